// structure_builder.cpp: see structure_builder.h.
#include "structure_builder.h"

#include "common/error.h"
#include "gpu/opencl_build.h"
#include "gpu/opencl_context.h"
#include "gpu/opencl_sort.h"
#include "gpu/opencl_tracer.h"
#include "reference/sort_candidates.h"
#include "reference/trace_grid.h"
#include "reference/trace_linespace.h"
#include "reference/voxelize.h"

namespace ls {

StructureBuilder::StructureBuilder(Backend backend, const std::string& device) : backend_(backend), device_(device) {
  if (backend == Backend::embree) throw Error("Embree builds its BVH, not these buffers (choose reference or opencl)");
}

StructureBuilder::~StructureBuilder() = default;

void StructureBuilder::prepare(bool with_sort, bool with_trace) {
  if (backend_ != Backend::opencl) return;
  if (!ctx_) ctx_ = std::make_shared<OpenClContext>(device_);
  if (!build_ready_) opencl_prepare_build(*ctx_);
  build_ready_ = true;
  if (with_sort && !sort_ready_) opencl_prepare_sort(*ctx_);
  sort_ready_ = sort_ready_ || with_sort;
  if (with_trace && !trace_ready_) opencl_prepare_trace(*ctx_);
  trace_ready_ = trace_ready_ || with_trace;
}

std::string StructureBuilder::device_name() {
  if (backend_ != Backend::opencl) return "";
  prepare(false);
  return ctx_->device().name;
}

VoxelGridBuffers StructureBuilder::voxelize(const GridScene& scene) {
  if (backend_ == Backend::reference) return ls::voxelize(scene);
  prepare(false);
  return opencl_voxelize(*ctx_, scene);
}

LineSpaceBuffers StructureBuilder::line_space(const GridScene& scene, const VoxelGridBuffers& grid,
                                              uint32_t min_candidates, ShaftClipStats* stats) {
  if (backend_ == Backend::reference) return build_line_space(scene, grid, stats, min_candidates);
  prepare(false);
  OpenClBuildOptions options;
  options.min_candidates = min_candidates;
  return opencl_build_line_space(*ctx_, scene, grid, options);
}

SortedLineSpace StructureBuilder::sort(const GridScene& scene, const LineSpaceBuffers& line_space, SortMethod method) {
  if (backend_ == Backend::reference) return sort_line_space(scene, line_space, method);
  prepare(true);
  return opencl_sort_line_space(*ctx_, scene, line_space, method);
}

std::unique_ptr<Tracer> StructureBuilder::tracer(const GridScene& scene, const TraceLists& lists,
                                                 ls_trace_method method, OpenClPasses passes) {
  if (!lists.grid) throw Error("a tracer needs the voxel grid (internal error)");
  const VoxelGridBuffers& grid = *lists.grid;
  if (backend_ == Backend::reference) {
    if (lists.compact)
      return std::make_unique<LineSpaceTracer>(scene, grid, *lists.compact, lists.sorted_lists, lists.compact_back,
                                               method);
    if (lists.line_space) return std::make_unique<LineSpaceTracer>(scene, grid, *lists.line_space, lists.sorted, method);
    return std::make_unique<GridTracer>(scene, grid);
  }
  prepare(false, true);
  std::unique_ptr<OpenClTracer> tracer =
      lists.compact ? std::make_unique<OpenClTracer>(ctx_, scene, grid, *lists.compact, lists.sorted_lists,
                                                     lists.compact_back, method)
                    : std::make_unique<OpenClTracer>(ctx_, scene, grid, lists.line_space, lists.sorted, method);
  tracer->set_passes(passes);
  return tracer;
}

Frame trace_frame(const GridScene& scene, const std::vector<ls_ray>& rays, const Tracer& tracer) {
  if (const auto* device = dynamic_cast<const OpenClTracer*>(&tracer)) return device->render(rays);
  return render_frame(scene, rays, tracer);
}

}  // namespace ls
