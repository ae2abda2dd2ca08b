// voxelize.h: the reference voxel grid build (thesis §3.2.1).
#ifndef LINESPACE_REFERENCE_VOXELIZE_H
#define LINESPACE_REFERENCE_VOXELIZE_H

#include "common/grid_scene.h"
#include "common/voxel_grid_buffers.h"

namespace ls {

// Two passes over the triangles: count the voxels each one overlaps, take the
// prefix sums, then fill the candidate list. Overlap is exact (closed sets).
VoxelGridBuffers voxelize(const GridScene& scene);

}  // namespace ls

#endif
