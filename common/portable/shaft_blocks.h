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
// ls_triangle_covers_block_sides is the same test with h of the 8 corners
// given (h[m] = normal . (corners[m] - a), normal not zero).
LS_FN int ls_triangle_covers_block_sides(ls_vec3l a, ls_vec3l b, ls_vec3l c, const ls_vec3l corners[8],
                                         const ls_i64 h[8]) {
  int side[2];  // +1 / -1: all 4 corners of the tile strictly on that side; 0 otherwise
  for (int t = 0; t < 2; ++t) {
    int pos = 1, neg = 1;
    for (int m = 0; m < 4; ++m) {
      pos &= h[4 * t + m] > 0;
      neg &= h[4 * t + m] < 0;
    }
    side[t] = pos ? 1 : (neg ? -1 : 0);
  }
  if (side[0] == 0 || side[0] != -side[1]) return 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 4; j < 8; ++j)
      if (!ls_line_meets_triangle(corners[i], corners[j], a, b, c)) return 0;
  return 1;
}
LS_FN int ls_triangle_covers_block(ls_vec3l a, ls_vec3l b, ls_vec3l c, ls_vec3l normal, const ls_vec3l corners[8]) {
  if (ls_is_zerol(normal)) return 0;
  ls_i64 h[8];
  for (int m = 0; m < 8; ++m) h[m] = ls_dotl(normal, ls_subl(corners[m], a));
  return ls_triangle_covers_block_sides(a, b, c, corners, h);
}

// ---------------------------------------------------------------------------
// LINES OF SHAFTS: hits along a line form an interval (thesis §2.3.1's
// numbering; the group decision of issue 11 part 4 after the block walk).
//
// A shaft of face pair (fa, fb) is (ia, ja, ib, jb): patch (ia, ja) of fa and
// patch (ib, jb) of fb, id = pair N^4 + (ja N + ia) N^2 + jb N + ib
// (ls_shaft_id's numbering, as ls_block_tiles reads it). Its 4 *axes* are the
// 4 coordinates; the *line* of a shaft along axis x is the N shafts that
// differ from it only in coordinate x.
//
// THEOREM. For a closed convex set T (a triangle, possibly degenerate) the
// shafts of a line that meet T are consecutive.
// PROOF (axis ib; jb alike, ia and ja with the faces' roles swapped). Fix the
// patch pa of fa and the row jb of fb. Shaft (pa, pb) = conv(pa ∪ pb) is the
// union of the segments [y, z], y in pa, z in pb (pa, pb convex), so it meets
// T iff pb meets the shadow C = {z in fb's plane : [y, z] meets T for some y
// in pa}. C is convex: if T meets pa, C is the whole plane; otherwise a point
// of C is z = y + m (x - y), y in pa, x in T, m >= 1, and for two such points
// z1, z2 (y1, x1, m1; y2, x2, m2) and w in [0, 1], w z1 + (1 - w) z2 is
// the point of m = w m1 + (1 - w) m2 >= 1, x = (w m1 x1 + (1 - w) m2 x2) / m
// (in T, convex) and y = (w (m1 - 1) y1 + (1 - w) (m2 - 1) y2) / (m - 1) (in
// pa, convex; for m = 1 the point is x itself, in T and so in C). The patches
// of row jb are the squares [ib s, (ib + 1) s] x [jb s, (jb + 1) s] (s = the
// patch size) of the strip R = [0, N s] x [jb s, (jb + 1) s]; such a square
// meets C iff its u-interval meets the u-projection of C ∩ R, an interval
// (C ∩ R is convex). The ib whose [ib s, (ib + 1) s] meet one interval are
// consecutive.
// So, along a line, a shaft between two hits is a hit, and a shaft beyond a
// miss that lies beyond a hit (hit, miss, shaft in this order, either way) is
// a miss: both are exact consequences of exact decisions.
//
// PHASES. The phase of a shaft is how many of its 4 coordinates are odd. The
// shafts are decided phase after phase (0 to 4). A shaft of phase p with an
// odd coordinate c on axis x has, on its line along x, the shafts of even
// coordinate t decided already (their phase is p - 1); from them
// ls_line_inference proves it a hit or a miss where it can, and only the
// others are tested. Within a phase no shaft waits for another, so a parallel
// backend decides a phase at once.

// Phase of a shaft: the number of odd coordinates among (ia, ja, ib, jb).
LS_FN ls_i32 ls_shaft_phase(ls_i32 shaft, ls_i32 n) {
  ls_i32 rest = shaft % (n * n * n * n);
  ls_i32 la = rest / (n * n), lb = rest % (n * n);
  return ((la % n) & 1) + ((la / n) & 1) + ((lb % n) & 1) + ((lb / n) & 1);
}

// Coordinate `axis` (0: ia, 1: ja, 2: ib, 3: jb) of a shaft, and the stride of
// its id along that axis.
LS_FN ls_i32 ls_shaft_coordinate(ls_i32 shaft, ls_i32 n, ls_i32 axis) {
  ls_i32 rest = shaft % (n * n * n * n);
  ls_i32 la = rest / (n * n), lb = rest % (n * n);
  ls_i32 l = axis < 2 ? la : lb;
  return (axis & 1) ? l / n : l % n;
}
LS_FN ls_i32 ls_shaft_axis_stride(ls_i32 n, ls_i32 axis) {
  ls_i32 strides[4];
  strides[0] = n * n;
  strides[1] = n * n * n;
  strides[2] = 1;
  strides[3] = n;
  return strides[axis];
}

// The odd coordinates of a shaft (as many as its phase) and the strides of
// its id along their axes: what its lines are read with, listed once per
// shaft by the builds (coord, stride: room for 4). Returns how many.
LS_FN ls_i32 ls_shaft_odd_axes(ls_i32 shaft, ls_i32 n, ls_i32* coord, ls_i32* stride) {
  ls_i32 odd = 0;
  for (ls_i32 axis = 0; axis < 4; ++axis) {
    const ls_i32 c = ls_shaft_coordinate(shaft, n, axis);
    if ((c & 1) == 0) continue;
    coord[odd] = c;
    stride[odd++] = ls_shaft_axis_stride(n, axis);
  }
  return odd;
}

// Along one line: c is the target's coordinate (odd), hit[t] for the even t
// of [0, n) (t != c) the hit masks of the decided shafts of the line (bit i:
// candidate i; 0 = a proven miss). Adds to *sure_hit the candidates with a
// hit on both sides, to *sure_miss those with a hit and then a miss on the way
// to c from either side (the theorem above).
LS_FN void ls_line_inference(const ls_u32* hit, ls_i32 n, ls_i32 c, ls_u32* sure_hit, ls_u32* sure_miss) {
  ls_u32 below = 0, miss = 0;  // below: a hit at some even t < c so far
  for (ls_i32 t = 0; t < c; t += 2) {
    miss |= below & ~hit[t];
    below |= hit[t];
  }
  ls_u32 above = 0;
  for (ls_i32 t = ((n - 1) & ~1); t > c; t -= 2) {
    miss |= above & ~hit[t];
    above |= hit[t];
  }
  *sure_hit |= below & above;
  *sure_miss |= miss;
}

#endif
