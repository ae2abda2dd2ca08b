// render_comparison.h: render one scene with two backends and count differences.
#ifndef LINESPACE_TESTS_RENDER_COMPARISON_H
#define LINESPACE_TESTS_RENDER_COMPARISON_H

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "app/structure/auto_settings.h"
#include "app/structure/backend_factory.h"
#include "app/options/line_space_rule.h"
#include "common/camera_rays.h"
#include "common/frame.h"
#include "common/portable/shading.h"
#include "common/scene_input/scene_loader.h"
#include "validation/exact_ray_check.h"
#include "validation/frame_judgement.h"
#include "test_paths.h"

namespace ls {

struct Comparison {
  size_t pixels = 0;
  size_t id_differs = 0;      // primary-hit primitive differs; each such pixel is judged (frame_judgement.h):
  size_t ties = 0;            // ... neither side wrong: a shared edge or vertex, or the same distance
  size_t near_ties = 0;       // ... a side wrong only within float resolution
  size_t ties_without_cause = 0;  // ties and near ties on a ray whose geometry allows none (near_tie_possible,
                                  // hit_judgement.h): must be 0, so that ties cannot hide errors
  size_t first_wrong = 0;     // ... the exact check proves the first frame wrong
  size_t second_wrong = 0;    // ... and the second (a pixel where both are wrong counts in both)
  size_t shadow_differs = 0;  // both hit the same primitive, but lit/shadowed state differs
  size_t shadow_ties = 0;     // ... of which each side's own shadow ray is a tie (it touches a boundary) or
                              //     answered right (the two rays start at slightly different hit points)
  size_t shadow_first_wrong = 0, shadow_second_wrong = 0;  // ... a side's own shadow ray answered wrong
  size_t rgb_differs = 0;
  std::string non_ties;       // the first differing pixels that are no ties, described
  // The share of pixels with the same id; a comparison of no pixels is an error, not agreement.
  double agreement() const {
    if (pixels == 0) throw std::logic_error("render comparison of zero pixels");
    return 1.0 - static_cast<double>(id_differs) / pixels;
  }
};

// Exact answer for a traced shadow ray: 0 free, 1 blocked (meets a triangle's
// interior), 2 touching (meets triangles only on their boundary: a tie).
inline int exact_shadow_ray(const GridScene& gs, const ls_ray& ray) {
  const ls_vec3f end = ls_add(ray.o, ls_scale(ray.d, ray.tmax));
  const float lo[3] = {std::fmin(ray.o.x, end.x) - 1, std::fmin(ray.o.y, end.y) - 1, std::fmin(ray.o.z, end.z) - 1};
  const float hi[3] = {std::fmax(ray.o.x, end.x) + 1, std::fmax(ray.o.y, end.y) + 1, std::fmax(ray.o.z, end.z) + 1};
  int truth = 0;
  for (size_t t = 0; t < gs.triangle_count(); ++t) {
    const ls_vec3f* p = &gs.triangle_vertices[3 * t];
    bool outside = false;
    for (int k = 0; k < 3; ++k) {
      const float a = ls_comp(p[0], k), b = ls_comp(p[1], k), c = ls_comp(p[2], k);
      outside |= std::fmax(a, std::fmax(b, c)) < lo[k] || std::fmin(a, std::fmin(b, c)) > hi[k];
    }
    if (outside) continue;
    const ExactVerdict v = exact_ray_triangle(ray, p[0], p[1], p[2]);
    if (v == ExactVerdict::interior) return 1;
    if (v == ExactVerdict::boundary) truth = 2;
  }
  return truth;
}

// Whether `frame`'s lit state for light i at pixel p contradicts the exact
// answer for its own shadow ray (rebuilt from its hit as common/frame.cpp does).
inline bool shadow_answer_wrong(const GridScene& gs, const ls_ray& ray, const Frame& frame, size_t p, size_t i) {
  ls_ray shadow;
  if (!pixel_shadow_ray(gs, ray, frame, p, i, &shadow)) return false;  // no shadow ray
  const bool lit = (frame.lit_lights[p] >> i) & 1u;
  const int truth = exact_shadow_ray(gs, shadow);
  return (truth == 1 && lit) || (truth == 0 && !lit);
}

// Compare two frames of the same rays, judging every pixel whose ids differ
// and every shadow state that differs.
inline Comparison compare_frames(const GridScene& gs, const std::vector<ls_ray>& rays, const Frame& a, const Frame& b) {
  Comparison c;
  c.pixels = a.ids.size();
  for (size_t p = 0; p < c.pixels; ++p) {
    if (a.ids[p] != b.ids[p]) {
      ++c.id_differs;
      const PixelJudgement j = judge_pixel(gs, rays[p], a.ids[p], b.ids[p]);
      c.first_wrong += j.a_wrong;
      c.second_wrong += j.b_wrong;
      c.ties += j.tie;
      c.near_ties += j.near_tie;
      if ((j.tie || j.near_tie) && !near_tie_possible(gs, rays[p])) ++c.ties_without_cause;
      if (!j.tie && c.id_differs - c.ties <= 5)
        c.non_ties += " pixel " + std::to_string(p) + ": id " + std::to_string(a.ids[p]) + " at t=" +
                      std::to_string(a.depth[p]) + " (exact: " + to_string(j.hits.va) + ") vs id " +
                      std::to_string(b.ids[p]) + " at t=" + std::to_string(b.depth[p]) + " (exact: " +
                      to_string(j.hits.vb) + ");";
    } else if (a.lit_lights[p] != b.lit_lights[p]) {
      ++c.shadow_differs;
      bool a_wrong = false, b_wrong = false;
      for (size_t i = 0; i < gs.lights.size(); ++i) {
        if (((a.lit_lights[p] ^ b.lit_lights[p]) >> i & 1u) == 0) continue;
        a_wrong |= shadow_answer_wrong(gs, rays[p], a, p, i);
        b_wrong |= shadow_answer_wrong(gs, rays[p], b, p, i);
      }
      c.shadow_first_wrong += a_wrong;
      c.shadow_second_wrong += b_wrong;
      c.shadow_ties += !a_wrong && !b_wrong;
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
  resolve_auto_settings(scene, kAutoLineSpaceMinCandidates);  // a bare mesh's "auto"
  const GridScene gs = snap_to_lattice(scene, scene.grid, scene.patches);
  const auto rays = primary_rays(scene.camera, gs);
  BuiltBackend a = build_backend(gs, first);
  BuiltBackend b = build_backend(gs, second);
  return compare_frames(gs, rays, a.render(gs, rays), b.render(gs, rays));
}

// Path of a scene file of this checkout, or "" when its mesh is not available.
inline std::string checkout_scene(const std::string& name, const std::string& mesh) {
  const std::string shared = test_shared_scenes_dir();
  if (!std::filesystem::exists(shared + "/" + mesh)) return "";
  return std::string(test_source_dir()) + "/scenes/" + name + ".json";
}

}  // namespace ls

#endif
