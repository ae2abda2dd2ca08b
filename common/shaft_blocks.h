// shaft_blocks.h: blocks of shafts, the hierarchy of the output-sensitive
// line space build (thesis §3.2.2, the count pass; shaft numbering of §2.3.1
// in shaft_index.h).
//
// Portable: the common subset of C++17 and OpenCL C 1.2 (see portable.h).
//
// TILES. Level k (0 <= k <= L, L = ls_block_levels(n), the least L with
// 2^L >= n) cuts each face's N x N patches into aligned squares of 2^k x 2^k
// patches, cut off at the face's border: tile (ti, tj) covers the patches
//   i in [ti 2^k, min((ti + 1) 2^k, N)),  j in [tj 2^k, min((tj + 1) 2^k, N)),
// t_k = ceil(N / 2^k) tiles a side, local tile id tj * t_k + ti (as a patch's
// local id, shaft_index.h). Level 0's tiles are the patches, level L's one
// tile is the whole face. A tile of level k is the union of the (up to 4)
// tiles (2 ti + di, 2 tj + dj), di, dj in {0, 1}, of level k - 1.
//
// BLOCKS. A block of level k is a pair of level-k tiles, A on face fa and B on
// fb, of one face pair (fa < fb); its id is numbered as a shaft id is,
//   block = pair * t_k^4 + local A * t_k^2 + local B,
// so level 0's blocks ARE the shafts (same ids, same 8 corners) and level L's
// 15 blocks are the face pairs. Its hull is conv(A ∪ B), the corners of A
// then those of B (ls_block_vertices).
//
// WHY A BLOCK CAN STAND FOR ITS SHAFTS. Every shaft (pa, pb) with pa in A and
// pb in B lies in conv(A ∪ B) (conv(pa ∪ pb) ⊆ conv(A ∪ B) since pa ⊆ A,
// pb ⊆ B). So a triangle that misses a block's hull misses every shaft of the
// block, and every shaft of level k - 1's children of a block is in one child.
#ifndef LINESPACE_SHAFT_BLOCKS_H
#define LINESPACE_SHAFT_BLOCKS_H

#include "portable.h"
#include "shaft_index.h"
#include "shaft_predicates.h"

// L: the least level whose one tile is the whole face.
LS_FN ls_i32 ls_block_levels(ls_i32 n) {
  ls_i32 levels = 0;
  while ((1 << levels) < n) ++levels;
  return levels;
}

// Tiles a side at level k: ceil(n / 2^k).
LS_FN ls_i32 ls_tiles_per_side(ls_i32 n, ls_i32 k) { return (n + (1 << k) - 1) >> k; }

// Blocks of level k (15 t_k^4; level 0: the shaft count).
LS_FN ls_i32 ls_block_count(ls_i32 n, ls_i32 k) {
  ls_i32 t = ls_tiles_per_side(n, k);
  return LS_FACE_PAIRS * t * t * t * t;
}

// The 4 lattice corners of tile `tile` (local id) of level k on `face`, in the cyclic
// order of ls_patch_vertices (for k = 0 the patch's own corners).
LS_FN void ls_tile_vertices(ls_i32 face, ls_i32 tile, ls_i32 k, ls_i32 n, ls_i64 voxel_units, ls_vec3l voxel_lo,
                            ls_vec3l* out) {
  ls_i32 t = ls_tiles_per_side(n, k);
  ls_i32 ti = tile % t, tj = tile / t;
  ls_i32 i0 = ti << k, j0 = tj << k;
  ls_i32 i1 = (ti + 1) << k, j1 = (tj + 1) << k;
  i1 = i1 < n ? i1 : n;
  j1 = j1 < n ? j1 : n;
  ls_i32 axis = face >> 1, side = face & 1;
  ls_i32 u = (axis + 1) % 3, v = (axis + 2) % 3;
  ls_i64 s = voxel_units / n;
  ls_i64 lo[3];
  lo[0] = voxel_lo.x;
  lo[1] = voxel_lo.y;
  lo[2] = voxel_lo.z;
  ls_i32 iu[4], jv[4];
  iu[0] = i0; jv[0] = j0;
  iu[1] = i1; jv[1] = j0;
  iu[2] = i1; jv[2] = j1;
  iu[3] = i0; jv[3] = j1;
  for (int c = 0; c < 4; ++c) {
    ls_i64 p[3];
    p[axis] = lo[axis] + side * voxel_units;
    p[u] = lo[u] + iu[c] * s;
    p[v] = lo[v] + jv[c] * s;
    out[c] = ls_v3l(p[0], p[1], p[2]);
  }
}

// Face pair and the two local tile ids of block `block` of level k.
LS_FN void ls_block_tiles(ls_i32 block, ls_i32 k, ls_i32 n, ls_i32* pair, ls_i32* local_a, ls_i32* local_b) {
  ls_i32 t = ls_tiles_per_side(n, k), tt = t * t;
  *pair = block / (tt * tt);
  ls_i32 rest = block - *pair * tt * tt;
  *local_a = rest / tt;
  *local_b = rest % tt;
}

