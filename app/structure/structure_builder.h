// structure_builder.h: the buffers of the structure built step by step by the
// chosen backend (reference or opencl), for the commands that look at the
// buffers themselves rather than trace with them (dump, explain). Both
// backends build the same bits (tests/test_opencl_equivalence.cpp).
#ifndef LINESPACE_APP_STRUCTURE_BUILDER_H
#define LINESPACE_APP_STRUCTURE_BUILDER_H

#include <cstdint>
#include <memory>
#include <string>

#include "common/grid_scene.h"
#include "common/linespace_buffers.h"
#include "common/voxel_grid_buffers.h"
#include "reference/sort_candidates.h"

namespace ls {

class OpenClContext;

class StructureBuilder {
 public:
  // backend: reference | opencl (device: the OpenCL device, "" = default);
  // ls::Error for another backend.
  StructureBuilder(const std::string& backend, const std::string& device);
  ~StructureBuilder();

  // OpenCL: create the context and compile the build kernels (and the sort's
  // with `with_sort`) now, so that a caller can time them apart; the steps
  // below do it on demand otherwise. The reference has nothing to prepare.
  void prepare(bool with_sort);

  VoxelGridBuffers voxelize(const GridScene& scene);
  // Voxels of at least min_candidates candidates get a line space (line_space_rule.h).
  LineSpaceBuffers line_space(const GridScene& scene, const VoxelGridBuffers& grid, uint32_t min_candidates);
  SortedLineSpace sort(const GridScene& scene, const LineSpaceBuffers& line_space, SortMethod method);

  const std::string& backend() const { return backend_; }

 private:
  std::string backend_, device_;
  std::unique_ptr<OpenClContext> ctx_;
  bool build_ready_ = false, sort_ready_ = false;
};

}  // namespace ls

#endif
