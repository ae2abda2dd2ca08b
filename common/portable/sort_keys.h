// sort_keys.h: the sort keys of the shaft candidate lists (thesis §3.2.3), one
// definition for every backend.
//
// Portable: the common subset of C++17 and OpenCL C 1.2 (see portable.h), in
// double precision (OpenCL: cl_khr_fp64). All pointers point to private memory.
// Membership of a triangle in a shaft stays exact (reference/shaft_clipping.h);
// these keys decide only the ORDER of a shaft's candidates, and every backend
// must compute them to the same bits. Everything that defines them is in this
// comment block.
//
// ---------------------------------------------------------------------------
// FRAME. Everything is computed relative to the voxel's lower corner: shaft
// corners are ls_shaft_vertices(shaft, N, U, (0,0,0)) (U = voxel_units), the
// triangle's lattice vertices are translated by -voxel_lo in int64 (exact).
// Every such integer (|x| <= 2^20) and every half-integer patch centre is exact
// in double. The keys therefore do not depend on where the voxel is.
//
// FRONT AND BACK. A shaft joins patch a (on the lower face index fa) and patch
// b (face fb > fa), see shaft_index.h. Its FRONT is patch a, its BACK patch b.
//
// THE FIVE RAYS, r = 0..4, each with an origin F_r on patch a, an end B_r on
// patch b and a direction D_r = B_r - F_r (exact: components are integers or
// half-integers), len_r = sqrt(D_r . D_r) (exact argument, one correctly
// rounded sqrt):
//   r = 0, the CENTRE RAY: F_0 = centre of patch a, B_0 = centre of patch b,
//          centre = (corner 0 + corner 2) * 0.5 (exact);
//   r = 1 + k, k = 0..3, the CORNER RAYS: F_r = corner k of patch a, B_r =
//          corner k of patch b, corners in the cyclic order of
//          ls_patch_vertices: k = 0 (i,j), 1 (i+1,j), 2 (i+1,j+1), 3 (i,j+1).
// So corners are paired by their (i, j) index order, each in its own face's
// (u, v) axes (shaft_index.h: face x: u=y, v=z; face y: u=z, v=x; face z:
// u=x, v=y):
//
//        patch a (face fa)                       patch b (face fb)
//     v_a ^                                   v_b ^
//         |  3 +---------+ 2                      |  3 +---------+ 2
//         |    |         |      corner ray k:     |    |         |
//         |    |    c    |      F = a_k --> B = b_k    |    c    |
//         |    |         |      centre ray:       |    |         |
//         |  0 +---------+ 1    c_a ----> c_b     |  0 +---------+ 1
//         +----------------> u_a                  +----------------> u_b
//
// For opposite faces (same u, v) the corner rays are the 4 long edges of the
// shaft. For adjacent faces they need not be edges of the shaft, and one can
// degenerate: e.g. N = 1, fa = 0 (x = 0; u = y, v = z), fb = 2 (y = 0; u = z,
// v = x): a_0 = b_0 = (0,0,0), a_1 = (0,U,0) -> b_1 = (0,0,U), a_2 = (0,U,U) ->
// b_2 = (U,0,U), a_3 = (0,0,U) -> b_3 = (U,0,0), centre (0,U/2,U/2) -> (U/2,0,U/2).
// DEGENERATE CORNER RAY: when a_k == b_k (patches sharing an edge, the shared
// corner), that ray keeps its origin F_r = B_r = a_k but takes the centre ray's
// direction and length: D_r = D_0, len_r = len_0.
//
// DISTANCES. The front distance of a point X on ray r is its signed distance
// from F_r along the unit direction, the back distance that from B_r along the
// reversed direction:
//   front_r(X) = dot(X - F_r, D_r) / len_r,     back_r(X) = dot(B_r - X, D_r) / len_r,
// with dot(p, q) = (p.x * q.x + p.y * q.y) + p.z * q.z, every vector difference
// componentwise, each operation one correctly rounded double operation in this
// order (no FMA: -ffp-contract=off in C++, FP_CONTRACT OFF in OpenCL).
// The MEAN OF FIVE values d_0..d_4 is ((((d_0 + d_1) + d_2) + d_3) + d_4) / 5.0.
//
// KEY 1, INTERSECTION (one list; traversal from the back reads it backwards).
//   n = cross(b - a, c - a) of the triangle (a, b, c) in int64 (exact, |n_i| <=
//   2^41), converted to double (exact). Per ray r:
//     den_r = dot(n, D_r);
//     den_r != 0.0:  d_r = (dot(n, A - F_r) / den_r) * len_r, A = vertex a as double:
//                    the signed distance at which the ray's LINE meets the
//                    triangle's PLANE (negative: behind F_r; beyond len_r: past
//                    patch b; hits outside the triangle count);
//     den_r == 0.0 (the ray is parallel to the plane, or the triangle is
//                    degenerate, n = 0):  d_r = min(front_r(a), front_r(b),
//                    front_r(c)), the nearest vertex projected onto the ray.
//   key1 = mean of five d_r. ("Parallel" is the double den_r == 0.0; it is the
//   exact test whenever every product n_i D_r,i is below 2^53 in magnitude. A
//   nonzero den_r is a multiple of 0.5, so d_r is always finite.)
//
// THE CLIPPED POLYGON (keys 2 and 3). Sutherland-Hodgman in double. A plane is
// (m, h), m an int64 normal, h int64; the kept side is the closed half-space
// f(X) = dot(m, X) - h <= 0, m and h converted to double (exact). One step maps
// the vertex cycle P_0..P_{n-1} to: for i = 0..n-1 in order, with Q = P_{(i+1) mod n},
//   P_i is appended when f(P_i) <= 0;
//   when f(P_i) < 0 < f(Q) or f(Q) < 0 < f(P_i), the crossing point
//   P_i + (Q - P_i) * t, t = f(P_i) / (f(P_i) - f(Q)), is appended
//   (componentwise: P.x + (Q.x - P.x) * t, ...).
// At most LS_SORT_POLY_MAX vertices are kept (exact arithmetic needs at most
// 3 + 18 = 21; further vertices would be dropped, which never happens in practice).
// The plane sequence, starting from the triangle (a, b, c) as doubles:
//   1. the 6 faces of the voxel box, face f = 0..5 (2 * axis + side):
//      side 0: m = -e_axis, h = 0;  side 1: m = +e_axis, h = U;
//   2. the shaft's facets (ls_sort_shaft_facets): for the triples i < j < k of
//      the 8 shaft corners in lexicographic order, n = cross(p_j - p_i, p_k - p_i)
//      != 0 whose plane has all 8 corners on one side; oriented outward (all
//      corners dot(n, p) <= dot(n, p_i)), divided by the gcd of |n_x|, |n_y|,
//      |n_z| (m = n / g, h = dot(n, p_i) / g); skipped when equal to a plane
//      listed before (a box face of step 1 or an earlier facet).
// EMPTY CLIP: when a step would leave no vertex (the exact membership said the
// triangle touches the shaft, but in double the contact is lost), clipping
// stops and the polygon before that step - the last nonempty one - is used.
// The polygon therefore always has 1 to LS_SORT_POLY_MAX vertices.
//
// KEY 2, PROJECTION (two lists). For the clipped polygon X_0..X_{m-1}:
//   front key = mean of five  min_v front_r(X_v),
//   back key  = mean of five  min_v back_r(X_v),
// min taken in vertex order (m = x < m ? x : m, starting with X_0).
//
// KEY 3, MEAN PROJECTION (one list; from the back read backwards).
//   key3 = mean of five  ((front_r(X_0) + front_r(X_1)) + ... + front_r(X_{m-1})) / (double)m.
//
// ORDER AND STORAGE. Each shaft's candidates are sorted by ascending key
// (nearest to the front first), equal keys (the same double) by ascending
// triangle index; the key is stored beside each entry as float (the double
// rounded once: the stored floats are non-decreasing along a slice, and two
// entries may share a float whose doubles differ). Key 2's second list is sorted the same way by ascending BACK
// key (nearest to patch b first) and read forwards by a ray that enters through
// patch b. For keys 1 and 3 a ray entering through patch b reads the one list
// from its end (there equal keys come in descending index): mathematically
// back distance = len_r - front distance on every ray, so the mean reverses
// exactly; for key 2 it does not (thesis Fig. 12).
// ---------------------------------------------------------------------------
#ifndef LINESPACE_SORT_KEYS_H
#define LINESPACE_SORT_KEYS_H

