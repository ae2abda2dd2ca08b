// voxel_grid_buffers.h: the buffers of the voxel grid as every backend builds them.
// Their layout is drawn in grid_layout.h (thesis Fig. 8).
#ifndef LINESPACE_VOXEL_GRID_BUFFERS_H
#define LINESPACE_VOXEL_GRID_BUFFERS_H

#include <cstdint>
#include <vector>

#include "common/portable/grid_layout.h"

namespace ls {

struct VoxelGridBuffers {
  ls_grid grid{};
  std::vector<uint32_t> offset_VoxelCandList;  // V+1 exclusive prefix sums of the candidate counts
  std::vector<uint32_t> voxelCandList;         // triangle indices, ascending within each voxel
  std::vector<uint8_t> emptyDistance;          // V bytes: how far empty space reaches (empty_space.h)

  uint32_t begin(uint32_t voxel) const { return offset_VoxelCandList[voxel]; }
  uint32_t end(uint32_t voxel) const { return offset_VoxelCandList[voxel + 1]; }
  uint32_t count(uint32_t voxel) const { return end(voxel) - begin(voxel); }
};

// Turn counts into exclusive prefix sums in place and return the total; the
// result has one more entry than the input (the total at the end). Throws
// ls::Error when the total does not fit into 32 bits.
uint32_t exclusive_prefix_sum(std::vector<uint32_t>& counts_then_offsets);

// Refuse (MemoryRefused, common/host_memory.h) a voxel grid whose host buffers
// would exceed the memory limit, before they are made: `voxels` voxels of
// `voxel_bytes` each (the buffers above and a build's own per-voxel arrays)
// and `candidates` list entries (0 before they are counted).
void require_voxel_grid_memory(uint64_t voxels, uint64_t voxel_bytes, uint64_t candidates);

}  // namespace ls

#endif
