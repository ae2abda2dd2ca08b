// Tests of the sort keys (common/portable/sort_keys.h) and the reference sorting of the
// shaft candidate lists (reference/sort_candidates.h), thesis §3.2.3.
//
// The hand-computed cases use one voxel of U = 12 lattice units. With N = 1 the
// shaft between faces 0 (x = 0) and 1 (x = 12) is the whole voxel and all its
// five rays run along +x with length 12, so every front distance is simply a
// point's x and every back distance 12 - x. The shaft between faces 0 (x = 0)
// and 2 (y = 0) is the wedge x, y >= 0, x + y <= 12, 0 <= z <= 12, with rays
//   centre (0,6,6) -> (6,0,6)     k = 0: (0,0,0) = (0,0,0), degenerate: centre direction
//   k = 1: (0,12,0) -> (0,0,12)   k = 2: (0,12,12) -> (12,0,12)   k = 3: (0,0,12) -> (12,0,0)
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <random>
#include <string>

#include "app/options/sort_option.h"
#include "common/error.h"
#include "common/scene_input/scene_loader.h"
#include "common/portable/early_out.h"
#include "common/portable/sort_keys.h"
#include "reference/sort_candidates.h"
#include "test_scenes.h"
#include "test_paths.h"

using namespace ls;

namespace {

const double kRoot2 = std::sqrt(2.0);

ls_vec3l P(ls_i64 x, ls_i64 y, ls_i64 z) { return ls_v3l(x, y, z); }

// Shaft id of patch (ia, ja) on face fa and patch (ib, jb) on face fb.
int32_t shaft_of(int fa, int ia, int ja, int fb, int ib, int jb, int n) {
  int front_to_back;
  return ls_shaft_id(ls_patch_id(fa, ia, ja, n), ls_patch_id(fb, ib, jb, n), n, &front_to_back);
}

ls_sort_shaft make_shaft(int32_t shaft, int n, ls_i64 units) {
  ls_sort_shaft s;
  ls_sort_shaft_make(shaft, n, units, &s);
  return s;
}

void check_point(ls_sort_vec3d p, double x, double y, double z) {
  CHECK(p.x == Approx(x).margin(1e-12));
  CHECK(p.y == Approx(y).margin(1e-12));
  CHECK(p.z == Approx(z).margin(1e-12));
}

// The slice of shaft `shaft` of voxel v in list.
std::vector<uint32_t> slice(const std::vector<uint32_t>& list, const LineSpaceBuffers& L, uint32_t v, int32_t shaft) {
  uint32_t begin, end;
  L.shaft_range(v, shaft, begin, end);
  return std::vector<uint32_t>(list.begin() + begin, list.begin() + end);
}

}  // namespace

