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
  // One entry per kind of problem the loader worked around (load_warning.h).
  j["warnings"] = nlohmann::json::array();
  for (const LoadWarning& w : scene.warnings)
    j["warnings"].push_back({{"kind", w.kind}, {"count", w.count}, {"message", w.message}});
  return j;
}

}  // namespace ls
