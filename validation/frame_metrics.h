// frame_metrics.h: the error of a frame against the Embree truth.
//
// Per pixel, against the truth frame of the same rays:
//   wrong id   the primary-hit primitive differs (holes and false hits included);
//   hole       the truth hits, the method misses;
//   false hit  the truth misses, the method hits;
//   shadow     both hit the same primitive but the set of visible lights differs;
// depth_rel_err is the mean |t - t_truth| / t_truth over pixels that both hit;
// rmse and psnr compare the 8-bit images (OpenImageIO's compare, values in [0,1]).
#ifndef LINESPACE_VALIDATION_FRAME_METRICS_H
#define LINESPACE_VALIDATION_FRAME_METRICS_H

#include <cstdint>
#include <vector>

#include "common/frame.h"

namespace ls {

struct FrameError {
  uint64_t pixels = 0, wrong_id = 0, holes = 0, false_hits = 0, shadow_wrong = 0;
  double depth_rel_err = 0.0, rmse = 0.0, psnr = 0.0;
  double pct(uint64_t n) const { return pixels ? 100.0 * static_cast<double>(n) / pixels : 0.0; }
};

FrameError frame_error(const Frame& method, const Frame& truth);

// The image that shows where the error is: the truth image darkened, with
// wrong-id pixels red, holes blue, false hits yellow and wrong shadows magenta.
std::vector<uint8_t> difference_image(const Frame& method, const Frame& truth);

}  // namespace ls

#endif
