// opencl_build.h: the parallel build of the voxel grid and the line space on an
// OpenCL device (thesis §3.2.1-§3.2.2), read back into the same buffers the
// reference builds, bit for bit (reference/voxelize.cpp, reference/linespace_build.cpp).
#ifndef LINESPACE_GPU_OPENCL_BUILD_H
#define LINESPACE_GPU_OPENCL_BUILD_H

#include <cstdint>

#include "common/grid_scene.h"
#include "common/linespace_buffers.h"
#include "common/voxel_grid_buffers.h"
#include "gpu/opencl_context.h"

namespace ls {

struct OpenClBuildOptions {
  // Most bytes of the per-chunk buffers of the line space passes (counts and
  // membership bits, and separately the chunk's part of lsCandList); 0: as
  // much as the device allows (CL_DEVICE_MAX_MEM_ALLOC_SIZE, half the free
  // global memory each). Tests set it small to exercise the chunking.
  uint64_t chunk_bytes = 0;
  // Voxels with fewer candidates keep their voxel list (reference/linespace_build.h).
  uint32_t min_candidates = 1;
};

struct OpenClLineSpaceStats {
  uint32_t chunks = 0;       // chunks of voxels of the count pass
  uint32_t fill_chunks = 0;  // pieces of the fill pass
  double count_ms = 0.0;     // the count pass (hull culls and exact shaft tests), all chunks
};

// Count (one work-item per triangle, atomics), prefix sums on the device, fill,
// and a per-voxel sort into ascending triangle index.
VoxelGridBuffers opencl_voxelize(OpenClContext& ctx, const GridScene& scene);

// The line spaces of the non-empty voxels of `grid` with at least
// options.min_candidates candidates (which must be the voxel
// grid of `scene`): offset_LS, count per (voxel, shaft) with the exact int64
// separating-axis test, prefix sums, fill in ascending candidate order.
LineSpaceBuffers opencl_build_line_space(OpenClContext& ctx, const GridScene& scene, const VoxelGridBuffers& grid,
                                         const OpenClBuildOptions& options = {}, OpenClLineSpaceStats* stats = nullptr);

// Compile the build programs now (so build timings leave compilation out).
void opencl_prepare_build(OpenClContext& ctx);

}  // namespace ls

#endif
