// Tests of the voxel grid: prefix sums, exact triangle-box overlap on touching
// cases, the 3D-DDA walk, and the grid tracer's closest-hit rule.
#include <catch2/catch.hpp>

#include <vector>

#include "common/portable/dda.h"
#include "common/error.h"
#include "common/portable/exact_predicates.h"
#include "common/voxel_grid_buffers.h"
#include "test_scenes.h"

using namespace ls;

TEST_CASE("exclusive prefix sums turn counts into slice starts", "[grid]") {
  std::vector<uint32_t> v{3, 0, 2, 7};
  CHECK(exclusive_prefix_sum(v) == 12);
  CHECK(v == std::vector<uint32_t>{0, 3, 3, 5, 12});
  std::vector<uint32_t> empty;
  CHECK(exclusive_prefix_sum(empty) == 0);
  CHECK(empty == std::vector<uint32_t>{0});
  std::vector<uint32_t> huge{0xF0000000u, 0x20000000u};
  CHECK_THROWS_AS(exclusive_prefix_sum(huge), Error);
}

namespace {
bool overlaps(ls_vec3l a, ls_vec3l b, ls_vec3l c) {
  return ls_triangle_overlaps_box(a, b, c, ls_v3l(0, 0, 0), ls_v3l(10, 10, 10)) != 0;
}
}  // namespace

TEST_CASE("triangle-box overlap is exact on touching cases", "[grid]") {
  // A vertex exactly on a box corner, the rest outside: touching counts.
  CHECK(overlaps(ls_v3l(10, 10, 10), ls_v3l(20, 10, 10), ls_v3l(10, 20, 15)));
  // The same triangle moved one lattice unit away: disjoint.
  CHECK_FALSE(overlaps(ls_v3l(11, 10, 10), ls_v3l(21, 10, 10), ls_v3l(11, 20, 15)));
  // An edge lying along a box edge.
  CHECK(overlaps(ls_v3l(0, 10, 10), ls_v3l(10, 10, 10), ls_v3l(5, 20, 20)));
  // A triangle in the box's top face plane, inside it and beside it.
  CHECK(overlaps(ls_v3l(2, 2, 10), ls_v3l(8, 2, 10), ls_v3l(2, 8, 10)));
  CHECK_FALSE(overlaps(ls_v3l(12, 2, 10), ls_v3l(18, 2, 10), ls_v3l(12, 8, 10)));
  // A triangle in the face plane that touches the face in one edge point only.
  CHECK(overlaps(ls_v3l(10, 5, 10), ls_v3l(15, 0, 10), ls_v3l(15, 10, 10)));
  // A triangle whose plane cuts a box corner: only the normal axis can separate.
  // x + y + z = 30 touches the box in the corner (10,10,10); x + y + z = 31 misses it.
  CHECK(overlaps(ls_v3l(30, 0, 0), ls_v3l(0, 30, 0), ls_v3l(0, 0, 30)));
  CHECK_FALSE(overlaps(ls_v3l(31, 0, 0), ls_v3l(0, 31, 0), ls_v3l(0, 0, 31)));
  // An edge passing the box's vertical edge (10,10,z): only an edge-cross axis separates.
  CHECK(overlaps(ls_v3l(20, 0, 5), ls_v3l(0, 20, 5), ls_v3l(30, 30, 5)) );
  CHECK(overlaps(ls_v3l(20, 0, 5), ls_v3l(0, 20, 5), ls_v3l(20, 0, 6)));
  CHECK_FALSE(overlaps(ls_v3l(21, 0, 5), ls_v3l(0, 21, 5), ls_v3l(21, 0, 6)));
  // Degenerate triangles: a point on a corner, a point outside, segments.
  CHECK(overlaps(ls_v3l(0, 0, 0), ls_v3l(0, 0, 0), ls_v3l(0, 0, 0)));
  CHECK_FALSE(overlaps(ls_v3l(0, 0, 11), ls_v3l(0, 0, 11), ls_v3l(0, 0, 11)));
  CHECK(overlaps(ls_v3l(-5, 5, 5), ls_v3l(15, 5, 5), ls_v3l(15, 5, 5)));
  CHECK(overlaps(ls_v3l(20, 0, 5), ls_v3l(0, 20, 5), ls_v3l(10, 10, 5)));
  CHECK_FALSE(overlaps(ls_v3l(21, 0, 5), ls_v3l(0, 21, 5), ls_v3l(10, 11, 5)));
  // Extreme lattice coordinates: no overflow at the ends of the 2^20 lattice.
  const ls_i64 m = LS_LATTICE_MAX_UNITS;
  CHECK(ls_triangle_overlaps_box(ls_v3l(0, 0, m), ls_v3l(m, 0, 0), ls_v3l(0, m, 0), ls_v3l(m - 1, 0, 0),
                                 ls_v3l(m, 1, 1)));
  CHECK_FALSE(ls_triangle_overlaps_box(ls_v3l(0, 0, m - 1), ls_v3l(m - 1, 0, 0), ls_v3l(0, m - 1, 0),
                                       ls_v3l(m - 1, m - 1, m - 1), ls_v3l(m, m, m)));
}

