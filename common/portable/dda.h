// dda.h: 3D-DDA voxel walk (Amanatides and Woo 1987), for every tracer.
//
// The ray (grid space) is first clipped to the grid's box; then the walk visits
// the voxels it crosses in order. For each voxel the walker gives the ray
// parameter interval [t_enter, t_exit] inside it. Zero direction components
// (including -0.0) never step along their axis. Ties between axes step x, then
// y, then z, so a ray through a voxel edge or corner visits the neighbours one
// after the other (with an empty interval in between); every voxel that touches
// the ray's line in a point is visited or is reached through a neighbour that
// holds the same triangles, since voxels are closed boxes.
#ifndef LINESPACE_DDA_H
#define LINESPACE_DDA_H

#include "grid_layout.h"
#include "ray_triangle.h"

typedef struct {
  ls_i32 cell[3];     // current voxel
  ls_i32 step[3];     // +1, -1 or 0 per axis
  float t_next[3];    // ray parameter of the current voxel's exit boundary along each axis
  float t_prev[3];    // ... and of its entry boundary (the voxel's other slab face)
  float t_after[3];   // ... and of the boundary after t_next (computed one step ahead)
  float t_enter;      // the current voxel's interval
  float t_exit;
  float t_end;        // where the ray leaves the grid (or its tmax)
  // The ray per axis, as arrays: the step's axis indexes them directly
  // (ls_comp would branch on it, and the axis changes unpredictably).
  float o[3], d[3];
  ls_i32 after_face[3];  // lattice coordinate of the boundary of t_after
} ls_dda;

// Ray parameter where the ray's line crosses the slab face at lattice
// coordinate `face_units` along `axis`. Computed afresh from the (exact)
// integer boundary rather than accumulated, so its error stays within two
// roundings; the same value the shaft lookup computes for that face
// (linespace_layout.h).
LS_FN float ls_dda_face_t(const ls_dda* w, int axis, ls_i32 face_units) {
  return ((float)face_units - w->o[axis]) / w->d[axis];
}

// The boundaries along `axis` of the voxel `cell` (on that axis): where the
// ray enters its slab, leaves it, and leaves the next one. An axis the ray
// does not move along never steps (infinite parameters).
LS_FN void ls_dda_slab(ls_grid g, ls_dda* w, int axis) {
  const ls_i32 s = w->step[axis];
  if (s == 0) {
    w->t_prev[axis] = -LS_FLOAT_INF;
    w->t_next[axis] = w->t_after[axis] = LS_FLOAT_INF;
    w->after_face[axis] = 0;
    return;
  }
  const ls_i32 exit_face = (w->cell[axis] + (s > 0 ? 1 : 0)) * g.voxel_units;
  w->after_face[axis] = exit_face + s * g.voxel_units;
  w->t_prev[axis] = ls_dda_face_t(w, axis, exit_face - s * g.voxel_units);
  w->t_next[axis] = ls_dda_face_t(w, axis, exit_face);
  w->t_after[axis] = ls_dda_face_t(w, axis, w->after_face[axis]);
}

// Clip the ray to the grid box; 0 when it misses the grid.
LS_FN int ls_dda_begin(ls_grid g, ls_ray ray, ls_dda* w) {
  float t0 = ray.tmin, t1 = ray.tmax;
  for (int k = 0; k < 3; ++k) {
    float o = ls_comp(ray.o, k), d = ls_comp(ray.d, k);
    float extent = (float)(g.res[k] * g.voxel_units);
    if (d == 0.0f) {
      // Parallel to this slab: inside it for the whole ray, or never.
      if (o < 0.0f || o > extent) return 0;
      continue;
    }
    float inv = 1.0f / d;
    float ta = (0.0f - o) * inv, tb = (extent - o) * inv;
    if (ta > tb) {
      float tmp = ta;
      ta = tb;
      tb = tmp;
    }
    t0 = ta > t0 ? ta : t0;
    t1 = tb < t1 ? tb : t1;
  }
  if (t0 > t1) return 0;

  // Locate the first voxel from the entry point and set up the per-axis steps.
  for (int k = 0; k < 3; ++k) {
    float o = ls_comp(ray.o, k), d = ls_comp(ray.d, k);
    float p = o + d * t0;
    ls_i32 c = (ls_i32)ls_floorf(p / (float)g.voxel_units);
    if (c < 0) c = 0;
    if (c > g.res[k] - 1) c = g.res[k] - 1;
    w->cell[k] = c;
    w->step[k] = d > 0.0f ? 1 : (d < 0.0f ? -1 : 0);
    w->o[k] = o;
    w->d[k] = d;
    ls_dda_slab(g, w, k);
  }
  w->t_enter = t0;
  w->t_end = t1;
  float tn = w->t_next[0] < w->t_next[1] ? w->t_next[0] : w->t_next[1];
  tn = tn < w->t_next[2] ? tn : w->t_next[2];
  w->t_exit = tn < t1 ? tn : t1;
  return 1;
}