TEST_CASE("sort keys: the five rays and the facets of a shaft", "[sort]") {
  SECTION("opposite faces, N = 1: the whole voxel, five rays along +x") {
    const ls_sort_shaft s = make_shaft(shaft_of(0, 0, 0, 1, 0, 0, 1), 1, 12);
    check_point(s.front[0], 0, 6, 6);
    check_point(s.back[0], 12, 6, 6);
    const double corners[4][3] = {{0, 0, 0}, {0, 12, 0}, {0, 12, 12}, {0, 0, 12}};
    for (int k = 0; k < 4; ++k) {
      check_point(s.front[1 + k], corners[k][0], corners[k][1], corners[k][2]);
      check_point(s.back[1 + k], 12, corners[k][1], corners[k][2]);
    }
    for (int r = 0; r < LS_SORT_RAYS; ++r) {
      check_point(s.dir[r], 12, 0, 0);
      CHECK(s.len[r] == 12.0);
    }
    CHECK(s.facet_count == 0);  // every facet is a face of the voxel box
  }
  SECTION("adjacent faces, N = 1: a wedge with a degenerate corner ray") {
    const ls_sort_shaft s = make_shaft(shaft_of(0, 0, 0, 2, 0, 0, 1), 1, 12);
    check_point(s.front[0], 0, 6, 6);
    check_point(s.back[0], 6, 0, 6);
    check_point(s.front[1], 0, 0, 0);
    check_point(s.back[1], 0, 0, 0);
    check_point(s.dir[1], 6, -6, 0);  // the centre ray's direction
    CHECK(s.len[1] == s.len[0]);
    check_point(s.front[2], 0, 12, 0);
    check_point(s.back[2], 0, 0, 12);
    check_point(s.front[3], 0, 12, 12);
    check_point(s.back[3], 12, 0, 12);
    check_point(s.front[4], 0, 0, 12);
    check_point(s.back[4], 12, 0, 0);
    CHECK(s.len[0] == std::sqrt(72.0));
    CHECK(s.len[2] == std::sqrt(288.0));
    REQUIRE(s.facet_count == 1);  // x + y <= 12; the rest are box faces
    CHECK(s.facet[0].m.x == 1);
    CHECK(s.facet[0].m.y == 1);
    CHECK(s.facet[0].m.z == 0);
    CHECK(s.facet[0].h == 12);
  }
  SECTION("every shaft for N = 2, 3: the facets hold the corners, the rays join the patches") {
    for (int n : {2, 3}) {
      const ls_i64 units = 6 * n;
      for (int32_t shaft = 0; shaft < ls_shaft_count(n); ++shaft) {
        const ls_sort_shaft s = make_shaft(shaft, n, units);
        ls_vec3l c[8];
        ls_shaft_vertices(shaft, n, units, ls_v3l(0, 0, 0), c);
        REQUIRE(s.facet_count <= LS_SORT_MAX_FACETS);
        for (int f = 0; f < s.facet_count; ++f) {
          int on = 0;
          for (int k = 0; k < 8; ++k) {
            const ls_i64 d = ls_dotl(s.facet[f].m, c[k]) - s.facet[f].h;
            CHECK(d <= 0);
            on += d == 0;
          }
          CHECK(on >= 3);
        }
        for (int r = 0; r < LS_SORT_RAYS; ++r) CHECK(s.len[r] > 0.0);
      }
    }
  }
}

TEST_CASE("sort keys: intersection (key 1) on hand-computed shafts", "[sort]") {
  const ls_sort_shaft along_x = make_shaft(shaft_of(0, 0, 0, 1, 0, 0, 1), 1, 12);
  const ls_sort_shaft wedge = make_shaft(shaft_of(0, 0, 0, 2, 0, 0, 1), 1, 12);

  SECTION("the plane x + y = 8 crosses the centre ray outside the triangle; the plane hit counts") {
    // The triangle covers y in [0, 4] only; the centre ray (y = 6) meets its
    // plane at (2, 6, 6), outside it. Rays: centre 2, corners 8, -4, -4, 8 (two
    // hits lie behind the origin: negative).
    const double key = ls_sort_key_intersection(&along_x, P(8, 0, 0), P(8, 0, 12), P(4, 4, 0));
    CHECK(key == Approx((2.0 + 8.0 - 4.0 - 4.0 + 8.0) / 5.0).epsilon(1e-14));
  }
  SECTION("a plane parallel to corner ray 3 takes the nearest vertex projected onto that ray") {
    // Plane x + z = 6, normal (1, 0, 1): parallel to corner ray k = 3, direction (12, 0, -12).
    // centre: t = 0 -> 0 (the hit (0,6,6) is outside the triangle: it counts);
    // k = 0 (degenerate, centre direction from (0,0,0)): t = 1 -> 6 sqrt 2;
    // k = 1: t = 1/2 -> 6 sqrt 2;  k = 2: t = -1/2 -> -6 sqrt 2;
    // k = 3: parallel; vertices projected from (0,0,12) along (1,0,-1)/sqrt 2:
    //        (0,1,6) -> 3 sqrt 2, (6,1,0) -> 9 sqrt 2, (3,8,3) -> 6 sqrt 2; nearest 3 sqrt 2.
    const double key = ls_sort_key_intersection(&wedge, P(0, 1, 6), P(6, 1, 0), P(3, 8, 3));
    CHECK(key == Approx((0.0 + 6 * kRoot2 + 6 * kRoot2 - 6 * kRoot2 + 3 * kRoot2) / 5.0).epsilon(1e-14));
  }
  SECTION("a plane parallel to every ray, and a degenerate triangle: nearest vertices") {
    CHECK(ls_sort_key_intersection(&along_x, P(2, 3, 0), P(6, 3, 0), P(3, 3, 6)) == 2.0);
    CHECK(ls_sort_key_intersection(&along_x, P(3, 3, 3), P(1, 1, 1), P(2, 2, 2)) == 1.0);
    // The plane x = 5 across the shaft meets every ray at 5.
    CHECK(ls_sort_key_intersection(&along_x, P(5, 0, 0), P(5, 12, 0), P(5, 0, 12)) == 5.0);
  }
  SECTION("the key does not depend on the triangle's vertex order beyond rounding") {
    const double k1 = ls_sort_key_intersection(&wedge, P(1, 2, 3), P(7, 1, 5), P(2, 9, 4));
    const double k2 = ls_sort_key_intersection(&wedge, P(7, 1, 5), P(2, 9, 4), P(1, 2, 3));
    CHECK(k1 == Approx(k2).epsilon(1e-13));
  }
}

