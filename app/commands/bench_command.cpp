// bench_command.cpp: `linespace bench SCENE ...`: build and frame times of every
// backend and exact structure, measured in one run, as JSON.
//
// For each configuration (Embree; reference grid and line space; OpenCL grid
// and line space where an OpenCL device is present) the structure is built
// once and F frames are rendered; the frame time is the median. Ratios are
// taken against Embree's frame time measured in the same run on the same
// machine, so the numbers can be compared across machines. Speed goals live
// here, never in tests.
//
// --traces adds line-space rows for other trace methods (closest hit by
// default; exact-early-out sorts by its depth bound, the others read the
// lists of --sort; NAME+plane is a plane variant), each timed as a
// configuration of its own. Methods in a row on the same lists share one
// build (BuiltBackend::switch_method), and report its build time.
//
// --rays adds ray kinds beyond the frame (common/secondary_rays.h): the ao and
// bounce rays of the exact primary hits (the reference grid's frame), made
// once and traced by every configuration, each a row of its own with its rays
// per second and how many answers differ from Embree's.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "app/structure/backend_factory.h"
#include "app/options/backend_options.h"
#include "commands.h"
#include "app/options/layout_option.h"
#include "app/options/line_space_rule.h"
#include "app/options/sort_option.h"
#include "app/options/trace_option.h"
#include "app/options/parsed_option.h"
#include "app/measure/ray_sets.h"
#include "common/camera_rays.h"
#include "common/error.h"
#include "common/outputs/output_files.h"
#include "gpu/opencl_tracer.h"
#include "validation/embree_backend.h"
#include "app/options/scene_options.h"
#include "app/measure/scene_summary.h"
#include "app/options/ray_kind_option.h"

