// trace_walk.h: thesis §3.3.1 and §3.3.2, the walk of one ray through the
// voxel grid or the line space, written once for every backend: the reference
// tracers (reference/trace_grid.cpp, reference/trace_linespace.cpp) and the
// OpenCL kernels (gpu/kernels/trace.cl) call these functions.
//
// The ray walks the grid voxel by voxel (3D-DDA, dda.h). In each voxel it
// tests a selection of candidates:
//   - the grid: the voxel's whole list;
//   - the line space: the list of the shaft its line passes through
//     (ls_choose_shaft_between, linespace_layout.h), in either layout (thesis or
//     compact, compact_layout.h); the voxel's whole list where the shaft is
//     not certain (near a patch border) or where the build left the voxel
//     without a line space (LS_VOXEL_LIST); nothing in an empty voxel.
// The trace method (trace_methods.h) decides how much of a sorted shaft list
// is tested, and whether the first hit ends the ray.
//
// Closest hit: a candidate can be hit beyond the voxel being walked (it
// reaches into later voxels). Such a hit is real, so it is kept as the best so
// far, but the walk stops only once the best hit lies within the current
// voxel's interval (t <= t_exit): no later voxel can then hold a closer one.
// Among hits at the same distance the lower primitive index wins, so the
// answer does not depend on the order the candidates are tested in.
#ifndef LINESPACE_TRACE_WALK_H
#define LINESPACE_TRACE_WALK_H

#include "compact_layout.h"
#include "dda.h"
#include "early_out.h"
#include "empty_space.h"
#include "linespace_layout.h"
#include "ray_triangle.h"
#include "trace_methods.h"

#define LS_STRUCTURE_GRID 0
#define LS_STRUCTURE_LINE_SPACE 1

// The buffers one walk reads. The grid reads the first group only. The line
// space reads offset_LS and, in the thesis layout, lineSpaces,
// offset_LSCandList and lsCandList (the sorted list when `sorted`) with
// lsCandListBack (the projection sort's back list, when `has_back`); in the
// compact layout lsCompact, with offset_LSBack and lsCompactBack for the back
// lists.
typedef struct {
  ls_grid g;
  ls_i32 structure;  // LS_STRUCTURE_*
  LS_GLOBAL const ls_u32* offset_VoxelCandList;
  LS_GLOBAL const ls_u32* voxelCandList;
  LS_GLOBAL const ls_u8* emptyDistance;  // per voxel (empty_space.h); may be null
  LS_GLOBAL const float* triangles;  // 9 floats per triangle (grid space)
  ls_i32 shafts;                     // 15 N^4
  ls_i32 layout;                     // LS_LAYOUT_*
  LS_GLOBAL const ls_u32* offset_LS;
  LS_GLOBAL const ls_u32* lineSpaces;
  LS_GLOBAL const ls_u32* offset_LSCandList;
  LS_GLOBAL const ls_u32* lsCandList;
  LS_GLOBAL const ls_u32* lsCandListBack;
  LS_GLOBAL const ls_u8* lsCompact;
  LS_GLOBAL const ls_u32* offset_LSBack;
  LS_GLOBAL const ls_u8* lsCompactBack;
  ls_i32 sorted;    // the lists are a sort's (read from the back when walked so)
  ls_i32 has_back;  // the projection sort's back lists exist
  ls_trace_method method;
} ls_structure;

typedef struct {
  float t;
  ls_u32 primitive;
} ls_hit;

// Per-ray counters (summed by the caller: common/tracer.h's TraceCounters).
typedef struct {
  ls_u32 rays, triangle_tests, shaft_lookups, shaft_fallbacks;
} ls_counts;

// The tie rule: is a hit at (t, primitive) closer than `best`?
LS_FN int ls_closer(float t, ls_u32 primitive, ls_hit best) {
  return t < best.t || (t == best.t && primitive < best.primitive);
}

