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
#include "app/structure/structure_builder.h"
#include "common/buffer_bytes.h"
#include "validation/any_hit_judgement.h"
#include "validation/embree_tracer.h"
#include "validation/flip_metric.h"
#include "validation/frame_judgement.h"
#include "validation/frame_metrics.h"
#include "app/options/backend_options.h"
#include "app/options/layout_option.h"
#include "app/options/line_space_rule.h"
#include "app/options/trace_option.h"
#include "scene_summary.h"

namespace ls {
namespace {

uint64_t total_bytes(const std::map<std::string, uint64_t>& bytes) {
  uint64_t sum = 0;
  for (const auto& [name, b] : bytes) sum += b;
  return sum;
}

// Render `frames` frames; keep the last, report the median time.
Frame timed_frames(const GridScene& gs, const std::vector<ls_ray>& rays, const Tracer& tracer, int frames,
                   double& median_ms) {
  std::vector<double> times;
  Frame frame;
  for (int i = 0; i < std::max(1, frames); ++i) {
    frame = trace_frame(gs, rays, tracer);
    times.push_back(frame.render_ms);
  }
  std::sort(times.begin(), times.end());
  median_ms = times[times.size() / 2];
  return frame;
}

struct RowSpec {
  std::string structure;  // embree, grid or linespace
  SortMethod sort;
  int trace;  // LS_TRACE_*
  bool plane;
};

std::string row_name(const RowSpec& r) {
  if (r.structure != "linespace") return r.structure;
  return fmt::format("{}_{}{}", sort_method_name(r.sort), trace_method_name(r.trace), r.plane ? "_plane" : "");
}

}  // namespace

nlohmann::json run_accuracy(const Scene& scene, const AccuracyOptions& opt) {
  const std::vector<RayKind>& kinds = opt.rays;
  const GridScene gs = snap_to_lattice(scene, scene.grid, scene.patches);
  const std::vector<ls_ray> rays = primary_rays(scene.camera, gs);
  if (!opt.images.empty()) std::filesystem::create_directories(opt.images);
  nlohmann::json result = scene_summary(scene, gs);
  result["mesh"] = scene.mesh;  // which mesh the rows used (the report names it)
  result["frames"] = opt.frames;
  result["line_space"] = line_space_rule_name(opt.line_space);
  result["layout"] = layout_name(opt.layout);
  const bool compact = opt.layout == Layout::compact;
  result["rows"] = nlohmann::json::array();
  result["builds"] = nlohmann::json::array();

  // Build the structures: grid and line space now, each sort before its rows.
  if (opt.backend == Backend::embree) throw Error("accuracy: Embree is the truth, not a backend to measure");
  result["backend"] = backend_name(opt.backend);
  StructureBuilder builder(opt.backend, opt.device);
  builder.prepare(/*with_sort=*/true, /*with_trace=*/true);
  std::fprintf(stderr, "accuracy %s: building (%s)\n", scene.name.c_str(), backend_name(opt.backend));
  auto start = std::chrono::steady_clock::now();
  // The truth: Embree's hits, their distances from the hit triangles' planes
  // as our tracers take them (validation/embree_tracer.h).
  const EmbreeTracer embree(gs, EmbreeHitDistance::plane);
  const double embree_ms = ms_since(start);
  const VoxelGridBuffers grid = builder.voxelize(gs);
  const LineSpaceBuffers line_space = builder.line_space(gs, grid, opt.line_space.min_candidates());
  const double grid_ms = builder.step_ms().at("voxel_grid"), ls_ms = builder.step_ms().at("line_space");
  // With the compact layout, each sort's lists (and the projection sort's
  // back lists) are encoded too; its time counts in the build.
  std::map<SortMethod, CompactLineSpace> compact_lists, compact_back;
  auto encode = [&](SortMethod name, const SortedLineSpace* s) {
    if (!compact) return 0.0;
    const auto encode_start = std::chrono::steady_clock::now();
    compact_lists.emplace(name, compact_line_space(line_space, s ? s->lsCandList : line_space.lsCandList, grid));
    if (s && !s->lsCandListBack.empty()) compact_back.emplace(name, compact_line_space(line_space, s->lsCandListBack, grid));
    return ms_since(encode_start);
  };
  // The lists of a sort (none: unsorted) in the chosen layout, and their bytes.
  auto lists_of = [&](SortMethod name, const SortedLineSpace* s) {
    if (!compact) return TraceLists::thesis(grid, line_space, s);
    return TraceLists::compact_layout(grid, compact_lists.at(name), s != nullptr,
                                      compact_back.count(name) ? &compact_back.at(name) : nullptr);
  };
  auto bytes_of = [&](const TraceLists& l) {
    return total_bytes(line_space_buffer_bytes(gs, grid, l.line_space, l.sorted, l.compact, l.compact_back));
  };
  const ls_trace_method closest{LS_TRACE_CLOSEST, 2, 1, 0};
  const double unsorted_encode_ms = encode(SortMethod::none, nullptr);
  result["builds"].push_back({{"sort", "none"},
                              {"build_ms", grid_ms + ls_ms + unsorted_encode_ms},
                              {"bytes", bytes_of(lists_of(SortMethod::none, nullptr))}});
  // One sort's lists at a time: each sort is built just before its rows and
  // freed after them, so that the largest scenes need the line space and one
  // sort, not all four. A sort that does not fit is a build with its refusal
  // and predicted bytes, and no rows; the others go on.
  std::map<SortMethod, SortedLineSpace> sorted;
  auto build_sort = [&](SortMethod method) -> bool {
    // Free the previous sort's lists (the unsorted line space's stay).
    sorted.clear();
    for (auto it = compact_lists.begin(); it != compact_lists.end();)
      it = it->first == SortMethod::none ? std::next(it) : compact_lists.erase(it);
    compact_back.clear();
    const char* name = sort_method_name(method);
    std::fprintf(stderr, "accuracy %s: %s sort\n", scene.name.c_str(), name);
    try {
      sorted.emplace(method, builder.sort(gs, line_space, method));
    } catch (const MemoryRefused& refused) {
      std::fprintf(stderr, "accuracy %s: the %s sort does not fit, its rows are left out: %s\n", scene.name.c_str(),
                   name, refused.what());
      result["builds"].push_back({{"sort", name}, {"refused", refused.what()}, {"predicted_bytes", refused.need},
                                  {"limit_bytes", refused.limit}});
      return false;
    }
    const double sort_ms = builder.step_ms().at("sort") + encode(method, &sorted.at(method));
    result["builds"].push_back(
        {{"sort", name}, {"build_ms", grid_ms + ls_ms + sort_ms}, {"sort_ms", sort_ms},
         {"bytes", bytes_of(lists_of(method, &sorted.at(method)))}});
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
  std::vector<RowSpec> specs = {{"embree", SortMethod::none, LS_TRACE_CLOSEST, false},
                                {"grid", SortMethod::none, LS_TRACE_CLOSEST, false},
                                {"linespace", SortMethod::none, LS_TRACE_CLOSEST, false}};
  for (SortMethod sort : {SortMethod::intersection, SortMethod::projection, SortMethod::mean_projection})
    for (const auto& [trace, plane] : std::vector<std::pair<int, bool>>{{LS_TRACE_FIRST_CANDIDATE, false},
                                                                        {LS_TRACE_FIRST_CANDIDATE, true},
                                                                        {LS_TRACE_FIRST_NK, false},
                                                                        {LS_TRACE_FIRST_NK, true},
                                                                        {LS_TRACE_FIRST_HIT, false},
                                                                        {LS_TRACE_CLOSEST, false}})
      specs.push_back({"linespace", sort, trace, plane});
  // Not the thesis': the exact early-out on its own sort (common/portable/early_out.h).
  specs.push_back({"linespace", SortMethod::depth_bound, LS_TRACE_EXACT_EARLY_OUT, false});

  // The rows' tracers, on the chosen backend: the grid's, and each line-space row's.
  const std::unique_ptr<Tracer> grid_tracer = builder.tracer(gs, TraceLists::grid_only(grid), closest);
  SortMethod held_sort = SortMethod::none;  // the sort whose lists are built now
  bool held_fits = true;
  std::set<SortMethod> sorts_done = {SortMethod::none};  // each sort is built once: its rows must be consecutive
  for (const RowSpec& spec : specs) {
    if (spec.sort != held_sort) {
      if (!sorts_done.insert(spec.sort).second)
        throw Error(std::string("accuracy: the rows of the ") + sort_method_name(spec.sort) +
                    " sort are not consecutive (internal error)");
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
      const ls_trace_method method{spec.trace, opt.k, opt.min_candidates, spec.plane ? 1 : 0};
      const SortedLineSpace* s = spec.sort == SortMethod::none ? nullptr : &sorted.at(spec.sort);
      line_space_row = builder.tracer(gs, lists_of(spec.sort, s), method);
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
                          {"sort", sort_method_name(spec.sort)},
                          {"trace", trace_method_name(spec.trace)},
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
