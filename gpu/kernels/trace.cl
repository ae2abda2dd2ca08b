#pragma OPENCL FP_CONTRACT OFF
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
// trace.cl: thesis §3.3.1 and §3.3.2, tracing the voxel grid and the line
// space, one work-item per pixel (or per ray); mirrors common/frame.cpp
// (primary ray, shading, one shadow ray per light facing the surface, 8-bit
// output) with reference/trace_grid.cpp and reference/trace_linespace.cpp as
// the tracers, including the trace methods of common/trace_methods.h on the
// sorted lists (closest, first-candidate, first-nk, first-hit, the plane
// variant) for primary and shadow rays.
// Everything a pixel computes is a common/ portable function, called in the
// same order with the same float operations as on the host: the DDA
// (dda.h), the shaft choice (linespace_layout.h), the watertight
// ray-triangle test (ray_triangle.h; its double fallback needs cl_khr_fp64),
// the plane test and candidate counts (trace_methods.h), the tie rule (the
// lower primitive id wins at equal t, common/tracer.h) and shading
// (shading.h). The primary rays are made on the host (common/camera_rays.cpp)
// and uploaded.
//
// Buffers: rays 8 floats each (o, d, tmin, tmax, as ls_ray); triangles 9
// floats each (grid space); albedo 3 floats per triangle; lights 6 floats each
// (grid-space position, colour). `structure` is 0 for the grid, 1 for the line
// space (whose buffers the grid ignores). For the line space, lsCandList is
// the unsorted list when `sorted` is 0, else the sorted list (SortedLineSpace,
// reference/sort_candidates.h), and lsCandListBack the projection sort's back
// list when `has_back` is 1. method, k, min_candidates, plane: ls_trace_method.
// `layout` LS_LAYOUT_COMPACT (common/compact_layout.h): offset_LS and lsCompact
// hold the compact records of the lists the method reads (sorted when `sorted`
// is 1), offset_LSBack and lsCompactBack the projection sort's back lists
// (has_back); lineSpaces, offset_LSCandList, lsCandList and lsCandListBack are
// then unused.
#include "compact_layout.h"
#include "dda.h"
#include "linespace_layout.h"
#include "ray_triangle.h"
#include "shading.h"
#include "trace_methods.h"

typedef struct {
  float t;
  uint primitive;
} ls_hit;

// Per-ray counters as common/tracer.h's TraceCounters (summed on the host).
typedef struct {
  uint rays, triangle_tests, shaft_lookups, shaft_fallbacks;
} ls_counts;

typedef struct {
  ls_grid g;
  int structure;
  __global const uint* offset_VoxelCandList;
  __global const uint* voxelCandList;
  __global const uint* offset_LS;
  __global const uint* lineSpaces;
  __global const uint* offset_LSCandList;
  __global const uint* lsCandList;
  int shafts;
  __global const float* triangles;
  int sorted;
  __global const uint* lsCandListBack;
  int has_back;
  ls_trace_method method;
  int layout;
  __global const uchar* lsCompact;
  __global const uint* offset_LSBack;
  __global const uchar* lsCompactBack;
} ls_structure;

// common/tracer.h: closer()
int ls_closer(float t, uint primitive, ls_hit best) {
  return t < best.t || (t == best.t && primitive < best.primitive);
}

// The candidates a ray tests in the walk's current voxel, in the order it
// walks them: list[first], list[first + step], ... (count of them); exact: the
// voxel's whole list or the exact method (closest hit on triangles). The
// entries are triangle ids in `list`, or (is_compact) local indices of a
// compact list, looked up in the voxel's list.
// (reference/trace_linespace.h: LineSpaceTracer::Selection)
typedef struct {
  __global const uint* list;
  int is_compact;
  __global const uchar* compact;
  ls_compact_list compact_list;
  __global const uint* voxel_list;
  long first, step;
  uint count;
  int exact;
} ls_selection;

// Triangle i of the selection (LineSpaceTracer::Selection::triangle).
uint ls_selection_triangle(const ls_selection* sel, uint i) {
  const long at = sel->first + sel->step * (long)i;
  if (!sel->is_compact) return sel->list[at];
  return ls_compact_candidate(sel->compact, sel->compact_list, (uint)at, sel->voxel_list);
}

// Select voxel v's whole list, exactly.
void ls_select_voxel_list(const ls_structure* S, uint v, ls_selection* sel) {
  sel->list = S->voxelCandList;
  sel->first = S->offset_VoxelCandList[v];
  sel->count = S->offset_VoxelCandList[v + 1] - S->offset_VoxelCandList[v];
  sel->exact = 1;
}