TEST_CASE("sort keys: the clipped polygon and its empty-clip fallback", "[sort]") {
  const ls_sort_shaft wedge = make_shaft(shaft_of(0, 0, 0, 2, 0, 0, 1), 1, 12);
  SECTION("box then facet: (2,2,6) (14,2,6) (2,14,6) becomes (2,2,6) (10,2,6) (2,10,6)") {
    ls_sort_vec3d poly[LS_SORT_POLY_MAX];
    const int count = ls_sort_clipped_polygon(&wedge, 12, P(2, 2, 6), P(14, 2, 6), P(2, 14, 6), poly);
    REQUIRE(count == 3);
    check_point(poly[0], 2, 2, 6);
    check_point(poly[1], 10, 2, 6);
    check_point(poly[2], 2, 10, 6);
  }
  SECTION("a step that would empty the polygon leaves the last nonempty one") {
    ls_sort_vec3d poly[LS_SORT_POLY_MAX], scratch[LS_SORT_POLY_MAX];
    poly[0] = ls_sort_v3d(0, 0, 0);
    poly[1] = ls_sort_v3d(4, 0, 0);
    poly[2] = ls_sort_v3d(0, 4, 0);
    ls_sort_plane planes[3];
    planes[0].m = P(1, 0, 0), planes[0].h = 2;    // x <= 2: cuts
    planes[1].m = P(-1, 0, 0), planes[1].h = -3;  // x >= 3: nothing left
    planes[2].m = P(0, 1, 0), planes[2].h = 1;    // not applied any more
    int emptied = 0;
    const int count = ls_sort_clip_planes(poly, 3, planes, 3, scratch, &emptied);
    CHECK(emptied == 1);
    REQUIRE(count == 4);
    check_point(poly[0], 0, 0, 0);
    check_point(poly[1], 2, 0, 0);
    check_point(poly[2], 2, 2, 0);
    check_point(poly[3], 0, 4, 0);
  }
  SECTION("a triangle the shaft's facets remove keeps its box polygon") {
    // Shaft between patch (0, 0) of face 0 and patch (0, 0) of face 1, N = 2: y, z in [0, 6].
    const ls_sort_shaft low = make_shaft(shaft_of(0, 0, 0, 1, 0, 0, 2), 2, 12);
    ls_sort_vec3d poly[LS_SORT_POLY_MAX];
    const int count = ls_sort_clipped_polygon(&low, 12, P(1, 8, 1), P(5, 8, 1), P(3, 10, 1), poly);
    REQUIRE(count == 3);
    check_point(poly[1], 5, 8, 1);
    // Key 2 from the whole triangle: min x = 1 from the front, 12 - max x = 7 from the back.
    double front, back;
    ls_sort_keys_projection(&low, poly, count, &front, &back);
    CHECK(front == Approx(1.0).epsilon(1e-14));
    CHECK(back == Approx(7.0).epsilon(1e-14));
  }
}

