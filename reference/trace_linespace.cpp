// trace_linespace.cpp: thesis §3.3.1 and §3.3.2: walk the grid with 3D-DDA and
// test, in each voxel, the candidates of the shaft the ray passes through.
//
// In each non-empty voxel the ray's entry and exit points give the entry and
// exit patches, hence the shaft and the direction it is walked in
// (ls_choose_shaft_between in common/portable/linespace_layout.h). The exact segment of the
// ray inside the voxel lies in that shaft, so the shaft's list holds every
// triangle whose closed geometry meets it, and the closest-hit method tests
// them all. It can still differ from the grid by a near tie: where the float
// test reports a triangle the exact ray misses that only the voxel's whole
// list holds (docs/line_space.md).
// Where the float entry or exit point lies within its rounding margin of a
// patch border, the neighbouring shaft could be the true one; there the
// voxel's whole list (a superset of every shaft's) is tested instead, and
// counted as a fallback. A voxel the build left without a line space (fewer
// candidates than its min_candidates: LS_VOXEL_LIST) is tested whole too, as
// the grid tests it. Closest hit and termination follow the grid tracer
// (trace_grid.cpp). The approximate methods of §3.3.2 (common/portable/trace_methods.h)
// test only part of a sorted shaft list, or stop at the first hit.
// The walk itself is common/portable/trace_walk.h (ls_voxel_candidates selects each
// voxel's candidates), the code the OpenCL kernels run too; this class hands
// it the buffers. The lists come from the thesis layout or from the compact layout
// (common/portable/compact_layout.h: distinct lists once per voxel, local indices);
// both give the same candidates in the same order.
#include "trace_linespace.h"

#include "common/buffer_bytes.h"
#include "common/walk_structure.h"

namespace ls {

LineSpaceTracer::LineSpaceTracer(const GridScene& scene, const VoxelGridBuffers& grid,
                                 const LineSpaceBuffers& line_space, const SortedLineSpace* sorted,
                                 ls_trace_method method)
    : scene_(scene),
      grid_(grid),
      ls_(&line_space),
      sorted_(sorted),
      walk_(thesis_walk_structure(scene, grid, line_space, sorted, method)) {
  require_lists_of_method(method.method, sorted);
}

LineSpaceTracer::LineSpaceTracer(const GridScene& scene, const VoxelGridBuffers& grid, const CompactLineSpace& lists,
                                 bool sorted_lists, const CompactLineSpace* back, ls_trace_method method)
    : scene_(scene),
      grid_(grid),
      compact_(&lists),
      compact_back_(back),
      walk_(compact_walk_structure(scene, grid, lists, sorted_lists, back, method)) {}

Hit LineSpaceTracer::closest_hit(const ls_ray& ray, TraceCounters& counters) const {
  return walk_closest_hit(walk_, ray, counters);
}

bool LineSpaceTracer::occluded(const ls_ray& ray, TraceCounters& counters) const {
  return walk_occluded(walk_, ray, counters);
}

std::map<std::string, uint64_t> LineSpaceTracer::buffer_bytes() const {
  return line_space_buffer_bytes(scene_, grid_, ls_, sorted_, compact_, compact_back_);
}

}  // namespace ls
