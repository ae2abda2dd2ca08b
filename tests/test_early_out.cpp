// Tests of the exact early-out (common/portable/early_out.h): its depth function, its
// keys and always-tested triangles, the depth-bound sort, and that the trace
// returns exactly what closest returns. The OpenCL side (the same sort and the
// same frames on the device) is in test_opencl_equivalence.cpp, the stress
// cases in test_stress.cpp.
#include <catch2/catch.hpp>

#include <random>

#include "common/portable/early_out.h"
#include "common/portable/trace_walk.h"
#include "reference/sort_candidates.h"
#include "test_scenes.h"

using namespace ls;

TEST_CASE("exact early-out: the depth function never decreases along a shaft's rays", "[early-out]") {
  for (int n : {1, 2, 3, 5}) {
    const ls_i64 units = 2 * n;
    for (int32_t shaft = 0; shaft < ls_shaft_count(n); ++shaft) {
      ls_vec3l c[8];
      ls_shaft_vertices(shaft, n, units, ls_v3l(0, 0, 0), c);
      const ls_vec3l w = ls_early_out_direction(shaft, n);
      // Every direction of the shaft is a positive combination of corner differences.
      for (int j = 0; j < 4; ++j)
        for (int k = 4; k < 8; ++k) {
          INFO("N = " << n << ", shaft " << shaft);
          CHECK(ls_dotl(w, ls_subl(c[k], c[j])) >= 0);
        }
      const int w1 = std::abs(static_cast<int>(w.x)) + std::abs(static_cast<int>(w.y)) + std::abs(static_cast<int>(w.z));
      CHECK(w1 == 2);
    }
  }
  // The rays the walk sends through a shaft, front or back: dot(w, d) >= 0 with the choice's w.
  ls_grid g;
  g.res[0] = g.res[1] = g.res[2] = 1;
  g.voxel_units = 60;
  g.patches = 3;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> pos(-100.0f, 160.0f);
  int chosen = 0;
  for (int i = 0; i < 20000; ++i) {
    const ls_vec3f o = ls_v3f(pos(rng), pos(rng), pos(rng)), t = ls_v3f(pos(rng), pos(rng), pos(rng));
    const ls_ray ray{o, ls_sub(t, o), 0.0f, LS_FLOAT_INF};
    ls_dda walk;
    if (!ls_dda_begin(g, ray, &walk)) continue;  // the voxel is the whole grid: its walk's first voxel
    const ls_shaft_choice choice = ls_choose_shaft_in_walk(g, ray, &walk);
    if (choice.shaft < 0) continue;
    ++chosen;
    const ls_early_out_shaft e = ls_early_out_begin(ray, choice.shaft, choice.front_to_back, g, ls_v3f(0, 0, 0));
    CHECK(e.g_slope >= 0.0f);
  }
  CHECK(chosen > 1000);
}

TEST_CASE("exact early-out: keys are the least depth over the vertices; odd triangles are always tested",
          "[early-out]") {
  const int n = 1;
  const ls_i64 units = 12;
  // Shaft from face x = 0 to face x = 12 (opposite faces, N = 1): w = (2, 0, 0).
  int ftb = 0;
  const int32_t straight = ls_shaft_id(ls_patch_id(0, 0, 0, n), ls_patch_id(1, 0, 0, n), n, &ftb);
  CHECK(ls_early_out_direction(straight, n).x == 2);
  double front, back;
  ls_early_out_keys(straight, n, units, ls_v3l(3, 1, 1), ls_v3l(5, 10, 2), ls_v3l(4, 3, 11), &front, &back);
  CHECK(front == 6.0);    // 2 * min x
  CHECK(back == -10.0);   // -2 * max x
  // No area; a sliver in the plane x = 2 (L^2 / 2A = 288 / 12 = 24 > 16); a fat
  // triangle in the plane x = 6, which every ray of the shaft crosses.
  ls_early_out_keys(straight, n, units, ls_v3l(1, 1, 1), ls_v3l(2, 2, 2), ls_v3l(3, 3, 3), &front, &back);
  CHECK(front == LS_EARLY_OUT_FIRST);
  ls_early_out_keys(straight, n, units, ls_v3l(2, 0, 0), ls_v3l(2, 12, 12), ls_v3l(2, 6, 7), &front, &back);
  CHECK(front == LS_EARLY_OUT_FIRST);
  ls_early_out_keys(straight, n, units, ls_v3l(2, 0, 0), ls_v3l(2, 12, 12), ls_v3l(2, 3, 9), &front, &back);
  CHECK(front == 4.0);  // L^2 / 2A = 288 / 72 = 4
  ls_early_out_keys(straight, n, units, ls_v3l(6, 0, 0), ls_v3l(6, 12, 0), ls_v3l(6, 0, 12), &front, &back);
  CHECK(front == 12.0);
  // A triangle in the plane y = 6: parallel to directions of the straight shaft, so a ray may graze it.
  ls_early_out_keys(straight, n, units, ls_v3l(2, 6, 1), ls_v3l(10, 6, 2), ls_v3l(5, 6, 11), &front, &back);
  CHECK(front == LS_EARLY_OUT_FIRST);
  CHECK(back == LS_EARLY_OUT_FIRST);
}