// Advance to the next voxel; 0 when the ray leaves the grid. The boundary
// after the new one is computed here, one step before the walk compares it:
// the division then runs beside the walk's next steps instead of holding them
// up (the values, and so the walk, are the same as computing it when needed).
LS_FN int ls_dda_next(ls_grid g, ls_dda* w) {
  if (w->t_exit >= w->t_end) return 0;
  int axis = 0;
  if (w->t_next[1] < w->t_next[axis]) axis = 1;
  if (w->t_next[2] < w->t_next[axis]) axis = 2;
  const ls_i32 s = w->step[axis];
  w->cell[axis] += s;
  if (w->cell[axis] < 0 || w->cell[axis] >= g.res[axis]) return 0;
  w->t_enter = w->t_exit;
  w->t_prev[axis] = w->t_next[axis];
  w->t_next[axis] = w->t_after[axis];
  w->after_face[axis] += s * g.voxel_units;
  w->t_after[axis] = ls_dda_face_t(w, axis, w->after_face[axis]);
  float tn = w->t_next[0] < w->t_next[1] ? w->t_next[0] : w->t_next[1];
  tn = tn < w->t_next[2] ? tn : w->t_next[2];
  w->t_exit = tn < w->t_end ? tn : w->t_end;
  if (w->t_exit < w->t_enter) w->t_exit = w->t_enter;
  return 1;
}

// JUMPING OVER AN EMPTY CUBE. The steps of ls_dda_next visit the slab
// crossings of the three axes merged in the order of (t, axis): the least t
// first, ties x before y before z (each axis' crossings come in order of their
// t, since (face - o) / d is monotone in the face). So the state the steps
// reach after any crossing follows from that crossing alone: on every other
// axis, the walk has taken exactly the crossings that come before it in this
// order. ls_dda_jump uses that to leave a cube of cells the caller knows to be
// empty in one go, landing in exactly the cell, with exactly the values, that
// ls_dda_next's steps reach when they first leave the cube.

// Is crossing (t, axis) before crossing (t_ref, axis_ref) in the walk's order?
LS_FN int ls_dda_crossing_before(float t, int axis, float t_ref, int axis_ref) {
  return t < t_ref || (t == t_ref && axis < axis_ref);
}

// Lattice coordinate of the j-th boundary (j >= 1) the ray crosses along
// `axis` from the current cell: j = 1 is the cell's exit face.
LS_FN ls_i32 ls_dda_crossing_face(ls_grid g, const ls_dda* w, int axis, ls_i32 j) {
  const ls_i32 s = w->step[axis];
  return (w->cell[axis] + (s > 0 ? 1 : 0) + s * (j - 1)) * g.voxel_units;
}

// Set axis' slab state for the cell j >= 1 cells on from the current one,
// entered through crossing j at t_entry and left through crossing j + 1 at
// t_leave.
LS_FN void ls_dda_move_axis(ls_grid g, ls_dda* w, int axis, ls_i32 j, float t_entry, float t_leave) {
  const ls_i32 s = w->step[axis];
  w->after_face[axis] = ls_dda_crossing_face(g, w, axis, j + 2);
  w->cell[axis] += s * j;
  w->t_prev[axis] = t_entry;
  w->t_next[axis] = t_leave;
  w->t_after[axis] = ls_dda_face_t(w, axis, w->after_face[axis]);
}