#include "portable.h"
#include "shaft_index.h"

#ifdef __OPENCL_VERSION__
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
#pragma OPENCL FP_CONTRACT OFF
#define ls_sort_sqrt(x) sqrt(x)
#else
inline double ls_sort_sqrt(double x) { return std::sqrt(x); }
#endif

#define LS_SORT_RAYS 5
#define LS_SORT_MAX_FACETS 12  // a convex hull of 8 points has at most 2 * 8 - 4 facets
#define LS_SORT_POLY_MAX 32

// A point or vector in double.
typedef struct {
  double x, y, z;
} ls_sort_vec3d;

// A clipping plane: kept side dot(m, X) - h <= 0.
typedef struct {
  ls_vec3l m;
  ls_i64 h;
} ls_sort_plane;

// What the keys need of one shaft, relative to the voxel's lower corner.
typedef struct {
  ls_sort_vec3d front[LS_SORT_RAYS];  // F_r: origins on patch a (centre ray first)
  ls_sort_vec3d back[LS_SORT_RAYS];   // B_r: ends on patch b
  ls_sort_vec3d dir[LS_SORT_RAYS];    // D_r
  double len[LS_SORT_RAYS];           // len_r
  ls_i32 facet_count;                 // facets not equal to a box face
  ls_sort_plane facet[LS_SORT_MAX_FACETS];
} ls_sort_shaft;

