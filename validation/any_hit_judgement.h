// any_hit_judgement.h: which of two blocked-or-not answers for the same
// any-hit ray (an ao ray of common/secondary_rays.h: the segment of points
// o + t d, t in [tmin, tmax]) is proven wrong.
//
// An any-hit answer names no triangle, so the judgement looks at every
// triangle near the segment (found through the voxel grid of the scene) and
// classifies the segment against each exactly (exact_ray_check.h, CGAL):
//   * blocks: the segment crosses the triangle's interior, away from the
//     triangle's boundary and from the segment's ends by more than float
//     resolution;
//   * near: it crosses within float resolution of the boundary or of an end
//     (the float test compares t with tmin and tmax), or misses by no more
//     than that: a float test may answer either way;
//   * touches: it meets the triangle only on its boundary (a tie);
//   * misses.
// Float resolution is hit_judgement.h's: 2^-18 of the coordinates'
// magnitude, and 2^-18 of the segment's parameter range at its ends.
//
// Two answers that differ are then: one side proven wrong (it says free where
// a triangle blocks, or blocked where every triangle misses), a near tie (no
// triangle blocks, one is near), or a tie (no triangle blocks or is near, one
// touches).
#ifndef LINESPACE_VALIDATION_ANY_HIT_JUDGEMENT_H
#define LINESPACE_VALIDATION_ANY_HIT_JUDGEMENT_H

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/grid_scene.h"
#include "common/voxel_grid_buffers.h"

namespace ls {

// The exact state of one any-hit segment against the scene.
enum class SegmentTruth { free, touches, near, blocked };

SegmentTruth segment_truth(const GridScene& scene, const VoxelGridBuffers& grid, const ls_ray& ray);

// The classes of the rays whose answers a and b differ (differ = ties +
// near_ties + a_proven_wrong + b_proven_wrong: one answer is blocked, the
// other free, so at most one side is wrong).
struct AnyHitJudgement {
  static constexpr size_t kExamples = 5;  // rays kept per proven-wrong class
  size_t rays = 0, differ = 0, ties = 0, near_ties = 0, a_proven_wrong = 0, b_proven_wrong = 0;
  std::vector<size_t> a_wrong_examples, b_wrong_examples;  // the first ray indices of each
};

// Judge every ray whose blocked flags in `a` and `b` (one byte per ray) differ.
AnyHitJudgement judge_any_hits(const GridScene& scene, const VoxelGridBuffers& grid, const std::vector<ls_ray>& rays,
                               const std::vector<uint8_t>& a, const std::vector<uint8_t>& b);

}  // namespace ls

#endif
