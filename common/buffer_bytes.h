// buffer_bytes.h: the bytes of each buffer a tracer reads, by the buffer's
// name (the "bytes" of every command's --json), counted once for every
// backend's tracer (reference/trace_grid.h, reference/trace_linespace.h,
// gpu/opencl_tracer.h).
#ifndef LINESPACE_BUFFER_BYTES_H
#define LINESPACE_BUFFER_BYTES_H

#include <cstdint>
#include <map>
#include <string>

#include "common/compact_line_space.h"
#include "common/grid_scene.h"
#include "common/linespace_buffers.h"
#include "common/sorted_line_space.h"
#include "common/voxel_grid_buffers.h"

namespace ls {

// The plain grid: its candidate lists, empty distances and the triangles.
std::map<std::string, uint64_t> grid_buffer_bytes(const GridScene& scene, const VoxelGridBuffers& grid);

// A line space over that grid, in the thesis layout (`line_space`, with the
// `sorted` lists when given: a sorted list replaces the unsorted one, its
// distances and a projection sort's second pair come on top) or in the
// compact layout (`compact`, with the `compact_back` lists when given).
// Exactly one of line_space and compact is set.
std::map<std::string, uint64_t> line_space_buffer_bytes(const GridScene& scene, const VoxelGridBuffers& grid,
                                                        const LineSpaceBuffers* line_space,
                                                        const SortedLineSpace* sorted,
                                                        const CompactLineSpace* compact,
                                                        const CompactLineSpace* compact_back);

}  // namespace ls

#endif