LS_FN ls_sort_vec3d ls_sort_v3d(double x, double y, double z) {
  ls_sort_vec3d r;
  r.x = x;
  r.y = y;
  r.z = z;
  return r;
}
LS_FN ls_sort_vec3d ls_sort_from_l(ls_vec3l p) { return ls_sort_v3d((double)p.x, (double)p.y, (double)p.z); }
LS_FN ls_sort_vec3d ls_sort_sub(ls_sort_vec3d a, ls_sort_vec3d b) {
  return ls_sort_v3d(a.x - b.x, a.y - b.y, a.z - b.z);
}
LS_FN double ls_sort_dot(ls_sort_vec3d a, ls_sort_vec3d b) { return (a.x * b.x + a.y * b.y) + a.z * b.z; }
LS_FN double ls_sort_mean5(const double* d) { return ((((d[0] + d[1]) + d[2]) + d[3]) + d[4]) / 5.0; }

// front_r(X) and back_r(X).
LS_FN double ls_sort_front_distance(const ls_sort_shaft* s, int r, ls_sort_vec3d x) {
  return ls_sort_dot(ls_sort_sub(x, s->front[r]), s->dir[r]) / s->len[r];
}
LS_FN double ls_sort_back_distance(const ls_sort_shaft* s, int r, ls_sort_vec3d x) {
  return ls_sort_dot(ls_sort_sub(s->back[r], x), s->dir[r]) / s->len[r];
}

LS_FN ls_i64 ls_sort_gcd(ls_i64 a, ls_i64 b) {
  a = a < 0 ? -a : a;
  b = b < 0 ? -b : b;
  while (b != 0) {
    ls_i64 t = a % b;
    a = b;
    b = t;
  }
  return a;
}

