// shaft_predicates.h: exact "does the closed triangle intersect the closed shaft?"
// with int64 separating axes (the bound on the int64 products: exact_predicates.h).
//
// Portable: the common subset of C++17 and OpenCL C 1.2 (see portable.h). All
// pointers point to private memory (OpenCL's default address space).
//
// NO OVERFLOW. Every decision below is a comparison of two int64 dot products
// axis . p, never a difference of them. Preconditions, met both in absolute
// grid space (all coordinates in [0, 2^20], LS_LATTICE_MAX_UNITS) and in a
// voxel-relative frame (triangle translated by -voxel_lo, so its coordinates
// lie in [-2^20, 2^20], shaft corners in [0, voxel_units]):
//   (P1) every coordinate of a triangle vertex or shaft point has |x| <= 2^20;
//   (P2) every difference of two triangle vertices, or of two shaft points,
//        has components |d| <= 2^20;
//   (P3) (for the orientation tests) so has every difference of a triangle
//        vertex and a shaft point: both are lattice points of [0, 2^20]^3,
//        translated alike.
// Then every axis (a cross product of two such differences) has components
// |a_i| <= 2^20 * 2^20 + 2^20 * 2^20 = 2^41, and every projection
// |axis . p| <= 3 * 2^41 * 2^20 = 3 * 2^61 < 2^63. Dividing an axis by the gcd of
// its components (done for the precomputed face normals) only lowers this.
// test_shaft_membership.cpp checks the bound against CGAL on triangles and
// shafts at the corners 0 and 2^20 of the lattice.
//
// WHY THIS IS EXACT AND CORRECT (proof sketch).
// (1) The shaft S = conv(p0..p7) and the triangle T = conv(a, b, c) are compact
//     convex polytopes. They are disjoint iff 0 is not in the Minkowski
//     difference M = S - T, a convex polytope; then some facet plane of M
//     separates 0 from M, i.e. along the facet's outward normal m,
//     max_S(m . x) < min_T(m . x): the projections are strictly disjoint. Each
//     facet of M is F_S - F_T with faces F_S of S and F_T of T whose dimensions
//     add up to a spanning 2D face, so m is (i) a facet normal of S (F_T a
//     vertex), (ii) the normal of T's plane (F_S a vertex, T full 2D), or
//     (iii) the cross product of an edge direction of S and an edge direction
//     of T (two non-parallel edges). So if S and T are disjoint, an axis in the
//     candidate set {facet normals of S, normal of T, edges(T) x edges(S)}
//     separates strictly. Conversely a strictly separating axis (any nonzero
//     vector) proves disjointness. A superset of candidates is harmless, so the
//     simple test uses all 28 segments between shaft points instead of the
//     edges, and all planes through 3 shaft points having all 8 on one side
//     (a support plane through 3 non-collinear points of S touches S in a face
//     containing a triangle: a facet; every facet has 3 non-collinear vertices).
// (2) Degenerate triangles. If T is a segment (collinear vertices), M's facets
//     are F_S - F_T with F_T a vertex (normal: a facet normal of S) or F_T the
//     segment with an edge of S (normal: segment x edge); a segment has no 2D
//     face. The segment's direction is a nonzero triangle edge, the other
//     edges are parallel or zero, the triangle normal is zero. If T is a point,
//     only S's facet normals remain. Zero axes are skipped (they cannot
//     separate), so the remaining candidates are exactly the needed ones.
//     Repeated shaft points (a wedge-shaped shaft between patches sharing an
//     edge) give zero segments and collinear triples, which are skipped too.
// (3) Exactness: all quantities are int64 sums of products of lattice integers
//     below the bound above, so every comparison is exact and the same on every
//     device with 64-bit integers.
// Early exits that do not change the answer: bounding boxes strictly disjoint
// along x, y or z (these are separating axes); and, in the precomputed variant,
// proofs of a common point: a triangle vertex inside all facet half-spaces of
// S lies in S (S is the intersection of its facet half-spaces); a triangle
// edge whose 1D clip by those half-spaces is not empty
// (ls_segment_meets_planes). The precomputed variant decides most pairs in 2D
// instead: when the triangle's plane cuts S's interior, the slice test
// (ls_triangle_edge_separates_slice) settles what the facets leave open, and
// only a plane that touches S without cutting it, or a degenerate triangle,
// goes on to the edge clip and the edge-edge axes. (The reference's ShaftClipper also accepts a
// segment between two shaft points, inside S, which is convex, that crosses
// the closed triangle (ls_line_meets_triangle); here the edge-edge axes
// decide those pairs: they run anyway, and such pairs are rare.)
#ifndef LINESPACE_SHAFT_PREDICATES_H
#define LINESPACE_SHAFT_PREDICATES_H

