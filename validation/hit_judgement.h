// hit_judgement.h: which of two answers for the same ray is proven wrong.
//
// Two tracers (a method and Embree, or two backends) report hits a and b (or
// LS_NO_HIT) for one ray. With the exact verdict of the ray against each
// reported triangle (exact_ray_check.h) and the exact distances of the hits,
// each side is
//   * wrong: it claims a triangle the ray misses, misses a triangle the ray
//     meets in its interior, or reports a farther hit than a triangle the ray
//     meets in its interior;
//   * near: wrong only within float resolution: the ray passes within 2^-18 of
//     the coordinates' magnitude of the triangle's boundary, or the two exact
//     hit distances agree to 2^-18 (float tests cannot do better there);
//   * right.
// Neither wrong nor near is a tie: a ray through a shared edge or vertex, or
// two hits at exactly the same distance.
#ifndef LINESPACE_VALIDATION_HIT_JUDGEMENT_H
#define LINESPACE_VALIDATION_HIT_JUDGEMENT_H

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/grid_scene.h"
#include "validation/exact_ray_check.h"

namespace ls {

enum class HitSide { right, near, wrong };

struct HitJudgement {
  HitSide a = HitSide::right, b = HitSide::right;
  ExactVerdict va = ExactVerdict::miss, vb = ExactVerdict::miss;  // the ray against triangle a, b
};

HitJudgement judge_hits(const GridScene& scene, const ls_ray& ray, uint32_t a, uint32_t b);

// Whether the ray's line passes within float resolution of the boundary of
// triangle `id` of the scene.
bool ray_near_boundary(const GridScene& scene, const ls_ray& ray, uint32_t id);

// Whether a near tie is possible on this ray at all, from the geometry alone
// (no tracer's answer): some triangle's boundary passes within float
// resolution of the ray at a parameter within its [tmin, tmax] (widened by
// that resolution), or two triangles whose interiors it crosses there are met
// at distances that agree to float resolution. judge_hits can call a side
// near only on such a ray, so the count over a frame's rays bounds the near
// ties of any comparison of two frames of those rays. Double precision, every
// triangle (brute force: for test scenes).
bool near_tie_possible(const GridScene& scene, const ls_ray& ray);
size_t count_near_tie_rays(const GridScene& scene, const std::vector<ls_ray>& rays);

}  // namespace ls

#endif