LS_FN int ls_sort_same_plane(ls_sort_plane p, ls_sort_plane q) {
  return p.m.x == q.m.x && p.m.y == q.m.y && p.m.z == q.m.z && p.h == q.h;
}

// Plane of box face f (0..5) of a voxel U units wide.
LS_FN ls_sort_plane ls_sort_box_plane(ls_i32 face, ls_i64 units) {
  ls_sort_plane p;
  ls_i32 axis = face >> 1, side = face & 1;
  ls_i64 sign = side ? 1 : -1;
  p.m = ls_v3l(axis == 0 ? sign : 0, axis == 1 ? sign : 0, axis == 2 ? sign : 0);
  p.h = side ? units : 0;
  return p;
}

// The shaft's facets (step 2 of the plane sequence) of the 8 corners p; writes
// at most LS_SORT_MAX_FACETS planes to out, returns how many.
LS_FN ls_i32 ls_sort_shaft_facets(const ls_vec3l* p, ls_i64 units, ls_sort_plane* out) {
  ls_i32 count = 0;
  for (int i = 0; i < 8; ++i) {
    for (int j = i + 1; j < 8; ++j) {
      for (int k = j + 1; k < 8; ++k) {
        ls_vec3l n = ls_crossl(ls_subl(p[j], p[i]), ls_subl(p[k], p[i]));
        if (ls_is_zerol(n)) continue;
        ls_i64 on = ls_dotl(n, p[i]), lo = on, hi = on;
        for (int q = 0; q < 8; ++q) {
          ls_i64 d = ls_dotl(n, p[q]);
          lo = d < lo ? d : lo;
          hi = d > hi ? d : hi;
        }
        if (on != hi && on != lo) continue;  // corners on both sides: not a support plane
        if (on != hi) {                      // all corners on the other side: flip outward
          n = ls_v3l(-n.x, -n.y, -n.z);
          on = -on;
        }
        ls_i64 g = ls_sort_gcd(ls_sort_gcd(n.x, n.y), n.z);
        ls_sort_plane pl;
        pl.m = ls_v3l(n.x / g, n.y / g, n.z / g);
        pl.h = on / g;
        int seen = 0;
        for (int f = 0; f < LS_VOXEL_FACES; ++f) seen |= ls_sort_same_plane(pl, ls_sort_box_plane(f, units));
        for (int q = 0; q < count; ++q) seen |= ls_sort_same_plane(pl, out[q]);
        if (!seen && count < LS_SORT_MAX_FACETS) out[count++] = pl;
      }
    }
  }
  return count;
}

// Everything the keys need of shaft `shaft` (N = n patches, voxels U units wide).
LS_FN void ls_sort_shaft_make(ls_i32 shaft, ls_i32 n, ls_i64 units, ls_sort_shaft* out) {
  ls_vec3l c[8];
  ls_shaft_vertices(shaft, n, units, ls_v3l(0, 0, 0), c);
  // Compute the five rays of the shaft: the centre ray, then corner rays k = 0..3.
  out->front[0] = ls_sort_v3d((double)(c[0].x + c[2].x) * 0.5, (double)(c[0].y + c[2].y) * 0.5,
                              (double)(c[0].z + c[2].z) * 0.5);
  out->back[0] = ls_sort_v3d((double)(c[4].x + c[6].x) * 0.5, (double)(c[4].y + c[6].y) * 0.5,
                             (double)(c[4].z + c[6].z) * 0.5);
  for (int k = 0; k < 4; ++k) {
    out->front[1 + k] = ls_sort_from_l(c[k]);
    out->back[1 + k] = ls_sort_from_l(c[4 + k]);
  }
  for (int r = 0; r < LS_SORT_RAYS; ++r) out->dir[r] = ls_sort_sub(out->back[r], out->front[r]);
  out->len[0] = ls_sort_sqrt(ls_sort_dot(out->dir[0], out->dir[0]));
  for (int r = 1; r < LS_SORT_RAYS; ++r) {
    if (ls_is_zerol(ls_subl(c[4 + r - 1], c[r - 1]))) {
      // Degenerate corner ray (shared corner): the centre ray's direction.
      out->dir[r] = out->dir[0];
      out->len[r] = out->len[0];
    } else {
      out->len[r] = ls_sort_sqrt(ls_sort_dot(out->dir[r], out->dir[r]));
    }
  }
  // Find the shaft's facet planes for the clipping of keys 2 and 3.
  out->facet_count = ls_sort_shaft_facets(c, units, out->facet);
}

