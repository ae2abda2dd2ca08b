// linespace_build.h: the reference line space build (thesis §3.2.2).
#ifndef LINESPACE_REFERENCE_LINESPACE_BUILD_H
#define LINESPACE_REFERENCE_LINESPACE_BUILD_H

#include "common/grid_scene.h"
#include "common/linespace_buffers.h"
#include "common/voxel_grid_buffers.h"
#include "shaft_clipping.h"

namespace ls {

// Build the line spaces of the non-empty voxels with at least `min_candidates`
// candidates (1: all of them, the thesis' rule; the others keep their voxel
// list, LS_VOXEL_LIST); membership by exact CGAL clipping (shaft_clipping.h).
// Prints progress to stderr on long builds.
LineSpaceBuffers build_line_space(const GridScene& scene, const VoxelGridBuffers& grid,
                                  ShaftClipStats* stats = nullptr, uint32_t min_candidates = 1);

}  // namespace ls

#endif
