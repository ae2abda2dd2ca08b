// voxel_grid_buffers.cpp: the exclusive prefix sum that turns counts into offsets, and the
// voxel grid's memory check.
#include "common/voxel_grid_buffers.h"

#include <fmt/format.h>

#include "common/error.h"
#include "common/host_memory.h"

namespace ls {

uint32_t exclusive_prefix_sum(std::vector<uint32_t>& values) {
  uint64_t running = 0;
  for (uint32_t& v : values) {
    const uint64_t count = v;
    v = static_cast<uint32_t>(running);
    running += count;
    if (running > UINT32_MAX)
      throw Error(fmt::format("candidate list exceeds 2^32 entries; use a coarser grid or fewer patches"));
  }
  values.push_back(static_cast<uint32_t>(running));
  return static_cast<uint32_t>(running);
}

void require_voxel_grid_memory(uint64_t voxels, uint64_t voxel_bytes, uint64_t candidates) {
  const uint64_t bytes = voxels * voxel_bytes + candidates * 4;
  if (candidates == 0) require_host_memory(bytes, fmt::format("the voxel grid's {} voxels", voxels));
  else require_host_memory(bytes, fmt::format("the voxel grid's {} candidates", candidates));
}

}  // namespace ls