#include "portable.h"

// Unsigned 64-bit integers and the high word of their 128-bit product.
#ifdef __OPENCL_VERSION__
typedef ulong ls_u64;
LS_FN ls_u64 ls_mul_hi_u64(ls_u64 a, ls_u64 b) { return mul_hi(a, b); }
#else
typedef uint64_t ls_u64;
LS_FN ls_u64 ls_mul_hi_u64(ls_u64 a, ls_u64 b) { return (ls_u64)(((unsigned __int128)a * b) >> 64); }
#endif

// The index of the lowest set bit of m != 0.
#ifdef __OPENCL_VERSION__
LS_FN int ls_lowest_bit64(ls_u64 m) { return 63 - (int)clz(m & (0 - m)); }
#else
LS_FN int ls_lowest_bit64(ls_u64 m) { return __builtin_ctzll(m); }
#endif

// a * b < c * d, the products taken exactly (128 bits: high words, then low).
LS_FN int ls_product_less(ls_u64 a, ls_u64 b, ls_u64 c, ls_u64 d) {
  ls_u64 h1 = ls_mul_hi_u64(a, b), h2 = ls_mul_hi_u64(c, d);
  if (h1 != h2) return h1 < h2;
  return a * b < c * d;
}

// Does the segment p + t (q - p), t in [0, 1], stay inside every plane for some
// t? dp[i], dq[i] = the signed distances (any positive multiple) of p and q
// from plane i, inside is <= 0, |dp|, |dq| < 2^63. Each plane bounds t by
// dp / (dp - dq) from below (p outside) or from above (q outside); the bounds
// are compared as exact fractions with nonnegative numerators and positive
// denominators below 2^64, by exact 128-bit products.
LS_FN int ls_segment_meets_planes(const ls_i64* dp, const ls_i64* dq, int count) {
  ls_u64 lo_num = 0, lo_den = 1, hi_num = 1, hi_den = 1;  // t in [lo_num/lo_den, hi_num/hi_den]
  for (int i = 0; i < count; ++i) {
    ls_i64 p = dp[i], q = dq[i];
    if (p > 0 && q > 0) return 0;
    if (p <= 0 && q <= 0) continue;
    // The crossing t = |p| / (|p| + |q|), from magnitudes.
    ls_u64 ap = p < 0 ? (ls_u64)(-(p + 1)) + 1 : (ls_u64)p;
    ls_u64 aq = q < 0 ? (ls_u64)(-(q + 1)) + 1 : (ls_u64)q;
    ls_u64 num = ap, den = ap + aq;
    if (p > 0) {  // entering: t >= num / den
      if (ls_product_less(lo_num, den, num, lo_den)) {
        lo_num = num;
        lo_den = den;
      }
    } else {  // leaving: t <= num / den
      if (ls_product_less(num, hi_den, hi_num, den)) {
        hi_num = num;
        hi_den = den;
      }
    }
  }
  return !ls_product_less(hi_num, lo_den, lo_num, hi_den);
}

LS_FN ls_i64 ls_min3l(ls_i64 a, ls_i64 b, ls_i64 c) { return a < b ? (a < c ? a : c) : (b < c ? b : c); }
LS_FN ls_i64 ls_max3l(ls_i64 a, ls_i64 b, ls_i64 c) { return a > b ? (a > c ? a : c) : (b > c ? b : c); }

// Projection interval of `count` points onto `axis`.
LS_FN void ls_points_interval(const ls_vec3l* p, int count, ls_vec3l axis, ls_i64* out_min, ls_i64* out_max) {
  ls_i64 mn = ls_dotl(axis, p[0]), mx = mn;
  for (int k = 1; k < count; ++k) {
    ls_i64 d = ls_dotl(axis, p[k]);
    mn = d < mn ? d : mn;
    mx = d > mx ? d : mx;
  }
  *out_min = mn;
  *out_max = mx;
}

