// stress_checks.h: the judgement of a frame traced on a stress case
// (stress_cases.h), counted per case, backend and method.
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
//     too: where the frame contradicts it, the tracer is wrong (shadow_rays_wrong).
//     Where the traced ray is answered right but differs from the ideal segment,
//     the shadow offset decided. The traced ray stays within the offset of the
//     ideal segment from start to end, so that can only happen near a triangle
//     whose boundary passes within the offset of the segment: those pairs are
//     offset ties (shadow_offset_ties, a shadow border moved by at most the
//     offset); the rest are acne and leaks.
//   * Embree counts as proven wrong too where it has a hole and the method not;
//   * depth: every hit's t against the exact parameter where the ray meets the
//     reported triangle's plane (worst relative error; float allows 2^-24).
//
// compare_with_grid compares a line space frame with the grid's frame of the
// same backend. The line space is proven to test every triangle whose closed
// geometry meets the exact ray segment inside a voxel (docs/line_space.md),
// not to reproduce every answer of the float watertight test: where
// that test reports a hit for a triangle the exact ray misses (near its edge),
// the grid, which tests the voxel's whole list, can report it and the line
// space not. Each differing pixel is judged exactly (hit_judgement.h): a side
// proven wrong is an error, a near tie is allowed and counted.
//
// compare_with_base compares a transformed copy of a case with its base case:
// the same camera rays must hit the same triangles at depths that agree once
// divided by the copy's scale.
#ifndef LINESPACE_VALIDATION_STRESS_CHECKS_H
#define LINESPACE_VALIDATION_STRESS_CHECKS_H

#include <cstdint>
#include <string>
#include <vector>

#include "common/frame.h"
#include "validation/stress_cases.h"

namespace ls {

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
  uint64_t near_tie_rays = 0;        // rays on which a tie or near tie is possible at all, from the case's
                                     // geometry alone (near_tie_possible, hit_judgement.h): ties + near_ties
                                     // can only come from these
  uint64_t ties_without_cause = 0;   // ties and near ties on other rays: an error of the judgement
  uint64_t shadow_differ = 0;        // same primary id as Embree, different set of visible lights
  uint64_t holes = 0, leaks = 0, acne = 0;
  uint64_t shadow_ties = 0;          // (pixel, light) pairs whose exact shadow segment only touches
  uint64_t shadow_checked = 0;       // (pixel, light) pairs judged for acne and leaks
  uint64_t shadow_offset_ties = 0;   // (pixel, light) pairs shadowed or lit against the ideal segment where a
                                     // deciding triangle's boundary passes within the shadow offset (plus float
                                     // resolution) of it: the offset ray cannot decide; neither acne nor leak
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

// A line space frame against the grid's frame of the same rays: pixels whose
// primary id differs, each judged exactly.
struct GridComparison {
  uint64_t differ = 0;       // primary id differs from the grid's
  uint64_t ties = 0;         // ... neither side wrong: a shared edge or vertex, or the same distance
  uint64_t near_ties = 0;    // ... a side wrong only within float resolution
  uint64_t ties_without_cause = 0;  // ties and near ties on a ray whose geometry allows none
  uint64_t method_wrong = 0; // ... the line space proven wrong
  uint64_t grid_wrong = 0;   // ... the grid proven wrong
  std::string examples;      // the first differing pixels that are not ties, described
};
GridComparison compare_with_grid(const StressCase& c, const Frame& frame, const Frame& grid_frame);

// Against the base case of a transformed copy: pixels whose primary id differs,
// and the worst relative depth error (depths divided by c.base_scale).
struct BaseComparison {
  uint64_t differ = 0;
  double worst_depth_rel_err = 0.0;
};
BaseComparison compare_with_base(const StressCase& c, const Frame& frame, const Frame& base_frame);

}  // namespace ls

#endif
