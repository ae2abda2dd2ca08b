// preview.h: the reduced frame `view` traces while the camera moves.
//
// While the camera moves, the viewer traces the image at 1/F of its width and
// height (F^2 fewer rays) and shows it enlarged, each traced pixel a block of
// F x F; once the camera is still it traces the full image. Blender's viewport
// and OSPRay's example viewer do the same. `play --preview F` traces every
// frame of a path this way, so the moving frame rate is measured headless.
#ifndef LINESPACE_APP_SESSION_PREVIEW_H
#define LINESPACE_APP_SESSION_PREVIEW_H

#include <cstdint>
#include <string>
#include <vector>

#include "common/frame.h"
#include "common/grid_scene.h"

namespace ls {

// The largest preview factor: a preview keeps at least 1/64 of the rays.
constexpr int kMaxPreviewFactor = 8;

// The image traced for a preview of factor F: 1/F of each side, at least one pixel.
ImageSize preview_size(ImageSize full, int factor);

// `frame` (a preview) enlarged to `full` by nearest pixel: pixel (x, y) of the
// result is pixel (x * w / W, y * h / H) of the frame.
std::vector<uint8_t> enlarged_rgb(const Frame& frame, ImageSize full);

// The factor for a moving camera when `--preview auto`: the least F whose
// preview is predicted to take at most `target_ms`, from the last full frame's
// time (the trace time is about proportional to the rays), at most kMaxPreviewFactor.
int automatic_preview_factor(double full_frame_ms, double target_ms);

// `--preview`: "auto" (0) or a factor from 1 (no preview) to kMaxPreviewFactor;
// ls::Error naming the accepted values otherwise.
int parse_preview_factor(const std::string& text, bool allow_auto);

}  // namespace ls

#endif