TEST_CASE("sort keys: projection (key 2) and mean projection (key 3) on hand-computed shafts", "[sort]") {
  SECTION("along x: box-clipped triangle, front = min x, back = 12 - max x, mean = mean of x") {
    // (-6,6,6) (6,0,6) (6,12,6) clipped at x = 0: (0,3,6) (6,0,6) (6,12,6) (0,9,6).
    const ls_sort_shaft s = make_shaft(shaft_of(0, 0, 0, 1, 0, 0, 1), 1, 12);
    ls_sort_vec3d poly[LS_SORT_POLY_MAX];
    const int count = ls_sort_clipped_polygon(&s, 12, P(-6, 6, 6), P(6, 0, 6), P(6, 12, 6), poly);
    REQUIRE(count == 4);
    check_point(poly[0], 0, 3, 6);
    check_point(poly[3], 0, 9, 6);
    double front, back;
    ls_sort_keys_projection(&s, poly, count, &front, &back);
    CHECK(front == 0.0);
    CHECK(back == 6.0);
    CHECK(ls_sort_key_mean_projection(&s, poly, count) == 3.0);
  }
  SECTION("the wedge: polygon (2,2,6) (10,2,6) (2,10,6) on five differently directed rays") {
    // Front distances per vertex (times sqrt 2):
    //   centre (x - y + 6):  6, 14, -2      k=0 (x - y):        0, 8, -8
    //   k=1 (12 - y + z):   16, 16,  8      k=2 (x - y + 12):  12, 20,  4
    //   k=3 (x - z + 12):    8, 16,  8
    // min: -2, -8, 8, 4, 8 -> sum 10;  mean: 6, 0, 40/3, 12, 32/3 -> sum 42.
    // Back: centre 12 - 14 = -2, k=0 (origin (0,0,0) again) -8, k=1 24 - 16 = 8,
    //   k=2 24 - 20 = 4, k=3 24 - 16 = 8 -> sum 10.
    const ls_sort_shaft s = make_shaft(shaft_of(0, 0, 0, 2, 0, 0, 1), 1, 12);
    ls_sort_vec3d poly[LS_SORT_POLY_MAX];
    const int count = ls_sort_clipped_polygon(&s, 12, P(2, 2, 6), P(14, 2, 6), P(2, 14, 6), poly);
    REQUIRE(count == 3);
    double front, back;
    ls_sort_keys_projection(&s, poly, count, &front, &back);
    CHECK(front == Approx(10.0 / kRoot2 / 5.0).epsilon(1e-14));
    CHECK(back == Approx(10.0 / kRoot2 / 5.0).epsilon(1e-14));
    CHECK(ls_sort_key_mean_projection(&s, poly, count) == Approx(42.0 / kRoot2 / 5.0).epsilon(1e-14));
  }
  SECTION("N = 2, skew shaft from patch (0,0) of x = 0 to patch (1,1) of x = 12") {
    // All rays have direction (12, 6, 6), length 6 sqrt 6; the centre starts at
    // (0,3,3), corner k at (0, 6 du, 6 dv). The point (6,6,6) lies on the centre
    // ray, halfway: distance 3 sqrt 6 there; on corner ray k the distance is
    // (72 + 6 (6 - 6 du) + 6 (6 - 6 dv)) / (6 sqrt 6) = (12 + 6 - 6 du + 6 - 6 dv) / sqrt 6.
    const ls_sort_shaft s = make_shaft(shaft_of(0, 0, 0, 1, 1, 1, 2), 2, 12);
    CHECK(s.len[0] == std::sqrt(216.0));
    // A small triangle around (6, 6, 6) in the plane x = 6, inside the shaft.
    ls_sort_vec3d poly[LS_SORT_POLY_MAX];
    const int count = ls_sort_clipped_polygon(&s, 12, P(6, 5, 5), P(6, 7, 5), P(6, 6, 7), poly);
    REQUIRE(count == 3);
    const double r6 = std::sqrt(6.0);
    // Projections of a vertex (6, y, z) from origin (0, oy, oz): (72 + 6 (y - oy) + 6 (z - oz)) / (6 r6).
    auto proj = [&](double y, double z, double oy, double oz) { return (72 + 6 * (y - oy) + 6 * (z - oz)) / (6 * r6); };
    const double origins[5][2] = {{3, 3}, {0, 0}, {6, 0}, {6, 6}, {0, 6}};
    const double vy[3] = {5, 7, 6}, vz[3] = {5, 5, 7};
    double sum_min = 0, sum_mean = 0, sum_back = 0;
    for (int r = 0; r < 5; ++r) {
      double mn = 1e300, mx = -1e300, mean = 0;
      for (int v = 0; v < 3; ++v) {
        const double d = proj(vy[v], vz[v], origins[r][0], origins[r][1]);
        mn = std::min(mn, d);
        mx = std::max(mx, d);
        mean += d / 3;
      }
      sum_min += mn;
      sum_mean += mean;
      sum_back += 6 * r6 - mx;
    }
    double front, back;
    ls_sort_keys_projection(&s, poly, count, &front, &back);
    CHECK(front == Approx(sum_min / 5).epsilon(1e-13));
    CHECK(back == Approx(sum_back / 5).epsilon(1e-13));
    CHECK(ls_sort_key_mean_projection(&s, poly, count) == Approx(sum_mean / 5).epsilon(1e-13));
  }
}

