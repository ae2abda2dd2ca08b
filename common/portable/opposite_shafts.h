// opposite_shafts.h: the shafts between two opposite faces of a voxel, decided
// a whole row at a time (thesis §3.2.2, the count pass; issue 23's
// output-sensitive decision). Shaft numbering: shaft_index.h.
//
// Portable: the common subset of C++17 and OpenCL C 1.2 (see portable.h).
//
// A SHAFT BETWEEN OPPOSITE FACES IS A BOX IN SHEARED COORDINATES. Take the
// pair's axis w (the low face at w = 0, the high face at w = H, H the voxel's
// edge in lattice units, both relative to the voxel's lower corner) and the
// faces' patch axes u, v (shaft_index.h: the same two for both faces), patch
// size s = H / N. Shaft (ia, ja; ib, jb) joins patch a = [ia s, ia s + s] x
// [ja s, ja s + s] at w = 0 to patch b at w = H. Its direction is
// (di, dj) = (ib - ia, jb - ja). At height w the shaft's cross-section is patch
// a moved by (di, dj) s w / H, so with N s = H
//   u in [ia s + di s w / H, ia s + di s w / H + s]
//      <=>  U := N u - di w  in  [H ia, H ia + H],
// and likewise V := N v - dj w in [H ja, H ja + H]. So the integer linear map
//   M(u, v, w) = (N u - di w, N v - dj w, w)     (det N^2, invertible)
// takes every shaft of direction (di, dj) onto the axis-aligned box
//   B(ia, ja) = [H ia, H ia + H] x [H ja, H ja + H] x [0, H]
// (the box's faces w = 0 and w = H are the two patches; a parallelepiped is
// the convex hull of two opposite faces, so M^-1 B is exactly conv(a ∪ b)).
// M maps lattice points to integer points, and T meets the shaft iff M T
// meets B. For one direction the boxes only move with (ia, ja).
//
// THE SEPARATING AXES (the proof of shaft_predicates.h, for a box): the closed
// triangle M T and the closed box are disjoint iff one of these axes strictly
// separates their projections: the box's 3 face normals, the triangle's
// normal, and the 9 products (triangle edge) x (box edge direction), the box
// edges being the 3 unit axes; zero axes never separate (their conditions
// below hold trivially). For each axis the box's interval moves linearly with
// (ia, ja), so "not separated" is a pair of linear inequalities in (ia, ja):
//   * the w normal: no condition on (ia, ja) (the whole pair at once);
//   * the U normal and the 3 axes edge x (V axis), which have no V term:
//     conditions on ia only, a column range; the V normal and the 3 axes
//     edge x (U axis), no U term: on ja only, a row range;
//   * the triangle's normal and the 3 axes edge x (w axis): on both, a strip
//     per axis; per row ja, each gives an interval of ia.
// So a direction's hits are, per row ja, one interval of ia: a row of shafts
// decided by a few integer comparisons, however many of them are hits. These
// decisions are the exact closed-set intersection, the same answer as every
// other exact decision of a pair (test_opposite_shafts.cpp compares them).
//
// NO OVERFLOW (int64). The triangle is relative to the voxel's lower corner,
// (P1)-(P3) of shaft_predicates.h: |coordinate| <= 2^20, differences of
// vertices <= 2^20. With N <= 24 and |di|, |dj| <= N - 1:
//   |U|, |V| <= N 2^20 + (N - 1) 2^20 < 2^26, and an edge of M T has
//   components below 2^26 too ((2N - 1) 2^20 < 2^26);
//   an edge axis is an edge with one component dropped: the triangle's
//   projections are sums of two products below 2^26 * 2^26: |.| < 2^53;
//   the box's terms are (edge component) * H * (index or 1), H <= 2^20,
//   index <= 24: below 2^51; every sum formed stays below 2^55.
// The triangle's normal is taken in the original frame, n = (b - a) x (c - a),
// |n_i| <= 2^41, against the shaft's 8 corners (lattice points of the voxel):
// n . (corner - a) is below 3 * 2^61 (shaft_predicates.h). The strip is
// written relative to the lowest valid (ia0, ja0), whose shaft lies in the
// voxel: x = ia - ia0, y = ja - ja0 in [0, N), n_u s x and n_v s y below
// 2^41 * H <= 2^61, and each sum formed is such a corner value (below
// 3 * 2^61) or the sum of one and a term below 2^61: < 2^63.
#ifndef LINESPACE_OPPOSITE_SHAFTS_H
#define LINESPACE_OPPOSITE_SHAFTS_H

#include "portable.h"
#include "shaft_index.h"
#include "shaft_predicates.h"

// The largest N the bounds above are proven for.
#define LS_OPPOSITE_MAX_PATCHES 24

// Is face pair `pair` (shaft_index.h's numbering) a pair of opposite faces?
LS_FN int ls_face_pair_is_opposite(ls_i32 pair) {
  ls_i32 fa, fb;
  ls_face_pair_faces(pair, &fa, &fb);
  return (fa >> 1) == (fb >> 1);
}

