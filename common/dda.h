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

LS_FN ls_i32 ls_dda_voxel(ls_grid g, const ls_dda* w) {
  return ls_voxel_index(g, w->cell[0], w->cell[1], w->cell[2]);
}

#endif
