// backend_factory.cpp: see backend_factory.h.
#include "backend_factory.h"

#include <chrono>
#include <cstdio>

#include "common/elapsed.h"
#include "common/camera_rays.h"
#include "common/compact_line_space.h"
#include "common/error.h"
#include "gpu/opencl_tracer.h"
#include "structure_builder.h"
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

// The host buffers a tracer refers to, kept alive as long as the backend,
// with the builder that makes its tracers.
struct KeptBuffers {
  std::shared_ptr<StructureBuilder> builder;
  std::shared_ptr<VoxelGridBuffers> grid;
  std::shared_ptr<LineSpaceBuffers> line_space;
  std::shared_ptr<SortedLineSpace> sorted;
  std::shared_ptr<CompactLineSpace> compact, compact_back;

  // The lists the tracers read: the compact layout's where it was encoded.
  TraceLists lists(bool sorted_lists) const {
    if (compact) return TraceLists::compact_layout(*grid, *compact, sorted_lists, compact_back.get());
    if (line_space) return TraceLists::thesis(*grid, *line_space, sorted.get());
    return TraceLists::grid_only(*grid);
  }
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

// Embree's BVH: the truth, one structure and one method.
BuiltBackend build_embree_backend(const GridScene& scene) {
  BuiltBackend built;
  const auto start = std::chrono::steady_clock::now();
  built.tracer = make_embree_tracer(scene);
  built.build_ms["embree_bvh"] = ms_since(start);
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
  return trace_frame(scene, rays, *tracer);
}

double BuiltBackend::total_build_ms() const {
  double sum = 0;
  for (const auto& [step, ms] : build_ms) sum += ms;
  return sum;
}

void check_trace_method(const ls_trace_method& m) {
  if (m.k < 1) throw Error("--k must be at least 1");
  if (m.min_candidates < 1) throw Error("--min-candidates must be at least 1");
  if (m.plane && m.method != LS_TRACE_FIRST_CANDIDATE && m.method != LS_TRACE_FIRST_NK)
    throw Error("--plane applies to first-candidate and first-nk only");
}

SortMethod sort_for_trace(const RenderOptions& options) {
  // The exact early-out needs the depth-bound order (common/portable/early_out.h).
  return options.trace.method == LS_TRACE_EXACT_EARLY_OUT ? SortMethod::depth_bound : options.sort;
}

void check_render_options(const RenderOptions& options) {
  if (options.backend == Backend::embree) return;  // Embree builds its BVH whatever the other options say
  check_trace_method(options.trace);
  if (options.structure == StructureKind::grid &&
      (options.sort != SortMethod::none || options.trace.method != LS_TRACE_CLOSEST))
    throw Error("--sort and --trace need --structure linespace");
}

BuiltBackend build_backend(const GridScene& scene, const RenderOptions& options) {
  check_render_options(options);  // a bad option is refused before any build
  if (options.backend != Backend::embree && sort_for_trace(options) != options.sort && options.sort != SortMethod::none)
    std::fprintf(stderr, "linespace: note: --trace exact-early-out sorts by its depth bound; --sort %s is not used\n",
                 sort_method_name(options.sort));
  if (options.backend == Backend::embree) return build_embree_backend(scene);

  // OpenCL: the context and the kernels first, timed apart.
  BuiltBackend built;
  const bool on_device = options.backend == Backend::opencl;
  const bool with_line_space = options.structure == StructureKind::linespace;
  const SortMethod sort = with_line_space ? sort_for_trace(options) : SortMethod::none;
  auto kept = std::make_shared<KeptBuffers>();
  kept->builder = std::make_shared<StructureBuilder>(options.backend, options.device);
  StructureBuilder& builder = *kept->builder;
  builder.prepare(sort != SortMethod::none, /*with_trace=*/true);

  // The voxel grid (thesis §3.1).
  kept->grid = std::make_shared<VoxelGridBuffers>(builder.voxelize(scene));
  uint32_t nonempty = 0;
  for (uint32_t v = 0; v + 1 < kept->grid->offset_VoxelCandList.size(); ++v) nonempty += kept->grid->count(v) > 0;
  built.counts["nonempty_voxels"] = nonempty;
  built.counts["voxel_candidates"] = kept->grid->voxelCandList.size();

  // The line space on top of it (§3.2), its lists sorted (§3.2.3) and, in the
  // compact layout, encoded.
  if (with_line_space) {
    ShaftClipStats clip;
    kept->line_space = std::make_shared<LineSpaceBuffers>(
        builder.line_space(scene, *kept->grid, options.line_space.min_candidates(), &clip));
    count_line_spaces(*kept->line_space, built.counts);
    if (!on_device) {
      built.counts["clip_pairs"] = clip.pairs;              // shafts decided one by one (adjacent faces)
      built.counts["clip_block_tests"] = clip.block_tests;  // blocks of shafts decided whole
      built.counts["opposite_rows"] = clip.opposite_rows;   // rows of opposite faces' shafts decided at once
      built.counts["clip_cgal_runs"] = clip.clipped;
    }
    if (sort != SortMethod::none)
      kept->sorted = std::make_shared<SortedLineSpace>(builder.sort(scene, *kept->line_space, sort));
  }
  built.build_ms = builder.step_ms();
  if (kept->line_space && options.layout == Layout::compact) encode_compact(*kept->grid, *kept, built);

  // The tracer of a trace method on these buffers (OpenCL: uploaded, and
  // rendering whole frames on the device).
  const bool sorted_lists = sort != SortMethod::none;
  const OpenClPasses passes = options.opencl_passes;
  auto install = [&scene, kept, sorted_lists, passes, on_device](BuiltBackend& b, ls_trace_method m) {
    b.tracer = kept->builder->tracer(scene, kept->lists(sorted_lists), m, passes);
    if (!on_device) return;
    const auto* device_tracer = static_cast<const OpenClTracer*>(b.tracer.get());
    b.camera_renderer = [device_tracer](const Camera& camera, ImageSize size) { return device_tracer->render(camera, size); };
  };
  const auto start = std::chrono::steady_clock::now();
  install(built, options.trace);
  if (on_device) built.build_ms["opencl_upload"] = ms_since(start);
  if (with_line_space) built.switch_method = install;
  built.buffers = kept;
  return built;
}

}  // namespace ls