// The candidates a ray tests in the walk's current voxel, in the order it
// walks them: entries first, first + step, ... (count of them), triangle ids
// in `list`, or (is_compact) local indices of a compact list looked up in the
// voxel's list. exact: the voxel's whole list or an exact method (closest
// hit on triangles, whatever the trace method). early_out: the exact
// early-out's stop rule applies to this shaft (early_out.h).
typedef struct {
  LS_GLOBAL const ls_u32* list;
  ls_i32 is_compact;
  LS_GLOBAL const ls_u8* compact;
  ls_compact_list compact_list;
  LS_GLOBAL const ls_u32* voxel_list;
  ls_i64 first, step;
  ls_u32 count;
  ls_i32 exact;
  ls_i32 early_out;
  ls_early_out_shaft stop;
} ls_selection;

// Triangle i of the selection.
LS_HOT_FN ls_u32 ls_selection_triangle(const ls_selection* sel, ls_u32 i) {
  const ls_i64 at = sel->first + sel->step * (ls_i64)i;
  if (!sel->is_compact) return sel->list[at];
  return ls_compact_candidate(sel->compact, sel->compact_list, (ls_u32)at, sel->voxel_list);
}

// Select voxel v's whole list, exactly.
LS_HOT_FN void ls_select_voxel_list(const ls_structure* S, ls_u32 v, ls_selection* sel) {
  sel->list = S->voxelCandList;
  sel->first = S->offset_VoxelCandList[v];
  sel->count = S->offset_VoxelCandList[v + 1] - S->offset_VoxelCandList[v];
  sel->exact = 1;
}

// Select shaft `shaft` of voxel v in the compact layout, walked from the
// front or the back.
LS_FN void ls_select_compact_shaft(const ls_structure* S, ls_u32 v, ls_i32 shaft, ls_i32 front_to_back,
                                   ls_selection* sel) {
  // From the back, the projection sort has lists of its own.
  const ls_i32 back_lists = !front_to_back && S->has_back;
  sel->is_compact = 1;
  sel->compact = back_lists ? S->lsCompactBack : S->lsCompact;
  const ls_u32 record = back_lists ? S->offset_LSBack[v] : S->offset_LS[v];
  const ls_u32 first = S->offset_VoxelCandList[v];
  sel->compact_list =
      ls_compact_shaft_list(sel->compact, record, shaft, S->shafts, S->offset_VoxelCandList[v + 1] - first);
  sel->voxel_list = S->voxelCandList + first;
  sel->count = ls_candidates_to_test(S->method, sel->compact_list.count);
  sel->exact = ls_is_exact_method(S->method);
  sel->first = 0;
  // A sorted list walked from the back without lists of its own: backwards.
  if (S->sorted && !front_to_back && !back_lists) {
    sel->first = (ls_i64)sel->compact_list.count - 1;
    sel->step = -1;
  }
}

// Select shaft `shaft` of voxel v in the thesis layout.
LS_FN void ls_select_thesis_shaft(const ls_structure* S, ls_u32 v, ls_i32 shaft, ls_i32 front_to_back,
                                  ls_selection* sel) {
  ls_u32 begin, end;
  ls_shaft_range(S->offset_LS, S->lineSpaces, S->offset_LSCandList, v, shaft, S->shafts, &begin, &end);
  sel->count = ls_candidates_to_test(S->method, end - begin);
  sel->list = S->lsCandList;
  sel->first = begin;
  sel->exact = ls_is_exact_method(S->method);
  if (!S->sorted) return;
  // Walked from the front: the sorted list forwards. From the back: the
  // projection sort's back list forwards, or the sorted list backwards.
  if (front_to_back) return;
  if (S->has_back) {
    sel->list = S->lsCandListBack;
    return;
  }
  sel->first = (ls_i64)end - 1;
  sel->step = -1;
}

// The shaft of the walk's current voxel, from the slab crossings the DDA has
// already computed: the voxel's slab crossings, entry and exit, per axis.
LS_FN ls_shaft_choice ls_choose_shaft_in_walk(ls_grid g, ls_ray ray, const ls_dda* walk) {
  return ls_choose_shaft_between(g, ray, walk->cell[0], walk->cell[1], walk->cell[2], walk->t_prev, walk->t_next);
}

