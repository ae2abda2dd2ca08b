// linespace_buffers.h: the four line space buffers as every backend builds them.
// Their layout is drawn in linespace_layout.h (thesis Fig. 9).
#ifndef LINESPACE_LINESPACE_BUFFERS_H
#define LINESPACE_LINESPACE_BUFFERS_H

#include <cstdint>
#include <vector>

#include "common/portable/linespace_layout.h"

namespace ls {

struct LineSpaceBuffers {
  ls_grid grid{};
  int32_t shafts_per_voxel = 0;             // 15 N^4
  uint32_t min_candidates = 1;              // voxels with fewer candidates keep their voxel list
  std::vector<uint32_t> offset_LS;          // per voxel: first lineSpaces entry, LS_VOXEL_LIST or LS_NO_LINESPACE
  std::vector<uint32_t> lineSpaces;         // per shaft: prefix sum of counts within its line space
  std::vector<uint32_t> offset_LSCandList;  // V+1: start of each voxel's slice of lsCandList
  std::vector<uint32_t> lsCandList;         // shaft candidates

  bool has_line_space(uint32_t voxel) const { return offset_LS[voxel] < LS_VOXEL_LIST; }
  // A non-empty voxel without a line space: the tracer tests its voxel list.
  bool uses_voxel_list(uint32_t voxel) const { return offset_LS[voxel] == LS_VOXEL_LIST; }
  bool is_empty(uint32_t voxel) const { return offset_LS[voxel] == LS_NO_LINESPACE; }
  void shaft_range(uint32_t voxel, int32_t shaft, uint32_t& begin, uint32_t& end) const {
    ls_shaft_range(offset_LS.data(), lineSpaces.data(), offset_LSCandList.data(), voxel, shaft, shafts_per_voxel,
                   &begin, &end);
  }
};

// Does any voxel of this offset_LS (either layout) have a line space? Where
// none has, the walk is the grid's (every non-empty voxel tests its list), and
// the tracers take the grid's loop, which skips the per-voxel check.
inline bool any_line_space(const std::vector<uint32_t>& offset_LS) {
  for (uint32_t offset : offset_LS)
    if (offset < LS_VOXEL_LIST) return true;
  return false;
}

}  // namespace ls

#endif
