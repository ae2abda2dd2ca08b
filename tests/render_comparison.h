// render_comparison.h: render one scene with two backends and count differences.
#ifndef LINESPACE_TESTS_RENDER_COMPARISON_H
#define LINESPACE_TESTS_RENDER_COMPARISON_H

#include <cmath>
#include <filesystem>
#include <string>

#include "app/backend_factory.h"
#include "common/camera_rays.h"
#include "common/frame.h"
#include "common/scene_loader.h"
#include "validation/exact_ray_check.h"

namespace ls {

struct Comparison {
  size_t pixels = 0;
  size_t id_differs = 0;      // primary-hit primitive differs
  size_t tie_differs = 0;     // ... of which both hits lie at the same depth (a shared edge or vertex)
  size_t edge_differs = 0;    // ... of which the exact check puts the ray on the boundary of a hit triangle
  size_t explained = 0;       // ties, boundary cases, or the second backend proven wrong
  size_t first_wrong = 0;     // ... of which the exact check says the first backend is wrong
  size_t second_wrong = 0;    // ... and the second backend is wrong
  size_t shadow_differs = 0;  // both hit the same primitive, but lit/shadowed state differs
  size_t rgb_differs = 0;
  std::string non_ties;       // the first differing pixels that are no ties, described
  double agreement() const { return pixels ? 1.0 - static_cast<double>(id_differs) / pixels : 1.0; }
};

// Exact verdict on the triangle `id` for the ray (miss for LS_NO_HIT).
inline ExactVerdict verdict(const GridScene& gs, const ls_ray& ray, uint32_t id) {
  if (id == LS_NO_HIT) return ExactVerdict::miss;
  const ls_vec3f* p = &gs.triangle_vertices[3 * static_cast<size_t>(id)];
  return exact_ray_triangle(ray, p[0], p[1], p[2]);
}

// Compare two frames of the same rays. Each pixel whose ids differ is
// classified: a tie (both at the same depth), a ray through the boundary of
// either hit triangle (exact check), and which side the exact check proves wrong
// (it claims a hit on a triangle the ray misses, or misses where the other's
// triangle is hit in its interior).
inline Comparison compare_frames(const GridScene& gs, const std::vector<ls_ray>& rays, const Frame& a, const Frame& b) {
  Comparison c;
  c.pixels = a.ids.size();
  for (size_t p = 0; p < c.pixels; ++p) {
    if (a.ids[p] != b.ids[p]) {
      ++c.id_differs;
      const float da = a.depth[p], db = b.depth[p];
      const ExactVerdict va = verdict(gs, rays[p], a.ids[p]), vb = verdict(gs, rays[p], b.ids[p]);
      c.edge_differs += va == ExactVerdict::boundary || vb == ExactVerdict::boundary;
      const bool a_wrong =
          (a.ids[p] != LS_NO_HIT && va == ExactVerdict::miss) || (a.ids[p] == LS_NO_HIT && vb == ExactVerdict::interior);
      const bool b_wrong =
          (b.ids[p] != LS_NO_HIT && vb == ExactVerdict::miss) || (b.ids[p] == LS_NO_HIT && va == ExactVerdict::interior);
      c.first_wrong += a_wrong;
      c.second_wrong += b_wrong;
      const bool tie = std::isfinite(da) && std::isfinite(db) && std::fabs(da - db) <= 1e-5f * std::fmax(da, db);
      const bool edge = va == ExactVerdict::boundary || vb == ExactVerdict::boundary;
      c.tie_differs += tie;
      c.explained += tie || edge || b_wrong;
      if (!(tie || edge) && c.id_differs - c.explained <= 5)
        c.non_ties += " pixel " + std::to_string(p) + ": id " + std::to_string(a.ids[p]) + " at t=" +
                      std::to_string(da) + " (exact: " + to_string(va) + ") vs id " + std::to_string(b.ids[p]) +
                      " at t=" + std::to_string(db) + " (exact: " + to_string(vb) + ");";
    } else if (a.lit_lights[p] != b.lit_lights[p]) {
      ++c.shadow_differs;
    }
    for (int k = 0; k < 3; ++k)
      if (a.rgb[3 * p + k] != b.rgb[3 * p + k]) {
        ++c.rgb_differs;
        break;
      }
  }
  return c;
}

// Render `scene_arg` at `size` x `size` with two backend configurations.
inline Comparison compare_backends(const std::string& scene_arg, int size, const RenderOptions& first,
                                   const RenderOptions& second, int grid = 0) {
  Scene scene = load_scene(scene_arg);
  scene.width = scene.height = size;
  if (grid > 0) scene.grid = GridRequest{grid, {0, 0, 0}};
  const GridScene gs = snap_to_lattice(scene, scene.grid, scene.patches);
  const auto rays = primary_rays(scene.camera, gs);
  BuiltBackend a = build_backend(gs, first);
  BuiltBackend b = build_backend(gs, second);
  return compare_frames(gs, rays, a.render(gs, rays), b.render(gs, rays));
}

// Path of a scene file of this checkout, or "" when its mesh is not available.
inline std::string checkout_scene(const std::string& name, const std::string& mesh) {
  const std::string shared = LINESPACE_SHARED_SCENES;
  if (!std::filesystem::exists(shared + "/" + mesh)) return "";
  return std::string(LINESPACE_SOURCE_DIR) + "/scenes/" + name + ".json";
}

}  // namespace ls

#endif