// The selection of the walk's current voxel; 0 when the voxel is skipped (the
// line space's empty voxels).
LS_HOT_FN int ls_voxel_candidates(const ls_structure* S, ls_ray ray, const ls_dda* walk, ls_selection* sel,
                              ls_counts* c) {
  const ls_u32 v = (ls_u32)ls_dda_voxel(S->g, walk);
  sel->step = 1;
  sel->is_compact = 0;
  sel->early_out = 0;
  if (S->structure == LS_STRUCTURE_GRID) {
    ls_select_voxel_list(S, v, sel);
    return 1;
  }
  if (S->offset_LS[v] == LS_NO_LINESPACE) return 0;
  if (S->offset_LS[v] == LS_VOXEL_LIST) {
    // A voxel left without a line space: its whole list, exactly.
    ls_select_voxel_list(S, v, sel);
    return 1;
  }
  // Compute the shaft of the ray's entry and exit patches.
  ++c->shaft_lookups;
  const ls_shaft_choice choice = ls_choose_shaft_in_walk(S->g, ray, walk);
  if (choice.shaft < 0) {
    // Near a patch border: the voxel's whole list, exactly.
    ++c->shaft_fallbacks;
    ls_select_voxel_list(S, v, sel);
    return 1;
  }
  if (S->layout == LS_LAYOUT_COMPACT) ls_select_compact_shaft(S, v, choice.shaft, choice.front_to_back, sel);
  else ls_select_thesis_shaft(S, v, choice.shaft, choice.front_to_back, sel);
  if (S->method.method == LS_TRACE_EXACT_EARLY_OUT && S->sorted) {
    // The depth-bound sort's list: set up the stop rule for this shaft.
    sel->early_out = 1;
    const float unit = (float)S->g.voxel_units;
    const ls_vec3f lo = ls_v3f((float)walk->cell[0] * unit, (float)walk->cell[1] * unit, (float)walk->cell[2] * unit);
    sel->stop = ls_early_out_begin(ray, choice.shaft, choice.front_to_back, S->g, lo);
  }
  return 1;
}

LS_HOT_FN ls_vec3f ls_load_vec3f(LS_GLOBAL const float* p) { return ls_v3f(p[0], p[1], p[2]); }

// Does the ray hit candidate `tri` of the selection, and where? The plane
// variant of an approximate method meets the triangle's plane; everything
// else the triangle itself.
LS_HOT_FN int ls_hit_candidate(const ls_structure* S, ls_ray ray, ls_ray_shear shear, const ls_dda* walk,
                           const ls_selection* sel, ls_u32 tri, float* t) {
  LS_GLOBAL const float* p = S->triangles + 9 * (ls_i64)tri;
  if (!sel->exact && ls_uses_planes(S->method))
    return ls_intersect_plane(ray, ls_load_vec3f(p), ls_load_vec3f(p + 3), ls_load_vec3f(p + 6), walk->t_enter, t);
  return ls_intersect_triangle(ray, shear, ls_load_vec3f(p), ls_load_vec3f(p + 3), ls_load_vec3f(p + 6), t);
}

// Does the walk stop at the first hit of an approximate selection (first-hit)?
LS_FN int ls_stops_at_first_hit(const ls_structure* S) {
  return S->structure == LS_STRUCTURE_LINE_SPACE && S->method.method == LS_TRACE_FIRST_HIT;
}

// What testing one candidate did (ls_test_candidate).
#define LS_CANDIDATE_MISSED 0
#define LS_CANDIDATE_HIT 1        // a hit, kept in best when closer
#define LS_CANDIDATE_ENDS_RAY 2   // first-hit: this hit is the ray's answer

// Test candidate `tri` of the selection and keep the better hit in *best;
// *t is where it was hit (when it was).
LS_HOT_FN int ls_test_candidate(const ls_structure* S, ls_ray ray, ls_ray_shear shear, const ls_dda* walk,
                                const ls_selection* sel, ls_u32 tri, int stop_at_first_hit, ls_hit* best, float* t,
                                ls_counts* c) {
  ++c->triangle_tests;
  if (!ls_hit_candidate(S, ray, shear, walk, sel, tri, t)) return LS_CANDIDATE_MISSED;
  if (stop_at_first_hit && !sel->exact) {
    best->t = *t;
    best->primitive = tri;
    return LS_CANDIDATE_ENDS_RAY;
  }
  if (ls_closer(*t, tri, *best)) {
    best->t = *t;
    best->primitive = tri;
  }
  return LS_CANDIDATE_HIT;
}

