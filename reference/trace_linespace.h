// trace_linespace.h: the reference line space tracer (thesis §3.3.1, §3.3.2).
#ifndef LINESPACE_REFERENCE_TRACE_LINESPACE_H
#define LINESPACE_REFERENCE_TRACE_LINESPACE_H

#include "common/dda.h"
#include "common/grid_scene.h"
#include "common/linespace_buffers.h"
#include "common/trace_methods.h"
#include "common/tracer.h"
#include "common/voxel_grid_buffers.h"
#include "sort_candidates.h"

namespace ls {

// The exact method (closest hit on the unsorted lists) unless a sorted line
// space and another trace method are given.
class LineSpaceTracer : public Tracer {
 public:
  LineSpaceTracer(const GridScene& scene, const VoxelGridBuffers& grid, const LineSpaceBuffers& line_space,
                  const SortedLineSpace* sorted = nullptr, ls_trace_method method = {LS_TRACE_CLOSEST, 2, 1, 0})
      : scene_(scene), grid_(grid), ls_(line_space), sorted_(sorted), method_(method) {}
  Hit closest_hit(const ls_ray& ray, TraceCounters& counters) const override;
  bool occluded(const ls_ray& ray, TraceCounters& counters) const override;
  std::map<std::string, uint64_t> buffer_bytes() const override;

 private:
  // The candidates the method tests in the DDA's current voxel, in the order
  // the ray walks them: list[first], list[first + step], ... (count of them).
  struct Selection {
    const uint32_t* list;
    int64_t first, step;
    uint32_t count;
    bool exact;  // the voxel's whole list (fallback): closest hit, triangles
  };
  Selection select(const ls_ray& ray, const ls_dda& walk, uint32_t voxel, TraceCounters& counters) const;
  // The voxel's whole list, exactly (as the grid tests it).
  Selection voxel_list(uint32_t voxel) const;
  bool hit_candidate(const ls_ray& ray, const ls_ray_shear& shear, const ls_dda& walk, const Selection& sel,
                     uint32_t triangle, float& t) const;
  const GridScene& scene_;
  const VoxelGridBuffers& grid_;
  const LineSpaceBuffers& ls_;
  const SortedLineSpace* sorted_;
  ls_trace_method method_;
};

}  // namespace ls

#endif
