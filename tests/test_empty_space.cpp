// Tests of the empty distance (common/empty_space.h): its values, and that the
// walk which steps over empty voxels with it takes the same steps as before.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <random>

#include "reference/walk_structure.h"
#include "test_scenes.h"

using namespace ls;

namespace {

ls_grid grid_of(int rx, int ry, int rz) {
  ls_grid g;
  g.res[0] = rx;
  g.res[1] = ry;
  g.res[2] = rz;
  g.voxel_units = 10;
  g.patches = 2;
  return g;
}

// offset_VoxelCandList of a grid whose voxel v has counts[v] candidates.
std::vector<uint32_t> offsets_of(const std::vector<uint32_t>& counts) {
  std::vector<uint32_t> offsets(counts.size() + 1, 0);
  for (size_t v = 0; v < counts.size(); ++v) offsets[v + 1] = offsets[v] + counts[v];
  return offsets;
}

// The definition: the Chebyshev distance to the nearest voxel with
// candidates, capped; by brute force over all pairs.
std::vector<uint8_t> brute_force_distances(const ls_grid& g, const std::vector<uint32_t>& counts) {
  std::vector<uint8_t> out(counts.size());
  for (int z = 0; z < g.res[2]; ++z)
    for (int y = 0; y < g.res[1]; ++y)
      for (int x = 0; x < g.res[0]; ++x) {
        int best = LS_EMPTY_DISTANCE_MAX;
        for (int w = 0; w < g.res[2]; ++w)
          for (int v = 0; v < g.res[1]; ++v)
            for (int u = 0; u < g.res[0]; ++u)
              if (counts[static_cast<size_t>(ls_voxel_index(g, u, v, w))] > 0)
                best = std::min(best, std::max({std::abs(u - x), std::abs(v - y), std::abs(w - z)}));
        out[static_cast<size_t>(ls_voxel_index(g, x, y, z))] = static_cast<uint8_t>(best);
      }
  return out;
}

}  // namespace

TEST_CASE("empty distance is the capped Chebyshev distance to the nearest voxel with candidates", "[grid][empty]") {
  std::mt19937 rng(7);
  struct Case {
    int rx, ry, rz;
    double density;
  };
  const Case cases[] = {{1, 1, 1, 0.0}, {1, 1, 1, 1.0}, {7, 5, 9, 0.02}, {7, 5, 9, 0.2}, {12, 12, 12, 0.005},
                        {40, 3, 2, 0.01}, {2, 45, 3, 0.0}, {70, 1, 1, 0.0}, {16, 16, 16, 0.5}};
  for (const Case& c : cases) {
    const ls_grid g = grid_of(c.rx, c.ry, c.rz);
    std::vector<uint32_t> counts(static_cast<size_t>(ls_voxel_count(g)), 0);
    std::bernoulli_distribution occupied(c.density);
    for (uint32_t& n : counts) n = occupied(rng) ? 1 + rng() % 3 : 0;
    INFO(c.rx << "x" << c.ry << "x" << c.rz << " density " << c.density);
    CHECK(empty_distances(g, offsets_of(counts)) == brute_force_distances(g, counts));
  }
  // A single voxel with candidates at one end of a long row: the distances
  // grow by one per voxel up to the cap.
  const ls_grid row = grid_of(70, 1, 1);
  std::vector<uint32_t> counts(70, 0);
  counts[0] = 1;
  const std::vector<uint8_t> d = empty_distances(row, offsets_of(counts));
  for (int x = 0; x < 70; ++x) CHECK(d[static_cast<size_t>(x)] == std::min(x, LS_EMPTY_DISTANCE_MAX));
}

TEST_CASE("the walk steps over empty voxels exactly as it walks them", "[grid][linespace][empty]") {
  // Small triangles scattered through a 16^3 grid: most voxels are empty.
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> centre(0, 160), offset(-6, 6);
  std::vector<LatticeTriangle> tris;
  for (int i = 0; i < 60; ++i) {
    const std::array<int, 3> c = {centre(rng), centre(rng), centre(rng)};
    LatticeTriangle t;
    for (auto& p : t)
      for (int k = 0; k < 3; ++k) p[k] = c[k] + offset(rng);
    tris.push_back(t);
  }
  TestScene s = make_test_scene(tris, 16, 10, 2);
  s.build_line_space();
  const VoxelGridBuffers& grid = *s.grid;
  REQUIRE(*std::max_element(grid.emptyDistance.begin(), grid.emptyDistance.end()) >= 4);  // long empty runs exist

  const ls_trace_method closest = {LS_TRACE_CLOSEST, 2, 1, 0};
  const ls_structure structures[] = {grid_walk_structure(s.scene, grid),
                                     thesis_walk_structure(s.scene, grid, *s.line_space, nullptr, closest)};
  std::uniform_real_distribution<float> inside(-20.0f, 180.0f), dir(-1.0f, 1.0f), tmax(20.0f, 400.0f);
  int hits = 0;
  for (const ls_structure& skipping : structures) {
    REQUIRE(skipping.emptyDistance != nullptr);
    ls_structure stepping = skipping;
    stepping.emptyDistance = nullptr;
    for (int i = 0; i < 4000; ++i) {
      ls_ray r;
      r.o = ls_v3f(inside(rng), inside(rng), inside(rng));
      r.d = ls_v3f(dir(rng), dir(rng), dir(rng));
      if (i % 2 == 0) {
        // Half the rays aim at a triangle's centroid.
        const ls_vec3f* v = &s.scene.triangle_vertices[3 * (rng() % tris.size())];
        r.d = ls_sub(ls_scale(ls_add(ls_add(v[0], v[1]), v[2]), 1.0f / 3.0f), r.o);
      }
      // Some rays along an axis or in a plane (zero components), some short.
      if (i % 7 == 0) r.d.y = 0.0f;
      if (i % 11 == 0) r.d = ls_v3f(0.0f, 0.0f, i % 2 ? 1.0f : -1.0f);
      if (i % 13 == 0) r.d.x = -0.0f;
      r.tmin = 0.0f;
      r.tmax = i % 3 == 0 ? tmax(rng) : LS_FLOAT_INF;
      ls_counts a = {0, 0, 0, 0}, b = {0, 0, 0, 0};
      const ls_hit ha = ls_trace_closest(&skipping, r, &a), hb = ls_trace_closest(&stepping, r, &b);
      INFO("ray " << i << " structure " << skipping.structure);
      REQUIRE(ha.primitive == hb.primitive);
      REQUIRE((ha.t == hb.t || ha.primitive == LS_NO_HIT));
      REQUIRE(a.triangle_tests == b.triangle_tests);
      REQUIRE(a.shaft_lookups == b.shaft_lookups);
      REQUIRE(a.shaft_fallbacks == b.shaft_fallbacks);
      REQUIRE(ls_trace_occluded(&skipping, r, &a) == ls_trace_occluded(&stepping, r, &b));
      REQUIRE(a.triangle_tests == b.triangle_tests);
      hits += ha.primitive != LS_NO_HIT;
    }
  }
  CHECK(hits > 1000);  // the rays do meet triangles
}
