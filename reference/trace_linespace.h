// trace_linespace.h: the reference exact line space tracer (thesis §3.3.1).
#ifndef LINESPACE_REFERENCE_TRACE_LINESPACE_H
#define LINESPACE_REFERENCE_TRACE_LINESPACE_H

#include "common/dda.h"
#include "common/grid_scene.h"
#include "common/linespace_buffers.h"
#include "common/tracer.h"
#include "common/voxel_grid_buffers.h"

namespace ls {

class LineSpaceTracer : public Tracer {
 public:
  LineSpaceTracer(const GridScene& scene, const VoxelGridBuffers& grid, const LineSpaceBuffers& line_space)
      : scene_(scene), grid_(grid), ls_(line_space) {}
  Hit closest_hit(const ls_ray& ray, TraceCounters& counters) const override;
  bool occluded(const ls_ray& ray, TraceCounters& counters) const override;
  std::map<std::string, uint64_t> buffer_bytes() const override;

 private:
  // The candidate range the ray tests in the DDA's current voxel.
  void candidates(const ls_ray& ray, const ls_dda& walk, uint32_t voxel, const uint32_t*& list,
                  uint32_t& begin, uint32_t& end, TraceCounters& counters) const;
  const GridScene& scene_;
  const VoxelGridBuffers& grid_;
  const LineSpaceBuffers& ls_;
};

}  // namespace ls

#endif
