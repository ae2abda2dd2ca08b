// stress_command.cpp: `linespace stress`: every generated hard case on every
// backend and trace method, against Embree and the exact checks (app/measure/stress.h).
#include <chrono>
#include <cstring>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "app/options/trace_option.h"
#include "app/structure/backend_factory.h"
#include "commands.h"
#include "common/elapsed.h"
#include "common/compact_line_space.h"
#include "common/error.h"
#include "common/outputs/output_files.h"
#include "app/structure/structure_builder.h"
#include "gpu/opencl_context.h"
#include "app/measure/stress.h"
#include "validation/bad_inputs.h"
#include "validation/stress_checks.h"

namespace ls {

std::vector<StressMethod> stress_methods(bool approximate) {
  const ls_trace_method closest = RenderOptions().trace;
  std::vector<StressMethod> m = {{"grid", StructureKind::grid, SortMethod::none, closest, true},
                                 {"linespace", StructureKind::linespace, SortMethod::none, closest, true}};
  const SortMethod sorts[] = {SortMethod::intersection, SortMethod::projection, SortMethod::mean_projection};
  for (SortMethod sort : sorts)
    m.push_back({std::string(sort_method_name(sort)) + "_closest", StructureKind::linespace, sort, closest, true});
  // The exact early-out (common/portable/early_out.h): must equal closest pixel for pixel.
  ls_trace_method early_out = closest;
  early_out.method = LS_TRACE_EXACT_EARLY_OUT;
  m.push_back({"exact-early-out", StructureKind::linespace, SortMethod::depth_bound, early_out, true});
  if (approximate)
    for (SortMethod sort : sorts)
      for (const auto& [method, plane] : std::vector<std::pair<int, int>>{{LS_TRACE_FIRST_CANDIDATE, 0},
                                                                          {LS_TRACE_FIRST_CANDIDATE, 1},
                                                                          {LS_TRACE_FIRST_NK, 0},
                                                                          {LS_TRACE_FIRST_NK, 1},
                                                                          {LS_TRACE_FIRST_HIT, 0}}) {
        ls_trace_method trace = closest;
        trace.method = method;
        trace.plane = plane;
        m.push_back({fmt::format("{}_{}{}", sort_method_name(sort), trace_method_name(method), plane ? "_plane" : ""),
                     StructureKind::linespace, sort, trace, false});
      }
  return m;
}

namespace {

RenderOptions options_of(const StressMethod& m, Backend backend, const std::string& device) {
  RenderOptions o;
  o.backend = backend;
  o.structure = m.structure;
  o.device = device;
  o.sort = m.sort;
  o.trace = m.trace;
  o.line_space = LineSpaceRule::all_voxels();  // as the reference rows: a line space in every non-empty voxel
  return o;
}

template <class T>
bool same_buffer(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// Pixels whose id, depth (bits), lit mask or colour differ.
uint64_t frame_differences(const Frame& a, const Frame& b) {
  if (a.ids.size() != b.ids.size()) return std::max(a.ids.size(), b.ids.size());
  uint64_t n = 0;
  for (size_t p = 0; p < a.ids.size(); ++p)
    n += a.ids[p] != b.ids[p] || std::memcmp(&a.depth[p], &b.depth[p], sizeof(float)) != 0 ||
         a.lit_lights[p] != b.lit_lights[p] || std::memcmp(&a.rgb[3 * p], &b.rgb[3 * p], 3) != 0;
  return n;
}

nlohmann::json row_of(const StressCase& c, const std::string& backend, const StressMethod& m, const FrameCheck& k,
                      const Frame& f) {
  nlohmann::json row = {{"name", c.name},
                        {"backend", backend},
                        {"method", m.name},
                        {"exact", m.exact},
                        {"rays", k.rays},
                        {"differ_from_embree", k.differ_from_embree},
                        {"embree_proven_wrong", k.embree_proven_wrong},
                        {"method_proven_wrong", k.method_proven_wrong},
                        {"ties", k.ties},
                        {"near_ties", k.near_ties},
                        {"near_tie_bound", k.near_tie_rays},
                        {"ties_without_cause", k.ties_without_cause},
                        {"shadow_differ", k.shadow_differ},
                        {"holes", k.holes},
                        {"leaks", k.leaks},
                        {"acne", k.acne},
                        {"shadow_ties", k.shadow_ties},
                        {"shadow_offset_ties", k.shadow_offset_ties},
                        {"shadow_checked", k.shadow_checked},
                        {"shadow_rays_wrong", k.shadow_rays_wrong},
                        {"worst_depth_rel_err", k.worst_depth_rel_err},
                        {"render_ms", f.render_ms},
                        {"triangle_tests_per_ray",
                         f.counters.rays ? static_cast<double>(f.counters.triangle_tests) / f.counters.rays : 0.0},
                        {"shaft_lookups", f.counters.shaft_lookups},
                        {"shaft_fallbacks", f.counters.shaft_fallbacks}};
  if (!k.acne_by_light.empty()) {
    row["acne_by_light"] = k.acne_by_light;
    row["leaks_by_light"] = k.leaks_by_light;
  }
  if (!k.examples.empty()) row["examples"] = k.examples;
  if (!k.embree_examples.empty()) row["embree_examples"] = k.embree_examples;
  if (!k.hole_examples.empty()) row["hole_examples"] = k.hole_examples;
  if (!k.shadow_examples.empty()) row["shadow_examples"] = k.shadow_examples;
  if (!k.worst_depth_example.empty()) row["worst_depth_example"] = k.worst_depth_example;
  return row;
}

// An exact line space row against the grid of its backend (compare_with_grid):
// ties and near ties are allowed, a side proven wrong is not.
void add_grid_comparison(nlohmann::json& row, const StressCase& c, const Frame& f, const Frame& grid_frame) {
  const GridComparison g = compare_with_grid(c, f, grid_frame);
  row["differ_from_grid"] = g.differ;
  row["grid_ties"] = g.ties;
  row["grid_near_ties"] = g.near_ties;
  row["grid_ties_without_cause"] = g.ties_without_cause;
  row["wrong_vs_grid"] = g.method_wrong;
  row["grid_wrong_vs_line_space"] = g.grid_wrong;
  if (!g.examples.empty()) row["grid_examples"] = g.examples;
}

// The line space with the defaults (the auto rule: voxels below 16
// candidates keep their list; the compact layout) against the one in every
// voxel: where they differ, the difference is a near tie like those against
// the grid, never an error.
void add_auto_rule_comparison(nlohmann::json& row, const StressCase& c, const Frame& all, const Frame& auto_rule) {
  const GridComparison g = compare_with_grid(c, all, auto_rule);
  row["differ_under_auto_rule"] = g.differ;
  row["auto_rule_near_ties"] = g.ties + g.near_ties;
  row["auto_rule_proven_wrong"] = g.method_wrong + g.grid_wrong;
}

bool row_passes(const nlohmann::json& row) {
  bool pass = row["method_proven_wrong"].get<uint64_t>() == 0 && row["holes"].get<uint64_t>() == 0 &&
              row["shadow_rays_wrong"].get<uint64_t>() == 0 &&
              row["acne"].get<uint64_t>() == 0 && row["leaks"].get<uint64_t>() == 0;
  if (row.contains("differ_from_grid"))
    pass = pass && row["wrong_vs_grid"].get<uint64_t>() == 0 && row["grid_wrong_vs_line_space"].get<uint64_t>() == 0;
  if (row.contains("buffers_identical")) pass = pass && row["buffers_identical"].get<bool>();
  if (row.contains("differ_from_reference")) pass = pass && row["differ_from_reference"].get<uint64_t>() == 0;
  if (row.contains("auto_rule_proven_wrong")) pass = pass && row["auto_rule_proven_wrong"].get<uint64_t>() == 0;
  if (row.contains("differ_between_layouts")) pass = pass && row["differ_between_layouts"].get<uint64_t>() == 0;
  if (row.contains("differ_from_closest")) pass = pass && row["differ_from_closest"].get<uint64_t>() == 0;
  return pass;
}

}  // namespace

nlohmann::json run_stress(const StressOptions& o, std::FILE* progress) {
  if (o.backend != "reference" && o.backend != "opencl" && o.backend != "all")
    throw Error("unknown backend '" + o.backend + "' (choose reference, opencl or all)");
  const bool want_reference = o.backend != "opencl", want_opencl = o.backend != "reference";
  const std::vector<StressCase> cases = make_stress_cases(o.size, o.only);
  const std::vector<StressMethod> methods = stress_methods(o.approximate);
  nlohmann::json result;
  result["size"] = o.size == StressSize::full ? "full" : "small";
  result["cases"] = nlohmann::json::array();
  result["summary"] = nlohmann::json::array();
  uint64_t failures = 0;

  // One builder per backend for the whole run (OpenCL: one context, its kernels compiled once).
  StructureBuilder reference(Backend::reference, "");
  std::unique_ptr<StructureBuilder> device;
  if (want_opencl) {
    if (list_opencl_devices().empty()) {
      if (o.backend == "opencl") throw Error("stress --backend opencl: no OpenCL platform or device");
      result["opencl"] = "no OpenCL platform or device: OpenCL skipped";
      if (progress) std::fprintf(progress, "stress: no OpenCL platform or device: OpenCL skipped\n");
    } else {
      device = std::make_unique<StructureBuilder>(Backend::opencl, o.device);
      device->prepare(/*with_sort=*/false, /*with_trace=*/true);
      result["opencl"] = device->device_name();
    }
  }

  // Frames of the base cases, kept for their transformed copies: [case][backend/method].
  std::set<std::string> bases;
  for (const StressCase& c : cases)
    if (!c.base.empty()) bases.insert(c.base);
  std::map<std::string, std::map<std::string, Frame>> base_frames;

  for (const StressCase& c : cases) {
    const GridScene& gs = c.grid_scene;
    const auto case_start = std::chrono::steady_clock::now();
    if (progress)
      std::fprintf(progress, "stress %s: %zu triangles, grid %dx%dx%d, N = %d, %zu rays\n", c.name.c_str(),
                   gs.triangle_count(), gs.grid.res[0], gs.grid.res[1], gs.grid.res[2], gs.grid.patches, c.rays.size());
    auto emit = [&](nlohmann::json row, const std::string& key, const Frame& f) {
      if (!c.base.empty()) {
        const auto it = base_frames.find(c.base);
        if (it != base_frames.end() && it->second.count(key)) {
          const BaseComparison b = compare_with_base(c, f, it->second.at(key));
          row["differ_from_base"] = b.differ;
          row["worst_depth_rel_err_vs_base"] = b.worst_depth_rel_err;
        }
      }
      if (bases.count(c.name)) base_frames[c.name][key] = f;
      if (row["exact"].get<bool>()) {
        row["pass"] = row_passes(row);
        failures += !row["pass"].get<bool>();
      }
      result["cases"].push_back(row);
    };

    // The truth.
    const BuiltBackend embree = build_backend(gs, render_options(Backend::embree));
    const Frame truth = embree.render(gs, c.rays);
    {
      const StressMethod m{"embree", StructureKind::grid, SortMethod::none, RenderOptions().trace, false};
      nlohmann::json row = row_of(c, "embree", m, check_frame(c, truth, truth), truth);
      row["triangles"] = gs.triangle_count();
      row["grid"] = {gs.grid.res[0], gs.grid.res[1], gs.grid.res[2]};
      row["patches"] = gs.grid.patches;
      row["aim"] = c.aim;
      emit(row, "embree", truth);
    }

    // The reference: grid, line space and sorts built once.
    const auto build_start = std::chrono::steady_clock::now();
    const uint32_t all_voxels = LineSpaceRule::all_voxels().min_candidates();
    const VoxelGridBuffers grid = reference.voxelize(gs);
    const LineSpaceBuffers line_space = reference.line_space(gs, grid, all_voxels);
    const double build_ms = ms_since(build_start);
    // The default rule (line spaces only in voxels of at least 16 candidates,
    // LineSpaceRule) must give the same exact frame as a line space in every voxel.
    const uint32_t auto_rule = LineSpaceRule{}.min_candidates();
    const LineSpaceBuffers auto_line_space = reference.line_space(gs, grid, auto_rule);
    // The same lists in the compact layout must give the same frame, pixel for pixel.
    const CompactLineSpace compact_all = compact_line_space(line_space, line_space.lsCandList, grid);
    const CompactLineSpace compact_auto = compact_line_space(auto_line_space, auto_line_space.lsCandList, grid);
    const ls_trace_method closest = RenderOptions().trace;
    std::map<SortMethod, SortedLineSpace> sorted;
    for (const StressMethod& m : methods)
      if (m.sort != SortMethod::none && !sorted.count(m.sort)) sorted.emplace(m.sort, reference.sort(gs, line_space, m.sort));
    // The unsorted lists of a compact layout.
    auto compact_lists = [](const VoxelGridBuffers& g, const CompactLineSpace& compact) {
      return TraceLists::compact_layout(g, compact, false, nullptr);
    };
    uint32_t largest_voxel = 0, largest_shaft = 0;
    for (uint32_t v = 0; v + 1 < grid.offset_VoxelCandList.size(); ++v) {
      largest_voxel = std::max(largest_voxel, grid.count(v));
      if (!line_space.has_line_space(v)) continue;
      for (int32_t s = 0; s < line_space.shafts_per_voxel; ++s) {
        uint32_t begin, end;
        line_space.shaft_range(v, s, begin, end);
        largest_shaft = std::max(largest_shaft, end - begin);
      }
    }
    std::map<std::string, Frame> reference_frames;
    if (want_reference)
      for (const StressMethod& m : methods) {
        const TraceLists lists =
            m.structure == StructureKind::grid
                ? TraceLists::grid_only(grid)
                : TraceLists::thesis(grid, line_space, m.sort == SortMethod::none ? nullptr : &sorted.at(m.sort));
        const Frame f = trace_frame(gs, c.rays, *reference.tracer(gs, lists, m.trace));
        nlohmann::json row = row_of(c, "reference", m, check_frame(c, f, truth), f);
        if (m.exact && m.structure == StructureKind::linespace) add_grid_comparison(row, c, f, reference_frames.at("grid"));
        if (m.trace.method == LS_TRACE_EXACT_EARLY_OUT)
          row["differ_from_closest"] = frame_differences(f, reference_frames.at("linespace"));
        if (m.name == "linespace") {
          row["differ_between_layouts"] =
              frame_differences(f, trace_frame(gs, c.rays, *reference.tracer(gs, compact_lists(grid, compact_all), closest)));
          add_auto_rule_comparison(
              row, c, f, trace_frame(gs, c.rays, *reference.tracer(gs, compact_lists(grid, compact_auto), closest)));
          row["build_ms"] = build_ms;
          row["largest_voxel_list"] = largest_voxel;
          row["largest_shaft_list"] = largest_shaft;
        }
        emit(row, "reference/" + m.name, f);
        reference_frames.emplace(m.name, f);
      }

    // OpenCL: its own buffers (compared with the reference's) and frames.
    if (device) {
      const VoxelGridBuffers ocl_grid = device->voxelize(gs);
      const LineSpaceBuffers ocl_ls = device->line_space(gs, ocl_grid, all_voxels);
      const LineSpaceBuffers ocl_auto_ls = device->line_space(gs, ocl_grid, auto_rule);
      const CompactLineSpace ocl_compact_all = compact_line_space(ocl_ls, ocl_ls.lsCandList, ocl_grid);
      const CompactLineSpace ocl_compact_auto = compact_line_space(ocl_auto_ls, ocl_auto_ls.lsCandList, ocl_grid);
      const bool grid_same = same_buffer(grid.offset_VoxelCandList, ocl_grid.offset_VoxelCandList) &&
                             same_buffer(grid.voxelCandList, ocl_grid.voxelCandList) &&
                             same_buffer(grid.emptyDistance, ocl_grid.emptyDistance);
      const bool ls_same = line_space.shafts_per_voxel == ocl_ls.shafts_per_voxel &&
                           same_buffer(line_space.offset_LS, ocl_ls.offset_LS) &&
                           same_buffer(line_space.lineSpaces, ocl_ls.lineSpaces) &&
                           same_buffer(line_space.offset_LSCandList, ocl_ls.offset_LSCandList) &&
                           same_buffer(line_space.lsCandList, ocl_ls.lsCandList) &&
                           same_buffer(auto_line_space.offset_LS, ocl_auto_ls.offset_LS) &&
                           same_buffer(auto_line_space.lineSpaces, ocl_auto_ls.lineSpaces) &&
                           same_buffer(auto_line_space.offset_LSCandList, ocl_auto_ls.offset_LSCandList) &&
                           same_buffer(auto_line_space.lsCandList, ocl_auto_ls.lsCandList) &&
                           same_buffer(compact_all.offset_LS, ocl_compact_all.offset_LS) &&
                           same_buffer(compact_all.lsCompact, ocl_compact_all.lsCompact) &&
                           same_buffer(compact_auto.offset_LS, ocl_compact_auto.offset_LS) &&
                           same_buffer(compact_auto.lsCompact, ocl_compact_auto.lsCompact);
      Frame ocl_grid_frame, ocl_closest_frame;
      for (const StressMethod& m : methods) {
        Frame f;
        if (m.name == "grid" || m.name == "linespace") {
          const TraceLists lists = m.name == "grid" ? TraceLists::grid_only(ocl_grid)
                                                    : TraceLists::thesis(ocl_grid, ocl_ls, nullptr);
          f = trace_frame(gs, c.rays, *device->tracer(gs, lists, closest));
        } else {
          if (!o.opencl_all_methods) continue;
          try {
            const BuiltBackend built = build_backend(gs, options_of(m, Backend::opencl, o.device));
            f = built.render(gs, c.rays);
          } catch (const Error& e) {
            result["cases"].push_back({{"name", c.name}, {"backend", "opencl"}, {"method", m.name}, {"exact", m.exact},
                                       {"skipped", e.what()}});
            continue;
          }
        }
        nlohmann::json row = row_of(c, "opencl", m, check_frame(c, f, truth), f);
        if (m.name == "grid") ocl_grid_frame = f;
        else if (m.exact && m.structure == StructureKind::linespace) add_grid_comparison(row, c, f, ocl_grid_frame);
        if (m.name == "linespace") ocl_closest_frame = f;
        if (m.trace.method == LS_TRACE_EXACT_EARLY_OUT) row["differ_from_closest"] = frame_differences(f, ocl_closest_frame);
        if (m.name == "linespace") {
          row["differ_between_layouts"] = frame_differences(
              f, trace_frame(gs, c.rays, *device->tracer(gs, compact_lists(ocl_grid, ocl_compact_all), closest)));
          add_auto_rule_comparison(
              row, c, f, trace_frame(gs, c.rays, *device->tracer(gs, compact_lists(ocl_grid, ocl_compact_auto), closest)));
        }
        row["buffers_identical"] = m.structure == StructureKind::grid ? grid_same : grid_same && ls_same;
        if (reference_frames.count(m.name)) row["differ_from_reference"] = frame_differences(reference_frames.at(m.name), f);
        emit(row, "opencl/" + m.name, f);
      }
    }
    if (progress) std::fprintf(progress, "stress %s: %.1f s\n", c.name.c_str(), ms_since(case_start) / 1000.0);
  }

  // Bad inputs: each must be refused with an ls::Error.
  result["bad_inputs"] = nlohmann::json::array();
  for (const BadInput& bad : bad_inputs()) {
    std::string message;
    bool rejected = false;
    try {
      bad.run();
    } catch (const Error& e) {
      message = e.what();
      rejected = message.find(bad.expected) != std::string::npos;
    }
    result["bad_inputs"].push_back({{"name", bad.name}, {"rejected", rejected}, {"message", message}});
    failures += !rejected;
  }
  result["failures"] = failures;
  return result;
}

std::string stress_table(const nlohmann::json& result) {
  std::ostringstream out;
  out << fmt::format("{:<24} {:<9} {:<38} {:>6} {:>6} {:>7} {:>5} {:>5} {:>5} {:>5} {:>5} {:>5} {:>8} {:>5} {:>11} {}\n",
                     "case", "backend", "method", "rays", "differ", "E.wrong", "wrong", "ties", "near", "holes", "leaks",
                     "acne", "depth", "base", "grid d/near", "pass");
  for (const auto& r : result["cases"]) {
    if (r.contains("skipped")) {
      out << fmt::format("{:<24} {:<9} {:<38} skipped: {}\n", r["name"].get<std::string>(), r["backend"].get<std::string>(),
                         r["method"].get<std::string>(), r["skipped"].get<std::string>());
      continue;
    }
    const std::string base = r.contains("differ_from_base") ? std::to_string(r["differ_from_base"].get<uint64_t>()) : "";
    const std::string pass = r.contains("pass") ? (r["pass"].get<bool>() ? "ok" : "FAIL")
                                                : (r["method"] == "embree" ? "truth" : "approx");
    // Against the grid of the same backend (exact line space rows): differing pixels / near ties.
    const std::string vs_grid = r.contains("differ_from_grid") ? fmt::format("{}/{}", r["differ_from_grid"].get<uint64_t>(),
                                                                            r["grid_near_ties"].get<uint64_t>())
                                                               : "";
    out << fmt::format("{:<24} {:<9} {:<38} {:>6} {:>6} {:>7} {:>5} {:>5} {:>5} {:>5} {:>5} {:>5} {:>8.1e} {:>5} {:>11} {}\n",
                       r["name"].get<std::string>(), r["backend"].get<std::string>(), r["method"].get<std::string>(),
                       r["rays"].get<uint64_t>(), r["differ_from_embree"].get<uint64_t>(),
                       r["embree_proven_wrong"].get<uint64_t>(), r["method_proven_wrong"].get<uint64_t>(),
                       r["ties"].get<uint64_t>(), r["near_ties"].get<uint64_t>(), r["holes"].get<uint64_t>(),
                       r["leaks"].get<uint64_t>(), r["acne"].get<uint64_t>(), r["worst_depth_rel_err"].get<double>(), base,
                       vs_grid, pass);
  }
  for (const auto& b : result["bad_inputs"])
    out << fmt::format("bad input {:<28} {}: {}\n", b["name"].get<std::string>(),
                       b["rejected"].get<bool>() ? "rejected" : "NOT REJECTED", b["message"].get<std::string>());
  return out.str();
}

namespace {

struct StressArgs {
  StressOptions options;
  std::string size = "small", json;
  bool exact_only = false;
};

}  // namespace

void add_stress_command(CLI::App& app) {
  auto args = std::make_shared<StressArgs>();
  CLI::App* cmd = app.add_subcommand("stress", "Run the generated hard cases on every backend and method against Embree");
  cmd->add_option("--backend", args->options.backend, "reference | opencl | all")->check(CLI::IsMember({"reference", "opencl", "all"}));
  cmd->add_option("--size", args->size, "small (CI) or full")->check(CLI::IsMember({"small", "full"}));
  cmd->add_option("--only", args->options.only, "only the cases whose name contains this");
  cmd->add_option("--device", args->options.device, "OpenCL device name or index");
  cmd->add_flag("--exact-only", args->exact_only, "leave out the approximate trace methods");
  cmd->add_option("--json", args->json, "write the rows as JSON");
  cmd->callback([args] {
    StressOptions options = args->options;
    options.size = args->size == "full" ? StressSize::full : StressSize::small;  // CLI11 accepts only these two
    options.approximate = !args->exact_only;
    const nlohmann::json result = run_stress(options, stderr);
    std::fputs(stress_table(result).c_str(), stdout);
    if (!args->json.empty()) write_text(args->json, result.dump(1) + "\n");
    const uint64_t failures = result["failures"].get<uint64_t>();
    if (failures) throw Error(fmt::format("stress: {} exact rows or bad inputs failed", failures));
    std::printf("stress: every exact method passed on every case; every bad input was rejected\n");
  });
}

}  // namespace ls
