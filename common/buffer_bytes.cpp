// buffer_bytes.cpp: the bytes of each buffer a tracer reads (buffer_bytes.h).
#include "common/buffer_bytes.h"

namespace ls {

std::map<std::string, uint64_t> grid_buffer_bytes(const GridScene& scene, const VoxelGridBuffers& grid) {
  return {{"offset_VoxelCandList", grid.offset_VoxelCandList.size() * sizeof(uint32_t)},
          {"voxelCandList", grid.voxelCandList.size() * sizeof(uint32_t)},
          {"emptyDistance", grid.emptyDistance.size()},
          {"triangles", scene.triangle_vertices.size() * sizeof(ls_vec3f)}};
}

std::map<std::string, uint64_t> line_space_buffer_bytes(const GridScene& scene, const VoxelGridBuffers& grid,
                                                        const LineSpaceBuffers* line_space,
                                                        const SortedLineSpace* sorted,
                                                        const CompactLineSpace* compact,
                                                        const CompactLineSpace* compact_back) {
  std::map<std::string, uint64_t> bytes = grid_buffer_bytes(scene, grid);
  // The compact layout: what the tracer reads, nothing else.
  if (compact) {
    add_compact_buffer_bytes(*compact, compact_back, bytes);
    return bytes;
  }
  if (!line_space) return bytes;
  bytes["offset_LS"] = line_space->offset_LS.size() * sizeof(uint32_t);
  bytes["lineSpaces"] = line_space->lineSpaces.size() * sizeof(uint32_t);
  bytes["offset_LSCandList"] = line_space->offset_LSCandList.size() * sizeof(uint32_t);
  bytes["lsCandList"] = line_space->lsCandList.size() * sizeof(uint32_t);
  // A sorted list replaces the unsorted one (same size); its distance buffers
  // (host only: no trace method reads them) and the projection sort's second
  // pair come on top.
  if (sorted)
    for (const auto& [name, b] : sorted->buffer_bytes())
      if (name != "lsCandList") bytes[name] = b;
  return bytes;
}

}  // namespace ls