// 1 when `axis` (nonzero) strictly separates triangle (a, b, c) from the points.
LS_FN int ls_axis_separates_triangle_points(ls_vec3l a, ls_vec3l b, ls_vec3l c, const ls_vec3l* p, int count,
                                            ls_vec3l axis) {
  ls_i64 pa = ls_dotl(axis, a), pb = ls_dotl(axis, b), pc = ls_dotl(axis, c);
  ls_i64 tmin = ls_min3l(pa, pb, pc), tmax = ls_max3l(pa, pb, pc);
  ls_i64 smin, smax;
  ls_points_interval(p, count, axis, &smin, &smax);
  return tmax < smin || tmin > smax;
}

// ---------------------------------------------------------------------------
// The simple version: everything from the 8 points, nothing precomputed.
// 1 iff the closed triangle (a, b, c) and conv(shaft[0..7]) share a point.
LS_FN int ls_triangle_overlaps_shaft(ls_vec3l a, ls_vec3l b, ls_vec3l c, const ls_vec3l shaft[8]) {
  // Bounding boxes (the x, y, z axes).
  for (int k = 0; k < 3; ++k) {
    ls_i64 smin = ls_compl(shaft[0], k), smax = smin;
    for (int m = 1; m < 8; ++m) {
      ls_i64 s = ls_compl(shaft[m], k);
      smin = s < smin ? s : smin;
      smax = s > smax ? s : smax;
    }
    ls_i64 pa = ls_compl(a, k), pb = ls_compl(b, k), pc = ls_compl(c, k);
    if (ls_max3l(pa, pb, pc) < smin || ls_min3l(pa, pb, pc) > smax) return 0;
  }
  // Shaft facet normals: planes through 3 of the 8 points with all 8 on one side.
  for (int i = 0; i < 8; ++i) {
    for (int j = i + 1; j < 8; ++j) {
      for (int k = j + 1; k < 8; ++k) {
        ls_vec3l n = ls_crossl(ls_subl(shaft[j], shaft[i]), ls_subl(shaft[k], shaft[i]));
        if (ls_is_zerol(n)) continue;
        ls_i64 smin, smax;
        ls_points_interval(shaft, 8, n, &smin, &smax);
        ls_i64 on = ls_dotl(n, shaft[i]);
        if (on != smin && on != smax) continue;  // not a support plane
        ls_i64 pa = ls_dotl(n, a), pb = ls_dotl(n, b), pc = ls_dotl(n, c);
        if (ls_max3l(pa, pb, pc) < smin || ls_min3l(pa, pb, pc) > smax) return 0;
      }
    }
  }
  // Triangle normal.
  ls_vec3l e[3];
  e[0] = ls_subl(b, a);
  e[1] = ls_subl(c, b);
  e[2] = ls_subl(a, c);
  ls_vec3l tn = ls_crossl(e[0], ls_subl(c, a));
  if (!ls_is_zerol(tn) && ls_axis_separates_triangle_points(a, b, c, shaft, 8, tn)) return 0;
  // Triangle edges x the 28 segments between shaft points.
  for (int t = 0; t < 3; ++t) {
    if (ls_is_zerol(e[t])) continue;
    for (int i = 0; i < 8; ++i) {
      for (int j = i + 1; j < 8; ++j) {
        ls_vec3l axis = ls_crossl(e[t], ls_subl(shaft[j], shaft[i]));
        if (ls_is_zerol(axis)) continue;
        if (ls_axis_separates_triangle_points(a, b, c, shaft, 8, axis)) return 0;
      }
    }
  }
  return 1;
}

// ---------------------------------------------------------------------------
// The precomputed version. A hull of 8 points has at most 2*8-4 = 12 facets and
// 3*8-6 = 18 edges.
#define LS_SHAFT_MAX_FACES 12
#define LS_SHAFT_MAX_EDGES 18

