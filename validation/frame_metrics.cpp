// frame_metrics.cpp: error counts, depth error and image error against the truth.
#include "frame_metrics.h"

#include <cmath>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "common/error.h"

namespace ls {
namespace {

OIIO::ImageBuf as_image(const Frame& f) {
  OIIO::ImageBuf image(OIIO::ImageSpec(f.width, f.height, 3, OIIO::TypeDesc::UINT8));
  image.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, f.rgb.data());
  return image;
}

}  // namespace

FrameError frame_error(const Frame& m, const Frame& truth) {
  if (m.ids.size() != truth.ids.size()) throw Error("frames of different sizes cannot be compared");
  FrameError e;
  e.pixels = m.ids.size();
  double depth_sum = 0.0;
  uint64_t both_hit = 0;
  for (size_t p = 0; p < e.pixels; ++p) {
    const bool mh = m.ids[p] != LS_NO_HIT, th = truth.ids[p] != LS_NO_HIT;
    if (m.ids[p] != truth.ids[p]) ++e.wrong_id;
    if (th && !mh) ++e.holes;
    if (!th && mh) ++e.false_hits;
    if (mh && th) {
      ++both_hit;
      depth_sum += std::fabs(static_cast<double>(m.depth[p]) - truth.depth[p]) / truth.depth[p];
      if (m.ids[p] == truth.ids[p] && m.lit_lights[p] != truth.lit_lights[p]) ++e.shadow_wrong;
    }
  }
  e.depth_rel_err = both_hit ? depth_sum / both_hit : 0.0;
  const OIIO::ImageBufAlgo::CompareResults r = OIIO::ImageBufAlgo::compare(as_image(m), as_image(truth), 1.0f, 1.0f, 0.0f, 0.0f);
  e.rmse = r.rms_error;
  e.psnr = r.PSNR;
  return e;
}

std::vector<uint8_t> difference_image(const Frame& m, const Frame& truth) {
  std::vector<uint8_t> rgb(truth.rgb.size());
  for (size_t p = 0; p < truth.ids.size(); ++p) {
    const bool mh = m.ids[p] != LS_NO_HIT, th = truth.ids[p] != LS_NO_HIT;
    uint8_t c[3];
    if (th && !mh) c[0] = 0, c[1] = 80, c[2] = 255;                // hole: blue
    else if (!th && mh) c[0] = 255, c[1] = 230, c[2] = 0;          // false hit: yellow
    else if (m.ids[p] != truth.ids[p]) c[0] = 255, c[1] = 0, c[2] = 0;  // wrong id: red
    else if (m.lit_lights[p] != truth.lit_lights[p]) c[0] = 255, c[1] = 0, c[2] = 255;  // shadow: magenta
    else
      for (int k = 0; k < 3; ++k) c[k] = static_cast<uint8_t>(truth.rgb[3 * p + k] / 3);  // correct: dimmed truth
    for (int k = 0; k < 3; ++k) rgb[3 * p + k] = c[k];
  }
  return rgb;
}

}  // namespace ls
