// backend_factory.h: build the acceleration structure a command asked for.
//
// One place maps (backend, structure) to a ready Tracer, timing each build
// step and keeping the buffers alive as long as the tracer.
#ifndef LINESPACE_APP_BACKEND_FACTORY_H
#define LINESPACE_APP_BACKEND_FACTORY_H

#include <map>
#include <memory>
#include <string>

#include "common/grid_scene.h"
#include "common/tracer.h"

namespace ls {

struct RenderOptions {
  std::string backend = "reference";   // reference | embree
  std::string structure = "linespace";  // grid | linespace
};

struct BuiltBackend {
  std::unique_ptr<Tracer> tracer;
  std::shared_ptr<void> buffers;            // whatever the tracer reads
  std::map<std::string, double> build_ms;   // per build step
  std::map<std::string, uint64_t> counts;   // structure statistics for --json
  double total_build_ms() const;
};

// Throws ls::Error for an unknown backend or structure.
BuiltBackend build_backend(const GridScene& scene, const RenderOptions& options);

}  // namespace ls

#endif