// The 8 lattice corners of block `block` of level k: out[0..3] tile A,
// out[4..7] tile B (for k = 0 exactly ls_shaft_vertices).
LS_FN void ls_block_vertices(ls_i32 block, ls_i32 k, ls_i32 n, ls_i64 voxel_units, ls_vec3l voxel_lo,
                             ls_vec3l out[8]) {
  ls_i32 pair, la, lb, fa, fb;
  ls_block_tiles(block, k, n, &pair, &la, &lb);
  ls_face_pair_faces(pair, &fa, &fb);
  ls_tile_vertices(fa, la, k, n, voxel_units, voxel_lo, out);
  ls_tile_vertices(fb, lb, k, n, voxel_units, voxel_lo, out + 4);
}

// The block of level k + 1 (k < L) that contains block `block` of level k.
LS_FN ls_i32 ls_block_parent(ls_i32 block, ls_i32 k, ls_i32 n) {
  ls_i32 pair, la, lb;
  ls_block_tiles(block, k, n, &pair, &la, &lb);
  ls_i32 t = ls_tiles_per_side(n, k), tp = ls_tiles_per_side(n, k + 1);
  ls_i32 pa = ((la / t) >> 1) * tp + ((la % t) >> 1);
  ls_i32 pb = ((lb / t) >> 1) * tp + ((lb % t) >> 1);
  return pair * tp * tp * tp * tp + pa * tp * tp + pb;
}

// The children (level k - 1, k >= 1) of block `block` of level k: writes up
// to 16 ids into out, returns how many.
LS_FN ls_i32 ls_block_children(ls_i32 block, ls_i32 k, ls_i32 n, ls_i32* out) {
  ls_i32 pair, la, lb;
  ls_block_tiles(block, k, n, &pair, &la, &lb);
  ls_i32 t = ls_tiles_per_side(n, k), tc = ls_tiles_per_side(n, k - 1);
  ls_i32 ca[4], cb[4], na = 0, nb = 0;
  for (ls_i32 d = 0; d < 4; ++d) {
    ls_i32 ia = 2 * (la % t) + (d & 1), ja = 2 * (la / t) + (d >> 1);
    if (ia < tc && ja < tc) ca[na++] = ja * tc + ia;
    ls_i32 ib = 2 * (lb % t) + (d & 1), jb = 2 * (lb / t) + (d >> 1);
    if (ib < tc && jb < tc) cb[nb++] = jb * tc + ib;
  }
  ls_i32 count = 0;
  for (ls_i32 x = 0; x < na; ++x)
    for (ls_i32 y = 0; y < nb; ++y) out[count++] = pair * tc * tc * tc * tc + ca[x] * tc * tc + cb[y];
  return count;
}

// 1 when the closed triangle (a, b, c), normal = (b - a) x (c - a), provably
// meets EVERY shaft of the block whose 8 corners are given (tile A's 4, then
// tile B's 4): the group acceptance of the output-sensitive build.
//
// PROOF. Let P be the triangle's plane and h(x) = normal . (x - a), and let
// h > 0 at A's 4 corners A_i and h < 0 at B's 4 corners B_j (or the reverse;
// checked strictly). Let c_ij be the point where segment A_i B_j crosses P.
// A shaft S = conv(pa ∪ pb) of the block (pa ⊆ A, pb ⊆ B) meets P (a segment
// from pa to pb goes from h > 0 to h < 0), and every point x of S ∩ P is a
// convex combination of the c_ij: x lies on a segment y z, y in pa, z in pb
// (S is the union of such segments), y = sum alpha_i A_i, z = sum beta_j B_j
// (convex weights), and with
//   w_ij = alpha_i beta_j (h(A_i) - h(B_j)) / (h(y) - h(z)) >= 0
// one checks sum w_ij = 1 and sum w_ij c_ij = (h(y) z - h(z) y) / (h(y) - h(z))
// = x (h is affine; c_ij = (h(A_i) B_j - h(B_j) A_i) / (h(A_i) - h(B_j))).
// So if the closed triangle T (convex) contains all 16 c_ij, it contains
// S ∩ P, which is not empty: T meets S. c_ij lies in T iff the line A_i B_j
// (which meets P only at c_ij) meets T: ls_line_meets_triangle. Exact int64
// (the bound of ls_orientation_sign: block corners are lattice points of the
// grid, as shaft corners are; h is below 3 * 2^61 likewise).
LS_FN int ls_triangle_covers_block(ls_vec3l a, ls_vec3l b, ls_vec3l c, ls_vec3l normal, const ls_vec3l corners[8]) {
  if (ls_is_zerol(normal)) return 0;
  int side[2];  // +1 / -1: all 4 corners of the tile strictly on that side; 0 otherwise
  for (int t = 0; t < 2; ++t) {
    int pos = 1, neg = 1;
    for (int m = 0; m < 4; ++m) {
      ls_i64 h = ls_dotl(normal, ls_subl(corners[4 * t + m], a));
      pos &= h > 0;
      neg &= h < 0;
    }
    side[t] = pos ? 1 : (neg ? -1 : 0);
  }
  if (side[0] == 0 || side[0] != -side[1]) return 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 4; j < 8; ++j)
      if (!ls_line_meets_triangle(corners[i], corners[j], a, b, c)) return 0;
  return 1;
}

#endif