// One Sutherland-Hodgman step of poly (count vertices) by plane pl into out;
// returns the new count. When no vertex lies outside, out is not written and
// count is returned with *identity = 1 (the step would copy poly unchanged).
LS_FN ls_i32 ls_sort_clip_step(const ls_sort_vec3d* poly, ls_i32 count, ls_sort_plane pl, ls_sort_vec3d* out,
                               int* identity) {
  ls_sort_vec3d m = ls_sort_from_l(pl.m);
  double h = (double)pl.h;
  double f[LS_SORT_POLY_MAX];
  int outside = 0;
  for (ls_i32 i = 0; i < count; ++i) {
    f[i] = ls_sort_dot(m, poly[i]) - h;
    outside |= f[i] > 0.0;
  }
  *identity = !outside;
  if (!outside) return count;
  ls_i32 k = 0;
  for (ls_i32 i = 0; i < count; ++i) {
    ls_i32 j = i + 1 == count ? 0 : i + 1;
    if (f[i] <= 0.0 && k < LS_SORT_POLY_MAX) out[k++] = poly[i];
    if (((f[i] < 0.0 && f[j] > 0.0) || (f[i] > 0.0 && f[j] < 0.0)) && k < LS_SORT_POLY_MAX) {
      double t = f[i] / (f[i] - f[j]);
      ls_sort_vec3d p = poly[i], q = poly[j];
      out[k++] = ls_sort_v3d(p.x + (q.x - p.x) * t, p.y + (q.y - p.y) * t, p.z + (q.z - p.z) * t);
    }
  }
  return k;
}

// Clip poly (count >= 1 vertices, capacity LS_SORT_POLY_MAX) in place by the
// planes in order; scratch has the same capacity. When a step would leave
// nothing, poly keeps the last nonempty polygon, *emptied is set to 1 and the
// remaining planes are not applied. Returns the vertex count.
LS_FN ls_i32 ls_sort_clip_planes(ls_sort_vec3d* poly, ls_i32 count, const ls_sort_plane* planes, ls_i32 plane_count,
                                 ls_sort_vec3d* scratch, int* emptied) {
  *emptied = 0;
  for (ls_i32 p = 0; p < plane_count; ++p) {
    int identity;
    ls_i32 k = ls_sort_clip_step(poly, count, planes[p], scratch, &identity);
    if (identity) continue;
    if (k == 0) {
      *emptied = 1;
      return count;
    }
    for (ls_i32 i = 0; i < k; ++i) poly[i] = scratch[i];
    count = k;
  }
  return count;
}

// Step 1 of the plane sequence: the triangle (relative lattice points) clipped
// by the voxel box into poly; *emptied as in ls_sort_clip_planes (then the
// shaft facets must not be applied).
LS_FN ls_i32 ls_sort_clip_triangle_box(ls_vec3l a, ls_vec3l b, ls_vec3l c, ls_i64 units, ls_sort_vec3d* poly,
                                       ls_sort_vec3d* scratch, int* emptied) {
  ls_sort_plane box[LS_VOXEL_FACES];
  for (int f = 0; f < LS_VOXEL_FACES; ++f) box[f] = ls_sort_box_plane(f, units);
  poly[0] = ls_sort_from_l(a);
  poly[1] = ls_sort_from_l(b);
  poly[2] = ls_sort_from_l(c);
  return ls_sort_clip_planes(poly, 3, box, LS_VOXEL_FACES, scratch, emptied);
}

