// voxel_grid_buffers.cpp: the exclusive prefix sum that turns counts into offsets.
#include "common/voxel_grid_buffers.h"

#include <fmt/format.h>

#include "common/error.h"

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

}  // namespace ls
