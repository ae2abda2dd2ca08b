// early_out.h: the exact early-out trace (`--trace exact-early-out`, not in the
// thesis: its conclusion was that no method on sorted lists gains speed
// without losing accuracy), one definition for every backend: the sort
// (reference/sort_candidates.cpp, gpu/kernels/sort_candidates.cl) and the walk
// (common/portable/trace_walk.h) include it.
//
// Portable: the common subset of C++17 and OpenCL C 1.2 (see portable.h); the
// key and the always-test rule in double (OpenCL: cl_khr_fp64), the stop rule
// in float. Design, argument and measurements: docs/early_out.md.
//
// DEPTH FUNCTION. A shaft joins patch a on face fa and patch b on face fb > fa
// (shaft_index.h). For a ray that enters the voxel through fa and leaves it
// through fb,
//     g(X) = dot(w, X),   w = inward(fa) + outward(fb),
// with inward(f) = +e_axis for a low face, -e_axis for a high one, and
// outward(f) = -inward(f), never decreases along the ray: dot(inward(fa), d) >= 0
// because the ray enters through fa, dot(outward(fb), d) >= 0 because it
// leaves through fb. Opposite faces give w = 2 e_axis, adjacent faces
// w = +-e_axis(fa) +- e_axis(fb). A ray that walks the shaft from the back
// (entering through fb) uses -w. Only the faces matter, not the patches.
//
// KEY. A triangle's key is its lowest value of g, K = min over its three
// vertices of g: every point of the triangle has g >= K. Vertices are lattice
// points (integers below 2^21), so K is an integer below 2^23 in magnitude,
// exact in int64, double and float alike: the sort's key and the walk's
// recomputation from the float vertices are the same number (the sort takes
// the vertices relative to the voxel's lower corner, the walk absolute ones:
// a constant shift per voxel that changes no order).
//
// ALWAYS TESTED. A triangle the float triangle test could report far from the
// triangle itself is keyed LS_EARLY_OUT_FIRST (sorted before every other
// candidate, never a reason to stop): one with no area, a sliver (longest edge
// L, area A: L^2 / (2 A) > 16), or one whose plane is within an angle of
// asin(1/8) of some direction of the shaft (or parallel to one), so that the
// ray could graze it. ls_early_out_always_test decides it in double from the
// vertices and the shaft's corners, both relative to the voxel's lower corner;
// sort and walk call it with the same numbers, so they agree bit for bit.
//
// STOP RULE. A ray walks a shaft's list (front list for w, back list for -w,
// sorted by ascending K, equal keys by triangle index). With a best hit at
// t_best so far, it stops testing the shaft when the next candidate is not
// always tested and
//     g(o + t_best d) + margin < K_next,   margin = 2^-9 |w|_1 R,
// R = max |o_i| + the grid's largest lattice extent (bounds every coordinate
// of a vertex or hit relative to the origin). Every remaining candidate c has
// K_c >= K_next. A hit the triangle test reports for c lies where the ray
// meets c's plane, within the test's float error of the triangle; for the
// triangles not always tested that error is below 2^-9 R by the bound of
// docs/early_out.md, so g there exceeds g(o + t_best d): the hit lies beyond
// t_best and cannot change the closest hit (ties included: equal t gives equal
// g). So the walk returns exactly what `closest` returns.
#ifndef LINESPACE_EARLY_OUT_H
#define LINESPACE_EARLY_OUT_H

#include "grid_layout.h"
#include "portable.h"
#include "ray_triangle.h"
#include "shaft_index.h"
#include "sort_keys.h"

// The key of an always-tested candidate: below every real key (|K| < 2^23).
#define LS_EARLY_OUT_FIRST (-1.0e30)
// Slivers: L^2 / (2 A) above this; grazing: sin of the angle below 1 / LS_EARLY_OUT_GRAZE.
#define LS_EARLY_OUT_ASPECT 16.0
#define LS_EARLY_OUT_GRAZE 8.0
// The stop rule's margin per unit of |w|_1 R (see above).
#define LS_EARLY_OUT_MARGIN (1.0f / 512.0f)

