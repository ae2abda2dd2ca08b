// backend_factory.cpp: the reference grid and Embree behind one interface.
#include "backend_factory.h"

#include <chrono>
#include <cstdio>

#include "common/elapsed.h"
#include "common/camera_rays.h"
#include "common/compact_line_space.h"
#include "common/error.h"
#include "gpu/opencl_build.h"
#include "app/options/backend_options.h"
#include "app/options/sort_option.h"
#include "app/options/layout_option.h"
#include "app/options/line_space_rule.h"
#include "gpu/opencl_sort.h"
#include "gpu/opencl_tracer.h"
#include "reference/linespace_build.h"
#include "reference/sort_candidates.h"
#include "reference/trace_grid.h"
#include "reference/trace_linespace.h"
#include "reference/voxelize.h"
#include "validation/embree_backend.h"

namespace ls {
namespace {

// What the line space left out and kept, for --json.
void count_line_spaces(const LineSpaceBuffers& ls, std::map<std::string, uint64_t>& counts) {
  uint64_t with = 0, voxel_list = 0;
  for (uint32_t v = 0; v < ls.offset_LS.size(); ++v) {
    with += ls.has_line_space(v);
    voxel_list += ls.uses_voxel_list(v);
  }
  counts["line_space_voxels"] = with;
  counts["voxel_list_voxels"] = voxel_list;  // non-empty, below line_space_min_candidates
  counts["line_space_min_candidates"] = ls.min_candidates;
  counts["shafts"] = ls.lineSpaces.size();
  counts["shaft_candidates"] = ls.lsCandList.size();
}

// The host buffers a tracer refers to, kept alive as long as the backend.
struct KeptBuffers {
  std::shared_ptr<VoxelGridBuffers> grid;
  std::shared_ptr<LineSpaceBuffers> line_space;
  std::shared_ptr<SortedLineSpace> sorted;
  std::shared_ptr<CompactLineSpace> compact, compact_back;
};

// The compact layout of the lists the trace method reads: the sorted lists
// if there are any (and the projection sort's back lists), else the unsorted
// ones. The thesis buffers are no longer needed afterwards.
void encode_compact(const VoxelGridBuffers& grid, KeptBuffers& kept, BuiltBackend& built) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<uint32_t>& lists = kept.sorted ? kept.sorted->lsCandList : kept.line_space->lsCandList;
  kept.compact = std::make_shared<CompactLineSpace>(compact_line_space(*kept.line_space, lists, grid));
  if (kept.sorted && !kept.sorted->lsCandListBack.empty())
    kept.compact_back =
        std::make_shared<CompactLineSpace>(compact_line_space(*kept.line_space, kept.sorted->lsCandListBack, grid));
  built.build_ms["compact_layout"] = ms_since(start);
  built.counts["compact_lists"] = kept.compact->distinct_lists;
  built.counts["compact_entries"] = kept.compact->distinct_entries;
  kept.line_space.reset();
  kept.sorted.reset();
}

// The OpenCL backend: build and sort on the device (gpu/opencl_build.h,
// gpu/opencl_sort.h), trace whole frames on it (gpu/opencl_tracer.h), with
// the same sorts and trace methods as the reference.
BuiltBackend build_opencl_backend(const GridScene& scene, const RenderOptions& options) {
  const ls_trace_method method = parse_trace_method(options);
  const SortMethod sort = sort_for_trace(options);
  BuiltBackend built;
  auto start = std::chrono::steady_clock::now();
  auto ctx = std::make_shared<OpenClContext>(options.device);
  opencl_prepare_build(*ctx);
  if (sort != SortMethod::none) opencl_prepare_sort(*ctx);
  opencl_prepare_trace(*ctx);
  built.build_ms["opencl_setup"] = ms_since(start);  // context and kernel compilation
  start = std::chrono::steady_clock::now();
  auto grid = std::make_shared<VoxelGridBuffers>(opencl_voxelize(*ctx, scene));
  built.build_ms["voxel_grid"] = ms_since(start);
  uint32_t nonempty = 0;
  for (uint32_t v = 0; v + 1 < grid->offset_VoxelCandList.size(); ++v) nonempty += grid->count(v) > 0;
  built.counts["nonempty_voxels"] = nonempty;
  built.counts["voxel_candidates"] = grid->voxelCandList.size();
  std::shared_ptr<LineSpaceBuffers> line_space;
  std::shared_ptr<SortedLineSpace> sorted;
  if (options.structure == "linespace") {
    start = std::chrono::steady_clock::now();
    OpenClBuildOptions build_options;
    build_options.min_candidates = line_space_min_candidates(options.line_space);
    line_space = std::make_shared<LineSpaceBuffers>(opencl_build_line_space(*ctx, scene, *grid, build_options));
    built.build_ms["line_space"] = ms_since(start);
    count_line_spaces(*line_space, built.counts);
    if (sort != SortMethod::none) {
      start = std::chrono::steady_clock::now();
      sorted = std::make_shared<SortedLineSpace>(opencl_sort_line_space(*ctx, scene, *line_space, sort));
      built.build_ms["sort"] = ms_since(start);
    }
  }
  auto kept = std::make_shared<KeptBuffers>(KeptBuffers{grid, line_space, sorted, nullptr, nullptr});
  const bool compact = line_space && parse_layout(options.layout) == LS_LAYOUT_COMPACT;
  if (compact) encode_compact(*grid, *kept, built);
  // The device tracer of a trace method on these buffers (uploaded), rendering whole frames.
  const bool sorted_lists = sorted != nullptr;
  const OpenClPasses passes = parse_opencl_passes(options.opencl_passes);
  auto install = [ctx, &scene, kept, compact, sorted_lists, passes](BuiltBackend& b, ls_trace_method m) {
    auto tracer = compact ? std::make_unique<OpenClTracer>(ctx, scene, *kept->grid, *kept->compact, sorted_lists,
                                                           kept->compact_back.get(), m)
                          : std::make_unique<OpenClTracer>(ctx, scene, *kept->grid, kept->line_space.get(),
                                                           kept->sorted.get(), m);
    tracer->set_passes(passes);
    const OpenClTracer* device_tracer = tracer.get();
    b.camera_renderer = [device_tracer](const Camera& camera, ImageSize size) { return device_tracer->render(camera, size); };
    b.frame_renderer = [device_tracer](const std::vector<ls_ray>& rays) { return device_tracer->render(rays); };
    b.tracer = std::move(tracer);
  };
  start = std::chrono::steady_clock::now();
  install(built, method);
  built.build_ms["opencl_upload"] = ms_since(start);
  if (line_space) built.switch_method = install;
  built.buffers = kept;
  return built;
}

}  // namespace

