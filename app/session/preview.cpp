// preview.cpp: see preview.h.
#include "preview.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace ls {

ImageSize preview_size(ImageSize full, int factor) {
  return {std::max(1, full.width / factor), std::max(1, full.height / factor)};
}

std::vector<uint8_t> enlarged_rgb(const Frame& frame, ImageSize full) {
  std::vector<uint8_t> rgb(static_cast<size_t>(full.width) * full.height * 3);
  for (int y = 0; y < full.height; ++y) {
    const size_t from_row = static_cast<size_t>(static_cast<int64_t>(y) * frame.height / full.height) * frame.width;
    for (int x = 0; x < full.width; ++x) {
      const size_t from = from_row + static_cast<size_t>(static_cast<int64_t>(x) * frame.width / full.width);
      std::copy_n(&frame.rgb[3 * from], 3, &rgb[3 * (static_cast<size_t>(y) * full.width + x)]);
    }
  }
  return rgb;
}

int automatic_preview_factor(double full_frame_ms, double target_ms) {
  if (!(full_frame_ms > target_ms)) return 1;
  const int factor = static_cast<int>(std::ceil(std::sqrt(full_frame_ms / target_ms)));
  return std::clamp(factor, 1, kMaxPreviewFactor);
}

int parse_preview_factor(const std::string& text, bool allow_auto) {
  if (allow_auto && text == "auto") return 0;
  // One digit: the factors are 1 to kMaxPreviewFactor (8).
  if (text.size() == 1 && text[0] >= '1' && text[0] - '0' <= kMaxPreviewFactor) return text[0] - '0';
  throw Error("--preview expects " + std::string(allow_auto ? "auto or " : "") + "a factor from 1 (none) to " +
              std::to_string(kMaxPreviewFactor) + ", got '" + text + "'");
}

}  // namespace ls
