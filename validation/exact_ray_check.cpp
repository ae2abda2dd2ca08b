// exact_ray_check.cpp: CGAL decides ray-triangle incidence exactly.
#include "exact_ray_check.h"

#include <CGAL/intersections.h>

#include "validation/exact_kernel.h"

namespace ls {

using exact::K;
using exact::point;

ExactVerdict exact_ray_triangle(const ls_ray& ray, ls_vec3f a, ls_vec3f b, ls_vec3f c) {
  const K::Point_3 o = point(ray.o);
  const K::Vector_3 d(ray.d.x, ray.d.y, ray.d.z);
  const K::Point_3 pa = point(a), pb = point(b), pc = point(c);
  // The part of the ray in [tmin, tmax] (tmax may be infinite: then a ray).
  const K::Point_3 start = o + d * ray.tmin;
  const bool bounded = std::isfinite(ray.tmax);
  auto meets = [&](const auto& object) {
    if (bounded) return CGAL::do_intersect(K::Segment_3(start, o + d * ray.tmax), object);
    return CGAL::do_intersect(K::Ray_3(start, d), object);
  };
  auto meets_point = [&](const K::Point_3& p) {
    return bounded ? K::Segment_3(start, o + d * ray.tmax).has_on(p) : K::Ray_3(start, d).has_on(p);
  };
  if (CGAL::collinear(pa, pb, pc)) {
    // A degenerate triangle has no interior; any contact is with its boundary.
    if (pa == pb && pb == pc) return meets_point(pa) ? ExactVerdict::boundary : ExactVerdict::miss;
    for (const K::Segment_3& e : {K::Segment_3(pa, pb), K::Segment_3(pb, pc), K::Segment_3(pc, pa)})
      if (!e.is_degenerate() && meets(e)) return ExactVerdict::boundary;
    return ExactVerdict::miss;
  }
  if (!meets(K::Triangle_3(pa, pb, pc))) return ExactVerdict::miss;
  for (const K::Segment_3& e : {K::Segment_3(pa, pb), K::Segment_3(pb, pc), K::Segment_3(pc, pa)})
    if (meets(e)) return ExactVerdict::boundary;
  return ExactVerdict::interior;
}

const char* to_string(ExactVerdict v) {
  switch (v) {
    case ExactVerdict::miss: return "miss";
    case ExactVerdict::interior: return "interior";
    case ExactVerdict::boundary: return "boundary";
  }
  return "?";
}

}  // namespace ls
