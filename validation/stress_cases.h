// stress_cases.h: generated hard cases for every backend (issue 6), and the
// checks that judge a frame traced on them.
//
// Each case is a scene made in code (camera, lights, grid, patches, image
// size), snapped onto the lattice like any scene, with the rays aimed at its
// difficulty: the camera's rays, then (where the case has them) rays of its
// own in grid space, e.g. axis rays with -0.0 components, rays exactly through
// patch corners, voxel edges, voxel corners, mesh vertices and shared edges,
// rays lying in a voxel face plane or grazing a triangle's plane. Every case
// exists in two sizes: `small` (CI) and `full`.
//
// The checks of a frame (check_frame) need no trust in any tracer:
//   * against Embree (the same float rays, the same lattice triangles): each
//     pixel whose primary id differs is judged by the exact CGAL check of that
//     ray (exact_ray_check.h) and an exact comparison of the two hit distances:
//     the method is proven wrong (it claims a triangle the ray misses, misses a
//     triangle the ray meets in its interior, or reports a farther hit than one
//     the ray meets in its interior), Embree is proven wrong (the same, the other
//     way round), or it is a tie (the ray meets a triangle only on its boundary,
//     an edge or a vertex, or both hits are at exactly the same distance). A
//     wrong answer within float resolution (the ray passes within 2^-18 of the
//     coordinates' magnitude of the triangle's boundary, or the exact distances
//     agree to 2^-18) is a near tie: float tests cannot do better there;
//   * holes: a closed mesh of the case has a body certainly inside it (a ball or
//     box, from the snapped triangles); a ray that passes through that body but
//     misses, or hits beyond the body's entry (it saw through the surface), is a
//     hole; where every ray starts inside the mesh, every miss is a hole;
//   * shadows (cases with check_shadows): for each lit-facing light the ideal
//     segment from the exact primary hit point (the ray meets the hit triangle's
//     plane, exact) to the light is classified exactly against every triangle:
//     free, blocked (crosses a triangle's interior), or touching (meets a
//     triangle only on its boundary, or runs inside its plane: a tie). Acne: free
//     but the frame says shadowed. Leak: blocked but the frame says lit. The
//     traced shadow ray itself (offset origin, t in [0, tmax]) is judged exactly
//     too: where the frame contradicts it, the tracer is wrong (shadow_rays_wrong);
//     elsewhere acne and leaks come from the shading's design.
//   * Embree counts as proven wrong too where it has a hole and the method not;
//   * depth: every hit's t against the exact parameter where the ray meets the
//     reported triangle's plane (worst relative error; float allows 2^-24).
#ifndef LINESPACE_VALIDATION_STRESS_CASES_H
#define LINESPACE_VALIDATION_STRESS_CASES_H

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/frame.h"
#include "common/grid_scene.h"
#include "common/ray_triangle.h"
#include "common/scene.h"

namespace ls {

enum class StressSize { small, full };
// "small" or "full"; ls::Error otherwise.
StressSize parse_stress_size(const std::string& name);

// A closed mesh of a case: its triangles and a body certainly inside it, in grid space.
struct ClosedBody {
  std::string name;
  uint32_t first = 0, count = 0;  // triangles [first, first + count) of the scene
  bool ball = true;               // inner body: a ball (centre, radius) or a box (lo, hi)
  std::array<double, 3> centre{0, 0, 0};
  double radius = 0;
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
  bool origins_inside = false;    // every ray of the case starts inside this mesh: any miss is a hole
};

struct StressExactCache;  // exact shadow truths, computed once per case (stress_cases.cpp)

struct StressCase {
  std::string name;
  std::string aim;                // the difficulty, one line
  Scene scene;                    // world space: camera, lights, grid request, patches, image size
  GridScene grid_scene;           // the scene snapped; width = number of rays, height = 1
  std::vector<ls_ray> rays;       // grid space: the camera's rays, then the case's own
  size_t camera_rays = 0;         // how many of `rays` come from the camera
  std::vector<ClosedBody> closed;
  bool check_shadows = false;     // count acne and leaks (exact, per pixel and light)
  std::string base;               // a transformed copy of case `base` (same camera rays): compared with it too
  double base_scale = 1.0;        // world scale relative to the base: depths compare after dividing by it
  mutable std::shared_ptr<StressExactCache> exact;
};

// Every case (in this order), or those whose name contains `filter`.
std::vector<StressCase> make_stress_cases(StressSize size, const std::string& filter = "");

// Inputs that must be refused with an ls::Error before anything is traced.
struct BadInput {
  std::string name;
  std::string expected;           // a part of the error message
  std::function<void()> run;      // snaps, makes rays, validates: must throw ls::Error
};
std::vector<BadInput> bad_inputs();

// Throws ls::Error naming the first ray with a non-finite origin or direction,
// a zero direction, or NaN / reversed bounds. Every case's rays pass it.
void validate_rays(const std::vector<ls_ray>& rays);

// The judgement of one frame of a case.
struct FrameCheck {
  uint64_t rays = 0;                 // primary rays (pixels)
  uint64_t differ_from_embree = 0;   // primary id differs from Embree's
  uint64_t embree_proven_wrong = 0;  // ... and the exact check proves Embree wrong (not the method)
  uint64_t method_proven_wrong = 0;  // ... and the exact check proves the method wrong
  uint64_t ties = 0;                 // ... and neither is wrong: a ray through an edge or vertex, or equal distances
  uint64_t near_ties = 0;            // ... and either is wrong only within float resolution: the ray passes
                                     //     within 2^-18 of the coordinates' magnitude of an edge or vertex, or
                                     //     the two exact hit distances agree to 2^-18
  uint64_t shadow_differ = 0;        // same primary id as Embree, different set of visible lights
  uint64_t holes = 0, leaks = 0, acne = 0;
  uint64_t shadow_ties = 0;          // (pixel, light) pairs whose exact shadow segment only touches
  uint64_t shadow_checked = 0;       // (pixel, light) pairs judged for acne and leaks
  uint64_t shadow_rays_wrong = 0;    // (pixel, light) pairs where the traced shadow ray itself is answered wrong
                                     // (exact: it crosses a triangle's interior but the pixel is lit, or it
                                     // touches nothing but the pixel is shadowed). Acne and leaks with none of
                                     // these come from the shading (shadow offset, ray ending on the light).
  std::vector<uint64_t> acne_by_light, leaks_by_light;  // (pixel, light) pairs, per light
  double worst_depth_rel_err = 0.0;  // max |t - t_exact| / t_exact over the hits, t_exact the exact parameter
                                     // where the ray meets the reported triangle's plane
  std::string examples;              // the first pixels the method is proven wrong on, described
  std::string embree_examples;       // the first pixels Embree is proven wrong on
  std::string hole_examples;         // the first holes
  std::string worst_depth_example;   // the pixel of the worst depth error
  std::string shadow_examples;       // the first acne and leak pixels
};

// `embree` is Embree's frame of the same rays (and its own holes, leaks and acne
// are found by check_frame(c, embree, embree)).
FrameCheck check_frame(const StressCase& c, const Frame& frame, const Frame& embree);

// Against the base case of a transformed copy: pixels whose primary id differs,
// and the worst relative depth error (depths divided by c.base_scale).
struct BaseComparison {
  uint64_t differ = 0;
  double worst_depth_rel_err = 0.0;
};
BaseComparison compare_with_base(const StressCase& c, const Frame& frame, const Frame& base_frame);

}  // namespace ls

#endif
