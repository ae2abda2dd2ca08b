// backend_options.h: the command-line options that choose what traces a frame
// (RenderOptions, app/structure/render_options.h): backend, device, structure,
// line-space rule, layout, sort, trace method and its parameters. Registered
// in one place for every command that traces frames with one chosen method
// (render, play, view); each is parsed as the command line is read.
#ifndef LINESPACE_APP_BACKEND_OPTIONS_H
#define LINESPACE_APP_BACKEND_OPTIONS_H

#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app/structure/render_options.h"

namespace ls {

// --backend, --device, --opencl-passes, --structure, --line-space, --layout,
// --sort, --trace, --k, --min-candidates, --plane.
void add_backend_options(CLI::App* cmd, RenderOptions& options);

// "reference", "embree" or "opencl"; ls::Error for another name.
Backend parse_backend(const std::string& spelling);
const char* backend_name(Backend backend);
// A backend that builds the structure's buffers (reference or opencl), for
// the commands that look at them or measure them against Embree.
Backend parse_building_backend(const std::string& spelling);
// --backend for those commands, into `backend`.
void add_building_backend_option(CLI::App* cmd, Backend& backend, const std::string& help);

// "grid" or "linespace"; ls::Error for another name.
StructureKind parse_structure(const std::string& spelling);
const char* structure_name(StructureKind structure);

// --opencl-passes fused|wavefront (OpenClPasses): how the OpenCL backend runs
// a frame's pixels.
void add_opencl_passes_option(CLI::App* cmd, OpenClPasses& passes);
OpenClPasses parse_opencl_passes(const std::string& spelling);
const char* opencl_passes_name(OpenClPasses passes);

// "BACKEND STRUCTURE (sort SORT, trace TRACE)", as the view says what it builds.
std::string describe_build(const RenderOptions& options);

// The options as the fields of a command's JSON: backend, structure ("bvh"
// for Embree), line_space and layout (line space only), sort, trace, k,
// min_candidates, plane.
nlohmann::json backend_json(const RenderOptions& options);

}  // namespace ls

#endif
