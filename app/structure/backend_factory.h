// backend_factory.h: build the acceleration structure a command asked for.
//
// One place maps (backend, structure) to a ready Tracer, timing each build
// step and keeping the buffers alive as long as the tracer.
#ifndef LINESPACE_APP_BACKEND_FACTORY_H
#define LINESPACE_APP_BACKEND_FACTORY_H

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/frame.h"
#include "common/grid_scene.h"
#include "common/portable/trace_methods.h"
#include "common/tracer.h"
#include "app/structure/render_options.h"
#include "reference/sort_candidates.h"

namespace ls {

// ls::Error where a trace method's parameters do not fit it: k or
// min_candidates below 1, the plane variant of a method that has none.
void check_trace_method(const ls_trace_method& method);
// The sort the build makes: the options', except that exact-early-out always
// takes its depth-bound sort (build_backend notes on stderr when the options
// named another).
SortMethod sort_for_trace(const RenderOptions& options);

struct BuiltBackend {
  std::unique_ptr<Tracer> tracer;
  std::shared_ptr<void> buffers;            // whatever the tracer reads
  std::map<std::string, double> build_ms;   // per build step
  std::map<std::string, uint64_t> counts;   // structure statistics for --json
  // Set by the backend that makes a camera's rays where it traces the frame
  // (opencl); else null and primary_rays makes them on the host.
  std::function<Frame(const Camera&, ImageSize)> camera_renderer;
  // Where the structure serves every trace method (the line space: a method
  // only chooses which candidates of its lists are tested), this replaces
  // the tracer (and the camera renderer) by one for another method, without
  // building anything again; null where there is one method only (the grid,
  // Embree).
  std::function<void(BuiltBackend&, ls_trace_method)> switch_method;
  double total_build_ms() const;
  // One frame of `camera` (primary_rays' rays): the backend's own renderer,
  // or render_frame with the tracer over primary_rays (made inside, so the
  // frame's CPU time includes them on every backend).
  Frame render(const GridScene& scene, const Camera& camera) const;
  // The same at another image size than the scene's (view's preview while moving).
  Frame render(const GridScene& scene, const Camera& camera, ImageSize size) const;
  // One frame of given rays (one per pixel), as above.
  Frame render(const GridScene& scene, const std::vector<ls_ray>& rays) const;
};

// ls::Error for a combination no backend builds (check_trace_method, a sort
// or trace method on the plain grid); nothing is built.
void check_render_options(const RenderOptions& options);

// check_render_options, then the build.
BuiltBackend build_backend(const GridScene& scene, const RenderOptions& options);

}  // namespace ls

#endif