// How many crossings along axis b (at most `most`) the walk takes before
// crossing (t_a, a), with the t of the last of them and of the one after it.
// The first two are the walk's own t_next and t_after; beyond them the count
// starts from where the ray's line is at t_a (an estimate) and is settled
// with the exact crossings, since the walk's own t values decide.
LS_FN ls_i32 ls_dda_crossings_before(ls_grid g, const ls_dda* w, int b, ls_i32 most, float t_a, int a,
                                     float* t_last, float* t_following) {
  if (most == 0 || !ls_dda_crossing_before(w->t_next[b], b, t_a, a)) return 0;
  if (most == 1 || !ls_dda_crossing_before(w->t_after[b], b, t_a, a)) {
    *t_last = w->t_next[b];
    *t_following = w->t_after[b];
    return 1;
  }
  const float p = w->o[b] + w->d[b] * t_a;
  ls_i32 j = w->step[b] * ((ls_i32)ls_floorf(p / (float)g.voxel_units) - w->cell[b]);
  j = j < 2 ? 2 : (j > most ? most : j);
  // (Crossing 2 is the walk's t_after, the same division of the same face.)
  float t_j = j == 2 ? w->t_after[b] : ls_dda_face_t(w, b, ls_dda_crossing_face(g, w, b, j));
  float t_j1 = ls_dda_face_t(w, b, ls_dda_crossing_face(g, w, b, j + 1));
  while (j < most && ls_dda_crossing_before(t_j1, b, t_a, a)) {
    ++j;
    t_j = t_j1;
    t_j1 = ls_dda_face_t(w, b, ls_dda_crossing_face(g, w, b, j + 1));
  }
  while (j > 2 && !ls_dda_crossing_before(t_j, b, t_a, a)) {
    --j;
    t_j1 = t_j;
    t_j = ls_dda_face_t(w, b, ls_dda_crossing_face(g, w, b, j));
  }
  // Crossing 2 (t_after) is before t_a, so j >= 2 holds.
  *t_last = t_j;
  *t_following = t_j1;
  return j;
}

// Leave the cube of cells within Chebyshev distance `radius` (>= 1) of the
// current cell, clipped to the grid, which the caller knows to be empty: the
// walk moves to the first cell outside it, in the state ls_dda_next's steps
// reach there. Returns 0 when those steps would end the walk inside the cube
// or leave the grid from it. *t_cube_exit is the t of the crossing that leaves
// the cube (the grid's walk, which ends once t_exit reaches its best hit,
// needs it: no cell inside the cube has a larger t_exit).
LS_FN int ls_dda_jump(ls_grid g, ls_dda* w, ls_i32 radius, float* t_cube_exit) {
  // Compute the cube's far cell on each axis and the crossing that leaves it.
  ls_i32 far[3];
  float t_leave[3];
  for (int k = 0; k < 3; ++k) {
    const ls_i32 s = w->step[k];
    ls_i32 f = w->cell[k] + s * radius;
    f = f < 0 ? 0 : (f > g.res[k] - 1 ? g.res[k] - 1 : f);
    far[k] = f;
    t_leave[k] = f == w->cell[k] ? w->t_next[k]
                                 : ls_dda_face_t(w, k, ls_dda_crossing_face(g, w, k, s * (f - w->cell[k]) + 1));
  }
  // The first of the three in the walk's order is where the walk leaves the cube.
  int a = 0;
  if (t_leave[1] < t_leave[a]) a = 1;
  if (t_leave[2] < t_leave[a]) a = 2;
  const float t_a = t_leave[a];
  *t_cube_exit = t_a;
  // The steps end inside the cube when a crossing up to this one reaches the
  // walk's end, and leave the grid when the cube's face is the grid's.
  if (w->t_exit >= w->t_end || t_a >= w->t_end) return 0;
  const ls_i32 s_a = w->step[a];
  if (far[a] + s_a < 0 || far[a] + s_a >= g.res[a]) return 0;

  // Move each other axis past the crossings it takes before t_a, then axis a
  // past the cube's face.
  for (int b = 0; b < 3; ++b) {
    if (b == a || w->step[b] == 0) continue;
    float t_last, t_following;
    const ls_i32 j = ls_dda_crossings_before(g, w, b, w->step[b] * (far[b] - w->cell[b]), t_a, a, &t_last,
                                             &t_following);
    if (j > 0) ls_dda_move_axis(g, w, b, j, t_last, t_following);
  }
  const ls_i32 j_a = s_a * (far[a] - w->cell[a]) + 1;
  ls_dda_move_axis(g, w, a, j_a, t_a, ls_dda_face_t(w, a, ls_dda_crossing_face(g, w, a, j_a + 1)));

  // The new cell's interval, as ls_dda_next sets it (every crossing in the
  // cube came before t_end, so the walk entered the new cell at t_a, or at its
  // old t_enter should the ray's first cell have been entered later).
  w->t_enter = t_a > w->t_enter ? t_a : w->t_enter;
  float tn = w->t_next[0] < w->t_next[1] ? w->t_next[0] : w->t_next[1];
  tn = tn < w->t_next[2] ? tn : w->t_next[2];
  w->t_exit = tn < w->t_end ? tn : w->t_end;
  if (w->t_exit < w->t_enter) w->t_exit = w->t_enter;
  return 1;
}

LS_FN ls_i32 ls_dda_voxel(ls_grid g, const ls_dda* w) {
  return ls_voxel_index(g, w->cell[0], w->cell[1], w->cell[2]);
}

#endif
