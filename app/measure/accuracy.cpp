// accuracy.cpp: the accuracy rows, their timing, error, Pareto front and images.
#include "accuracy.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "python_script.h"
#include "ray_sets.h"
#include "common/elapsed.h"
#include "common/camera_rays.h"
#include "common/compact_line_space.h"
#include "common/error.h"
#include "common/frame.h"
#include "common/host_memory.h"
#include "common/outputs/output_files.h"
#include "gpu/opencl_build.h"
#include "gpu/opencl_sort.h"
#include "gpu/opencl_tracer.h"
#include "reference/linespace_build.h"
#include "reference/sort_candidates.h"
#include "reference/trace_grid.h"
#include "reference/trace_linespace.h"
#include "reference/voxelize.h"
#include "validation/any_hit_judgement.h"
#include "validation/embree_tracer.h"
#include "validation/flip_metric.h"
#include "validation/frame_judgement.h"
#include "validation/frame_metrics.h"
#include "app/options/layout_option.h"
#include "app/options/line_space_rule.h"
#include "app/options/sort_option.h"
#include "scene_summary.h"
#include "app/options/ray_kind_option.h"

namespace ls {
namespace {

uint64_t total_bytes(const std::map<std::string, uint64_t>& bytes) {
  uint64_t sum = 0;
  for (const auto& [name, b] : bytes) sum += b;
  return sum;
}

// One frame with a host tracer, or on the device with the OpenCL tracer.
Frame render_with(const GridScene& gs, const std::vector<ls_ray>& rays, const Tracer& tracer) {
  if (const auto* device = dynamic_cast<const OpenClTracer*>(&tracer)) return device->render(rays);
  return render_frame(gs, rays, tracer);
}

// Render `frames` frames; keep the last, report the median time.
Frame timed_frames(const GridScene& gs, const std::vector<ls_ray>& rays, const Tracer& tracer, int frames,
                   double& median_ms) {
  std::vector<double> times;
  Frame frame;
  for (int i = 0; i < std::max(1, frames); ++i) {
    frame = render_with(gs, rays, tracer);
    times.push_back(frame.render_ms);
  }
  std::sort(times.begin(), times.end());
  median_ms = times[times.size() / 2];
  return frame;
}

struct RowSpec {
  std::string structure, sort, trace;
  bool plane;
};

std::string row_name(const RowSpec& r) {
  if (r.structure != "linespace") return r.structure;
  return fmt::format("{}_{}{}", r.sort, r.trace, r.plane ? "_plane" : "");
}

}  // namespace

nlohmann::json run_accuracy(const Scene& scene, const AccuracyOptions& opt) {
  std::vector<RayKind> kinds;  // a bad --rays is refused before any work
  for (const std::string& name : opt.rays) kinds.push_back(parse_ray_kind(name));
  const GridScene gs = snap_to_lattice(scene, scene.grid, scene.patches);
  const std::vector<ls_ray> rays = primary_rays(scene.camera, gs);
  if (!opt.images.empty()) std::filesystem::create_directories(opt.images);
  nlohmann::json result = scene_summary(scene, gs);
  result["mesh"] = scene.mesh;  // which mesh the rows used (the report names it)
  result["frames"] = opt.frames;
  result["line_space"] = opt.line_space;
  result["layout"] = opt.layout;
  const bool compact = parse_layout(opt.layout) == LS_LAYOUT_COMPACT;
  result["rows"] = nlohmann::json::array();
  result["builds"] = nlohmann::json::array();

  // Build the structures: grid and line space now, each sort before its rows.
  if (opt.backend != "reference" && opt.backend != "opencl")
    throw Error("accuracy: unknown backend '" + opt.backend + "' (choose reference or opencl)");
  const bool on_device = opt.backend == "opencl";
  result["backend"] = opt.backend;
  std::shared_ptr<OpenClContext> ctx;
  if (on_device) {
    ctx = std::make_shared<OpenClContext>(opt.device);
    opencl_prepare_build(*ctx);
    opencl_prepare_sort(*ctx);
  }
  std::fprintf(stderr, "accuracy %s: building (%s)\n", scene.name.c_str(), opt.backend.c_str());
  auto start = std::chrono::steady_clock::now();
  // The truth: Embree's hits, their distances from the hit triangles' planes
  // as our tracers take them (validation/embree_tracer.h).
  const EmbreeTracer embree(gs, EmbreeHitDistance::plane);
  const double embree_ms = ms_since(start);
  start = std::chrono::steady_clock::now();
  const VoxelGridBuffers grid = on_device ? opencl_voxelize(*ctx, gs) : voxelize(gs);
  const double grid_ms = ms_since(start);
  start = std::chrono::steady_clock::now();
  OpenClBuildOptions build_options;
  build_options.min_candidates = line_space_min_candidates(opt.line_space);
  const LineSpaceBuffers line_space = on_device ? opencl_build_line_space(*ctx, gs, grid, build_options)
                                                : build_line_space(gs, grid, nullptr, build_options.min_candidates);
  const double ls_ms = ms_since(start);
  // With the compact layout, each sort's lists (and the projection sort's
  // back lists) are encoded too; its time counts in the build.
  std::map<std::string, CompactLineSpace> compact_lists, compact_back;
  auto encode = [&](const std::string& name, const SortedLineSpace* s) {
    if (!compact) return 0.0;
    const auto encode_start = std::chrono::steady_clock::now();
    compact_lists.emplace(name, compact_line_space(line_space, s ? s->lsCandList : line_space.lsCandList, grid));
    if (s && !s->lsCandListBack.empty()) compact_back.emplace(name, compact_line_space(line_space, s->lsCandListBack, grid));
    return ms_since(encode_start);
  };
  // A line space tracer for a sort's lists ("none": unsorted) in the chosen
  // layout; on the host unless `device` (the OpenCL backend's rows). The
  // buffers' bytes are counted on a host tracer: the same buffers, no upload.
  auto line_space_tracer = [&](const std::string& name, const SortedLineSpace* s, ls_trace_method method,
                               bool device) -> std::unique_ptr<Tracer> {
    if (!compact) {
      if (device) return std::make_unique<OpenClTracer>(ctx, gs, grid, &line_space, s, method);
      return std::make_unique<LineSpaceTracer>(gs, grid, line_space, s, method);
    }
    const CompactLineSpace* back = compact_back.count(name) ? &compact_back.at(name) : nullptr;
    if (device) return std::make_unique<OpenClTracer>(ctx, gs, grid, compact_lists.at(name), s != nullptr, back, method);
    return std::make_unique<LineSpaceTracer>(gs, grid, compact_lists.at(name), s != nullptr, back, method);
  };
  const ls_trace_method closest{LS_TRACE_CLOSEST, 2, 1, 0};
  const double unsorted_encode_ms = encode("none", nullptr);
  result["builds"].push_back({{"sort", "none"},
                              {"build_ms", grid_ms + ls_ms + unsorted_encode_ms},
                              {"bytes", total_bytes(line_space_tracer("none", nullptr, closest, false)->buffer_bytes())}});
  // One sort's lists at a time: each sort is built just before its rows and
  // freed after them, so that the largest scenes need the line space and one
  // sort, not all four. A sort that does not fit is a build with its refusal
  // and predicted bytes, and no rows; the others go on.
  std::map<std::string, SortedLineSpace> sorted;
  auto build_sort = [&](const std::string& name) -> bool {
    // Free the previous sort's lists (the unsorted line space's stay).
    sorted.clear();
    for (auto it = compact_lists.begin(); it != compact_lists.end();)
      it = it->first == "none" ? std::next(it) : compact_lists.erase(it);
    compact_back.clear();
    std::fprintf(stderr, "accuracy %s: %s sort\n", scene.name.c_str(), name.c_str());
    start = std::chrono::steady_clock::now();
    const SortMethod method = parse_sort_method(name);
    try {
      sorted.emplace(name, on_device ? opencl_sort_line_space(*ctx, gs, line_space, method)
                                     : sort_line_space(gs, line_space, method));
    } catch (const MemoryRefused& refused) {
      std::fprintf(stderr, "accuracy %s: the %s sort does not fit, its rows are left out: %s\n", scene.name.c_str(),
                   name.c_str(), refused.what());
      result["builds"].push_back({{"sort", name}, {"refused", refused.what()}, {"predicted_bytes", refused.need},
                                  {"limit_bytes", refused.limit}});
      return false;
    }
    const double sort_ms = ms_since(start) + encode(name, &sorted.at(name));
    result["builds"].push_back({{"sort", name}, {"build_ms", grid_ms + ls_ms + sort_ms}, {"sort_ms", sort_ms},
                                {"bytes", total_bytes(line_space_tracer(name, &sorted.at(name), closest, false)->buffer_bytes())}});
    return true;
  };

  // FLIP is optional: without it the rows still come, with "flip": null.
  const bool with_flip = flip_available();
  if (!with_flip)
    std::fprintf(stderr, "linespace: warning: NVIDIA FLIP not found at '%s' (set LINESPACE_FLIP, or run "
                         "`bash build.sh`, which installs it in build/venv): no FLIP column\n", flip_program().c_str());

  // The truth, then every row against it.
  double truth_ms = 0;
  const Frame truth = timed_frames(gs, rays, embree, opt.frames, truth_ms);
  // Secondary rays (--rays): traced by Embree first, then by every row.
  std::vector<RaySet> ray_sets = make_ray_sets(kinds, gs, rays);
  for (RaySet& set : ray_sets) trace_ray_set(set, embree, 1, true);
  std::vector<RowSpec> specs = {{"embree", "none", "closest", false}, {"grid", "none", "closest", false},
                                {"linespace", "none", "closest", false}};
  for (const char* sort : {"intersection", "projection", "mean-projection"})
    for (const auto& [trace, plane] : std::vector<std::pair<std::string, bool>>{{"first-candidate", false},
                                                                                {"first-candidate", true},
                                                                                {"first-nk", false},
                                                                                {"first-nk", true},
                                                                                {"first-hit", false},
                                                                                {"closest", false}})
      specs.push_back({"linespace", sort, trace, plane});
  // Not the thesis': the exact early-out on its own sort (common/portable/early_out.h).
  specs.push_back({"linespace", "depth-bound", "exact-early-out", false});

  // A tracer for a row: the reference's classes, or the OpenCL tracer with the
  // same lists and method.
  const std::unique_ptr<Tracer> grid_tracer =
      on_device ? std::unique_ptr<Tracer>(std::make_unique<OpenClTracer>(ctx, gs, grid, nullptr))
                : std::unique_ptr<Tracer>(std::make_unique<GridTracer>(gs, grid));
  std::string held_sort = "none";  // the sort whose lists are built now
  bool held_fits = true;
  std::set<std::string> sorts_done = {"none"};  // each sort is built once: its rows must be consecutive
  for (const RowSpec& spec : specs) {
    if (spec.sort != held_sort) {
      if (!sorts_done.insert(spec.sort).second)
        throw Error("accuracy: the rows of the " + spec.sort + " sort are not consecutive (internal error)");
      held_sort = spec.sort;
      held_fits = build_sort(spec.sort);
    }
    if (!held_fits) continue;
    const std::string name = row_name(spec);
    std::fprintf(stderr, "accuracy %s: %s\n", scene.name.c_str(), name.c_str());
    double render_ms = truth_ms;
    Frame frame;
    const Tracer* row_tracer = &embree;
    std::unique_ptr<Tracer> line_space_row;
    if (spec.structure == "embree") {
      frame = truth;
    } else if (spec.structure == "grid") {
      frame = timed_frames(gs, rays, *grid_tracer, opt.frames, render_ms);
      row_tracer = grid_tracer.get();
    } else {
      ls_trace_method method{LS_TRACE_CLOSEST, opt.k, opt.min_candidates, spec.plane ? 1 : 0};
      if (spec.trace == "first-candidate") method.method = LS_TRACE_FIRST_CANDIDATE;
      if (spec.trace == "first-nk") method.method = LS_TRACE_FIRST_NK;
      if (spec.trace == "first-hit") method.method = LS_TRACE_FIRST_HIT;
      if (spec.trace == "exact-early-out") method.method = LS_TRACE_EXACT_EARLY_OUT;
      const SortedLineSpace* s = spec.sort == "none" ? nullptr : &sorted.at(spec.sort);
      line_space_row = line_space_tracer(spec.sort, s, method, on_device);
      frame = timed_frames(gs, rays, *line_space_row, opt.frames, render_ms);
      row_tracer = line_space_row.get();
    }
    const FrameError e = frame_error(frame, truth);
    // Judge every pixel whose id differs from the truth exactly, so that ties
    // and float-resolution differences are told from proven errors.
    start = std::chrono::steady_clock::now();
    const FrameJudgement judged = judge_frames(gs, rays, frame.ids, truth.ids);
    const double judge_ms = ms_since(start);
    const std::string flip_map =
        opt.images.empty() || spec.structure == "embree" ? "" : opt.images + "/" + name + "_flip.png";
    nlohmann::json flip = nullptr;
    if (with_flip) flip = mean_flip(frame.width, frame.height, truth.rgb, frame.rgb, flip_map);
    nlohmann::json row = {{"name", name},
                          {"structure", spec.structure},
                          {"sort", spec.sort},
                          {"trace", spec.trace},
                          {"k", opt.k},
                          {"min_candidates", opt.min_candidates},
                          {"plane", spec.plane},
                          {"render_ms", render_ms},
                          {"rays_per_s", frame.counters.rays / (render_ms / 1000.0)},
                          {"triangle_tests_per_ray",
                           frame.counters.rays ? static_cast<double>(frame.counters.triangle_tests) / frame.counters.rays : 0.0},
                          {"wrong_id_pct", e.pct(e.wrong_id)},
                          {"hole_pct", e.pct(e.holes)},
                          {"false_hit_pct", e.pct(e.false_hits)},
                          {"shadow_wrong_pct", e.pct(e.shadow_wrong)},
                          {"ids_ties", judged.ties},
                          {"ids_near_ties", judged.near_ties},
                          {"ids_proven_wrong", judged.a_proven_wrong},
                          {"ids_truth_proven_wrong", judged.b_proven_wrong},
                          {"proven_wrong_pct", e.pct(judged.a_proven_wrong)},
                          {"judge_ms", judge_ms},
                          {"depth_rel_err", e.depth_rel_err},
                          {"rmse", e.rmse},
                          {"psnr", e.psnr},
                          {"flip", flip}};
    if (spec.structure == "embree") row["triangle_tests_per_ray"] = nullptr;  // Embree does not report them
    for (RaySet& set : ray_sets) {
      RayBatch answers;
      nlohmann::json secondary = trace_ray_set(set, *row_tracer, opt.frames, false, &answers);
      if (spec.structure == "embree") secondary["triangle_tests_per_ray"] = nullptr;
      // Answers unlike Embree's are judged exactly: closest hits (bounce) as
      // the frame's pixels are, blocked-or-not (ao) against every triangle
      // near the segment (validation/any_hit_judgement.h). Either way: ties,
      // near ties, and proven wrong on either side.
      if (is_any_hit(set.kind)) {
        const AnyHitJudgement j = judge_any_hits(gs, grid, set.rays, answers.blocked, set.truth.blocked);
        secondary["judged"] = j.differ;
        secondary["ties"] = j.ties;
        secondary["near_ties"] = j.near_ties;
        secondary["proven_wrong"] = j.a_proven_wrong;
        secondary["truth_proven_wrong"] = j.b_proven_wrong;
      } else {
        std::vector<uint32_t> ours, truth;
        for (const Hit& h : answers.hits) ours.push_back(h.primitive);
        for (const Hit& h : set.truth.hits) truth.push_back(h.primitive);
        const FrameJudgement j = judge_frames(gs, set.rays, ours, truth);
        secondary["judged"] = j.differ;
        secondary["ties"] = j.ties;
        secondary["near_ties"] = j.near_ties;
        secondary["proven_wrong"] = j.a_proven_wrong;
        secondary["truth_proven_wrong"] = j.b_proven_wrong;
      }
      row["secondary"][ray_kind_name(set.kind)] = secondary;
    }
    result["rows"].push_back(row);
    if (!opt.images.empty()) {
      write_image(opt.images + "/" + name + ".png", frame.width, frame.height, frame.rgb);
      if (spec.structure != "embree")
        write_image(opt.images + "/" + name + "_diff.png", frame.width, frame.height, difference_image(frame, truth));
    }
  }

  // Pareto front of (render time, wrong ids) among our methods (Embree, the
  // truth, is marked apart): no other row is at least as good in both and
  // better in one.
  auto& rows = result["rows"];
  for (auto& r : rows) {
    bool dominated = r["structure"] == "embree";
    for (const auto& o : rows) {
      if (o["structure"] == "embree") continue;
      const double rt = r["render_ms"], ot = o["render_ms"], re = r["wrong_id_pct"], oe = o["wrong_id_pct"];
      if (ot <= rt && oe <= re && (ot < rt || oe < re)) dominated = true;
    }
    r["pareto"] = !dominated;
  }
  result["embree_build_ms"] = embree_ms;
  return result;
}

namespace {

// The CSV columns: the JSON rows' keys, in order.
const char* const kColumns[] = {"name", "structure", "sort", "trace", "k", "plane", "render_ms", "rays_per_s",
                                "triangle_tests_per_ray", "wrong_id_pct", "hole_pct", "false_hit_pct",
                                "shadow_wrong_pct", "ids_ties", "ids_near_ties", "ids_proven_wrong",
                                "ids_truth_proven_wrong", "proven_wrong_pct", "judge_ms", "depth_rel_err", "rmse",
                                "psnr", "flip", "pareto"};

}  // namespace

std::string accuracy_csv(const nlohmann::json& result) {
  std::ostringstream out;
  for (size_t i = 0; i < std::size(kColumns); ++i) out << (i ? "," : "") << kColumns[i];
  out << "\n";
  for (const auto& row : result["rows"]) {
    for (size_t i = 0; i < std::size(kColumns); ++i) {
      const auto& v = row[kColumns[i]];
      out << (i ? "," : "") << (v.is_string() ? v.get<std::string>() : v.dump());
    }
    out << "\n";
  }
  return out.str();
}

bool plot_accuracy(const nlohmann::json& result, const std::string& png_path) {
  const std::string json_path = png_path + ".json";
  write_text(json_path, result.dump());
  const int status = run_python_script("validation/plot_accuracy.py", {json_path, png_path});
  std::filesystem::remove(json_path);
  if (status != 0) {
    std::fprintf(stderr, "linespace: note: no plot written (python3 with matplotlib is needed: apt-get install python3-matplotlib)\n");
    return false;
  }
  return true;
}

}  // namespace ls
