// pinhole.h: the pinhole camera's ray through a pixel, written once for every
// backend (camera_rays.cpp on the host, trace.cl's kernels on the device).
//
// Pixel (x, y), y counted from the top, gets the ray through the centre of the
// pixel. The direction is made in world space in double, then mapped to grid
// space and rounded to float once; the origin, the eye in grid space, is the
// same for every pixel and rounded to float once by the host. Every operation
// is a double add, multiply, divide or sqrt (correctly rounded on both sides,
// no fused multiply-add), so the host and the device make the same float rays.
//
// What depends on the camera alone (its frame, the tangent of half the field
// of view: a transcendental function) is computed on the host, once per
// frame, into ls_pinhole (camera_rays.h: pinhole_camera); the device gets that
// struct, not a buffer of rays.
#ifndef LINESPACE_PINHOLE_H
#define LINESPACE_PINHOLE_H

#include "portable.h"
#include "ray_triangle.h"

// A vector with double components (world space).
typedef struct {
  double x, y, z;
} ls_vec3d;

// The camera of one frame: its frame in world space, the image plane at
// distance 1 spanning [-half_width, half_width] x [-half_height, half_height],
// the map of directions to grid space, and the image size in pixels.
typedef struct {
  ls_vec3d eye;                     // world space
  ls_vec3d forward, right, up;      // unit vectors, world space
  ls_vec3d units_per_world;         // grid = (world - lo) * units_per_world (grid_scene.h)
  double half_width, half_height;
  ls_vec3f eye_grid;                // every ray's origin: the eye in grid space, as float
  ls_i32 width, height;
} ls_pinhole;

// The ray of pixel (x, y) of `c`, in grid space, with t in [0, inf).
LS_FN ls_ray ls_pinhole_ray(LS_CONST ls_pinhole* c, ls_i32 x, ls_i32 y) {
  // Where the pixel centre lies on the image plane.
  const double sx = (2.0 * ((double)x + 0.5) / (double)c->width - 1.0) * c->half_width;
  const double sy = (1.0 - 2.0 * ((double)y + 0.5) / (double)c->height) * c->half_height;
  // The unit direction through it, world space.
  const double vx = c->forward.x + c->right.x * sx + c->up.x * sy;
  const double vy = c->forward.y + c->right.y * sx + c->up.y * sy;
  const double vz = c->forward.z + c->right.z * sx + c->up.z * sy;
  const double inverse_length = 1.0 / ls_sqrtd(vx * vx + vy * vy + vz * vz);
  // Mapped to grid space, rounded to float once.
  ls_ray r;
  r.o = c->eye_grid;
  r.d = ls_v3f((float)(vx * inverse_length * c->units_per_world.x), (float)(vy * inverse_length * c->units_per_world.y),
               (float)(vz * inverse_length * c->units_per_world.z));
  r.tmin = 0.0f;
  r.tmax = LS_FLOAT_INF;
  return r;
}

// 1 when the ray can be traced: a finite origin and a finite, non-zero
// direction (a camera far from a tiny scene can leave float's range).
LS_FN int ls_camera_ray_ok(ls_ray r) {
  return ls_isfinitef(r.o.x) && ls_isfinitef(r.o.y) && ls_isfinitef(r.o.z) && ls_isfinitef(r.d.x) &&
         ls_isfinitef(r.d.y) && ls_isfinitef(r.d.z) && !(r.d.x == 0.0f && r.d.y == 0.0f && r.d.z == 0.0f);
}

#endif