TEST_CASE("projection sort builds a second list on the configuration of thesis Fig. 12", "[sort]") {
  // One voxel of 12 units, N = 1. The shaft from face x = 0 to face x = 12 is the
  // whole voxel; all its rays run along +x, so the front key is the smallest x
  // of a triangle and the back key 12 minus its largest x.
  //   triangle 0 ("green", short, in the middle):  x in [4, 6]: front 4, back 6;
  //   triangle 1 ("orange", long):                 x in [1, 11]: front 1, back 1.
  // From the front orange comes first; from the back orange comes first too,
  // which reading the front list backwards would get wrong.
  TestScene s = make_test_scene({tri({4, 3, 9}, {6, 3, 9}, {5, 9, 3}), tri({1, 2, 2}, {11, 2, 2}, {6, 10, 10})}, 1, 12,
                                1);
  s.build_line_space();
  const LineSpaceBuffers& L = *s.line_space;
  const int32_t shaft = shaft_of(0, 0, 0, 1, 0, 0, 1);
  REQUIRE(slice(L.lsCandList, L, 0, shaft) == std::vector<uint32_t>{0, 1});

  const SortedLineSpace p = sort_line_space(s.scene, L, SortMethod::projection);
  const std::vector<uint32_t> front = slice(p.lsCandList, L, 0, shaft), back = slice(p.lsCandListBack, L, 0, shaft);
  CHECK(front == std::vector<uint32_t>{1, 0});
  CHECK(back == std::vector<uint32_t>{1, 0});
  std::vector<uint32_t> reversed(front.rbegin(), front.rend());
  CHECK(back != reversed);
  uint32_t begin, end;
  L.shaft_range(0, shaft, begin, end);
  CHECK(p.distances[begin] == 1.0f);
  CHECK(p.distances[begin + 1] == 4.0f);
  CHECK(p.distancesBack[begin] == 1.0f);
  CHECK(p.distancesBack[begin + 1] == 6.0f);

  // Mean projection: mean x, green (4 + 6 + 5) / 3 = 5, orange (1 + 11 + 6) / 3 = 6.
  const SortedLineSpace m = sort_line_space(s.scene, L, SortMethod::mean_projection);
  CHECK(slice(m.lsCandList, L, 0, shaft) == std::vector<uint32_t>{0, 1});
  CHECK(m.distances[begin] == 5.0f);
  CHECK(m.distances[begin + 1] == 6.0f);
  CHECK(m.lsCandListBack.empty());
  CHECK(m.distancesBack.empty());
  CHECK(m.buffer_bytes().count("distancesBack") == 0);
  CHECK(p.buffer_bytes().at("distancesBack") == 4 * L.lsCandList.size());
}

