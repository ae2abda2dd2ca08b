// backend_options.cpp: see backend_options.h.
#include "backend_options.h"

#include "common/error.h"
#include "layout_option.h"
#include "line_space_rule.h"

namespace ls {

void add_backend_options(CLI::App* cmd, RenderOptions& o) {
  cmd->add_option("--backend", o.backend, "reference | embree | opencl")->capture_default_str();
  cmd->add_option("--device", o.device, "OpenCL device: index or name (see 'linespace devices')");
  add_opencl_passes_option(cmd, o.opencl_passes);
  cmd->add_option("--structure", o.structure, "grid | linespace (the exact line space)")->capture_default_str();
  add_line_space_option(cmd, o.line_space);
  add_layout_option(cmd, o.layout);
  cmd->add_option("--sort", o.sort, "none | intersection | projection | mean-projection | depth-bound")
      ->capture_default_str();
  cmd->add_option("--trace", o.trace, "closest | first-candidate | first-nk | first-hit | exact-early-out (sorts by depth-bound itself)")
      ->capture_default_str();
  cmd->add_option("--k", o.k, "first-nk: test the first n/k candidates")->capture_default_str();
  cmd->add_option("--min-candidates", o.min_candidates, "first-nk: test at least this many")->capture_default_str();
  cmd->add_flag("--plane", o.plane, "Intersect candidate planes (first-candidate, first-nk)");
}

void add_opencl_passes_option(CLI::App* cmd, std::string& passes) {
  cmd->add_option("--opencl-passes", passes,
                  "opencl: wavefront (primary hits, the shadow rays compacted, shading: separate passes) | "
                  "fused (a pixel's rays in one work-item); the same images")
      ->capture_default_str();
}

OpenClPasses parse_opencl_passes(const std::string& name) {
  if (name == "fused") return OpenClPasses::fused;
  if (name == "wavefront") return OpenClPasses::wavefront;
  throw Error("unknown --opencl-passes '" + name + "' (choose fused or wavefront)");
}

nlohmann::json backend_json(const RenderOptions& o) {
  nlohmann::json j;
  j["backend"] = o.backend;
  j["structure"] = o.backend == "embree" ? "bvh" : o.structure;
  if (o.backend == "opencl") j["opencl_passes"] = o.opencl_passes;
  if (o.structure == "linespace" && o.backend != "embree") {
    j["line_space"] = o.line_space;
    j["layout"] = o.layout;
  }
  j["sort"] = o.backend == "embree" ? "none" : sort_method_name(sort_for_trace(o));  // the sort the build makes
  j["trace"] = o.trace;
  j["k"] = o.k;
  j["min_candidates"] = o.min_candidates;
  j["plane"] = o.plane;
  return j;
}

}  // namespace ls