// A triangle relative to the voxel's lower corner, in the frame (u, v, w) of
// the opposite pair along axis w, prepared once for all its directions.
typedef struct {
  ls_i64 nu3[3], nv3[3], w[3];  // N u, N v and w of the 3 vertices
  ls_i64 u0, v0;                // vertex a's u and v
  ls_i64 nu, nv, nw;            // (b - a) x (c - a) in the same frame
} ls_opposite_triangle;

LS_FN void ls_opposite_triangle_init(ls_vec3l a, ls_vec3l b, ls_vec3l c, ls_i32 axis, ls_i32 n,
                                     ls_opposite_triangle* t) {
  const ls_i32 u = (axis + 1) % 3, v = (axis + 2) % 3;
  const ls_vec3l p[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    t->nu3[k] = n * ls_compl(p[k], u);
    t->nv3[k] = n * ls_compl(p[k], v);
    t->w[k] = ls_compl(p[k], axis);
  }
  t->u0 = ls_compl(a, u);
  t->v0 = ls_compl(a, v);
  const ls_vec3l nrm = ls_crossl(ls_subl(b, a), ls_subl(c, a));
  t->nu = ls_compl(nrm, u);
  t->nv = ls_compl(nrm, v);
  t->nw = ls_compl(nrm, axis);
}

// Does the triangle's w-range meet [0, H] (the w normal: no shaft of the pair
// can meet it otherwise)?
LS_FN int ls_opposite_pair_reached(const ls_opposite_triangle* t, ls_i64 H) {
  return ls_max3l(t->w[0], t->w[1], t->w[2]) >= 0 && ls_min3l(t->w[0], t->w[1], t->w[2]) <= H;
}

// The integers x of [*lo, *hi] with c x <= r (a closed half-line): shrinks
// the range step by step (ranges are at most N long; every product c x is
// one the bounds above allow).
LS_FN void ls_restrict_range(ls_i64 c, ls_i64 r, ls_i32* lo, ls_i32* hi) {
  if (c > 0)
    while (*hi >= *lo && c * *hi > r) --*hi;
  else if (c < 0)
    while (*lo <= *hi && c * *lo > r) ++*lo;
  else if (r < 0)
    *hi = *lo - 1;
}

// The valid indices of a patch row for direction d: i and i + d both in [0, n).
LS_FN void ls_opposite_valid_range(ls_i32 n, ls_i32 d, ls_i32* lo, ls_i32* hi) {
  *lo = d < 0 ? -d : 0;
  *hi = n - 1 - (d > 0 ? d : 0);
}

// floor(a / b) for b > 0 (C and OpenCL C division truncates toward zero).
LS_FN ls_i64 ls_floor_div(ls_i64 a, ls_i64 b) {
  ls_i64 q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}

// The conditions on one index alone: for the column index ia with d = di and
// p3 = t->nu3 (P = U = N u - di w), for the row index ja with d = dj and
// p3 = t->nv3 (P = V). The P normal (H i <= max P, H i + H >= min P) and the
// 3 axes edge x (the other box axis), q = ew P - eP w, whose box interval is
// ew H i + {0, ew H} + {0, -eP H}. Writes the range of the index (valid
// patches on both faces, empty when *lo > *hi).
LS_FN void ls_opposite_index_range(const ls_opposite_triangle* t, const ls_i64* p3, ls_i32 n, ls_i64 H, ls_i32 d,
                                   ls_i32* lo, ls_i32* hi) {
  ls_opposite_valid_range(n, d, lo, hi);
  ls_i64 P[3];
  for (int k = 0; k < 3; ++k) P[k] = p3[k] - d * t->w[k];
  const ls_i64 pmax = ls_max3l(P[0], P[1], P[2]), pmin = ls_min3l(P[0], P[1], P[2]);
  const ls_i64 top = ls_floor_div(pmax, H), bottom = -ls_floor_div(H - pmin, H);  // ceil((min P - H) / H)
  if (top < *hi) *hi = (ls_i32)(top < *lo - 1 ? *lo - 1 : top);
  if (bottom > *lo) *lo = (ls_i32)(bottom > *hi + 1 ? *hi + 1 : bottom);
  for (int k = 0; k < 3 && *lo <= *hi; ++k) {
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    const ls_i64 ep = P[k1] - P[k], ew = t->w[k1] - t->w[k];
    // The triangle's values: vertices k and k1 share one (the axis is normal to the edge).
    const ls_i64 q0 = ew * P[k] - ep * t->w[k], q2 = ew * P[k2] - ep * t->w[k2];
    const ls_i64 tmin = q0 < q2 ? q0 : q2, tmax = q0 < q2 ? q2 : q0;
    const ls_i64 ci = ew * H, cw = -ep * H;
    const ls_i64 bmin = (ci < 0 ? ci : 0) + (cw < 0 ? cw : 0), bmax = (ci > 0 ? ci : 0) + (cw > 0 ? cw : 0);
    ls_restrict_range(ci, tmax - bmin, lo, hi);   // box min <= triangle max
    ls_restrict_range(-ci, bmax - tmin, lo, hi);  // box max >= triangle min
  }
}

