// structure_builder.cpp: see structure_builder.h.
#include "structure_builder.h"

#include <chrono>

#include "common/elapsed.h"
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
  if (build_ready_ && (sort_ready_ || !with_sort) && (trace_ready_ || !with_trace)) return;
  // What is made now counts in the setup time, with what earlier calls made.
  const auto start = std::chrono::steady_clock::now();
  if (!ctx_) ctx_ = std::make_shared<OpenClContext>(device_);
  if (!build_ready_) opencl_prepare_build(*ctx_);
  build_ready_ = true;
  if (with_sort && !sort_ready_) opencl_prepare_sort(*ctx_);
  sort_ready_ = sort_ready_ || with_sort;
  if (with_trace && !trace_ready_) opencl_prepare_trace(*ctx_);
  trace_ready_ = trace_ready_ || with_trace;
  step_ms_["opencl_setup"] += ms_since(start);
}

std::string StructureBuilder::device_name() {
  if (backend_ != Backend::opencl) return "";
  prepare(false);
  return ctx_->device().name;
}

VoxelGridBuffers StructureBuilder::voxelize(const GridScene& scene) {
  prepare(false);
  const auto start = std::chrono::steady_clock::now();
  VoxelGridBuffers grid = backend_ == Backend::reference ? ls::voxelize(scene) : opencl_voxelize(*ctx_, scene);
  step_ms_["voxel_grid"] = ms_since(start);
  return grid;
}

LineSpaceBuffers StructureBuilder::line_space(const GridScene& scene, const VoxelGridBuffers& grid,
                                              uint32_t min_candidates, ShaftClipStats* stats) {
  prepare(false);
  const auto start = std::chrono::steady_clock::now();
  OpenClBuildOptions options;
  options.min_candidates = min_candidates;
  LineSpaceBuffers line_space = backend_ == Backend::reference
                                    ? build_line_space(scene, grid, stats, min_candidates)
                                    : opencl_build_line_space(*ctx_, scene, grid, options);
  step_ms_["line_space"] = ms_since(start);
  return line_space;
}

SortedLineSpace StructureBuilder::sort(const GridScene& scene, const LineSpaceBuffers& line_space, SortMethod method) {
  prepare(true);
  const auto start = std::chrono::steady_clock::now();
  SortedLineSpace sorted = backend_ == Backend::reference ? sort_line_space(scene, line_space, method)
                                                          : opencl_sort_line_space(*ctx_, scene, line_space, method);
  step_ms_["sort"] = ms_since(start);
  return sorted;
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
