// backend_options.cpp: see backend_options.h.
#include "backend_options.h"

#include "app/structure/backend_factory.h"
#include "common/error.h"
#include "layout_option.h"
#include "line_space_rule.h"
#include "parsed_option.h"
#include "sort_option.h"
#include "trace_option.h"

namespace ls {

Backend parse_backend(const std::string& spelling) {
  for (Backend b : {Backend::reference, Backend::embree, Backend::opencl})
    if (spelling == backend_name(b)) return b;
  throw Error("unknown backend '" + spelling + "' (choose reference, embree or opencl)");
}

const char* backend_name(Backend backend) {
  switch (backend) {
    case Backend::embree: return "embree";
    case Backend::opencl: return "opencl";
    case Backend::reference: break;
  }
  return "reference";
}

Backend parse_building_backend(const std::string& spelling) {
  if (spelling == "reference") return Backend::reference;
  if (spelling == "opencl") return Backend::opencl;
  throw Error("unknown backend '" + spelling + "' (choose reference or opencl)");
}

void add_building_backend_option(CLI::App* cmd, Backend& backend, const std::string& help) {
  add_parsed_option(cmd, "--backend", backend, parse_building_backend, backend_name, help);
}

StructureKind parse_structure(const std::string& spelling) {
  if (spelling == "grid") return StructureKind::grid;
  if (spelling == "linespace") return StructureKind::linespace;
  throw Error("unknown structure '" + spelling + "' (choose grid or linespace)");
}

const char* structure_name(StructureKind structure) {
  return structure == StructureKind::grid ? "grid" : "linespace";
}

OpenClPasses parse_opencl_passes(const std::string& spelling) {
  if (spelling == "fused") return OpenClPasses::fused;
  if (spelling == "wavefront") return OpenClPasses::wavefront;
  throw Error("unknown --opencl-passes '" + spelling + "' (choose fused or wavefront)");
}

const char* opencl_passes_name(OpenClPasses passes) { return passes == OpenClPasses::fused ? "fused" : "wavefront"; }

void add_opencl_passes_option(CLI::App* cmd, OpenClPasses& passes) {
  add_parsed_option(cmd, "--opencl-passes", passes, parse_opencl_passes, opencl_passes_name,
                    "opencl: wavefront (primary hits, the shadow rays compacted, shading: separate passes) | "
                    "fused (a pixel's rays in one work-item); the same images");
}

void add_backend_options(CLI::App* cmd, RenderOptions& o) {
  add_parsed_option(cmd, "--backend", o.backend, parse_backend, backend_name, "reference | embree | opencl");
  cmd->add_option("--device", o.device, "OpenCL device: index or name (see 'linespace devices')");
  add_opencl_passes_option(cmd, o.opencl_passes);
  add_parsed_option(cmd, "--structure", o.structure, parse_structure, structure_name,
                    "grid | linespace (the exact line space)");
  add_line_space_option(cmd, o.line_space);
  add_layout_option(cmd, o.layout);
  add_sort_option(cmd, o.sort, "none | intersection | projection | mean-projection | depth-bound");
  add_parsed_option(cmd, "--trace", o.trace.method, parse_trace_method, trace_method_name,
                    "closest | first-candidate | first-nk | first-hit | exact-early-out (sorts by depth-bound itself)");
  cmd->add_option("--k", o.trace.k, "first-nk: test the first n/k candidates")->capture_default_str();
  cmd->add_option("--min-candidates", o.trace.min_candidates, "first-nk: test at least this many")
      ->capture_default_str();
  cmd->add_flag_function(
      "--plane", [&o](int64_t count) { o.trace.plane = count > 0 ? 1 : 0; },
      "Intersect candidate planes (first-candidate, first-nk)");
}

std::string describe_build(const RenderOptions& o) {
  return std::string(backend_name(o.backend)) + " " + structure_name(o.structure) + " (sort " +
         sort_method_name(o.sort) + ", trace " + trace_method_name(o.trace.method) + ")";
}

nlohmann::json backend_json(const RenderOptions& o) {
  nlohmann::json j;
  j["backend"] = backend_name(o.backend);
  j["structure"] = o.backend == Backend::embree ? "bvh" : structure_name(o.structure);
  if (o.backend == Backend::opencl) j["opencl_passes"] = opencl_passes_name(o.opencl_passes);
  if (o.structure == StructureKind::linespace && o.backend != Backend::embree) {
    j["line_space"] = line_space_rule_name(o.line_space);
    j["layout"] = layout_name(o.layout);
  }
  j["sort"] = o.backend == Backend::embree ? "none" : sort_method_name(sort_for_trace(o));  // the sort the build makes
  j["trace"] = trace_method_name(o.trace.method);
  j["k"] = o.trace.k;
  j["min_candidates"] = o.trace.min_candidates;
  j["plane"] = o.trace.plane != 0;
  return j;
}

}  // namespace ls
