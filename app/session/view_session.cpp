// view_session.cpp: see view_session.h.
#include "view_session.h"

#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "app/options/backend_options.h"
#include "app/options/layout_option.h"
#include "app/options/line_space_rule.h"
#include "app/options/sort_option.h"
#include "app/options/trace_option.h"
#include "app/session/preview.h"
#include "common/error.h"

namespace ls {
namespace {

// How many built structures the session keeps.
constexpr size_t kKeptBuilds = 4;

// What decides a build: the backend, the structure and its options, the
// shadows (the OpenCL tracer keeps the shading it was made with).
std::string build_key(const ViewSettings& s) {
  const RenderOptions& o = s.options;
  // The sort the build makes (exact-early-out takes its own, backend_factory.h).
  return fmt::format("{}|{}|{}|{}|{}|{}|{}", backend_name(o.backend), o.device, structure_name(o.structure),
                     line_space_rule_name(o.line_space), layout_name(o.layout), sort_method_name(sort_for_trace(o)),
                     s.shadows);
}

// What a build traces with: the trace method and its parameters.
std::string method_key(const RenderOptions& o) {
  return fmt::format("{}|{}|{}|{}", o.trace.method, o.trace.k, o.trace.min_candidates, o.trace.plane);
}

bool parse_switch(const std::string& name, const std::string& value) {
  if (value == "on") return true;
  if (value == "off") return false;
  throw Error(fmt::format("setting {} expects on or off, got '{}'", name, value));
}

int parse_count(const std::string& name, const std::string& value) {
  size_t used = 0;
  int n = 0;
  try {
    n = std::stoi(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || n < 1) throw Error(fmt::format("setting {} expects a positive integer, got '{}'", name, value));
  return n;
}

}  // namespace

ViewSession::ViewSession(const std::string& scene_argument, const SceneOverrides& overrides,
                         const RenderOptions& options) {
  scene_ = load_scene_with(scene_argument, overrides, options.line_space);
  grid_scene_ = snap_to_lattice(scene_, scene_.grid, scene_.patches);
  camera_ = scene_.camera;
  const Bounds b = scene_bounds(scene_);
  double diagonal2 = 0;
  for (int k = 0; k < 3; ++k) diagonal2 += (b.hi[k] - b.lo[k]) * (b.hi[k] - b.lo[k]);
  fly_step_ = diagonal2 > 0 ? std::sqrt(diagonal2) / 50.0 : 1.0;
  check_render_options(options);
  settings_.options = options;
  settings_.shadows = scene_.shadows;
  grid_scene_.shading.cast_shadows = settings_.shadows ? 1 : 0;
}

void ViewSession::set_camera(const Camera& camera) {
  camera_ = camera;
  dirty_ = true;
}

const BuiltBackend& ViewSession::built_for(const ViewSettings& s) {
  check_render_options(s.options);
  const std::string key = build_key(s), method = method_key(s.options);
  for (auto it = built_.begin(); it != built_.end(); ++it)
    if (it->key == key) {
      built_.splice(built_.begin(), built_, it);  // newest first
      Kept& kept = built_.front();
      // Another trace method on the same line space: a new tracer, no build
      // (the grid and Embree have only one method: nothing to switch).
      if (kept.method != method && kept.built->switch_method) {
        kept.built->switch_method(*kept.built, s.options.trace);
        std::fprintf(stderr, "view: trace %s on the structure built\n", trace_method_name(s.options.trace.method));
      }
      kept.method = method;
      return *kept.built;
    }
  // Not built yet: build (the OpenCL tracer keeps the shading of the scene it was built with).
  std::fprintf(stderr, "view: building %s ...\n", describe_build(s.options).c_str());
  grid_scene_.shading.cast_shadows = s.shadows ? 1 : 0;
  auto built = std::make_shared<BuiltBackend>(build_backend(grid_scene_, s.options));
  std::fprintf(stderr, "view: built in %.1f ms\n", built->total_build_ms());
  built_.push_front(Kept{key, method, built});
  if (built_.size() > kKeptBuilds) built_.pop_back();
  return *built;
}

void ViewSession::apply(const ViewSettings& settings) {
  const bool old_shadows = grid_scene_.shading.cast_shadows != 0;
  try {
    build_ms_ = built_for(settings).total_build_ms();
  } catch (...) {
    grid_scene_.shading.cast_shadows = old_shadows ? 1 : 0;
    throw;
  }
  grid_scene_.shading.cast_shadows = settings.shadows ? 1 : 0;
  settings_ = settings;
  dirty_ = true;
}

ViewSettings with_setting(const ViewSettings& settings, const std::string& name, const std::string& value) {
  ViewSettings s = settings;
  RenderOptions& o = s.options;
  if (name == "backend") o.backend = parse_backend(value);
  else if (name == "structure") o.structure = parse_structure(value);
  else if (name == "line-space") o.line_space = parse_line_space_rule(value);
  else if (name == "layout") o.layout = parse_layout(value);
  else if (name == "sort") o.sort = parse_sort_method(value);
  else if (name == "trace") o.trace.method = parse_trace_method(value);
  else if (name == "k") o.trace.k = parse_count(name, value);
  else if (name == "min-candidates") o.trace.min_candidates = parse_count(name, value);
  else if (name == "plane") o.trace.plane = parse_switch(name, value) ? 1 : 0;
  else if (name == "shadows") s.shadows = parse_switch(name, value);
  else if (name == "overlay") s.overlay = parse_switch(name, value);
  else throw Error("no setting named '" + name + "'");
  return s;
}

void ViewSession::set(const std::string& name, const std::string& value) { apply(with_setting(settings_, name, value)); }

bool ViewSession::needs_build(const ViewSettings& settings) const {
  const std::string key = build_key(settings);
  for (const Kept& kept : built_)
    if (kept.key == key) return false;
  return true;
}

bool ViewSession::approximate() const {
  return settings_.options.backend != Backend::embree && !ls_is_exact_method(settings_.options.trace);
}

bool ViewSession::update(int preview) {
  if (!dirty_ && !(preview == 1 && shown_preview_ != 1)) return false;
  const BuiltBackend& built = built_for(settings_);
  build_ms_ = built.total_build_ms();
  const ImageSize full = grid_scene_.image_size();
  frame_ = built.render(grid_scene_, camera_, preview > 1 ? preview_size(full, preview) : full);
  shown_preview_ = preview > 1 ? preview : 1;
  enlarged_ = preview > 1 ? enlarged_rgb(frame_, full) : std::vector<uint8_t>{};
  error_.reset();
  difference_.clear();
  if (approximate() && shown_preview_ == 1) {
    // Embree's frame at the same camera: the truth for the live error.
    if (!embree_) {
      embree_ = std::make_shared<BuiltBackend>(build_backend(grid_scene_, render_options(Backend::embree)));
    }
    const Frame truth = embree_->render(grid_scene_, camera_);
    error_ = frame_error(frame_, truth);
    difference_ = difference_image(frame_, truth);
  }
  dirty_ = false;
  return true;
}

const std::vector<uint8_t>& ViewSession::displayed_rgb() const {
  if (settings_.overlay && !difference_.empty()) return difference_;
  return shown_preview_ > 1 ? enlarged_ : frame_.rgb;
}

}  // namespace ls
