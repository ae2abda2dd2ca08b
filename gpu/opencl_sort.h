// opencl_sort.h: sorting the shaft candidate lists on an OpenCL device (thesis
// §3.2.3), read back into the same SortedLineSpace that the reference's
// sort_line_space() makes (reference/sort_candidates.h), bit for bit: the
// sorted lsCandList, the float distances, and for the projection sort the
// second list and its distances (kernels in gpu/kernels/sort_candidates.cl,
// keys from common/portable/sort_keys.h).
#ifndef LINESPACE_GPU_OPENCL_SORT_H
#define LINESPACE_GPU_OPENCL_SORT_H

#include <cstdint>

#include "common/grid_scene.h"
#include "common/linespace_buffers.h"
#include "gpu/opencl_context.h"
#include "common/sorted_line_space.h"

namespace ls {

struct OpenClSortOptions {
  // Most bytes of one chunk's buffers (its lineSpaces, candidates, keys and
  // distances); 0: 512 MiB, or less where the device allows less
  // (CL_DEVICE_MAX_MEM_ALLOC_SIZE per buffer, half the free global memory in
  // all). Tests set it small to exercise the chunking.
  uint64_t chunk_bytes = 0;
};

struct OpenClSortStats {
  uint32_t chunks = 0;  // chunks of consecutive line spaces
};

// Sort every shaft's candidates of the line space `ls` of `scene` by `method`,
// one work-item per (non-empty voxel, shaft), in chunks of consecutive line
// spaces that fit the device. The result equals sort_line_space(scene, ls,
// method) byte for byte. Throws ls::Error when the line space was not built
// for the scene's grid, or the device lacks cl_khr_fp64 or memory.
SortedLineSpace opencl_sort_line_space(OpenClContext& ctx, const GridScene& scene, const LineSpaceBuffers& ls,
                                       SortMethod method, const OpenClSortOptions& options = {},
                                       OpenClSortStats* stats = nullptr);

// Compile the sort program now (so sort timings leave compilation out).
void opencl_prepare_sort(OpenClContext& ctx);

}  // namespace ls

#endif