// The whole plane sequence: the clipped polygon of keys 2 and 3 for triangle
// (a, b, c) relative to the voxel's lower corner. Returns the vertex count.
LS_FN ls_i32 ls_sort_clipped_polygon(const ls_sort_shaft* s, ls_i64 units, ls_vec3l a, ls_vec3l b, ls_vec3l c,
                                     ls_sort_vec3d* poly) {
  ls_sort_vec3d scratch[LS_SORT_POLY_MAX];
  int emptied;
  ls_i32 count = ls_sort_clip_triangle_box(a, b, c, units, poly, scratch, &emptied);
  if (emptied) return count;
  return ls_sort_clip_planes(poly, count, s->facet, s->facet_count, scratch, &emptied);
}

// Key 1 of triangle (a, b, c) relative to the voxel's lower corner.
LS_FN double ls_sort_key_intersection(const ls_sort_shaft* s, ls_vec3l a, ls_vec3l b, ls_vec3l c) {
  ls_sort_vec3d n = ls_sort_from_l(ls_crossl(ls_subl(b, a), ls_subl(c, a)));
  ls_sort_vec3d v[3];
  v[0] = ls_sort_from_l(a);
  v[1] = ls_sort_from_l(b);
  v[2] = ls_sort_from_l(c);
  double d[LS_SORT_RAYS];
  for (int r = 0; r < LS_SORT_RAYS; ++r) {
    double den = ls_sort_dot(n, s->dir[r]);
    if (den != 0.0) {
      // Distance at which the ray's line meets the triangle's plane.
      d[r] = (ls_sort_dot(n, ls_sort_sub(v[0], s->front[r])) / den) * s->len[r];
    } else {
      // Parallel (or degenerate triangle): the nearest vertex projected onto the ray.
      double m = ls_sort_front_distance(s, r, v[0]);
      for (int q = 1; q < 3; ++q) {
        double x = ls_sort_front_distance(s, r, v[q]);
        m = x < m ? x : m;
      }
      d[r] = m;
    }
  }
  return ls_sort_mean5(d);
}

// Key 2 (front and back) of the clipped polygon (count >= 1 vertices).
LS_FN void ls_sort_keys_projection(const ls_sort_shaft* s, const ls_sort_vec3d* poly, ls_i32 count, double* front,
                                   double* back) {
  double df[LS_SORT_RAYS], db[LS_SORT_RAYS];
  for (int r = 0; r < LS_SORT_RAYS; ++r) {
    double mf = ls_sort_front_distance(s, r, poly[0]), mb = ls_sort_back_distance(s, r, poly[0]);
    for (ls_i32 v = 1; v < count; ++v) {
      double xf = ls_sort_front_distance(s, r, poly[v]), xb = ls_sort_back_distance(s, r, poly[v]);
      mf = xf < mf ? xf : mf;
      mb = xb < mb ? xb : mb;
    }
    df[r] = mf;
    db[r] = mb;
  }
  *front = ls_sort_mean5(df);
  *back = ls_sort_mean5(db);
}

// Key 3 of the clipped polygon (count >= 1 vertices).
LS_FN double ls_sort_key_mean_projection(const ls_sort_shaft* s, const ls_sort_vec3d* poly, ls_i32 count) {
  double d[LS_SORT_RAYS];
  for (int r = 0; r < LS_SORT_RAYS; ++r) {
    double sum = ls_sort_front_distance(s, r, poly[0]);
    for (ls_i32 v = 1; v < count; ++v) sum = sum + ls_sort_front_distance(s, r, poly[v]);
    d[r] = sum / (double)count;
  }
  return ls_sort_mean5(d);
}

#endif
