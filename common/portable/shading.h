// shading.h: Lambert shading with point lights and shadow rays, for every backend.
//
// The pixel colour of a primary hit is
//   colour = albedo * (ambient + sum over visible lights of light_colour * max(0, n.l))
// with n the geometric normal turned towards the viewer and l the unit direction
// to the light, both in world space. A light behind the surface (n.l <= 0)
// contributes nothing and costs no shadow ray. For every other light a shadow
// ray starts at the hit point moved off the surface along n by `shadow_offset`
// lattice units and stops the same distance before the light; any hit on
// t in [0, tmax] blocks. Stopping short keeps a light that sits on a surface
// (a lamp on a wall) from being shadowed by that surface.
// With `cast_shadows` 0 (`--no-shadows`) no shadow ray is cast: every light
// facing the surface reaches it.
//
// The offset is scale-aware: the lattice spans the scene's bounds with about
// 2^20 units whatever the world size or position, so an offset of
// LS_SHADOW_OFFSET_FRACTION of the lattice extent (16 units, about 1.5e-5 of the
// scene size, 128 float ulps at the far end of the grid) is the same fraction
// of every scene.
//
// The 8-bit output applies gamma 2 (a square root: correctly rounded in C++ and
// OpenCL alike, unlike pow) and rounds to nearest.
//
// Grid space is grid = world * units_per_world (per axis). A plane's normal maps
// the other way: n_world is proportional to n_grid * units_per_world; a world
// direction is a grid direction * world_per_unit. Which side of a plane a point
// lies on is the same in both spaces, so facing is decided in grid space.
#ifndef LINESPACE_SHADING_H
#define LINESPACE_SHADING_H

#include "portable.h"
#include "ray_triangle.h"

#define LS_SHADOW_OFFSET_FRACTION (1.0f / 65536.0f)
#define LS_AMBIENT 0.1f
#define LS_MAX_LIGHTS 32

typedef struct {
  ls_vec3f position;  // grid space
  ls_vec3f color;
} ls_light;

typedef struct {
  ls_vec3f units_per_world;  // lattice units per world unit, per axis
  ls_vec3f world_per_unit;   // its reciprocal
  ls_vec3f background;
  float shadow_offset;  // lattice units
  float ambient;
  int cast_shadows;     // 0: every light facing the surface reaches it (no shadow rays)
} ls_shading;

// The shading frame at a primary hit.
typedef struct {
  ls_vec3f point;           // hit point, grid space
  ls_vec3f normal_grid;     // unit normal facing the ray origin, grid space
  ls_vec3f normal_world;    // unit normal facing the ray origin, world space
} ls_surface;

// Hit point and facing normals of triangle (a, b, c) hit at t by ray (o, d).
LS_FN ls_surface ls_surface_at(ls_vec3f a, ls_vec3f b, ls_vec3f c, ls_vec3f o, ls_vec3f d, float t,
                               LS_CONST ls_shading* s) {
  ls_surface surf;
  surf.point = ls_add(o, ls_scale(d, t));
  ls_vec3f n = ls_cross(ls_sub(b, a), ls_sub(c, a));
  if (ls_dot(n, d) > 0.0f) n = ls_scale(n, -1.0f);
  surf.normal_grid = ls_normalize(n);
  surf.normal_world = ls_normalize(ls_mul(n, s->units_per_world));
  return surf;
}

// Lambert factor n.l of `light` at the surface, and the shadow ray that decides
// whether it is visible (the light is at t = 1, the ray stops at tmax < 1).
// Returns 0 (and no ray is needed) when the light is behind the surface.
LS_FN float ls_light_factor(ls_surface surf, ls_light light, LS_CONST ls_shading* s, ls_ray* shadow) {
  ls_vec3f to_light_world = ls_normalize(ls_mul(ls_sub(light.position, surf.point), s->world_per_unit));
  float cosine = ls_dot(surf.normal_world, to_light_world);
  if (!(cosine > 0.0f)) return 0.0f;
  // Start off the surface, aim at the light, stop shadow_offset before it.
  shadow->o = ls_add(surf.point, ls_scale(surf.normal_grid, s->shadow_offset));
  shadow->d = ls_sub(light.position, shadow->o);
  float length = ls_sqrtf(ls_dot(shadow->d, shadow->d));
  shadow->tmin = 0.0f;
  shadow->tmax = length > 2.0f * s->shadow_offset ? 1.0f - s->shadow_offset / length : 0.5f;
  return cosine;
}

// Final colour from the albedo and the summed light (sum of colour * n.l of
// the visible lights).
LS_FN ls_vec3f ls_shade_color(ls_vec3f albedo, ls_vec3f light_sum, LS_CONST ls_shading* s) {
  return ls_mul(albedo, ls_add(ls_v3f(s->ambient, s->ambient, s->ambient), light_sum));
}

// Colour channel to 8 bits: clamp to [0, 1], gamma 2, round to nearest.
LS_FN ls_u32 ls_to_8bit(float c) {
  float v = c < 0.0f ? 0.0f : (c > 1.0f ? 1.0f : c);
  return (ls_u32)(ls_sqrtf(v) * 255.0f + 0.5f);
}

#endif