Frame BuiltBackend::render(const GridScene& scene, const Camera& camera) const {
  return render(scene, camera, scene.image_size());
}

Frame BuiltBackend::render(const GridScene& scene, const Camera& camera, ImageSize size) const {
  return camera_renderer ? camera_renderer(camera, size)
                         : render_frame(scene, primary_rays(camera, scene, size), *tracer, size);
}

Frame BuiltBackend::render(const GridScene& scene, const std::vector<ls_ray>& rays) const {
  return frame_renderer ? frame_renderer(rays) : render_frame(scene, rays, *tracer);
}

double BuiltBackend::total_build_ms() const {
  double sum = 0;
  for (const auto& [step, ms] : build_ms) sum += ms;
  return sum;
}

ls_trace_method parse_trace_method(const RenderOptions& o) {
  ls_trace_method m{LS_TRACE_CLOSEST, o.k, o.min_candidates, o.plane ? 1 : 0};
  if (o.trace == "closest") m.method = LS_TRACE_CLOSEST;
  else if (o.trace == "first-candidate") m.method = LS_TRACE_FIRST_CANDIDATE;
  else if (o.trace == "first-nk") m.method = LS_TRACE_FIRST_NK;
  else if (o.trace == "first-hit") m.method = LS_TRACE_FIRST_HIT;
  else if (o.trace == "exact-early-out") m.method = LS_TRACE_EXACT_EARLY_OUT;
  else
    throw Error("unknown trace method '" + o.trace +
                "' (choose closest, first-candidate, first-nk, first-hit or exact-early-out)");
  if (o.k < 1) throw Error("--k must be at least 1");
  if (o.min_candidates < 1) throw Error("--min-candidates must be at least 1");
  if (o.plane && m.method != LS_TRACE_FIRST_CANDIDATE && m.method != LS_TRACE_FIRST_NK)
    throw Error("--plane applies to first-candidate and first-nk only");
  return m;
}

SortMethod sort_for_trace(const RenderOptions& options) {
  // The exact early-out needs the depth-bound order (common/portable/early_out.h).
  return options.trace == "exact-early-out" ? SortMethod::depth_bound : parse_sort_method(options.sort);
}

