// backend_options.h: the command-line options that choose what traces a frame
// (RenderOptions of backend_factory.h): backend, device, structure, line-space
// rule, layout, sort, trace method and its parameters. Registered in one place
// for every command that traces frames with one chosen method (render, play,
// view).
#ifndef LINESPACE_APP_BACKEND_OPTIONS_H
#define LINESPACE_APP_BACKEND_OPTIONS_H

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app/structure/backend_factory.h"
#include "gpu/opencl_tracer.h"

namespace ls {

// --backend, --device, --opencl-passes, --structure, --line-space, --layout,
// --sort, --trace, --k, --min-candidates, --plane.
void add_backend_options(CLI::App* cmd, RenderOptions& options);

// --opencl-passes fused|wavefront (OpenClPasses): how the OpenCL backend runs
// a frame's pixels.
void add_opencl_passes_option(CLI::App* cmd, std::string& passes);
// "fused" or "wavefront"; throws ls::Error for another name.
OpenClPasses parse_opencl_passes(const std::string& name);

// The options as the fields of a command's JSON: backend, structure ("bvh"
// for Embree), line_space and layout (line space only), sort, trace, k,
// min_candidates, plane.
nlohmann::json backend_json(const RenderOptions& options);

}  // namespace ls

#endif
