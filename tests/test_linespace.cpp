// Tests of the reference line space: buffer invariants, and the exact tracer
// against the grid on rays aimed at patch borders, patch corners and voxel
// edges, and on random rays. Where the two report different triangles, the
// difference is judged exactly (hit_judgement.h): neither may be proven
// wrong; near ties are allowed and counted (docs/line_space.md).
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "test_scenes.h"
#include "validation/hit_judgement.h"

using namespace ls;

namespace {

// A few random triangles inside a 3x3x3 grid of 60-unit voxels, plus some that
// lie in voxel face planes and along voxel edges.
TestScene random_scene(unsigned seed, int patches) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> coord(0, 180);
  std::vector<LatticeTriangle> tris;
  for (int i = 0; i < 12; ++i)
    tris.push_back(tri({coord(rng), coord(rng), coord(rng)}, {coord(rng), coord(rng), coord(rng)},
                       {coord(rng), coord(rng), coord(rng)}));
  tris.push_back(tri({0, 60, 60}, {180, 60, 60}, {90, 120, 60}));   // in the face plane z = 60
  tris.push_back(tri({60, 60, 0}, {60, 60, 180}, {60, 62, 90}));    // along the voxel edge x = y = 60
  tris.push_back(tri({12, 0, 24}, {36, 0, 24}, {24, 0, 48}));       // on the grid's outer face y = 0
  TestScene s = make_test_scene(tris, 3, 60, patches);
  s.build_line_space();
  return s;
}

}  // namespace

TEST_CASE("line space buffers keep their invariants", "[linespace]") {
  for (int patches : {1, 2, 3}) {
    const TestScene s = random_scene(7 + patches, patches);
    const LineSpaceBuffers& L = *s.line_space;
    const VoxelGridBuffers& G = *s.grid;
    const uint32_t voxels = static_cast<uint32_t>(ls_voxel_count(L.grid));
    REQUIRE(L.shafts_per_voxel == 15 * patches * patches * patches * patches);
    REQUIRE(L.offset_LSCandList.size() == voxels + 1u);
    CHECK(L.offset_LSCandList.back() == L.lsCandList.size());
    uint32_t expected_ls = 0;
    for (uint32_t v = 0; v < voxels; ++v) {
      CHECK(L.offset_LSCandList[v] <= L.offset_LSCandList[v + 1]);
      if (G.count(v) == 0) {
        // Empty voxels get no line space and no candidates.
        CHECK(L.offset_LS[v] == LS_NO_LINESPACE);
        CHECK(L.offset_LSCandList[v] == L.offset_LSCandList[v + 1]);
        continue;
      }
      CHECK(L.offset_LS[v] == expected_ls);
      expected_ls += L.shafts_per_voxel;
      const uint32_t* voxel_first = &G.voxelCandList[G.begin(v)];
      const uint32_t* voxel_last = voxel_first + G.count(v);
      uint32_t previous_end = L.offset_LSCandList[v];
      for (int32_t shaft = 0; shaft < L.shafts_per_voxel; ++shaft) {
        uint32_t begin, end;
        L.shaft_range(v, shaft, begin, end);
        // Prefix sums are monotone and contiguous.
        CHECK(begin == previous_end);
        CHECK(begin <= end);
        previous_end = end;
        for (uint32_t i = begin; i < end; ++i) {
          // Ascending triangle index, and each candidate is one of the voxel's.
          if (i > begin) CHECK(L.lsCandList[i - 1] < L.lsCandList[i]);
          CHECK(std::binary_search(voxel_first, voxel_last, L.lsCandList[i]));
        }
      }
      CHECK(previous_end == L.offset_LSCandList[v + 1]);
    }
    CHECK(expected_ls == L.lineSpaces.size());
  }
}