TEST_CASE("sorted lists are permutations of the unsorted ones, in (key, index) order", "[sort]") {
  std::vector<LatticeTriangle> tris = random_lattice_triangles(2017, 14, 60);
  tris.push_back(tri({0, 30, 30}, {60, 30, 30}, {30, 50, 30}));  // in the face plane z = 30
  tris.push_back(tri({30, 30, 0}, {30, 30, 60}, {30, 31, 20}));  // along the voxel edge x = y = 30
  tris.push_back(tri({5, 5, 5}, {10, 10, 10}, {20, 20, 20}));    // degenerate (a segment)
  TestScene s = make_test_scene(tris, 2, 30, 3);
  s.build_line_space();
  const LineSpaceBuffers& L = *s.line_space;
  const ls_grid& g = s.scene.grid;

  std::vector<ls_sort_shaft> geometry(static_cast<size_t>(L.shafts_per_voxel));
  for (int32_t sh = 0; sh < L.shafts_per_voxel; ++sh) ls_sort_shaft_make(sh, g.patches, g.voxel_units, &geometry[sh]);

  for (SortMethod method : {SortMethod::none, SortMethod::intersection, SortMethod::projection,
                            SortMethod::mean_projection, SortMethod::depth_bound}) {
    INFO("method " << sort_method_name(method));
    const SortedLineSpace sorted = sort_line_space(s.scene, L, method);
    REQUIRE(sorted.lsCandList.size() == L.lsCandList.size());
    if (method == SortMethod::none) {
      CHECK(sorted.lsCandList == L.lsCandList);
      CHECK(sorted.distances.empty());
      continue;
    }
    REQUIRE(sorted.distances.size() == L.lsCandList.size());
    const bool two = has_back_lists(method);
    CHECK(sorted.lsCandListBack.size() == (two ? L.lsCandList.size() : 0u));
    uint64_t entries = 0;
    for (uint32_t v = 0; v < static_cast<uint32_t>(ls_voxel_count(g)); ++v) {
      if (!L.has_line_space(v)) continue;
      const ls_vec3l lo = ls_voxel_lo(g, v % g.res[0], (v / g.res[0]) % g.res[1], v / (g.res[0] * g.res[1]));
      for (int32_t sh = 0; sh < L.shafts_per_voxel; ++sh) {
        uint32_t begin, end;
        L.shaft_range(v, sh, begin, end);
        const std::vector<uint32_t> unsorted = slice(L.lsCandList, L, v, sh);
        for (int list = 0; list < (two ? 2 : 1); ++list) {
          const std::vector<uint32_t>& out = list == 0 ? sorted.lsCandList : sorted.lsCandListBack;
          const std::vector<float>& keys = list == 0 ? sorted.distances : sorted.distancesBack;
          std::vector<uint32_t> mine = slice(out, L, v, sh);
          std::vector<uint32_t> as_set = mine;
          std::sort(as_set.begin(), as_set.end());
          CHECK(as_set == unsorted);
          // Each entry's key, recomputed with the full plane sequence (no
          // per-voxel box cache), and the (key, index) order.
          double previous = -1e300;
          uint32_t previous_t = 0;
          for (uint32_t e = begin; e < end; ++e) {
            ++entries;
            const uint32_t t = out[e];
            ls_vec3l a, b, c;
            s.scene.lattice_triangle(t, a, b, c);
            a = ls_subl(a, lo), b = ls_subl(b, lo), c = ls_subl(c, lo);
            double key;
            if (method == SortMethod::intersection) {
              key = ls_sort_key_intersection(&geometry[sh], a, b, c);
            } else if (method == SortMethod::depth_bound) {
              double front, back;
              ls_early_out_keys(sh, g.patches, g.voxel_units, a, b, c, &front, &back);
              key = list == 0 ? front : back;
            } else {
              ls_sort_vec3d poly[LS_SORT_POLY_MAX];
              const int count = ls_sort_clipped_polygon(&geometry[sh], g.voxel_units, a, b, c, poly);
              REQUIRE(count >= 1);
              double front, back;
              ls_sort_keys_projection(&geometry[sh], poly, count, &front, &back);
              key = method == SortMethod::mean_projection ? ls_sort_key_mean_projection(&geometry[sh], poly, count)
                                                           : (list == 0 ? front : back);
            }
            REQUIRE(std::isfinite(key));
            CHECK(keys[e] == static_cast<float>(key));
            if (e > begin) CHECK((previous < key || (previous == key && previous_t < t)));
            previous = key;
            previous_t = t;
          }
        }
      }
    }
    CHECK(entries == L.lsCandList.size() * (two ? 2 : 1));
  }
}

