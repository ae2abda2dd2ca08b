// Cross-check of the int64 triangle-box test against CGAL's exact predicates on
// random lattice triangles around one box: small coordinates make touching
// configurations (shared planes, edges, corners) frequent.
#include <catch2/catch.hpp>

#include <random>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include "common/portable/exact_predicates.h"

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

// CGAL's answer for a possibly degenerate triangle against the closed box.
bool cgal_overlaps(ls_vec3l a, ls_vec3l b, ls_vec3l c, const K::Iso_cuboid_3& box) {
  const K::Point_3 p(a.x, a.y, a.z), q(b.x, b.y, b.z), r(c.x, c.y, c.z);
  if (!CGAL::collinear(p, q, r)) return CGAL::do_intersect(K::Triangle_3(p, q, r), box);
  // Degenerate: the triangle is its longest edge, or a point.
  if (p == q && q == r) return !box.has_on_unbounded_side(p);
  // Collinear: the union of its edges is the segment it covers.
  const K::Segment_3 edges[3] = {K::Segment_3(p, q), K::Segment_3(q, r), K::Segment_3(r, p)};
  for (const auto& e : edges)
    if (!e.is_degenerate() && CGAL::do_intersect(e, box)) return true;
  return false;
}

}  // namespace

TEST_CASE("int64 triangle-box test agrees with CGAL on random touching cases", "[grid][exact]") {
  std::mt19937 rng(12345);
  const K::Iso_cuboid_3 box(K::Point_3(0, 0, 0), K::Point_3(10, 10, 10));
  int intersecting = 0, disjoint = 0, degenerate = 0;
  for (int range : {2, 6, 20}) {
    std::uniform_int_distribution<int> coord(-range, 10 + range);
    for (int i = 0; i < 20000; ++i) {
      ls_vec3l v[3];
      for (auto& p : v) p = ls_v3l(coord(rng), coord(rng), coord(rng));
      // Every fifth triangle is made degenerate: repeated or collinear vertices.
      if (i % 10 == 0) v[2] = v[1];
      if (i % 10 == 5) v[2] = ls_v3l(2 * v[1].x - v[0].x, 2 * v[1].y - v[0].y, 2 * v[1].z - v[0].z);
      const bool ours = ls_triangle_overlaps_box(v[0], v[1], v[2], ls_v3l(0, 0, 0), ls_v3l(10, 10, 10)) != 0;
      const bool theirs = cgal_overlaps(v[0], v[1], v[2], box);
      if (ours != theirs) {
        FAIL_CHECK("disagreement on (" << v[0].x << "," << v[0].y << "," << v[0].z << ") (" << v[1].x << ","
                                       << v[1].y << "," << v[1].z << ") (" << v[2].x << "," << v[2].y << ","
                                       << v[2].z << "): int64 " << ours << ", CGAL " << theirs);
      }
      (ours ? intersecting : disjoint)++;
      degenerate += (i % 10 == 0 || i % 10 == 5);
    }
  }
  WARN("triangle-box cross-check: " << intersecting << " intersecting, " << disjoint << " disjoint, " << degenerate
                                    << " degenerate");
  CHECK(intersecting > 1000);
  CHECK(disjoint > 1000);
}
