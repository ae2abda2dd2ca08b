// linespace_build.h: the reference line space build (thesis §3.2.2).
#ifndef LINESPACE_REFERENCE_LINESPACE_BUILD_H
#define LINESPACE_REFERENCE_LINESPACE_BUILD_H

#include "common/grid_scene.h"
#include "common/linespace_buffers.h"
#include "common/voxel_grid_buffers.h"
#include "shaft_clipping.h"

namespace ls {

// Build the line spaces of all non-empty voxels; membership by exact CGAL
// clipping (shaft_clipping.h). Prints progress to stderr on long builds.
LineSpaceBuffers build_line_space(const GridScene& scene, const VoxelGridBuffers& grid,
                                  ShaftClipStats* stats = nullptr);

}  // namespace ls

#endif