// Shaft `shaft` of voxel v in the compact layout, walked from the front or
// the back (reference/trace_linespace.cpp: LineSpaceTracer::compact_shaft).
void ls_select_compact_shaft(const ls_structure* S, uint v, ls_i32 shaft, int front_to_back, ls_selection* sel) {
  // From the back, the projection sort has lists of its own.
  const int back_lists = !front_to_back && S->has_back;
  sel->is_compact = 1;
  sel->compact = back_lists ? S->lsCompactBack : S->lsCompact;
  const uint record = back_lists ? S->offset_LSBack[v] : S->offset_LS[v];
  const uint first = S->offset_VoxelCandList[v];
  sel->compact_list =
      ls_compact_shaft_list(sel->compact, record, shaft, S->shafts, S->offset_VoxelCandList[v + 1] - first);
  sel->voxel_list = S->voxelCandList + first;
  sel->count = ls_candidates_to_test(S->method, sel->compact_list.count);
  sel->exact = !S->sorted && S->method.method == LS_TRACE_CLOSEST;
  sel->first = 0;
  // A sorted list walked from the back without lists of its own: backwards.
  if (S->sorted && !front_to_back && !back_lists) {
    sel->first = (long)sel->compact_list.count - 1;
    sel->step = -1;
  }
}

// 0 when the voxel is skipped (line space: an empty voxel); else the selection
// (reference/trace_grid.cpp; reference/trace_linespace.cpp:
// LineSpaceTracer::select).
int ls_voxel_candidates(const ls_structure* S, ls_ray ray, const ls_dda* walk, ls_selection* sel, ls_counts* c) {
  const uint v = (uint)ls_dda_voxel(S->g, walk);
  sel->step = 1;
  sel->is_compact = 0;
  if (S->structure == 0) {
    ls_select_voxel_list(S, v, sel);
    return 1;
  }
  if (S->offset_LS[v] == LS_NO_LINESPACE) return 0;
  if (S->offset_LS[v] == LS_VOXEL_LIST) {
    // A voxel left without a line space: its whole list, exactly.
    ls_select_voxel_list(S, v, sel);
    return 1;
  }
  ++c->shaft_lookups;
  ls_shaft_choice choice = ls_choose_shaft(S->g, ray, walk->cell[0], walk->cell[1], walk->cell[2]);
  if (choice.shaft < 0) {
    // Near a patch border: the voxel's whole list, exactly.
    ++c->shaft_fallbacks;
    ls_select_voxel_list(S, v, sel);
    return 1;
  }
  if (S->layout == LS_LAYOUT_COMPACT) {
    ls_select_compact_shaft(S, v, choice.shaft, choice.front_to_back, sel);
    return 1;
  }
  uint begin, end;
  ls_shaft_range(S->offset_LS, S->lineSpaces, S->offset_LSCandList, v, choice.shaft, S->shafts, &begin, &end);
  sel->count = ls_candidates_to_test(S->method, end - begin);
  sel->list = S->lsCandList;
  sel->first = begin;
  sel->exact = 0;
  if (!S->sorted) {
    sel->exact = S->method.method == LS_TRACE_CLOSEST;
    return 1;
  }
  // Walked from the front: the sorted list forwards. From the back: the
  // projection sort's back list forwards, or the sorted list backwards.
  if (choice.front_to_back) return 1;
  if (S->has_back) {
    sel->list = S->lsCandListBack;
    return 1;
  }
  sel->first = (long)end - 1;
  sel->step = -1;
  return 1;
}

ls_vec3f ls_load_vec3f(__global const float* p) { return ls_v3f(p[0], p[1], p[2]); }

// reference/trace_linespace.cpp: LineSpaceTracer::hit_candidate (the grid
// tracer's selections are exact: always the triangle).
int ls_hit_candidate(const ls_structure* S, ls_ray ray, ls_ray_shear shear, const ls_dda* walk,
                     const ls_selection* sel, uint tri, float* t) {
  __global const float* p = S->triangles + 9 * (size_t)tri;
  if (!sel->exact && ls_uses_planes(S->method))
    return ls_intersect_plane(ray, ls_load_vec3f(p), ls_load_vec3f(p + 3), ls_load_vec3f(p + 6), walk->t_enter, t);
  return ls_intersect_triangle(ray, shear, ls_load_vec3f(p), ls_load_vec3f(p + 3), ls_load_vec3f(p + 6), t);
}

