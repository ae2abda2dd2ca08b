// view_session.h: what `linespace view` shows, without the window.
//
// The session holds the scene on its lattice, the current camera and
// settings, and the structures built for them; it traces the frame the window
// displays. A change of camera only re-traces (the rays of the new camera in
// the same grid space); a change of the trace method, k, min-candidates or
// plane on a line space makes only a new tracer on the same structure
// (BuiltBackend::switch_method); any other setting re-builds (the structures
// of the last few settings are kept, so switching back is immediate). For an
// approximate trace method (anything but closest on our backends) it also
// traces Embree's frame at the same camera and measures the error against
// it (validation/frame_metrics.h); the overlay shows its difference image,
// in the colours of `accuracy --images`.
#ifndef LINESPACE_APP_VIEW_SESSION_H
#define LINESPACE_APP_VIEW_SESSION_H

#include <list>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/structure/backend_factory.h"
#include "app/options/scene_options.h"
#include "common/frame.h"
#include "common/grid_scene.h"
#include "common/scene.h"
#include "validation/frame_metrics.h"

namespace ls {

struct ViewSettings {
  RenderOptions options;
  bool shadows = true;
  bool overlay = false;  // show the difference image against Embree (approximate methods)
};

// `settings` with one setting changed, by its script name (view_script.h) and
// value; ls::Error for a bad name or value (not yet for a combination no
// backend builds: check_render_options).
ViewSettings with_setting(const ViewSettings& settings, const std::string& name, const std::string& value);

class ViewSession {
 public:
  // Loads and snaps the scene; the structure of `options` is built by the
  // first update() (so a window can open first and say so).
  ViewSession(const std::string& scene_argument, const SceneOverrides& overrides, const RenderOptions& options);

  const Scene& scene() const { return scene_; }
  const GridScene& grid_scene() const { return grid_scene_; }
  int width() const { return grid_scene_.width; }
  int height() const { return grid_scene_.height; }

  const Camera& camera() const { return camera_; }
  void set_camera(const Camera& camera);
  void reset_camera() { set_camera(scene_.camera); }
  // World units of one fly step: 1/50 of the diagonal of the scene's bounds.
  double fly_step() const { return fly_step_; }

  const ViewSettings& settings() const { return settings_; }
  // Switch to `settings`, building what they need; on ls::Error (a bad
  // value, a combination no backend builds) the old settings stay.
  void apply(const ViewSettings& settings);
  // One setting by its script name (view_script.h) and value.
  void set(const std::string& name, const std::string& value);
  // Whether switching to `settings` builds a structure (none kept serves them).
  bool needs_build(const ViewSettings& settings) const;

  // Trace the frame if the camera or the settings changed since the last
  // one, at 1/`preview` of the image's size (app/session/preview.h; 1: the
  // full image), or the full image if a preview is shown and `preview` is 1
  // (the camera came to rest); true when it traced. The error against
  // Embree is measured on full frames only.
  bool update(int preview = 1);
  const Frame& frame() const { return frame_; }
  // The factor of the frame shown: 1 for the full image.
  int shown_preview() const { return shown_preview_; }
  // The pixels to display, at the image's size: the frame (a preview
  // enlarged), or with the overlay on (approximate methods, full frames) the
  // difference image against Embree.
  const std::vector<uint8_t>& displayed_rgb() const;
  // Whether the current method is approximate, and its error against Embree.
  bool approximate() const;
  const std::optional<FrameError>& error() const { return error_; }
  double build_ms() const { return build_ms_; }

 private:
  const BuiltBackend& built_for(const ViewSettings& settings);

  Scene scene_;
  GridScene grid_scene_;
  Camera camera_;
  double fly_step_ = 1.0;
  ViewSettings settings_;
  // The structures of the last settings built, newest first, by their key,
  // each with the trace method it traces with now.
  struct Kept {
    std::string key, method;
    std::shared_ptr<BuiltBackend> built;
  };
  std::list<Kept> built_;
  std::shared_ptr<BuiltBackend> embree_;
  double build_ms_ = 0.0;
  bool dirty_ = true;
  Frame frame_;
  int shown_preview_ = 1;
  std::vector<uint8_t> enlarged_;  // a preview's pixels at the image's size
  std::optional<FrameError> error_;
  std::vector<uint8_t> difference_;
};

}  // namespace ls

#endif
