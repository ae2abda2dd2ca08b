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
#include "common/tracer.h"

namespace ls {

struct RenderOptions {
  std::string backend = "reference";   // reference | embree | opencl
  std::string structure = "linespace";  // grid | linespace
  std::string device;                   // opencl: --device NAME|INDEX ("" = default)
};

struct BuiltBackend {
  std::unique_ptr<Tracer> tracer;
  std::shared_ptr<void> buffers;            // whatever the tracer reads
  std::map<std::string, double> build_ms;   // per build step
  std::map<std::string, uint64_t> counts;   // structure statistics for --json
  // Set by backends that render a whole frame at once (opencl); else null and
  // common/frame.h's render_frame drives the tracer.
  std::function<Frame(const std::vector<ls_ray>&)> frame_renderer;
  double total_build_ms() const;
};

// Throws ls::Error for an unknown backend or structure.
BuiltBackend build_backend(const GridScene& scene, const RenderOptions& options);

}  // namespace ls

#endif