// Closest hit, or the trace method's hit (reference/trace_grid.cpp and
// trace_linespace.cpp: closest_hit).
ls_hit ls_trace_closest(const ls_structure* S, ls_ray ray, ls_counts* c) {
  ++c->rays;
  ls_hit best;
  best.t = LS_FLOAT_INF;
  best.primitive = LS_NO_HIT;
  ls_dda walk;
  if (!ls_dda_begin(S->g, ray, &walk)) return best;
  const ls_ray_shear shear = ls_make_shear(ray.d);
  const int stop_at_first_hit = S->structure == 1 && S->method.method == LS_TRACE_FIRST_HIT;
  do {
    ls_selection sel;
    if (!ls_voxel_candidates(S, ray, &walk, &sel, c)) continue;
    for (uint i = 0; i < sel.count; ++i) {
      const uint tri = ls_selection_triangle(&sel, i);
      float t;
      ++c->triangle_tests;
      if (!ls_hit_candidate(S, ray, shear, &walk, &sel, tri, &t)) continue;
      if (stop_at_first_hit && !sel.exact) {
        best.t = t;
        best.primitive = tri;
        return best;
      }
      if (ls_closer(t, tri, best)) {
        best.t = t;
        best.primitive = tri;
      }
    }
    // A hit inside this voxel's interval cannot be beaten by a later voxel.
    if (best.t <= walk.t_exit) break;
  } while (ls_dda_next(S->g, ray, &walk));
  return best;
}

// Any hit (reference/trace_grid.cpp and trace_linespace.cpp: occluded).
int ls_trace_occluded(const ls_structure* S, ls_ray ray, ls_counts* c) {
  ++c->rays;
  ls_dda walk;
  if (!ls_dda_begin(S->g, ray, &walk)) return 0;
  const ls_ray_shear shear = ls_make_shear(ray.d);
  do {
    ls_selection sel;
    if (!ls_voxel_candidates(S, ray, &walk, &sel, c)) continue;
    for (uint i = 0; i < sel.count; ++i) {
      float t;
      ++c->triangle_tests;
      if (ls_hit_candidate(S, ray, shear, &walk, &sel, ls_selection_triangle(&sel, i), &t)) return 1;
    }
  } while (ls_dda_next(S->g, ray, &walk));
  return 0;
}

ls_ray ls_load_ray(__global const float* r) {
  ls_ray ray;
  ray.o = ls_v3f(r[0], r[1], r[2]);
  ray.d = ls_v3f(r[3], r[4], r[5]);
  ray.tmin = r[6];
  ray.tmax = r[7];
  return ray;
}

#define LS_STRUCTURE_ARGS                                                                                    \
  int rx, int ry, int rz, int voxel_units, int patches, int structure,                                       \
      __global const uint *offset_VoxelCandList, __global const uint *voxelCandList,                         \
      __global const uint *offset_LS, __global const uint *lineSpaces, __global const uint *offset_LSCandList, \
      __global const uint *lsCandList, int shafts, __global const float *triangles, int sorted,                \
      __global const uint *lsCandListBack, int has_back, int method, int method_k, int min_candidates, int plane, \
      int layout, __global const uchar *lsCompact, __global const uint *offset_LSBack,                         \
      __global const uchar *lsCompactBack

ls_structure ls_make_structure(int rx, int ry, int rz, int voxel_units, int patches, int structure,
                               __global const uint* offset_VoxelCandList, __global const uint* voxelCandList,
                               __global const uint* offset_LS, __global const uint* lineSpaces,
                               __global const uint* offset_LSCandList, __global const uint* lsCandList, int shafts,
                               __global const float* triangles, int sorted, __global const uint* lsCandListBack,
                               int has_back, int method, int method_k, int min_candidates, int plane, int layout,
                               __global const uchar* lsCompact, __global const uint* offset_LSBack,
                               __global const uchar* lsCompactBack) {
  ls_structure S;
  S.g.res[0] = rx;
  S.g.res[1] = ry;
  S.g.res[2] = rz;
  S.g.voxel_units = voxel_units;
  S.g.patches = patches;
  S.structure = structure;
  S.offset_VoxelCandList = offset_VoxelCandList;
  S.voxelCandList = voxelCandList;
  S.offset_LS = offset_LS;
  S.lineSpaces = lineSpaces;
  S.offset_LSCandList = offset_LSCandList;
  S.lsCandList = lsCandList;
  S.shafts = shafts;
  S.triangles = triangles;
  S.sorted = sorted;
  S.lsCandListBack = lsCandListBack;
  S.has_back = has_back;
  S.method.method = method;
  S.method.k = method_k;
  S.method.min_candidates = min_candidates;
  S.method.plane = plane;
  S.layout = layout;
  S.lsCompact = lsCompact;
  S.offset_LSBack = offset_LSBack;
  S.lsCompactBack = lsCompactBack;
  return S;
}

