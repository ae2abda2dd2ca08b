// trace_methods.h: the trace methods on sorted shaft lists (thesis §3.3.2), for
// every backend.
//
//   closest          test every candidate of the shaft, keep the closest hit
//                    (exact on any sort order: the method of the unsorted line space);
//   first-candidate  test only the first candidate of the shaft;
//   first-nk         of n candidates test the first max(min_candidates, n / k),
//                    at most n (the thesis suggests min_candidates = 2);
//   first-hit        test the candidates in order and stop the ray at the first hit;
//   exact-early-out  (not the thesis') test the candidates of the depth-bound
//                    sort in order until none of the rest can be closer than
//                    the best hit so far (early_out.h): exact, like closest.
// "First" is in the order the ray walks the shaft: front to back reads the
// sorted list forwards; from the back, the projection sort has a list of its
// own (read forwards), the other sorts read the list backwards.
// Plane variant (first-candidate and first-nk): intersect the candidates'
// planes instead of the triangles; a plane hit counts from the voxel's entry
// on (not behind it), and a ray parallel to the plane misses it.
// Where the shaft lookup falls back to the voxel's list (near a patch border,
// linespace_layout.h) every method tests that list exactly (closest hit).
#ifndef LINESPACE_TRACE_METHODS_H
#define LINESPACE_TRACE_METHODS_H

#include "ray_triangle.h"

#define LS_TRACE_CLOSEST 0
#define LS_TRACE_FIRST_CANDIDATE 1
#define LS_TRACE_FIRST_NK 2
#define LS_TRACE_FIRST_HIT 3
#define LS_TRACE_EXACT_EARLY_OUT 4

typedef struct {
  ls_i32 method;          // LS_TRACE_*
  ls_i32 k;               // first-nk: test n / k
  ls_i32 min_candidates;  // first-nk: at least this many
  ls_i32 plane;           // 1: plane variant (first-candidate, first-nk)
} ls_trace_method;

// How many of a shaft's n candidates the method tests.
LS_FN ls_u32 ls_candidates_to_test(ls_trace_method m, ls_u32 n) {
  if (m.method == LS_TRACE_FIRST_CANDIDATE) return n < 1u ? n : 1u;
  if (m.method == LS_TRACE_FIRST_NK) {
    ls_u32 count = n / (ls_u32)m.k;
    ls_u32 at_least = m.min_candidates < 1 ? 1u : (ls_u32)m.min_candidates;
    count = count < at_least ? at_least : count;
    return count < n ? count : n;
  }
  return n;
}

// Does the method return the closest hit, exactly?
LS_FN int ls_is_exact_method(ls_trace_method m) {
  return m.method == LS_TRACE_CLOSEST || m.method == LS_TRACE_EXACT_EARLY_OUT;
}

// Does the method intersect planes instead of triangles?
LS_FN int ls_uses_planes(ls_trace_method m) {
  return m.plane && (m.method == LS_TRACE_FIRST_CANDIDATE || m.method == LS_TRACE_FIRST_NK);
}

// The plane variant: where the ray meets the plane of triangle (a, b, c), if
// that is within [max(ray.tmin, t_from), ray.tmax].
LS_FN int ls_intersect_plane(ls_ray ray, ls_vec3f a, ls_vec3f b, ls_vec3f c, float t_from, float* t_hit) {
  ls_vec3f n = ls_cross(ls_sub(b, a), ls_sub(c, a));
  float denominator = ls_dot(n, ray.d);
  if (denominator == 0.0f) return 0;
  float t = ls_dot(n, ls_sub(a, ray.o)) / denominator;
  float lowest = t_from > ray.tmin ? t_from : ray.tmin;
  if (!(t >= lowest && t <= ray.tmax)) return 0;
  *t_hit = t;
  return 1;
}

#endif