TEST_CASE("exact early-out: always-tested triangles lead the depth-bound lists", "[early-out][sort]") {
  // (The order itself is checked with the other sorts in test_sort_keys.cpp.)
  TestScene s = make_test_scene(random_lattice_triangles(77, 30, 120), 2, 60, 2);
  s.build_line_space();
  const LineSpaceBuffers& L = *s.line_space;
  const SortedLineSpace sorted = sort_line_space(s.scene, L, SortMethod::depth_bound);
  REQUIRE(sorted.lsCandListBack.size() == L.lsCandList.size());
  uint64_t always = 0;
  for (int list = 0; list < 2; ++list) {
    const std::vector<float>& keys = list == 0 ? sorted.distances : sorted.distancesBack;
    for (size_t e = 0; e < keys.size(); ++e) always += keys[e] == static_cast<float>(LS_EARLY_OUT_FIRST);
  }
  CHECK(always > 0);                          // the random soup has slivers and grazing planes
  CHECK(always < 2 * L.lsCandList.size());    // ... and triangles the stop rule may skip
  CHECK(has_back_lists(SortMethod::depth_bound));
}

namespace {
// Layers of small triangles in planes z = const, each layer a tiling of
// squares: a ray through the stack meets many candidates behind its hit.
TestScene layered_scene() {
  std::vector<LatticeTriangle> tris;
  for (int z = 4; z < 120; z += 9)
    for (int x = 0; x < 120; x += 12)
      for (int y = 0; y < 120; y += 12) {
        tris.push_back(tri({x, y, z}, {x + 12, y, z + 1}, {x + 12, y + 12, z + 2}));
        tris.push_back(tri({x, y, z}, {x + 12, y + 12, z + 2}, {x, y + 12, z + 1}));
      }
  TestScene s = make_test_scene(tris, 2, 60, 2);
  s.build_line_space();
  return s;
}
}  // namespace

TEST_CASE("exact early-out returns what closest returns, ray for ray, with fewer tests", "[early-out][trace]") {
  for (int scene_kind = 0; scene_kind < 2; ++scene_kind) {
    TestScene s;
    if (scene_kind == 0) {
      s = layered_scene();
    } else {
      s = make_test_scene(random_lattice_triangles(31, 60, 120), 2, 60, 2);
      s.build_line_space();
    }
    INFO((scene_kind == 0 ? "layers" : "random soup"));
    const SortedLineSpace sorted = sort_line_space(s.scene, *s.line_space, SortMethod::depth_bound);
    const LineSpaceTracer closest(s.scene, *s.grid, *s.line_space, &sorted, {LS_TRACE_CLOSEST, 2, 1, 0});
    const LineSpaceTracer early(s.scene, *s.grid, *s.line_space, &sorted, {LS_TRACE_EXACT_EARLY_OUT, 2, 1, 0});
    std::mt19937 rng(8);
    std::uniform_real_distribution<float> pos(-60.0f, 180.0f);
    TraceCounters closest_counts, early_counts, closest_shadow_counts, early_shadow_counts;
    size_t differ = 0, hits = 0, shadow_differ = 0, blocked = 0;
    for (int i = 0; i < 20000; ++i) {
      const ls_vec3f o = ls_v3f(pos(rng), pos(rng), pos(rng)), t = ls_v3f(pos(rng), pos(rng), pos(rng));
      const ls_ray r{o, ls_sub(t, o), 0.0f, LS_FLOAT_INF};
      const Hit a = closest.closest_hit(r, closest_counts), b = early.closest_hit(r, early_counts);
      differ += a.primitive != b.primitive || a.t != b.t;
      hits += a.found();
      // The segment from o to t as a shadow ray.
      const ls_ray segment{o, ls_sub(t, o), 0.0f, 1.0f};
      const bool sa = closest.occluded(segment, closest_shadow_counts), sb = early.occluded(segment, early_shadow_counts);
      shadow_differ += sa != sb;
      blocked += sa;
    }
    CHECK(differ == 0);
    CHECK(hits > 2000);
    CHECK(early_counts.triangle_tests <= closest_counts.triangle_tests);
    if (scene_kind == 0) CHECK(early_counts.triangle_tests < closest_counts.triangle_tests * 9 / 10);
    // Shadow rays (any hit) are not changed by it: the same answers from the same tests.
    CHECK(shadow_differ == 0);
    CHECK(blocked > 1000);
    CHECK(early_shadow_counts.triangle_tests == closest_shadow_counts.triangle_tests);
    WARN((scene_kind == 0 ? "layers" : "random soup") << ": " << blocked << " of 20000 shadow segments blocked"
         << "; triangle tests, closest " << closest_counts.triangle_tests << ", exact early-out "
         << early_counts.triangle_tests);
  }
}

TEST_CASE("exact early-out refuses lists of another sort", "[early-out]") {
  TestScene s = layered_scene();
  const SortedLineSpace other = sort_line_space(s.scene, *s.line_space, SortMethod::intersection);
  CHECK_THROWS_WITH(LineSpaceTracer(s.scene, *s.grid, *s.line_space, &other, {LS_TRACE_EXACT_EARLY_OUT, 2, 1, 0}),
                    Catch::Contains("depth-bound"));
}