typedef struct {
  ls_vec3l lo, hi;                             // bounding box of the shaft
  ls_vec3l pts[8];                             // the distinct shaft points
  ls_vec3l face_n[LS_SHAFT_MAX_FACES];         // outward facet normals, divided by their gcd
  ls_i64 face_max[LS_SHAFT_MAX_FACES];         // max over the shaft of face_n . x (the facet plane)
  ls_i64 face_min[LS_SHAFT_MAX_FACES];         // min over the shaft of face_n . x
  ls_vec3l edge_d[LS_SHAFT_MAX_EDGES];         // edge directions, divided by gcd, sign-normalised, distinct
  ls_u64 edge_pairs;                           // the edges as point pairs: bit 8 i + j (i < j) for pts[i] pts[j]
  ls_i32 npts, nfaces, nedges;
} ls_shaft_sat;

// A triangle prepared once for many shafts (same frame as the shafts).
typedef struct {
  ls_vec3l v[3];    // a, b, c
  ls_vec3l e[3];    // b - a, c - b, a - c
  ls_vec3l n;       // (b - a) x (c - a), zero for a degenerate triangle
  ls_vec3l lo, hi;  // bounding box
} ls_tri_sat;

LS_FN ls_i64 ls_absl(ls_i64 x) { return x < 0 ? -x : x; }
LS_FN ls_i64 ls_gcdl(ls_i64 a, ls_i64 b) {
  a = ls_absl(a);
  b = ls_absl(b);
  while (b != 0) {
    ls_i64 t = a % b;
    a = b;
    b = t;
  }
  return a;
}
// v divided by the gcd of its components (v nonzero).
LS_FN ls_vec3l ls_primitivel(ls_vec3l v) {
  ls_i64 g = ls_gcdl(ls_gcdl(v.x, v.y), v.z);
  return ls_v3l(v.x / g, v.y / g, v.z / g);
}
LS_FN int ls_equall(ls_vec3l a, ls_vec3l b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

// Fill `out` from the 8 shaft points (any frame meeting (P1), (P2)). The points
// must span 3D, as every shaft does (and every hull of a patch or face with a
// patch or face of another face of the voxel): the facets found are then
// complete, which the "vertex inside" accept relies on.
LS_FN void ls_shaft_sat_init(const ls_vec3l shaft[8], ls_shaft_sat* out) {
  // Distinct points and bounding box.
  out->npts = 0;
  for (int i = 0; i < 8; ++i) {
    int dup = 0;
    for (int k = 0; k < out->npts; ++k) dup |= ls_equall(out->pts[k], shaft[i]);
    if (!dup) out->pts[out->npts++] = shaft[i];
  }
  out->lo = shaft[0];
  out->hi = shaft[0];
  for (int i = 1; i < 8; ++i) {
    out->lo.x = shaft[i].x < out->lo.x ? shaft[i].x : out->lo.x;
    out->lo.y = shaft[i].y < out->lo.y ? shaft[i].y : out->lo.y;
    out->lo.z = shaft[i].z < out->lo.z ? shaft[i].z : out->lo.z;
    out->hi.x = shaft[i].x > out->hi.x ? shaft[i].x : out->hi.x;
    out->hi.y = shaft[i].y > out->hi.y ? shaft[i].y : out->hi.y;
    out->hi.z = shaft[i].z > out->hi.z ? shaft[i].z : out->hi.z;
  }
  const ls_vec3l* p = out->pts;
  int np = out->npts;
  // Facets: support planes through 3 points, outward normal, deduplicated
  // (distinct facets of a convex polytope have distinct outward directions).
  out->nfaces = 0;
  for (int i = 0; i < np; ++i) {
    for (int j = i + 1; j < np; ++j) {
      for (int k = j + 1; k < np; ++k) {
        ls_vec3l n = ls_crossl(ls_subl(p[j], p[i]), ls_subl(p[k], p[i]));
        if (ls_is_zerol(n)) continue;
        n = ls_primitivel(n);
        ls_i64 smin, smax;
        ls_points_interval(p, np, n, &smin, &smax);
        ls_i64 on = ls_dotl(n, p[i]);
        if (on != smin && on != smax) continue;
        if (on == smin) {  // make it outward: the shaft below the plane
          n = ls_v3l(-n.x, -n.y, -n.z);
          ls_i64 t = smin;
          smin = -smax;
          smax = -t;
        }
        int dup = 0;
        for (int f = 0; f < out->nfaces; ++f) dup |= ls_equall(out->face_n[f], n);
        if (dup || out->nfaces >= LS_SHAFT_MAX_FACES) continue;
        out->face_n[out->nfaces] = n;
        out->face_max[out->nfaces] = smax;
        out->face_min[out->nfaces] = smin;
        out->nfaces++;
      }
    }
  }
  // Edges: segments between two points lying on two different facets, each
  // kept as a pair; the direction is kept once (up to sign).
  out->nedges = 0;
  out->edge_pairs = 0;
  for (int i = 0; i < np; ++i) {
    for (int j = i + 1; j < np; ++j) {
      int on_faces = 0;
      for (int f = 0; f < out->nfaces; ++f)
        on_faces += ls_dotl(out->face_n[f], p[i]) == out->face_max[f] &&
                    ls_dotl(out->face_n[f], p[j]) == out->face_max[f];
      if (on_faces < 2) continue;
      out->edge_pairs |= (ls_u64)1 << (8 * i + j);
      ls_vec3l d = ls_primitivel(ls_subl(p[j], p[i]));
      if (d.x < 0 || (d.x == 0 && (d.y < 0 || (d.y == 0 && d.z < 0)))) d = ls_v3l(-d.x, -d.y, -d.z);
      int dup = 0;
      for (int k = 0; k < out->nedges; ++k) dup |= ls_equall(out->edge_d[k], d);
      if (dup || out->nedges >= LS_SHAFT_MAX_EDGES) continue;
      out->edge_d[out->nedges++] = d;
    }
  }
}

LS_FN void ls_tri_sat_init(ls_vec3l a, ls_vec3l b, ls_vec3l c, ls_tri_sat* t) {
  t->v[0] = a;
  t->v[1] = b;
  t->v[2] = c;
  t->e[0] = ls_subl(b, a);
  t->e[1] = ls_subl(c, b);
  t->e[2] = ls_subl(a, c);
  t->n = ls_crossl(t->e[0], ls_subl(c, a));
  t->lo = ls_v3l(ls_min3l(a.x, b.x, c.x), ls_min3l(a.y, b.y, c.y), ls_min3l(a.z, b.z, c.z));
  t->hi = ls_v3l(ls_max3l(a.x, b.x, c.x), ls_max3l(a.y, b.y, c.y), ls_max3l(a.z, b.z, c.z));
}

// 1 when one of the axes (triangle edge) x dirs[k] strictly separates the
// triangle from the points p[0..np): a proof that the triangle and conv(p)
// are disjoint (any nonzero axis with strictly disjoint projections is). With
// dirs = the edge directions of conv(p) this is case (iii) of the proof above.
// dirs[k]: differences of two points (or such divided by a common factor).
LS_FN int ls_edge_axes_separate_points(const ls_tri_sat* t, const ls_vec3l* p, int np, const ls_vec3l* dirs,
                                       int ndirs) {
  for (int e = 0; e < 3; ++e) {
    ls_vec3l te = t->e[e];
    if (ls_is_zerol(te)) continue;
    // The edge's two end points project alike; the third vertex is apart.
    ls_vec3l v_on = t->v[e], v_off = t->v[(e + 2) % 3];
    for (int k = 0; k < ndirs; ++k) {
      ls_vec3l axis = ls_crossl(te, dirs[k]);
      if (ls_is_zerol(axis)) continue;
      ls_i64 p0 = ls_dotl(axis, v_on), p1 = ls_dotl(axis, v_off);
      ls_i64 tmin = p0 < p1 ? p0 : p1, tmax = p0 < p1 ? p1 : p0;
      ls_i64 smin, smax;
      ls_points_interval(p, np, axis, &smin, &smax);
      if (tmax < smin || tmin > smax) return 1;
    }
  }
  return 0;
}

// The same for a prepared shaft: its points and edge directions.
LS_FN int ls_edge_axes_separate(const ls_tri_sat* t, const ls_shaft_sat* s) {
  return ls_edge_axes_separate_points(t, s->pts, s->npts, s->edge_d, s->nedges);
}

// Sign of the orientation of (p, q, x, y): which side of the plane through the
// line pq and x the point y lies on. With p, q, x, y lattice points of the grid
// (in one frame, possibly translated: pairwise differences at most 2^20 in
// magnitude, (P3)) the cross product is below 2^41 and the result below
// 3 * 2^61: exact in int64.
LS_FN int ls_orientation_sign(ls_vec3l p, ls_vec3l q, ls_vec3l x, ls_vec3l y) {
  ls_i64 d = ls_dotl(ls_subl(q, p), ls_crossl(ls_subl(x, p), ls_subl(y, p)));
  return (d > 0) - (d < 0);
}

// Does the line through p and q meet the closed triangle (a, b, c)? (Callers
// ensure p and q lie on different sides of, or one on, the triangle's plane,
// so the meeting point lies on the segment.) The line meets the triangle iff
// it passes on the same side of all three edges, zeros allowed; all three
// zero means the line lies in the plane, which is not decided here (0).
LS_FN int ls_line_meets_triangle(ls_vec3l p, ls_vec3l q, ls_vec3l a, ls_vec3l b, ls_vec3l c) {
  int s0 = ls_orientation_sign(p, q, a, b), s1 = ls_orientation_sign(p, q, b, c), s2 = ls_orientation_sign(p, q, c, a);
  if (s0 == 0 && s1 == 0 && s2 == 0) return 0;
  return (s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0);
}

// The plane through a with normal n (nonzero) against the points p[0..np):
// side[m] = n . (p[m] - a). Returns 1 when points lie strictly on both sides
// (the plane cuts the interior of their hull: the slice test below decides),
// -1 when all lie strictly on one side (the plane separates, case (ii)), 0
// when the plane only touches the hull. Exact int64: for a triangle's normal
// and lattice points, n . (p - a) is below 3 * 2^61 (P3).
LS_FN int ls_plane_cuts_sides(const ls_i64* side, int np) {  // the same, from side[] already known
  int above = 0, below = 0, on = 0;
  for (int m = 0; m < np; ++m) {
    above |= side[m] > 0;
    below |= side[m] < 0;
    on |= side[m] == 0;
  }
  if (above && below) return 1;
  return on ? 0 : -1;
}
LS_FN int ls_plane_cuts_points(ls_vec3l n, ls_vec3l a, const ls_vec3l* p, int np, ls_i64* side) {
  for (int m = 0; m < np; ++m) side[m] = ls_dotl(n, ls_subl(p[m], a));
  return ls_plane_cuts_sides(side, np);
}

// THE SLICE TEST: the last step of a complete decision, once every facet of
// the hull has been tried (the plane loop of the callers).
// Let T = (a, b, c) be a non-degenerate triangle in the plane P, with
// h(x) = n . (x - a), n = (b - a) x (c - a), and let the hull H = conv(p[0..np))
// have points with h > 0 and points with h < 0. Then P passes through H's
// interior, and the slice H ∩ P is a convex polygon with nonempty interior
// whose edges lie in facets F of H (its half-planes are F's half-spaces
// within P). Two convex polygons are disjoint iff one lies strictly beyond
// the line of an edge of the other ((1) above, in 2D: a facet of their
// Minkowski difference separates 0). T beyond a slice edge is "all 3 vertices
// strictly outside a facet": the plane loop. The slice beyond a triangle edge
// is tested here. The slice's vertices are the points x where P meets an
// edge p_i p_j of H with h(p_i) > 0 >= h(p_j) (a corner on P is the meeting
// point of one of its edges to a corner above: were all its neighbours at
// h <= 0, so would be H, which lies in the cone of its edges). The orientation
//   o = (q - p) . ((a - p) x (b - p)),  p = p_i, q = p_j,
// does not change as p moves along the line pq, so o = (q - p) . ((a - x) x (b - x));
// (a - x) x (b - x) = k n with k > 0 iff x lies on c's side of the line ab,
// and (q - p) . n = h(q) - h(p) < 0: x is strictly beyond the edge ab iff o > 0.
// Returns 1 when one triangle edge has every such x strictly beyond it (the
// two are disjoint: a miss, as no facet separated), 0 otherwise (a hit).
// side[m] = h(p[m]); edges: H's edges as point pairs, bit 8 i + j (i < j).
// Exact int64: o is ls_orientation_sign's determinant.
LS_FN int ls_triangle_edge_separates_slice(ls_vec3l a, ls_vec3l b, ls_vec3l c, const ls_vec3l* p,
                                           const ls_i64* side, ls_u64 edges) {
  ls_vec3l v[3];
  v[0] = a;
  v[1] = b;
  v[2] = c;
  int beyond = 7;  // bit e: every meeting point so far lies strictly beyond edge (v[e], v[e + 1])
  for (ls_u64 m = edges; m != 0 && beyond != 0; m &= m - 1) {  // H's edges (i, j), bit 8 i + j
    const int bit = ls_lowest_bit64(m), i = bit / 8, j = bit % 8;
    int above, other;  // the edge's end with h > 0, and its other end (h <= 0)
    if (side[i] > 0 && side[j] <= 0) {
      above = i;
      other = j;
    } else if (side[j] > 0 && side[i] <= 0) {
      above = j;
      other = i;
    } else {
      continue;  // the edge does not meet P, or lies in it
    }
    const ls_vec3l pa = p[above], d = ls_subl(p[other], pa);
    for (int e = 0; e < 3; ++e)
      if ((beyond >> e) & 1)
        if (ls_dotl(d, ls_crossl(ls_subl(v[e], pa), ls_subl(v[(e + 1) % 3], pa))) <= 0) beyond &= ~(1 << e);
  }
  return beyond != 0;
}

// 1 iff the closed triangle and the closed shaft share a point (same answer as
// ls_triangle_overlaps_shaft on the same points).
LS_FN int ls_triangle_overlaps_shaft_pre(const ls_tri_sat* t, const ls_shaft_sat* s) {
  if (t->hi.x < s->lo.x || t->lo.x > s->hi.x || t->hi.y < s->lo.y || t->lo.y > s->hi.y || t->hi.z < s->lo.z ||
      t->lo.z > s->hi.z)
    return 0;
  ls_vec3l a = t->v[0], b = t->v[1], c = t->v[2];
  int in_a = 1, in_b = 1, in_c = 1;
  ls_i64 dist[3][LS_SHAFT_MAX_FACES];  // n . v - face_max of a, b, c: inside is <= 0
  for (int f = 0; f < s->nfaces; ++f) {
    ls_vec3l n = s->face_n[f];
    ls_i64 pa = ls_dotl(n, a), pb = ls_dotl(n, b), pc = ls_dotl(n, c);
    ls_i64 mx = s->face_max[f];
    if (pa > mx && pb > mx && pc > mx) return 0;
    ls_i64 mn = s->face_min[f];
    if (pa < mn && pb < mn && pc < mn) return 0;
    in_a &= pa <= mx;
    in_b &= pb <= mx;
    in_c &= pc <= mx;
    // n . v - face_max = n . (v - p0) for a shaft point p0 on the facet, below
    // 3 * 2^61 in magnitude by (P3); the operands are too, so the difference
    // is formed modulo 2^64 (unsigned, no overflow) and is exact.
    dist[0][f] = (ls_i64)((ls_u64)pa - (ls_u64)mx);
    dist[1][f] = (ls_i64)((ls_u64)pb - (ls_u64)mx);
    dist[2][f] = (ls_i64)((ls_u64)pc - (ls_u64)mx);
  }
  if (in_a | in_b | in_c) return 1;  // a vertex inside the shaft
  const ls_vec3l* p = s->pts;
  int np = s->npts;
  // The shaft's points against the triangle's plane: all strictly on one side
  // separates (the triangle's normal, case (ii)); points strictly on both
  // sides leave the slice test, which decides.
  if (!ls_is_zerol(t->n)) {
    ls_i64 side[8];
    const int cut = ls_plane_cuts_points(t->n, a, p, np, side);
    if (cut > 0) return !ls_triangle_edge_separates_slice(a, b, c, p, side, s->edge_pairs);
    if (cut < 0) return 0;
  }
  // Left: a degenerate triangle, or a plane that touches the shaft without
  // cutting it. A triangle edge that meets the shaft (the intersection of its
  // facet half-spaces): exact 1D clipping of the edge.
  for (int e = 0; e < 3; ++e)
    if (ls_segment_meets_planes(dist[e], dist[(e + 1) % 3], s->nfaces)) return 1;
  // The facet normals (the plane loop above) and the triangle's normal did
  // not separate; the edge-edge axes, case (iii), are the last candidates:
  // if none separates either, the two share a point.
  return !ls_edge_axes_separate(t, s);
}

#endif