namespace ls {
namespace {

struct BenchArgs {
  std::string scene = "cornell";
  SceneOverrides overrides;
  // Embree first for the ratios, where this build has it (the GPU bundle has not).
  std::vector<Backend> backends = embree_in_build() ? std::vector<Backend>{Backend::embree, Backend::reference, Backend::opencl}
                                                    : std::vector<Backend>{Backend::reference, Backend::opencl};
  std::string device, json;
  OpenClPasses opencl_passes = OpenClPasses::wavefront;
  LineSpaceRule line_space;
  Layout layout = Layout::compact;
  std::vector<RayKind> rays{RayKind::primary_shadow};
  // The line space's trace methods (LS_TRACE_*, k and min_candidates at
  // their defaults) and their lists' sort (exact-early-out: its own).
  std::vector<ls_trace_method> traces{RenderOptions().trace};
  SortMethod sort = SortMethod::none;
  int frames = 3;
};

// One configuration of a backend: its structure and, for the line space, the
// trace method and the sort its lists get.
struct BenchConfig {
  std::string structure;  // bvh (Embree), grid or linespace
  ls_trace_method trace = RenderOptions().trace;
  SortMethod sort = SortMethod::none;
};

// The spelling of a --traces entry's plane variant.
constexpr const char* kPlaneSuffix = "+plane";

// A --traces entry: a trace method, NAME+plane for its plane variant; throws
// ls::Error for an unknown method, and +plane on a method without a plane variant.
ls_trace_method parse_bench_trace(const std::string& entry) {
  ls_trace_method m = RenderOptions().trace;
  const size_t n = std::strlen(kPlaneSuffix);
  m.plane = entry.size() > n && entry.compare(entry.size() - n, n, kPlaneSuffix) == 0;
  m.method = parse_trace_method(m.plane ? entry.substr(0, entry.size() - n) : entry);
  check_trace_method(m);
  return m;
}

// The configurations of `backend`, in the order bench runs them.
std::vector<BenchConfig> bench_configs(Backend backend, const BenchArgs& args) {
  if (backend == Backend::embree) return {BenchConfig{"bvh"}};
  std::vector<BenchConfig> configs{BenchConfig{"grid"}};
  for (const ls_trace_method& m : args.traces) {
    RenderOptions o;
    o.trace = m;
    o.sort = args.sort;
    configs.push_back(BenchConfig{"linespace", m, sort_for_trace(o)});
  }
  return configs;
}

// Median of a list of timings (sorted in place).
double median(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// " (trace, sort)" for a line space traced other than by closest hit on unsorted lists.
std::string trace_label(const BenchConfig& c) {
  if (c.trace.method == LS_TRACE_CLOSEST && c.sort == SortMethod::none) return "";
  return " (" + std::string(trace_method_name(c.trace.method)) + (c.trace.plane ? kPlaneSuffix : "") +
         (c.sort == SortMethod::none ? "" : ", " + std::string(sort_method_name(c.sort)) + " sort") + ")";
}

void run_bench(const BenchArgs& args) {
  if (args.frames < 1) throw Error("--frames must be at least 1");
  const Scene scene = load_scene_with(args.scene, args.overrides, args.line_space);
  const GridScene gs = snap_to_lattice(scene, scene.grid, scene.patches);
  const std::vector<ls_ray> rays = primary_rays(scene.camera, gs);
  const std::vector<RayKind>& kinds = args.rays;
  std::vector<RaySet> ray_sets = make_ray_sets(kinds, gs, rays);
  const bool frame_rows = std::find(kinds.begin(), kinds.end(), RayKind::primary_shadow) != kinds.end();
  nlohmann::json out = scene_summary(scene, gs);
  out["frames"] = args.frames;
  out["runs"] = nlohmann::json::array();

  double embree_frame_ms = 0;
  for (const Backend backend : args.backends) {
    const char* backend_label = backend_name(backend);
    BuiltBackend built;
    std::optional<BenchConfig> built_for;  // the configuration `built` holds the structure of
    for (const BenchConfig& c : bench_configs(backend, args)) {
      const std::string& structure = c.structure;
      RenderOptions options;
      options.backend = backend;
      options.structure = structure == "linespace" ? StructureKind::linespace : StructureKind::grid;
      options.device = args.device;
      options.opencl_passes = args.opencl_passes;
      options.line_space = args.line_space;
      options.layout = args.layout;
      options.trace = c.trace;
      options.sort = c.sort;
      try {
        // A method on the lists of the previous row is switched to, not built again.
        if (built_for && built_for->structure == c.structure && built_for->sort == c.sort && built.switch_method) {
          built.switch_method(built, options.trace);
        } else {
          built = BuiltBackend{};  // the previous structure goes before the next is built
          built_for.reset();
          built = build_backend(gs, options);
          built_for = c;
        }
      } catch (const Error& e) {
        // No OpenCL device here: say so in the output and go on.
        if (backend != Backend::opencl) throw;
        out["runs"].push_back({{"backend", backend_label}, {"structure", structure}, {"skipped", e.what()}});
        std::fprintf(stderr, "bench: %s skipped: %s\n", backend_label, e.what());
        break;
      }
      // What describes the configuration in each of its rows.
      nlohmann::json config = {{"backend", backend_label},
                               {"structure", structure},
                               {"sort", sort_method_name(c.sort)},
                               {"trace", trace_method_name(c.trace.method)},
                               {"plane", c.trace.plane != 0},
                               {"build_ms", built.total_build_ms()}};
      if (backend == Backend::opencl) config["opencl_passes"] = opencl_passes_name(args.opencl_passes);
      if (structure == "linespace") {
        config["line_space"] = line_space_rule_name(args.line_space);
        config["layout"] = layout_name(args.layout);
      }
      for (RaySet& set : ray_sets) {
        nlohmann::json row = trace_ray_set(set, *built.tracer, args.frames, backend == Backend::embree);
        row.update(config);
        std::fprintf(stderr, "bench %s: %s %s%s, %s rays: %.1f ms, %.2f Mrays/s\n", scene.name.c_str(), backend_label,
                     structure.c_str(), trace_label(c).c_str(), ray_kind_name(set.kind), row["frame_ms"].get<double>(),
                     row["rays_per_s"].get<double>() / 1e6);
        out["runs"].push_back(row);
      }
      if (!frame_rows) continue;
      // Wall time per frame, and the process' CPU time (all its threads): on a
      // machine shared with other work the CPU time of the single-threaded
      // reference varies far less than its wall time.
      std::vector<double> times, cpu_times, kernel_times;
      Frame frame;
      for (int i = 0; i < args.frames; ++i) {
        const std::clock_t cpu_start = std::clock();
        frame = built.render(gs, scene.camera);
        cpu_times.push_back(1000.0 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC);
        times.push_back(frame.render_ms);
        kernel_times.push_back(frame.kernel_ms);
      }
      const double frame_ms = median(times);
      if (backend == Backend::embree) embree_frame_ms = frame_ms;
      // The frame: primary and shadow rays, with the configuration's lists and trace method.
      nlohmann::json run = config;
      run.update({{"ray_kind", "primary+shadow"},
                            {"frame_ms", frame_ms},
                            {"frame_cpu_ms", median(cpu_times)},
                            {"rays", frame.counters.rays},
                            {"rays_per_s", frame.counters.rays / (frame_ms / 1000.0)},
                            {"triangle_tests_per_ray",
                             frame.counters.rays ? static_cast<double>(frame.counters.triangle_tests) / frame.counters.rays
                                                 : 0.0},
                            {"shaft_lookups_per_ray",
                             frame.counters.rays ? static_cast<double>(frame.counters.shaft_lookups) / frame.counters.rays
                                                 : 0.0}});
      // OpenCL: the frame split into the kernel and the rest (uploading the
      // rays, reading the results back); null where there is no split (host).
      const double kernel_ms = median(kernel_times);
      run["kernel_ms"] = kernel_ms >= 0 ? nlohmann::json(kernel_ms) : nlohmann::json(nullptr);
      run["transfer_ms"] = kernel_ms >= 0 ? nlohmann::json(frame_ms - kernel_ms) : nlohmann::json(nullptr);
      for (const auto& [step, ms] : built.build_ms) run["build_ms_by_step"][step] = ms;
      for (const auto& [name, value] : built.counts) run[name] = value;
      uint64_t bytes_total = 0;
      for (const auto& [name, bytes] : built.tracer->buffer_bytes()) {
        run["bytes"][name] = bytes;
        bytes_total += bytes;
      }
      run["bytes_total"] = bytes_total;
      if (embree_frame_ms > 0) run["frame_time_vs_embree"] = frame_ms / embree_frame_ms;
      std::fprintf(stderr, "bench %s: %s %s%s: build %.1f ms, frame %.1f ms\n", scene.name.c_str(), backend_label,
                   structure.c_str(), trace_label(c).c_str(), built.total_build_ms(), frame_ms);
      out["runs"].push_back(run);
    }
  }
  const std::string text = out.dump(2) + "\n";
  if (!args.json.empty()) write_text(args.json, text);
  std::printf("%s", text.c_str());
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Build and frame times of every backend and exact structure (JSON)");
  cmd->add_option("scene", args->scene, "Built-in name (cornell), scene .json or mesh file")->capture_default_str();
  add_scene_options(cmd, args->overrides);
  add_list_option(cmd, "--backends", args->backends, parse_backend, backend_name,
                  "Backends to run, Embree first for the ratios");
  cmd->add_option("--device", args->device, "OpenCL device NAME or INDEX");
  add_opencl_passes_option(cmd, args->opencl_passes);
  cmd->add_option("--frames", args->frames, "Frames per configuration (median)")->capture_default_str();
  add_line_space_option(cmd, args->line_space);
  add_layout_option(cmd, args->layout);
  add_list_option(cmd, "--traces", args->traces, parse_bench_trace,
                  [](const ls_trace_method& m) {
                    return std::string(trace_method_name(m.method)) + (m.plane ? kPlaneSuffix : "");
                  },
                  "Line-space trace methods, comma-separated, each a row: closest, first-candidate, first-nk, "
                  "first-hit, exact-early-out; first-candidate+plane and first-nk+plane for the plane variants "
                  "(methods on the same lists share one build)");
  add_sort_option(cmd, args->sort,
                  "Sort of the lists those methods read: none | intersection | projection | mean-projection | "
                  "depth-bound (exact-early-out always sorts by its depth bound)");
  add_list_option(cmd, "--rays", args->rays, parse_ray_kind, ray_kind_name,
                  "Ray kinds, comma-separated: primary+shadow (the frame), ao, bounce (common/secondary_rays.h)");
  cmd->add_option("--json", args->json, "Also write the JSON to this file");
  cmd->callback([args] { run_bench(*args); });
}

}  // namespace ls
