// structure_builder.cpp: see structure_builder.h.
#include "structure_builder.h"

#include "common/error.h"
#include "gpu/opencl_build.h"
#include "gpu/opencl_context.h"
#include "gpu/opencl_sort.h"
#include "reference/linespace_build.h"
#include "reference/voxelize.h"

namespace ls {

StructureBuilder::StructureBuilder(const std::string& backend, const std::string& device)
    : backend_(backend), device_(device) {
  if (backend != "reference" && backend != "opencl")
    throw Error("unknown backend '" + backend + "' (choose reference or opencl)");
}

StructureBuilder::~StructureBuilder() = default;

void StructureBuilder::prepare(bool with_sort) {
  if (backend_ != "opencl") return;
  if (!ctx_) ctx_ = std::make_unique<OpenClContext>(device_);
  if (!build_ready_) opencl_prepare_build(*ctx_);
  build_ready_ = true;
  if (with_sort && !sort_ready_) opencl_prepare_sort(*ctx_);
  sort_ready_ = sort_ready_ || with_sort;
}

VoxelGridBuffers StructureBuilder::voxelize(const GridScene& scene) {
  if (backend_ == "reference") return ls::voxelize(scene);
  prepare(false);
  return opencl_voxelize(*ctx_, scene);
}

LineSpaceBuffers StructureBuilder::line_space(const GridScene& scene, const VoxelGridBuffers& grid,
                                              uint32_t min_candidates) {
  if (backend_ == "reference") return build_line_space(scene, grid, nullptr, min_candidates);
  prepare(false);
  OpenClBuildOptions options;
  options.min_candidates = min_candidates;
  return opencl_build_line_space(*ctx_, scene, grid, options);
}

SortedLineSpace StructureBuilder::sort(const GridScene& scene, const LineSpaceBuffers& line_space, SortMethod method) {
  if (backend_ == "reference") return sort_line_space(scene, line_space, method);
  prepare(true);
  return opencl_sort_line_space(*ctx_, scene, line_space, method);
}

}  // namespace ls
