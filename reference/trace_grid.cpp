// trace_grid.cpp: thesis §3.3.1 on the grid alone: walk the voxel grid with
// 3D-DDA and test each voxel's whole candidate list.
//
// The walk is common/portable/trace_walk.h (ls_trace_closest, ls_trace_occluded), the
// same code the OpenCL kernels run; for the grid it selects, in every voxel,
// the voxel's list. Closest hit: a candidate can be hit beyond the voxel
// being walked (it reaches into later voxels). Such a hit is real, so it is
// kept as the best so far, but the walk stops only once the best hit lies
// within the current voxel's interval (t <= t_exit): no later voxel can then
// hold a closer one.
#include "trace_grid.h"

#include "common/buffer_bytes.h"
#include "common/walk_structure.h"

namespace ls {

GridTracer::GridTracer(const GridScene& scene, const VoxelGridBuffers& grid)
    : scene_(scene), grid_(grid), walk_(grid_walk_structure(scene, grid)) {}

Hit GridTracer::closest_hit(const ls_ray& ray, TraceCounters& counters) const {
  return walk_closest_hit(walk_, ray, counters);
}

bool GridTracer::occluded(const ls_ray& ray, TraceCounters& counters) const {
  return walk_occluded(walk_, ray, counters);
}

std::map<std::string, uint64_t> GridTracer::buffer_bytes() const { return grid_buffer_bytes(scene_, grid_); }

}  // namespace ls
