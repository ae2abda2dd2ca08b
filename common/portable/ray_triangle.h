// ray_triangle.h: the watertight ray-triangle test used by every tracer.
//
// Woop, Benthin, Wald: "Watertight Ray/Triangle Intersection", JCGT 2013. The
// ray is sheared so that it runs along +z from the origin; the triangle's
// vertices are transformed the same way and the test becomes three 2D edge
// functions U, V, W with consistent signs on shared edges, so a ray cannot
// slip between two triangles that share an edge or vertex. When an edge
// function is exactly zero it is recomputed in double (as in the paper), which
// resolves rays through edges consistently.
//
// The edge functions decide *whether* the ray hits. The distance t of a hit is
// then taken from the triangle's plane, in double:
//   t = n.(a - o) / n.d,   n = (b - a) x (c - a)
// The watertight test's own t = T / det loses most of its digits when the ray
// grazes the triangle (det is a difference of nearly equal float products: a
// ray at 1e-6 rad from the plane gave t with a relative error of 4e-3). With
// lattice vertices (integers below 2^21) the edges and n are exact in double
// and the quotient keeps about 1e-8 relative accuracy even there. A triangle
// with no area (n = 0) keeps T / det.
// Every operation is float or double, in a fixed order, with correctly rounded
// divisions: the same bits on host and device.
#ifndef LINESPACE_RAY_TRIANGLE_H
#define LINESPACE_RAY_TRIANGLE_H

#include "portable.h"

// A ray in grid space: points o + t d for t in [tmin, tmax].
typedef struct {
  ls_vec3f o, d;
  float tmin, tmax;
} ls_ray;

// Per-ray constants of the watertight test.
typedef struct {
  int kx, ky, kz;    // permutation: kz the dominant axis of d
  float sx, sy, sz;  // shear
} ls_ray_shear;

LS_FN ls_ray_shear ls_make_shear(ls_vec3f d) {
  ls_ray_shear s;
  float ax = ls_fabsf(d.x), ay = ls_fabsf(d.y), az = ls_fabsf(d.z);
  s.kz = (ax > ay) ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
  s.kx = s.kz == 2 ? 0 : s.kz + 1;
  s.ky = s.kx == 2 ? 0 : s.kx + 1;
  if (ls_comp(d, s.kz) < 0.0f) {
    int tmp = s.kx;
    s.kx = s.ky;
    s.ky = tmp;
  }
  float dz = ls_comp(d, s.kz);
  s.sx = ls_comp(d, s.kx) / dz;
  s.sy = ls_comp(d, s.ky) / dz;
  s.sz = 1.0f / dz;
  return s;
}

// Distance along the ray to the plane of triangle (a, b, c), in double (see
// the top of the file); `fallback` where the plane is undefined or parallel.
LS_RARE_FN float ls_plane_distance(ls_ray ray, ls_vec3f a, ls_vec3f b, ls_vec3f c, float fallback) {
  double ex = (double)b.x - (double)a.x, ey = (double)b.y - (double)a.y, ez = (double)b.z - (double)a.z;
  double fx = (double)c.x - (double)a.x, fy = (double)c.y - (double)a.y, fz = (double)c.z - (double)a.z;
  double nx = ey * fz - ez * fy, ny = ez * fx - ex * fz, nz = ex * fy - ey * fx;
  double toward = nx * (double)ray.d.x + ny * (double)ray.d.y + nz * (double)ray.d.z;
  if (toward == 0.0) return fallback;
  double offset = nx * ((double)a.x - (double)ray.o.x) + ny * ((double)a.y - (double)ray.o.y) +
                  nz * ((double)a.z - (double)ray.o.z);
  return (float)(offset / toward);
}

// Intersect the ray with triangle (a, b, c). On a hit inside [ray.tmin, ray.tmax]
// returns 1 and writes the distance to *t_hit.
LS_HOT_FN int ls_intersect_triangle(ls_ray ray, ls_ray_shear s, ls_vec3f a, ls_vec3f b, ls_vec3f c, float* t_hit) {
  // Translate the vertices to the ray origin and shear them onto the ray's frame.
  ls_vec3f A = ls_sub(a, ray.o), B = ls_sub(b, ray.o), C = ls_sub(c, ray.o);
  float Az = ls_comp(A, s.kz), Bz = ls_comp(B, s.kz), Cz = ls_comp(C, s.kz);
  float Ax = ls_comp(A, s.kx) - s.sx * Az, Ay = ls_comp(A, s.ky) - s.sy * Az;
  float Bx = ls_comp(B, s.kx) - s.sx * Bz, By = ls_comp(B, s.ky) - s.sy * Bz;
  float Cx = ls_comp(C, s.kx) - s.sx * Cz, Cy = ls_comp(C, s.ky) - s.sy * Cz;

  // Scaled barycentrics: signed areas of the ray's trace against each edge.
  float U = Cx * By - Cy * Bx;
  float V = Ax * Cy - Ay * Cx;
  float W = Bx * Ay - By * Ax;
  if (U == 0.0f || V == 0.0f || W == 0.0f) {
    U = (float)((double)Cx * (double)By - (double)Cy * (double)Bx);
    V = (float)((double)Ax * (double)Cy - (double)Ay * (double)Cx);
    W = (float)((double)Bx * (double)Ay - (double)By * (double)Ax);
  }
  if ((U < 0.0f || V < 0.0f || W < 0.0f) && (U > 0.0f || V > 0.0f || W > 0.0f)) return 0;
  float det = U + V + W;
  if (det == 0.0f) return 0;

  // Distance, compared before the division to skip it on misses.
  Az = s.sz * Az;
  Bz = s.sz * Bz;
  Cz = s.sz * Cz;
  float T = U * Az + V * Bz + W * Cz;
  if (det < 0.0f) {
    T = -T;
    det = -det;
  }
  if (T < ray.tmin * det || T > ray.tmax * det) return 0;
  *t_hit = ls_plane_distance(ray, a, b, c, T / det);
  return *t_hit >= ray.tmin && *t_hit <= ray.tmax;
}

#endif