void check_render_options(const RenderOptions& options) {
  if (options.backend == "embree") return;  // Embree builds its BVH whatever the other options say
  if (options.backend != "reference" && options.backend != "opencl")
    throw Error("unknown backend '" + options.backend + "' (choose reference, embree or opencl)");
  if (options.structure != "grid" && options.structure != "linespace")
    throw Error("unknown structure '" + options.structure + "' (choose grid or linespace)");
  line_space_min_candidates(options.line_space);
  parse_layout(options.layout);
  parse_opencl_passes(options.opencl_passes);
  const ls_trace_method method = parse_trace_method(options);
  const SortMethod sort = parse_sort_method(options.sort);
  if (options.structure == "grid" && (sort != SortMethod::none || method.method != LS_TRACE_CLOSEST))
    throw Error("--sort and --trace need --structure linespace");
}

BuiltBackend build_backend(const GridScene& scene, const RenderOptions& options) {
  check_render_options(options);  // a bad option is refused before any build
  if (options.backend != "embree" && sort_for_trace(options) != parse_sort_method(options.sort) &&
      parse_sort_method(options.sort) != SortMethod::none)
    std::fprintf(stderr, "linespace: note: --trace exact-early-out sorts by its depth bound; --sort %s is not used\n",
                 options.sort.c_str());
  BuiltBackend built;
  if (options.backend == "embree") {
    const auto start = std::chrono::steady_clock::now();
    built.tracer = make_embree_tracer(scene);
    built.build_ms["embree_bvh"] = ms_since(start);
    return built;
  }
  if (options.backend == "opencl") return build_opencl_backend(scene, options);

  const auto start = std::chrono::steady_clock::now();
  auto grid = std::make_shared<VoxelGridBuffers>(voxelize(scene));
  built.build_ms["voxel_grid"] = ms_since(start);
  uint32_t nonempty = 0;
  for (uint32_t v = 0; v + 1 < grid->offset_VoxelCandList.size(); ++v) nonempty += grid->count(v) > 0;
  built.counts["nonempty_voxels"] = nonempty;
  built.counts["voxel_candidates"] = grid->voxelCandList.size();
  const ls_trace_method method = parse_trace_method(options);
  const SortMethod sort = sort_for_trace(options);
  if (options.structure == "grid") {
    built.tracer = std::make_unique<GridTracer>(scene, *grid);
    built.buffers = grid;
    return built;
  }

  // The line space on top of the grid.
  const auto ls_start = std::chrono::steady_clock::now();
  ShaftClipStats clip;
  auto line_space = std::make_shared<LineSpaceBuffers>(
      build_line_space(scene, *grid, &clip, line_space_min_candidates(options.line_space)));
  built.build_ms["line_space"] = ms_since(ls_start);
  count_line_spaces(*line_space, built.counts);
  built.counts["clip_pairs"] = clip.pairs;              // shafts decided one by one (adjacent faces)
  built.counts["clip_block_tests"] = clip.block_tests;  // blocks of shafts decided whole
  built.counts["opposite_rows"] = clip.opposite_rows;   // rows of opposite faces' shafts decided at once
  built.counts["clip_cgal_runs"] = clip.clipped;
  std::shared_ptr<SortedLineSpace> sorted;
  if (sort != SortMethod::none) {
    const auto sort_start = std::chrono::steady_clock::now();
    sorted = std::make_shared<SortedLineSpace>(sort_line_space(scene, *line_space, sort));
    built.build_ms["sort"] = ms_since(sort_start);
  }
  auto kept = std::make_shared<KeptBuffers>(KeptBuffers{grid, line_space, sorted, nullptr, nullptr});
  const bool compact = parse_layout(options.layout) == LS_LAYOUT_COMPACT;
  if (compact) encode_compact(*grid, *kept, built);
  // The tracer of a trace method on these buffers.
  const bool sorted_lists = sorted != nullptr;
  auto install = [&scene, kept, compact, sorted_lists](BuiltBackend& b, ls_trace_method m) {
    if (compact)
      b.tracer = std::make_unique<LineSpaceTracer>(scene, *kept->grid, *kept->compact, sorted_lists,
                                                   kept->compact_back.get(), m);
    else
      b.tracer = std::make_unique<LineSpaceTracer>(scene, *kept->grid, *kept->line_space, kept->sorted.get(), m);
  };
  install(built, method);
  built.switch_method = install;
  built.buffers = kept;
  return built;
}

}  // namespace ls
