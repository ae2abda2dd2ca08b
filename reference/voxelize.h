// voxelize.h: the reference voxel grid build (thesis §3.2.1).
#ifndef LINESPACE_REFERENCE_VOXELIZE_H
#define LINESPACE_REFERENCE_VOXELIZE_H

#include "common/grid_scene.h"
#include "common/voxel_grid_buffers.h"

namespace ls {

// Two passes over the triangles: count the voxels each one overlaps, take the
// prefix sums, then fill the candidate list. Overlap is exact (closed sets).
// A third pass gives every voxel its empty distance (common/portable/empty_space.h).
VoxelGridBuffers voxelize(const GridScene& scene);

// The empty distance of every voxel of grid g whose candidate counts are the
// differences of `offsets` (offset_VoxelCandList): seeded from the counts,
// then one pass along each axis.
std::vector<uint8_t> empty_distances(const ls_grid& g, const std::vector<uint32_t>& offsets);

}  // namespace ls

#endif