namespace {

// Counts of the rays on which the line space and the grid report different
// triangles, judged exactly.
struct GridAgreement {
  size_t differ = 0, near_ties = 0;
};

// Line space hit l against grid hit g on ray r: the same triangle at the same
// float distance (the same float test), or a difference no side is proven wrong on.
void check_against_grid(const TestScene& s, const ls_ray& r, const Hit& l, const Hit& g, GridAgreement& a) {
  if (l.primitive == g.primitive) {
    CHECK(l.t == g.t);
    return;
  }
  ++a.differ;
  const HitJudgement j = judge_hits(s.scene, r, l.primitive, g.primitive);
  CHECK(j.a != HitSide::wrong);
  CHECK(j.b != HitSide::wrong);
  // A tie or near tie only where the geometry allows one: the ray passes within
  // float resolution of a triangle's boundary, or meets two at nearly one distance.
  CHECK(near_tie_possible(s.scene, r));
  a.near_ties += j.a == HitSide::near || j.b == HitSide::near;
}

}  // namespace

TEST_CASE("exact line space tracer agrees with the grid on rays at patch borders", "[linespace]") {
  const int patches = 3;
  const TestScene s = random_scene(99, patches);
  const int units = s.scene.grid.voxel_units, step = units / patches, top = 3 * units;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> jitter(-200.0f, 400.0f);
  size_t rays = 0, hits = 0;
  TraceCounters counters;
  GridAgreement agreement;
  // Targets: every patch corner lattice point of every voxel face plane, which
  // covers patch borders, patch corners, voxel edges and voxel corners. Origins:
  // random points around and inside the grid, and axis-aligned ones.
  for (int x = 0; x <= top; x += step)
    for (int y = 0; y <= top; y += step)
      for (int z = 0; z <= top; z += step) {
        for (float nudge : {0.0f, 0.01f, -0.01f}) {
        // Exactly on the lattice point, and just off it (beyond the rounding
        // margin, so the shaft is chosen, right next to a patch border).
        const ls_vec3f target = ls_v3f(x + nudge, y - nudge, z + 0.5f * nudge);
        ls_vec3f origins[4] = {ls_v3f(jitter(rng), jitter(rng), jitter(rng)), ls_v3f(jitter(rng), jitter(rng), -50.0f),
                               ls_v3f(target.x, target.y, -37.0f), ls_v3f(-41.0f, target.y, target.z)};
        for (const ls_vec3f& o : origins) {
          const ls_ray r{o, ls_sub(target, o), 0.0f, LS_FLOAT_INF};
          if (r.d.x == 0.0f && r.d.y == 0.0f && r.d.z == 0.0f) continue;
          const Hit g = s.trace_grid(r);
          const Hit l = s.trace_line_space(r, &counters);
          ++rays;
          hits += g.found();
          INFO("ray from (" << o.x << "," << o.y << "," << o.z << ") to (" << x << "," << y << "," << z << ")");
          check_against_grid(s, r, l, g, agreement);
        }
        }
      }
  WARN(rays << " rays at and next to patch corners: " << hits << " hit; " << counters.shaft_fallbacks << " of "
            << counters.shaft_lookups << " shaft lookups fell back to the voxel list; " << agreement.differ
            << " differ from the grid (" << agreement.near_ties << " near ties)");
  CHECK(hits > rays / 10);
}

TEST_CASE("exact line space tracer agrees with the grid on random rays", "[linespace]") {
  const TestScene s = random_scene(1234, 2);
  std::mt19937 rng(77);
  std::uniform_real_distribution<float> pos(-100.0f, 280.0f);
  TraceCounters counters;
  GridAgreement agreement;
  size_t hits = 0;
  for (int i = 0; i < 20000; ++i) {
    const ls_vec3f o = ls_v3f(pos(rng), pos(rng), pos(rng)), t = ls_v3f(pos(rng), pos(rng), pos(rng));
    const ls_ray r{o, ls_sub(t, o), 0.0f, LS_FLOAT_INF};
    const Hit g = s.trace_grid(r);
    const Hit l = s.trace_line_space(r, &counters);
    hits += g.found();
    check_against_grid(s, r, l, g, agreement);
  }
  WARN("random rays: " << hits << " of 20000 hit; " << counters.shaft_fallbacks << " of " << counters.shaft_lookups
                       << " shaft lookups fell back; " << agreement.differ << " differ from the grid ("
                       << agreement.near_ties << " near ties)");
  // Floors, so that the test cannot pass with every ray missing or no shaft read.
  CHECK(hits > 2000);
  CHECK(counters.shaft_lookups > 10000);
}