TEST_CASE("equal keys are ordered by triangle index", "[sort]") {
  // Triangles 0 and 2 coincide; triangle 1 lies nearer to x = 0 in the same shafts.
  const LatticeTriangle far = tri({8, 2, 3}, {9, 10, 4}, {10, 5, 11});
  TestScene s = make_test_scene({far, tri({2, 2, 3}, {3, 10, 4}, {4, 5, 11}), far}, 1, 12, 1);
  s.build_line_space();
  const LineSpaceBuffers& L = *s.line_space;
  const int32_t shaft = shaft_of(0, 0, 0, 1, 0, 0, 1);
  REQUIRE(slice(L.lsCandList, L, 0, shaft) == std::vector<uint32_t>{0, 1, 2});
  for (SortMethod method : {SortMethod::intersection, SortMethod::projection, SortMethod::mean_projection}) {
    INFO("method " << sort_method_name(method));
    const SortedLineSpace sorted = sort_line_space(s.scene, L, method);
    CHECK(slice(sorted.lsCandList, L, 0, shaft) == std::vector<uint32_t>{1, 0, 2});
    if (method == SortMethod::projection) CHECK(slice(sorted.lsCandListBack, L, 0, shaft) == std::vector<uint32_t>{0, 2, 1});
    // In every shaft holding both, 0 comes before 2 and their keys are equal.
    for (int32_t sh = 0; sh < L.shafts_per_voxel; ++sh) {
      for (int list = 0; list < (method == SortMethod::projection ? 2 : 1); ++list) {
        const std::vector<uint32_t> mine = slice(list == 0 ? sorted.lsCandList : sorted.lsCandListBack, L, 0, sh);
        const auto p0 = std::find(mine.begin(), mine.end(), 0u), p2 = std::find(mine.begin(), mine.end(), 2u);
        CHECK((p0 == mine.end()) == (p2 == mine.end()));
        if (p0 != mine.end() && p2 != mine.end()) CHECK(p0 < p2);
      }
    }
  }
}

TEST_CASE("sort method names", "[sort]") {
  CHECK(parse_sort_method("none") == SortMethod::none);
  CHECK(parse_sort_method("intersection") == SortMethod::intersection);
  CHECK(parse_sort_method("projection") == SortMethod::projection);
  CHECK(parse_sort_method("mean-projection") == SortMethod::mean_projection);
  CHECK(parse_sort_method("depth-bound") == SortMethod::depth_bound);
  CHECK_THROWS_AS(parse_sort_method("mean_projection"), ls::Error);
  CHECK_THROWS_AS(parse_sort_method(""), ls::Error);
  for (SortMethod m : {SortMethod::none, SortMethod::intersection, SortMethod::projection, SortMethod::mean_projection,
                       SortMethod::depth_bound})
    CHECK(parse_sort_method(sort_method_name(m)) == m);
}

// Hidden (not run by ctest): sort time and memory of each method on the teapot,
// for thesis Tables 2-4. Run with: linespace_tests "[sort-timing]"
TEST_CASE("sort time and memory on the teapot", "[.][sort-timing]") {
  const Scene scene = load_scene(std::string(test_source_dir()) + "/scenes/teapot.json");
  const GridScene grid_scene = snap_to_lattice(scene, scene.grid, scene.patches);
  const VoxelGridBuffers grid = voxelize(grid_scene);
  std::clock_t cpu = std::clock();
  const LineSpaceBuffers L = build_line_space(grid_scene, grid);
  const double build_cpu_ms = 1000.0 * static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC;
  const uint64_t unsorted_bytes =
      4 * (L.offset_LS.size() + L.lineSpaces.size() + L.offset_LSCandList.size() + L.lsCandList.size());
  WARN("teapot: " << L.lsCandList.size() << " shaft entries, unsorted line space " << unsorted_bytes
                  << " bytes, build " << build_cpu_ms << " ms CPU");
  for (SortMethod method : {SortMethod::intersection, SortMethod::projection, SortMethod::mean_projection}) {
    const auto wall = std::chrono::steady_clock::now();
    cpu = std::clock();
    const SortedLineSpace sorted = sort_line_space(grid_scene, L, method);
    const double cpu_ms = 1000.0 * static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC;
    const double wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall).count();
    uint64_t bytes = unsorted_bytes - 4 * L.lsCandList.size();
    for (const auto& entry : sorted.buffer_bytes()) bytes += entry.second;
    WARN(sort_method_name(method) << ": sort " << cpu_ms << " ms CPU (" << wall_ms << " ms wall), line space "
                                  << bytes << " bytes (+" << 100.0 * (static_cast<double>(bytes) / unsorted_bytes - 1)
                                  << "% against unsorted)");
  }
}