// inward(f): the unit normal of face f pointing into the voxel.
LS_FN ls_vec3l ls_early_out_inward(ls_i32 face) {
  const ls_i64 sign = ls_face_side(face) ? -1 : 1;
  const ls_i32 axis = ls_face_axis(face);
  return ls_v3l(axis == 0 ? sign : 0, axis == 1 ? sign : 0, axis == 2 ? sign : 0);
}

// w of the shaft, for the ray walking it from the front (patch a to patch b).
LS_FN ls_vec3l ls_early_out_direction(ls_i32 shaft, ls_i32 n) {
  ls_i32 pa, pb;
  ls_shaft_patches(shaft, n, &pa, &pb);
  return ls_subl(ls_early_out_inward(ls_patch_face(pa, n)), ls_early_out_inward(ls_patch_face(pb, n)));
}

// K: the least g = dot(w, v) over the triangle's vertices.
LS_FN double ls_early_out_key(ls_vec3l w, ls_sort_vec3d a, ls_sort_vec3d b, ls_sort_vec3d c) {
  const ls_sort_vec3d wd = ls_sort_from_l(w);
  double k = ls_sort_dot(wd, a), kb = ls_sort_dot(wd, b), kc = ls_sort_dot(wd, c);
  k = kb < k ? kb : k;
  return kc < k ? kc : k;
}

// Is triangle (a, b, c) tested whatever the stop rule says (see the top of the
// file)? Vertices and the shaft's 8 corners (ls_shaft_vertices at the origin)
// relative to the voxel's lower corner.
LS_FN int ls_early_out_always_test(ls_sort_vec3d a, ls_sort_vec3d b, ls_sort_vec3d c, const ls_vec3l* corners) {
  // No area, or a sliver.
  const ls_sort_vec3d e1 = ls_sort_sub(b, a), e2 = ls_sort_sub(c, a), e3 = ls_sort_sub(c, b);
  const ls_sort_vec3d n = ls_sort_v3d(e1.y * e2.z - e1.z * e2.y, e1.z * e2.x - e1.x * e2.z, e1.x * e2.y - e1.y * e2.x);
  const double nn = ls_sort_dot(n, n);
  if (nn == 0.0) return 1;
  double longest = ls_sort_dot(e1, e1), l2 = ls_sort_dot(e2, e2), l3 = ls_sort_dot(e3, e3);
  longest = l2 > longest ? l2 : longest;
  longest = l3 > longest ? l3 : longest;
  // L^2 / |n| > aspect  <=>  L^4 > aspect^2 |n|^2  (|n| = 2 A).
  if (longest * longest > (LS_EARLY_OUT_ASPECT * LS_EARLY_OUT_ASPECT) * nn) return 1;
  // The shaft's directions are the cone of the corner differences B_k - F_j;
  // n . d keeps one sign on the cone, with |n . d| >= |n| |d| / graze, when it
  // does so at every nonzero corner difference.
  int positive = 0, negative = 0;
  for (int j = 0; j < 4; ++j) {
    for (int k = 4; k < 8; ++k) {
      const ls_sort_vec3d d = ls_sort_from_l(ls_subl(corners[k], corners[j]));
      const double dd = ls_sort_dot(d, d);
      if (dd == 0.0) continue;
      const double nd = ls_sort_dot(n, d);
      positive |= nd > 0.0;
      negative |= nd < 0.0;
      if (nd * nd * (LS_EARLY_OUT_GRAZE * LS_EARLY_OUT_GRAZE) < nn * dd) return 1;
    }
  }
  return positive && negative;
}

// The sort's front and back keys of triangle (a, b, c) (lattice points
// relative to the voxel's lower corner) in shaft `shaft` of N = n patches.
LS_FN void ls_early_out_keys(ls_i32 shaft, ls_i32 n, ls_i64 units, ls_vec3l a, ls_vec3l b, ls_vec3l c,
                             double* front, double* back) {
  ls_vec3l corners[8];
  ls_shaft_vertices(shaft, n, units, ls_v3l(0, 0, 0), corners);
  const ls_sort_vec3d da = ls_sort_from_l(a), db = ls_sort_from_l(b), dc = ls_sort_from_l(c);
  if (ls_early_out_always_test(da, db, dc, corners)) {
    *front = LS_EARLY_OUT_FIRST;
    *back = LS_EARLY_OUT_FIRST;
    return;
  }
  const ls_vec3l w = ls_early_out_direction(shaft, n);
  *front = ls_early_out_key(w, da, db, dc);
  *back = ls_early_out_key(ls_v3l(-w.x, -w.y, -w.z), da, db, dc);
}

