// shaft_index.h: the one numbering of patches and shafts of a voxel (thesis §2.3.1).
//
// Portable: the common subset of C++17 and OpenCL C 1.2 (see portable.h).
//
// FACES. A voxel has 6 faces, f = 2 * axis + side, axis 0 = x, 1 = y, 2 = z,
// side 0 = the low face (coordinate lo[axis]), side 1 = the high face
// (lo[axis] + voxel_units).
//
// PATCHES. Face f is split into N x N patches. Patch (i, j), i, j in [0, N),
// spans the two other axes u = (axis + 1) % 3 (index i) and v = (axis + 2) % 3
// (index j):  face x: u = y, v = z;  face y: u = z, v = x;  face z: u = x, v = y.
// Its local index on the face is  local = j * N + i,  its patch id
// p = f * N^2 + local, in [0, 6 N^2). With s = voxel_units / N lattice units:
//
//        v ^
//          |  +-------+-------+-------+
//          |  | i=0   | i=1   | i=2   |  j = 2:  local 6, 7, 8
//          |  +-------+-------+-------+
//          |  |       |       |       |  j = 1:  local 3, 4, 5
//          |  +-------+-------+-------+
//          |  |       |       |       |  j = 0:  local 0, 1, 2
//          |  +-------+-------+-------+---> u
//        lo[u], lo[v]                       (N = 3; patch (i, j) covers
//                                            u in lo[u] + [i, i+1] * s,
//                                            v in lo[v] + [j, j+1] * s)
//
// SHAFTS. A shaft joins two patches on different faces; it is the convex hull
// of the two patch rectangles and serves both directions, so only unordered
// pairs count. The 15 unordered face pairs (fa < fb) in lexicographic order get
// the pair index 0..14:
//
//     fb:    1   2   3   4   5
//   fa = 0:  0   1   2   3   4          (0,1) (2,3) (4,5) = opposite faces,
//   fa = 1:      5   6   7   8           the other 12 pairs are adjacent faces
//   fa = 2:          9  10  11
//   fa = 3:             12  13          pair_index(fa, fb) = fa * (11 - fa) / 2
//   fa = 4:                 14                             + (fb - fa - 1)
//
//   shaft id = pair_index * N^4 + local_a * N^2 + local_b,
//
// where patch a lies on fa (the lower face index) and patch b on fb. That makes
// 15 N^4 shafts per voxel (9375 for N = 5), ids in [0, 15 N^4). The shaft's
// FRONT is patch a: a ray entering the voxel through a and leaving through b
// walks the shaft front-to-back; entering through b and leaving through a, from
// the back.
//
// SHAFT VERTICES. ls_shaft_vertices gives the 8 lattice corners of the shaft:
// out[0..3] the corners of patch a, out[4..7] those of patch b, each patch in
// the cyclic order (i, j), (i+1, j), (i+1, j+1), (i, j+1) in its (u, v) indices.
// Two patches on adjacent faces may share an edge; their shaft then repeats two
// points (it is a wedge), which the predicates accept.
#ifndef LINESPACE_SHAFT_INDEX_H
#define LINESPACE_SHAFT_INDEX_H

#include "portable.h"

// Number of faces, face pairs and shafts.
#define LS_VOXEL_FACES 6
#define LS_FACE_PAIRS 15

LS_FN ls_i32 ls_shaft_count(ls_i32 n) { return LS_FACE_PAIRS * n * n * n * n; }
LS_FN ls_i32 ls_patch_count(ls_i32 n) { return LS_VOXEL_FACES * n * n; }

LS_FN ls_i32 ls_face_axis(ls_i32 face) { return face >> 1; }
LS_FN ls_i32 ls_face_side(ls_i32 face) { return face & 1; }

// Pair index of two distinct faces, given in either order; -1 if fa == fb.
LS_FN ls_i32 ls_face_pair_index(ls_i32 fa, ls_i32 fb) {
  if (fa == fb) return -1;
  if (fa > fb) {
    ls_i32 t = fa;
    fa = fb;
    fb = t;
  }
  return fa * (11 - fa) / 2 + (fb - fa - 1);
}