#define LS_MAKE_STRUCTURE()                                                                                    \
  ls_make_structure(rx, ry, rz, voxel_units, patches, structure, offset_VoxelCandList, voxelCandList, offset_LS, \
                    lineSpaces, offset_LSCandList, lsCandList, shafts, triangles, sorted, lsCandListBack, has_back,  \
                    method, method_k, min_candidates, plane, layout, lsCompact, offset_LSBack, lsCompactBack)

// One pixel of the frame (common/frame.cpp: render_frame's loop body).
__kernel void render_pixels(LS_STRUCTURE_ARGS, uint pixel_count, __global const float* rays,
                            __global const float* albedo, __global const float* lights, uint light_count,
                            __constant ls_shading* shading, __global uchar* rgb, __global uint* ids,
                            __global float* depth, __global uint* lit_lights, __global uint* counters) {
  const uint p = (uint)get_global_id(0);
  if (p >= pixel_count) return;
  const ls_structure S = LS_MAKE_STRUCTURE();
  ls_counts c;
  c.rays = c.triangle_tests = c.shaft_lookups = c.shaft_fallbacks = 0;

  // Trace the primary ray.
  const ls_ray ray = ls_load_ray(rays + 8 * (size_t)p);
  const ls_hit hit = ls_trace_closest(&S, ray, &c);
  ls_vec3f color = shading->background;
  uint id = LS_NO_HIT, lit = 0;
  float t_hit = LS_FLOAT_INF;
  if (hit.primitive != LS_NO_HIT) {
    // Shade: one shadow ray per light that faces the surface.
    __global const float* v = triangles + 9 * (size_t)hit.primitive;
    const ls_surface surface =
        ls_surface_at(ls_load_vec3f(v), ls_load_vec3f(v + 3), ls_load_vec3f(v + 6), ray.o, ray.d, hit.t, shading);
    ls_vec3f light_sum = ls_v3f(0, 0, 0);
    for (uint i = 0; i < light_count; ++i) {
      ls_light light;
      light.position = ls_load_vec3f(lights + 6 * i);
      light.color = ls_load_vec3f(lights + 6 * i + 3);
      ls_ray shadow;
      const float factor = ls_light_factor(surface, light, shading, &shadow);
      if (factor == 0.0f) continue;
      if (ls_trace_occluded(&S, shadow, &c)) continue;
      lit |= 1u << i;
      light_sum = ls_add(light_sum, ls_scale(light.color, factor));
    }
    color = ls_shade_color(ls_load_vec3f(albedo + 3 * (size_t)hit.primitive), light_sum, shading);
    id = hit.primitive;
    t_hit = hit.t;
  }
  rgb[3 * (size_t)p + 0] = (uchar)ls_to_8bit(color.x);
  rgb[3 * (size_t)p + 1] = (uchar)ls_to_8bit(color.y);
  rgb[3 * (size_t)p + 2] = (uchar)ls_to_8bit(color.z);
  ids[p] = id;
  depth[p] = t_hit;
  lit_lights[p] = lit;
  counters[4 * (size_t)p + 0] = c.rays;
  counters[4 * (size_t)p + 1] = c.triangle_tests;
  counters[4 * (size_t)p + 2] = c.shaft_lookups;
  counters[4 * (size_t)p + 3] = c.shaft_fallbacks;
}

// Single rays (the Tracer interface): occluded == 0 the closest hit (t and
// primitive), occluded == 1 whether anything blocks the ray (primitive 1 or 0).
__kernel void trace_rays(LS_STRUCTURE_ARGS, uint ray_count, __global const float* rays, int occluded,
                         __global float* t_out, __global uint* primitive_out, __global uint* counters) {
  const uint r = (uint)get_global_id(0);
  if (r >= ray_count) return;
  const ls_structure S = LS_MAKE_STRUCTURE();
  ls_counts c;
  c.rays = c.triangle_tests = c.shaft_lookups = c.shaft_fallbacks = 0;
  const ls_ray ray = ls_load_ray(rays + 8 * (size_t)r);
  if (occluded) {
    primitive_out[r] = (uint)ls_trace_occluded(&S, ray, &c);
    t_out[r] = 0.0f;
  } else {
    const ls_hit hit = ls_trace_closest(&S, ray, &c);
    primitive_out[r] = hit.primitive;
    t_out[r] = hit.t;
  }
  counters[4 * (size_t)r + 0] = c.rays;
  counters[4 * (size_t)r + 1] = c.triangle_tests;
  counters[4 * (size_t)r + 2] = c.shaft_lookups;
  counters[4 * (size_t)r + 3] = c.shaft_fallbacks;
}

// Layout check: the host uploads ls_shading as bytes and ls_ray as 8 floats.
__kernel void layout_sizes(__global uint* out) {
  out[0] = (uint)sizeof(ls_shading);
  out[1] = (uint)sizeof(ls_ray);
}
