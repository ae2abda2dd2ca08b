// frame_judgement.h: the exact judgement of every pixel where two id maps of
// the same rays differ.
//
// Each differing pixel falls into a class by the exact check of its ray
// against both reported triangles (hit_judgement.h):
//   * tie: neither side wrong nor near: the ray meets a shared edge or vertex,
//     or both hits are at exactly the same distance;
//   * near tie: no side proven wrong, but a side wrong within float resolution;
//   * A proven wrong, B proven wrong: that side claims a triangle the ray
//     misses, misses a triangle the ray meets in its interior, or reports a
//     farther hit than such a triangle. Both sides can be proven wrong at one
//     pixel (each reports a triangle the ray misses): such a pixel counts in
//     both, so differ = ties + near_ties + a_proven_wrong + b_proven_wrong -
//     both_proven_wrong.
#ifndef LINESPACE_VALIDATION_FRAME_JUDGEMENT_H
#define LINESPACE_VALIDATION_FRAME_JUDGEMENT_H

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/grid_scene.h"
#include "validation/hit_judgement.h"

namespace ls {

// The class of one pixel whose ids differ.
struct PixelJudgement {
  HitJudgement hits;  // each side's verdict
  bool tie = false, near_tie = false, a_wrong = false, b_wrong = false;
};

// Judge one ray whose two answers a != b differ.
PixelJudgement judge_pixel(const GridScene& scene, const ls_ray& ray, uint32_t a, uint32_t b);

struct FrameJudgement {
  static constexpr size_t kExamples = 5;  // pixels kept per class
  size_t pixels = 0, differ = 0, ties = 0, near_ties = 0;
  size_t a_proven_wrong = 0, b_proven_wrong = 0, both_proven_wrong = 0;
  // The first kExamples pixel indices (row-major) of each class.
  std::vector<size_t> tie_examples, near_tie_examples, a_wrong_examples, b_wrong_examples;
};

// Judge every pixel where id maps a and b (one id per ray) differ.
FrameJudgement judge_frames(const GridScene& scene, const std::vector<ls_ray>& rays, const std::vector<uint32_t>& a,
                            const std::vector<uint32_t>& b);

}  // namespace ls

#endif
