// trace_linespace.h: the reference line space tracer (thesis §3.3.1, §3.3.2).
#ifndef LINESPACE_REFERENCE_TRACE_LINESPACE_H
#define LINESPACE_REFERENCE_TRACE_LINESPACE_H

#include "common/compact_line_space.h"
#include "common/grid_scene.h"
#include "common/linespace_buffers.h"
#include "common/portable/trace_methods.h"
#include "common/portable/trace_walk.h"
#include "common/tracer.h"
#include "common/voxel_grid_buffers.h"
#include "sort_candidates.h"

namespace ls {

// The exact method (closest hit on the unsorted lists) unless a sorted line
// space and another trace method are given. Either layout: the thesis'
// buffers (with the sorted lists, if any), or the compact layout of the lists
// the method reads (common/compact_line_space.h).
class LineSpaceTracer : public Tracer {
 public:
  // The thesis layout.
  LineSpaceTracer(const GridScene& scene, const VoxelGridBuffers& grid, const LineSpaceBuffers& line_space,
                  const SortedLineSpace* sorted = nullptr, ls_trace_method method = {LS_TRACE_CLOSEST, 2, 1, 0});
  // The compact layout: `lists` encodes the unsorted lists, or with
  // `sorted_lists` a sort's lists; `back` the projection sort's back lists.
  LineSpaceTracer(const GridScene& scene, const VoxelGridBuffers& grid, const CompactLineSpace& lists,
                  bool sorted_lists, const CompactLineSpace* back, ls_trace_method method);
  Hit closest_hit(const ls_ray& ray, TraceCounters& counters) const override;
  bool occluded(const ls_ray& ray, TraceCounters& counters) const override;
  std::map<std::string, uint64_t> buffer_bytes() const override;

 private:
  const GridScene& scene_;
  const VoxelGridBuffers& grid_;
  const LineSpaceBuffers* ls_ = nullptr;  // thesis layout
  const SortedLineSpace* sorted_ = nullptr;
  const CompactLineSpace* compact_ = nullptr;  // compact layout
  const CompactLineSpace* compact_back_ = nullptr;
  ls_structure walk_;  // the buffers as common/portable/trace_walk.h reads them
};

}  // namespace ls

#endif
