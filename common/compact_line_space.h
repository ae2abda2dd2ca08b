// compact_line_space.h: the compact layout's buffers (compact_layout.h) and
// their encoding from the thesis layout, the same code for every backend.
#ifndef LINESPACE_COMPACT_LINE_SPACE_H
#define LINESPACE_COMPACT_LINE_SPACE_H

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/portable/compact_layout.h"
#include "common/linespace_buffers.h"
#include "common/voxel_grid_buffers.h"

namespace ls {

struct CompactLineSpace {
  std::vector<uint32_t> offset_LS;  // per voxel: byte offset of its record, LS_VOXEL_LIST or LS_NO_LINESPACE
  std::vector<uint8_t> lsCompact;   // the records (compact_layout.h)
  uint64_t distinct_lists = 0;      // lists stored, all voxels together
  uint64_t distinct_entries = 0;    // local indices stored

  bool has_line_space(uint32_t voxel) const { return offset_LS[voxel] < LS_VOXEL_LIST; }
  uint64_t bytes() const { return offset_LS.size() * sizeof(uint32_t) + lsCompact.size(); }
};

// The bytes of each compact buffer a tracer reads, by name: `lists`, and the
// projection sort's `back` lists when given (for --json).
void add_compact_buffer_bytes(const CompactLineSpace& lists, const CompactLineSpace* back,
                              std::map<std::string, uint64_t>& bytes);

// Encode the shaft lists of `line_space` in the compact layout. `list` holds
// the entries the shafts' ranges index: line_space.lsCandList, or a sort's
// list over the same ranges (reference/sort_candidates.h). Throws ls::Error
// when the records exceed 4 GiB or a list holds a triangle its voxel lacks,
// and MemoryRefused (common/host_memory.h) before a voxel's record would take
// what is held past the memory limit.
CompactLineSpace compact_line_space(const LineSpaceBuffers& line_space, const std::vector<uint32_t>& list,
                                    const VoxelGridBuffers& grid);

}  // namespace ls

#endif