// What the walk needs to apply the stop rule in one shaft.
typedef struct {
  ls_vec3f w;       // the ray's w (-w from the back), as float (exact)
  float g_origin;   // dot(w, o)
  float g_slope;    // dot(w, d) >= 0
  float margin;     // LS_EARLY_OUT_MARGIN |w|_1 R
  ls_i32 shaft, n;  // for the always-test rule
  ls_i64 units;
  ls_vec3f lo;      // the voxel's lower corner
} ls_early_out_shaft;

// R of a ray (see the top of the file).
LS_FN float ls_early_out_reach(ls_grid g, ls_ray ray) {
  float r = ls_fabsf(ray.o.x);
  r = ls_fabsf(ray.o.y) > r ? ls_fabsf(ray.o.y) : r;
  r = ls_fabsf(ray.o.z) > r ? ls_fabsf(ray.o.z) : r;
  ls_i32 extent = g.res[0] > g.res[1] ? g.res[0] : g.res[1];
  extent = g.res[2] > extent ? g.res[2] : extent;
  return r + (float)extent * (float)g.voxel_units;
}

// Set up the stop rule for the ray in shaft `shaft` of the voxel with lower
// corner lo.
LS_FN ls_early_out_shaft ls_early_out_begin(ls_ray ray, ls_i32 shaft, ls_i32 front_to_back, ls_grid g, ls_vec3f lo) {
  ls_early_out_shaft e;
  ls_vec3l w = ls_early_out_direction(shaft, g.patches);
  if (!front_to_back) w = ls_v3l(-w.x, -w.y, -w.z);
  e.w = ls_v3f((float)w.x, (float)w.y, (float)w.z);
  e.g_origin = ls_dot(e.w, ray.o);
  e.g_slope = ls_dot(e.w, ray.d);
  const ls_i64 w1 = (w.x < 0 ? -w.x : w.x) + (w.y < 0 ? -w.y : w.y) + (w.z < 0 ? -w.z : w.z);
  e.margin = LS_EARLY_OUT_MARGIN * (float)w1 * ls_early_out_reach(g, ray);
  e.shaft = shaft;
  e.n = g.patches;
  e.units = g.voxel_units;
  e.lo = lo;
  return e;
}

// The stop rule: may the ray stop testing this shaft at the candidate with
// vertices (a, b, c), its best hit so far at t_best?
LS_FN int ls_early_out_stop(const ls_early_out_shaft* e, float t_best, ls_vec3f a, ls_vec3f b, ls_vec3f c) {
  float key = ls_dot(e->w, a), kb = ls_dot(e->w, b), kc = ls_dot(e->w, c);
  key = kb < key ? kb : key;
  key = kc < key ? kc : key;
  const float g_best = e->g_origin + t_best * e->g_slope;
  if (!(g_best + e->margin < key)) return 0;
  // The rule holds for this candidate's key; it may stop only where the
  // candidate is not one of the always-tested ones (which come first).
  ls_vec3l corners[8];
  ls_shaft_vertices(e->shaft, e->n, e->units, ls_v3l(0, 0, 0), corners);
  const ls_sort_vec3d da = ls_sort_v3d((double)(a.x - e->lo.x), (double)(a.y - e->lo.y), (double)(a.z - e->lo.z));
  const ls_sort_vec3d db = ls_sort_v3d((double)(b.x - e->lo.x), (double)(b.y - e->lo.y), (double)(b.z - e->lo.z));
  const ls_sort_vec3d dc = ls_sort_v3d((double)(c.x - e->lo.x), (double)(c.y - e->lo.y), (double)(c.z - e->lo.z));
  return !ls_early_out_always_test(da, db, dc, corners);
}

#endif
