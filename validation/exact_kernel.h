// exact_kernel.h: the CGAL kernel of the exact checks, and the constructions
// they share. Include it only from .cpp files (CGAL compiles slowly).
//
// Every float of a ray or a lattice triangle is an exact binary fraction, so
// handing them to CGAL's exact kernel answers for exactly the ray and the
// triangle a tracer was given.
#ifndef LINESPACE_VALIDATION_EXACT_KERNEL_H
#define LINESPACE_VALIDATION_EXACT_KERNEL_H

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include "common/portable/ray_triangle.h"

namespace ls::exact {

using K = CGAL::Exact_predicates_exact_constructions_kernel;

inline K::Point_3 point(ls_vec3f p) { return K::Point_3(p.x, p.y, p.z); }

// Whether triangle p[0..2] has no area (collinear or repeated corners).
inline bool collinear_triangle(const ls_vec3f* p) { return CGAL::collinear(point(p[0]), point(p[1]), point(p[2])); }

// Exact ray parameter where ray r meets the plane of triangle p; false for a
// triangle without area or a ray parallel to the plane.
inline bool hit_parameter(const ls_ray& r, const ls_vec3f* p, K::FT& t) {
  if (collinear_triangle(p)) return false;
  const K::Vector_3 n = CGAL::cross_product(point(p[1]) - point(p[0]), point(p[2]) - point(p[0]));
  const K::Vector_3 d(r.d.x, r.d.y, r.d.z);
  const K::FT den = n * d;
  if (den == 0) return false;
  t = (n * (point(p[0]) - point(r.o))) / den;
  return true;
}

}  // namespace ls::exact

#endif