// One direction (di, dj) of the opposite pair, prepared for its rows: the
// strips c_k x <= r_k + d_k y, in x = ia - ia0 and y = ja - ja0 from the
// lowest valid (ia0, ja0), of the 4 axes that involve both indices.
typedef struct {
  ls_i32 ia0, ja0;
  ls_i64 c[8], r[8], d[8];  // 4 axes, 2 sides each
} ls_opposite_direction;

LS_FN void ls_opposite_direction_init(const ls_opposite_triangle* t, ls_i32 n, ls_i64 H, ls_i32 di, ls_i32 dj,
                                      ls_opposite_direction* o) {
  o->ia0 = di < 0 ? -di : 0;
  o->ja0 = dj < 0 ? -dj : 0;
  ls_i64 U[3], V[3];
  for (int k = 0; k < 3; ++k) {
    U[k] = t->nu3[k] - di * t->w[k];
    V[k] = t->nv3[k] - dj * t->w[k];
  }
  // The 3 axes edge x (w axis), h = ev U - eu V: the box interval is
  // ev H ia - eu H ja + {0, ev H} + {0, -eu H}.
  for (int k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    const ls_i64 eu = U[k1] - U[k], ev = V[k1] - V[k];
    const ls_i64 h0 = ev * U[k] - eu * V[k], h2 = ev * U[k2] - eu * V[k2];
    const ls_i64 tmin = h0 < h2 ? h0 : h2, tmax = h0 < h2 ? h2 : h0;
    const ls_i64 cu = ev * H, cv = -eu * H;
    const ls_i64 bmin = (cu < 0 ? cu : 0) + (cv < 0 ? cv : 0), bmax = (cu > 0 ? cu : 0) + (cv > 0 ? cv : 0);
    const ls_i64 base = cu * o->ia0 + cv * o->ja0;  // the box's moving term at (ia0, ja0)
    // cu x + cv y + base + bmin <= tmax;  cu x + cv y + base + bmax >= tmin.
    o->c[2 * k] = cu;
    o->r[2 * k] = tmax - base - bmin;
    o->d[2 * k] = -cv;
    o->c[2 * k + 1] = -cu;
    o->r[2 * k + 1] = base + bmax - tmin;
    o->d[2 * k + 1] = cv;
  }
  // The triangle's normal, in the original frame, against the 8 corners of
  // shaft (ia0, ja0; ia0 + di, ja0 + dj): n . (corner - a) is
  //   base + du n_u s + dv n_v s + end n . (b_corner - a_corner),
  // du, dv, end in {0, 1}, so its least and greatest values add the negative
  // or the positive terms (each partial sum is a corner's value). At
  // (ia0 + x, ja0 + y) all 8 values add n_u s x + n_v s y. Not separated:
  // least <= 0 <= greatest.
  {
    const ls_i64 s = H / n;
    const ls_i64 base = t->nu * (o->ia0 * s - t->u0) + t->nv * (o->ja0 * s - t->v0) - t->nw * t->w[0];
    const ls_i64 su = t->nu * s, sv = t->nv * s, along = su * di + sv * dj + t->nw * H;
    const ls_i64 mn = base + (su < 0 ? su : 0) + (sv < 0 ? sv : 0) + (along < 0 ? along : 0);
    const ls_i64 mx = base + (su > 0 ? su : 0) + (sv > 0 ? sv : 0) + (along > 0 ? along : 0);
    // su x + sv y + mn <= 0;  su x + sv y + mx >= 0.
    o->c[6] = su;
    o->r[6] = -mn;
    o->d[6] = -sv;
    o->c[7] = -su;
    o->r[7] = mx;
    o->d[7] = sv;
  }
}

// Row ja of a prepared direction: the ia of its hits within the column range
// [ia_lo, ia_hi] (ls_opposite_index_range), as [*lo, *hi] (empty when *lo > *hi).
LS_FN void ls_opposite_row(const ls_opposite_direction* o, ls_i32 ja, ls_i32 ia_lo, ls_i32 ia_hi, ls_i32* lo,
                           ls_i32* hi) {
  const ls_i64 y = ja - o->ja0;
  ls_i32 xlo = ia_lo - o->ia0, xhi = ia_hi - o->ia0;
  for (int k = 0; k < 8 && xlo <= xhi; ++k) ls_restrict_range(o->c[k], o->r[k] + o->d[k] * y, &xlo, &xhi);
  *lo = o->ia0 + xlo;
  *hi = o->ia0 + xhi;
}

// The shaft id of (ia, ja) on the low face and (ia + di, ja + dj) on the high
// face of opposite pair `pair` (shaft_index.h: a on the lower face index).
LS_FN ls_i32 ls_opposite_shaft_id(ls_i32 pair, ls_i32 n, ls_i32 ia, ls_i32 ja, ls_i32 di, ls_i32 dj) {
  return ((pair * n * n + ja * n + ia) * n + ja + dj) * n + ia + di;
}

#endif