// The exact early-out (early_out.h): may the walk stop testing this shaft at
// candidate `tri`, no candidate from here on being closer than `best`?
LS_HOT_FN int ls_early_out_here(const ls_structure* S, const ls_selection* sel, ls_hit best, ls_u32 tri) {
  if (!sel->early_out || best.primitive == LS_NO_HIT) return 0;
  LS_GLOBAL const float* p = S->triangles + 9 * (ls_i64)tri;
  return ls_early_out_stop(&sel->stop, best.t, ls_load_vec3f(p), ls_load_vec3f(p + 3), ls_load_vec3f(p + 6));
}

// After a voxel: a hit inside its interval cannot be beaten by a later voxel.
LS_FN int ls_walk_done(ls_hit best, const ls_dda* walk) { return best.t <= walk->t_exit; }

// Advance the walk to the next voxel it must look at; 0 when the walk ends.
// An empty voxel of empty distance d >= LS_EMPTY_JUMP_DISTANCE sits in a cube
// of empty voxels d - 1 wide on every side (empty_space.h): the walk jumps to
// the first voxel after it (ls_dda_jump), in exactly the state its steps
// would reach there, so every hit and counter stays the same. The grid, which
// checks ls_walk_done after every voxel (the line space only after voxels
// with candidates), ends where a step inside the cube would have ended it.
LS_HOT_FN int ls_walk_next(const ls_structure* S, ls_dda* walk, ls_hit best) {
  const ls_i32 d = S->emptyDistance ? (ls_i32)S->emptyDistance[ls_dda_voxel(S->g, walk)] : 0;
  if (d < LS_EMPTY_JUMP_DISTANCE) return ls_dda_next(S->g, walk);
  float t_cube_exit;
  if (!ls_dda_jump(S->g, walk, d - 1, &t_cube_exit)) return 0;
  return !(S->structure == LS_STRUCTURE_GRID && best.t <= t_cube_exit);
}

// The closest hit, or the trace method's hit. (app/explain/ray_walk_record.cpp
// walks with the same steps and records each.)
LS_FN ls_hit ls_trace_closest(const ls_structure* S, ls_ray ray, ls_counts* c) {
  ++c->rays;
  ls_hit best;
  best.t = LS_FLOAT_INF;
  best.primitive = LS_NO_HIT;
  ls_dda walk;
  if (!ls_dda_begin(S->g, ray, &walk)) return best;
  const ls_ray_shear shear = ls_make_shear(ray.d);
  const int stop_at_first_hit = ls_stops_at_first_hit(S);
  do {
    // Test the selected candidates of the current voxel.
    ls_selection sel;
    if (!ls_voxel_candidates(S, ray, &walk, &sel, c)) continue;
    for (ls_u32 i = 0; i < sel.count; ++i) {
      const ls_u32 tri = ls_selection_triangle(&sel, i);
      if (ls_early_out_here(S, &sel, best, tri)) break;
      float t;
      if (ls_test_candidate(S, ray, shear, &walk, &sel, tri, stop_at_first_hit, &best, &t, c) == LS_CANDIDATE_ENDS_RAY)
        return best;
    }
    if (ls_walk_done(best, &walk)) break;
  } while (ls_walk_next(S, &walk, best));
  return best;
}

// Does anything block the ray (any hit)?
LS_FN int ls_trace_occluded(const ls_structure* S, ls_ray ray, ls_counts* c) {
  ++c->rays;
  ls_dda walk;
  if (!ls_dda_begin(S->g, ray, &walk)) return 0;
  const ls_ray_shear shear = ls_make_shear(ray.d);
  ls_hit no_hit;  // any hit ends the walk, so it never goes on with one
  no_hit.t = LS_FLOAT_INF;
  no_hit.primitive = LS_NO_HIT;
  do {
    ls_selection sel;
    if (!ls_voxel_candidates(S, ray, &walk, &sel, c)) continue;
    for (ls_u32 i = 0; i < sel.count; ++i) {
      float t;
      ++c->triangle_tests;
      if (ls_hit_candidate(S, ray, shear, &walk, &sel, ls_selection_triangle(&sel, i), &t)) return 1;
    }
  } while (ls_walk_next(S, &walk, no_hit));
  return 0;
}

#endif