// Inverse of ls_face_pair_index: the faces fa < fb of pair index `pair`.
LS_FN void ls_face_pair_faces(ls_i32 pair, ls_i32* fa, ls_i32* fb) {
  ls_i32 a = 0;
  while (a < 4 && pair >= (a + 1) * (10 - a) / 2) ++a;  // (a+1)*(11-(a+1))/2 = first index of row a+1
  *fa = a;
  *fb = pair - a * (11 - a) / 2 + a + 1;
}

// Patch id from face and (i, j); and back.
LS_FN ls_i32 ls_patch_id(ls_i32 face, ls_i32 i, ls_i32 j, ls_i32 n) { return face * n * n + j * n + i; }
LS_FN ls_i32 ls_patch_face(ls_i32 patch, ls_i32 n) { return patch / (n * n); }
LS_FN ls_i32 ls_patch_local(ls_i32 patch, ls_i32 n) { return patch % (n * n); }

// Shaft id of the two patches, given in either order. *front_to_back = 1 when
// (patch_first, patch_second) is the order front (patch a) to back (patch b),
// 0 when it is the reverse. Returns -1 (and *front_to_back = 0) when both
// patches lie on the same face, which is no shaft.
LS_FN ls_i32 ls_shaft_id(ls_i32 patch_first, ls_i32 patch_second, ls_i32 n, ls_i32* front_to_back) {
  ls_i32 nn = n * n;
  ls_i32 f1 = patch_first / nn, f2 = patch_second / nn;
  if (f1 == f2) {
    *front_to_back = 0;
    return -1;
  }
  ls_i32 pa = patch_first, pb = patch_second, fa = f1, fb = f2;
  *front_to_back = 1;
  if (f1 > f2) {
    pa = patch_second;
    pb = patch_first;
    fa = f2;
    fb = f1;
    *front_to_back = 0;
  }
  return ls_face_pair_index(fa, fb) * nn * nn + (pa - fa * nn) * nn + (pb - fb * nn);
}

// The two patches of a shaft: *pa on the lower face index (the front), *pb.
LS_FN void ls_shaft_patches(ls_i32 shaft, ls_i32 n, ls_i32* pa, ls_i32* pb) {
  ls_i32 nn = n * n;
  ls_i32 pair = shaft / (nn * nn);
  ls_i32 rest = shaft - pair * nn * nn;
  ls_i32 fa, fb;
  ls_face_pair_faces(pair, &fa, &fb);
  *pa = fa * nn + rest / nn;
  *pb = fb * nn + rest % nn;
}

// The 4 lattice corners of a patch of the voxel with lower corner voxel_lo,
// in the cyclic order (i, j), (i+1, j), (i+1, j+1), (i, j+1). voxel_units must
// be a multiple of n.
LS_FN void ls_patch_vertices(ls_i32 patch, ls_i32 n, ls_i64 voxel_units, ls_vec3l voxel_lo, ls_vec3l* out) {
  ls_i32 nn = n * n;
  ls_i32 face = patch / nn, cell = patch % nn;
  ls_i32 axis = face >> 1, side = face & 1;
  ls_i32 i = cell % n, j = cell / n;
  ls_i64 s = voxel_units / n;
  ls_i64 lo[3];
  lo[0] = voxel_lo.x;
  lo[1] = voxel_lo.y;
  lo[2] = voxel_lo.z;
  ls_i32 u = (axis + 1) % 3, v = (axis + 2) % 3;
  ls_i64 du[4], dv[4];
  du[0] = 0; dv[0] = 0;
  du[1] = 1; dv[1] = 0;
  du[2] = 1; dv[2] = 1;
  du[3] = 0; dv[3] = 1;
  for (int k = 0; k < 4; ++k) {
    ls_i64 c[3];
    c[axis] = lo[axis] + side * voxel_units;
    c[u] = lo[u] + (i + du[k]) * s;
    c[v] = lo[v] + (j + dv[k]) * s;
    out[k] = ls_v3l(c[0], c[1], c[2]);
  }
}

// The 8 lattice corners of a shaft: out[0..3] patch a, out[4..7] patch b.
LS_FN void ls_shaft_vertices(ls_i32 shaft, ls_i32 n, ls_i64 voxel_units, ls_vec3l voxel_lo, ls_vec3l out[8]) {
  ls_i32 pa, pb;
  ls_shaft_patches(shaft, n, &pa, &pb);
  ls_patch_vertices(pa, n, voxel_units, voxel_lo, out);
  ls_patch_vertices(pb, n, voxel_units, voxel_lo, out + 4);
}

#endif