namespace {
ls_grid test_grid() {
  ls_grid g;
  g.res[0] = g.res[1] = g.res[2] = 4;
  g.voxel_units = 10;
  g.patches = 5;
  return g;
}
struct Visit {
  int x, y, z;
  float t0, t1;
};
std::vector<Visit> walk(ls_grid g, ls_ray r) {
  std::vector<Visit> out;
  ls_dda w;
  if (!ls_dda_begin(g, r, &w)) return out;
  do out.push_back({w.cell[0], w.cell[1], w.cell[2], w.t_enter, w.t_exit});
  while (ls_dda_next(g, &w) && out.size() < 100);
  return out;
}
ls_ray ray(ls_vec3f o, ls_vec3f d) { return ls_ray{o, d, 0.0f, LS_FLOAT_INF}; }
}  // namespace

TEST_CASE("DDA walks axis-parallel rays along voxel edges", "[grid][dda]") {
  // Along +x exactly on the edge y = z = 10: one row of voxels, in order.
  auto v = walk(test_grid(), ray(ls_v3f(-5, 10, 10), ls_v3f(1, 0, 0)));
  REQUIRE(v.size() == 4);
  for (int i = 0; i < 4; ++i) {
    CHECK(v[i].x == i);
    CHECK(v[i].t0 == Approx(5 + 10 * i));
    CHECK(v[i].t1 == Approx(15 + 10 * i));
  }
  // Along -z with a negative-zero x component, from inside the grid.
  v = walk(test_grid(), ray(ls_v3f(35, 0, 25), ls_v3f(-0.0f, 0, -2)));
  REQUIRE(v.size() == 3);
  CHECK((v[0].x == 3 && v[0].y == 0 && v[0].z == 2));
  CHECK(v[2].z == 0);
  CHECK(v[0].t0 == 0.0f);
  // A ray parallel to a slab but outside it misses the grid.
  CHECK(walk(test_grid(), ray(ls_v3f(-1, 5, 5), ls_v3f(0, 0, 1))).empty());
  // A ray in the outer face plane x = 0 still walks the grid (closed boxes).
  CHECK(walk(test_grid(), ray(ls_v3f(0, 5, -5), ls_v3f(0, 0, 1))).size() == 4);
}

TEST_CASE("DDA walks diagonal rays through voxel corners", "[grid][dda]") {
  auto v = walk(test_grid(), ray(ls_v3f(-1, -1, -1), ls_v3f(1, 1, 1)));
  // Every diagonal voxel (k,k,k) is visited, each with the full interval.
  int diagonal = 0;
  for (const Visit& s : v)
    if (s.x == s.y && s.y == s.z) {
      CHECK(s.t0 == Approx(1 + 10 * s.x));
      CHECK(s.t1 == Approx(11 + 10 * s.x));
      ++diagonal;
    } else {
      CHECK(s.t0 == s.t1);  // side steps through an edge or corner take no time
    }
  CHECK(diagonal == 4);
  CHECK(v.back().t1 == Approx(41));
  // Intervals are contiguous and ordered.
  for (size_t i = 1; i < v.size(); ++i) CHECK(v[i].t0 == v[i - 1].t1);
}

TEST_CASE("grid tracer keeps a hit beyond the current voxel until a closer one is ruled out", "[grid]") {
  // Triangle A slants through the voxels of the ray's row from x = 0 to x = 37
  // and meets the ray (along +x at y = 2, z = 3) only near x = 31.7. Triangle B
  // lies in x = 25, only in the third voxel, and is the true closest hit.
  TestScene s = make_test_scene({tri({37, 0, 2}, {37, 20, 2}, {0, 2, 9}),     // A: tested first, hit late
                                 tri({25, 0, 0}, {25, 10, 0}, {25, 0, 10})},  // B: hit at x = 25
                                4, 10);
  const ls_ray r = ray(ls_v3f(-1, 2, 3), ls_v3f(1, 0, 0));
  const Hit h = s.trace_grid(r);
  CHECK(h.primitive == 1u);
  CHECK(h.t == Approx(26.0f));
  CHECK(h.primitive == s.trace_brute_force(r).primitive);
}
