// grid_layout.h: the voxel grid in grid space and its buffers (thesis §3.2.1, Fig. 8).
//
// Grid space: the scene's bounds mapped onto an integer lattice (grid_scene.h,
// snap_to_lattice). The grid has res_x * res_y * res_z voxels, each
// `voxel_units` lattice units wide along every axis, so voxel (x, y, z) is the
// closed box
//   [x, x+1] * voxel_units  x  [y, y+1] * voxel_units  x  [z, z+1] * voxel_units.
// Voxels are numbered x fastest, then y, then z.
//
// Buffers of the voxel grid, built in two passes (count, exclusive prefix sum, fill):
//
//   voxel id v:            0     1     2     3   ...   V-1     V
//                       +-----+-----+-----+-----+-----+-----+-----+
//   offset_VoxelCandList|  0  |  3  |  3  |  5  | ... |  n' |  n  |   V+1 entries
//                       +-----+-----+-----+-----+-----+-----+-----+
//                          |           |     |
//                          v           v     v
//                       +--+--+--+-----+--+--+--+-------------+---+
//   voxelCandList       | 4| 7| 9|     | 7|12| 3| ...         |   |   n entries
//                       +--+--+--+-----+--+--+--+-------------+---+
//                        voxel 0      voxel 2 (voxel 1 is empty)
//
// The candidates of voxel v are voxelCandList[offset_VoxelCandList[v] ..
// offset_VoxelCandList[v+1]), triangle indices in ascending order.
#ifndef LINESPACE_GRID_LAYOUT_H
#define LINESPACE_GRID_LAYOUT_H

#include "portable.h"

typedef struct {
  ls_i32 res[3];       // voxels along x, y, z
  ls_i32 voxel_units;  // lattice units per voxel edge (a multiple of patches)
  ls_i32 patches;      // N: patches per voxel face edge
} ls_grid;

LS_FN ls_i32 ls_voxel_count(ls_grid g) { return g.res[0] * g.res[1] * g.res[2]; }

LS_FN ls_i32 ls_voxel_index(ls_grid g, ls_i32 x, ls_i32 y, ls_i32 z) {
  return x + g.res[0] * (y + g.res[1] * z);
}

// Lower and upper lattice corner of voxel (x, y, z).
LS_FN ls_vec3l ls_voxel_lo(ls_grid g, ls_i32 x, ls_i32 y, ls_i32 z) {
  return ls_v3l((ls_i64)x * g.voxel_units, (ls_i64)y * g.voxel_units, (ls_i64)z * g.voxel_units);
}
LS_FN ls_vec3l ls_voxel_hi(ls_grid g, ls_i32 x, ls_i32 y, ls_i32 z) {
  return ls_voxel_lo(g, x + 1, y + 1, z + 1);
}

#endif
