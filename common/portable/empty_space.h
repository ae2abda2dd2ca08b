// empty_space.h: how far the walk may go through empty voxels without
// looking at them (issue 12: leave out the walk a scene does not need).
//
// Most voxels a ray visits are empty (on the bunny, teapot and sponza 77-86%
// of all visits), and visiting one costs a DDA step and a read of its
// buffers. So the voxel grid gets a third buffer beside its lists:
//
//   emptyDistance[v]  0 when voxel v has candidates; otherwise the Chebyshev
//                     distance (in voxels) from v to the nearest voxel with
//                     candidates, at most LS_EMPTY_DISTANCE_MAX (1 byte each)
//
// Every voxel w with max(|wx - vx|, |wy - vy|, |wz - vz|) < emptyDistance[v]
// is then empty: the walk leaves that cube in one jump (common/portable/dda.h,
// ls_dda_jump; common/portable/trace_walk.h, ls_walk_next), landing in exactly the
// voxel and state its steps would reach, so every hit, image and counter stays
// the same.
//
// The distance is separable: with the nearest-voxel distance along x first,
// then the best over y of max(|dy|, that), then the best over z, each voxel
// reads only its own line in each pass. Both backends run these passes
// (reference/voxelize.cpp, gpu/kernels/voxelize.cl) with ls_empty_distance_pass
// and so write the same bytes. A capped value is never larger than the true
// distance, so the cube it promises is empty.
#ifndef LINESPACE_EMPTY_SPACE_H
#define LINESPACE_EMPTY_SPACE_H

#include "grid_layout.h"

// The cap: a voxel costs each pass at most 2 * 32 reads, and a run of 31
// steps in one read is already most of what skipping saves.
#define LS_EMPTY_DISTANCE_MAX 32

// The least empty distance the walk jumps from. A jump costs about as much as
// a few steps (a division per axis for the cube's faces, and up to three per
// axis for the new voxel's boundaries), so smaller cubes are stepped through.
#define LS_EMPTY_JUMP_DISTANCE 3

// The input of the first pass: 0 for a voxel with candidates, the cap for an
// empty one.
LS_FN ls_u8 ls_empty_distance_seed(ls_u32 candidate_count) {
  return (ls_u8)(candidate_count > 0 ? 0 : LS_EMPTY_DISTANCE_MAX);
}

// One pass along `axis` for voxel (x, y, z): the least max(|p - q|, in[q])
// over the voxels q of its line along that axis (p its own position there),
// searched outwards from p until no farther q can be better.
LS_FN ls_u8 ls_empty_distance_pass(ls_grid g, LS_GLOBAL const ls_u8* in, int axis, ls_i32 x, ls_i32 y,
                                   ls_i32 z) {
  const ls_i32 p = axis == 0 ? x : (axis == 1 ? y : z);
  const ls_i32 n = g.res[axis];
  const ls_i32 stride = axis == 0 ? 1 : (axis == 1 ? g.res[0] : g.res[0] * g.res[1]);
  LS_GLOBAL const ls_u8* line = in + ls_voxel_index(g, x, y, z) - (ls_i64)p * stride;
  ls_i32 best = line[(ls_i64)p * stride];
  for (ls_i32 k = 1; k < best && (p - k >= 0 || p + k < n); ++k) {
    // A voxel k away gives at least k: nothing farther can beat best.
    if (p - k >= 0) {
      const ls_i32 v = line[(ls_i64)(p - k) * stride];
      const ls_i32 m = v > k ? v : k;
      best = m < best ? m : best;
    }
    if (p + k < n) {
      const ls_i32 v = line[(ls_i64)(p + k) * stride];
      const ls_i32 m = v > k ? v : k;
      best = m < best ? m : best;
    }
  }
  return (ls_u8)best;
}

#endif
