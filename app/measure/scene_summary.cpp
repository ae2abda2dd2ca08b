// scene_summary.cpp: see scene_summary.h.
#include "scene_summary.h"

namespace ls {

nlohmann::json scene_summary(const Scene& scene, const GridScene& grid_scene) {
  nlohmann::json j;
  j["scene"] = scene.name;
  j["triangles"] = grid_scene.triangle_count();
  j["grid"] = {grid_scene.grid.res[0], grid_scene.grid.res[1], grid_scene.grid.res[2]};
  j["patches"] = grid_scene.grid.patches;
  j["size"] = {grid_scene.width, grid_scene.height};
  // What --grid auto / --patches auto chose, and what the model expected of it
  // (app/structure/auto_settings.h); null when the scene gave both explicitly.
  const AutoSettingsChoice& a = scene.auto_settings;
  j["auto_settings"] = nullptr;
  if (a.any())
    j["auto_settings"] = {{"grid", a.grid_auto ? "auto" : "given"},
                          {"patches", a.patches_auto ? "auto" : "given"},
                          {"chosen_grid", a.longest_axis},
                          {"chosen_patches", a.patches},
                          {"expected_tests_per_ray", a.expected_tests_per_ray},
                          {"expected_cost_per_ray", a.expected_cost_per_ray},
                          {"expected_bytes", a.expected_bytes},
                          {"expected_build_ms", a.expected_build_ms},
                          {"expected_line_space_voxels", a.line_space_voxels},
                          {"expected_shafts", a.shafts},
                          {"expected_shaft_candidates", a.shaft_candidates}};
  // One entry per kind of problem the loader worked around (load_warning.h).
  j["warnings"] = nlohmann::json::array();
  for (const LoadWarning& w : scene.warnings)
    j["warnings"].push_back({{"kind", w.kind}, {"count", w.count}, {"message", w.message}});
  return j;
}

}  // namespace ls
