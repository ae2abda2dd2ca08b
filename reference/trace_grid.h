// trace_grid.h: the reference voxel-grid tracer (thesis §3.3.1 on the grid alone).
#ifndef LINESPACE_REFERENCE_TRACE_GRID_H
#define LINESPACE_REFERENCE_TRACE_GRID_H

#include "common/grid_scene.h"
#include "common/portable/trace_walk.h"
#include "common/tracer.h"
#include "common/voxel_grid_buffers.h"

namespace ls {

class GridTracer : public Tracer {
 public:
  GridTracer(const GridScene& scene, const VoxelGridBuffers& grid);
  Hit closest_hit(const ls_ray& ray, TraceCounters& counters) const override;
  bool occluded(const ls_ray& ray, TraceCounters& counters) const override;
  std::map<std::string, uint64_t> buffer_bytes() const override;

 private:
  const GridScene& scene_;
  const VoxelGridBuffers& grid_;
  ls_structure walk_;  // the buffers as common/portable/trace_walk.h reads them
};

}  // namespace ls

#endif
