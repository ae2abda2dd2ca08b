// Tests of the empty distance (common/portable/empty_space.h): its values, and that the
// walk which steps over empty voxels with it takes the same steps as before.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <random>

#include "common/walk_structure.h"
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

namespace {

// Every field of the walk's state, bit for bit (floats compared as values,
// and +-0 or NaN do not occur in a walk's parameters).
bool same_walk(const ls_dda& a, const ls_dda& b) {
  for (int k = 0; k < 3; ++k)
    if (a.cell[k] != b.cell[k] || a.step[k] != b.step[k] || a.t_next[k] != b.t_next[k] ||
        a.t_prev[k] != b.t_prev[k] || a.t_after[k] != b.t_after[k] || a.after_face[k] != b.after_face[k] ||
        a.o[k] != b.o[k] || a.d[k] != b.d[k])
      return false;
  return a.t_enter == b.t_enter && a.t_exit == b.t_exit && a.t_end == b.t_end;
}

int chebyshev(const ls_i32* a, const ls_i32* b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

}  // namespace

TEST_CASE("a jump over an empty cube lands where the DDA's steps first leave it, in their state",
          "[grid][empty][dda]") {
  std::mt19937 rng(23);
  const ls_grid grids[] = {grid_of(16, 16, 16), grid_of(40, 3, 7), grid_of(1, 30, 2), grid_of(9, 9, 9)};
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), dir(-1.0f, 1.0f);
  std::uniform_int_distribution<int> small(-3, 3), radius_of(0, 10);
  long jumps = 0, landed = 0;
  for (const ls_grid& g : grids) {
    const float extent[3] = {float(g.res[0] * g.voxel_units), float(g.res[1] * g.voxel_units),
                             float(g.res[2] * g.voxel_units)};
    for (int i = 0; i < 12000; ++i) {
      ls_ray r;
      // Origins around the grid; every third on the lattice (rays through
      // voxel edges and corners), directions with exact ties in the stiff ones.
      float o[3], d[3];
      for (int k = 0; k < 3; ++k) {
        o[k] = (unit(rng) * 1.4f - 0.2f) * extent[k];
        d[k] = dir(rng);
        if (i % 3 == 0) o[k] = std::round(o[k] / g.voxel_units) * g.voxel_units;
        if (i % 4 == 0) d[k] = float(small(rng));                       // axis-aligned, diagonal, zero
        if (i % 17 == 0 && k == 1) d[k] = (i % 2 ? 1e-7f : -1e-7f);     // nearly parallel
        if (i % 19 == 0 && k == 2) d[k] = -0.0f;
      }
      r.o = ls_v3f(o[0], o[1], o[2]);
      r.d = ls_v3f(d[0], d[1], d[2]);
      r.tmin = 0.0f;
      r.tmax = i % 5 == 0 ? unit(rng) * 3.0f * extent[0] : LS_FLOAT_INF;
      ls_dda start;
      if (!ls_dda_begin(g, r, &start)) continue;
      // Walk a few steps first, so jumps start from every kind of state.
      for (int s = int(rng() % 4); s > 0; --s)
        if (!ls_dda_next(g, &start)) break;
      if (start.t_exit >= start.t_end && rng() % 2) continue;
      const ls_i32 radius = radius_of(rng);
      ls_dda jumped = start, stepped = start;
      float t_cube_exit = 0.0f;
      const int jump_lands = ls_dda_jump(g, &jumped, radius, &t_cube_exit);
      // The steps: until the first voxel outside the cube, or the walk's end.
      int step_lands = 0;
      float t_last_exit_inside = stepped.t_exit;
      while (ls_dda_next(g, &stepped)) {
        if (chebyshev(stepped.cell, start.cell) > radius) {
          step_lands = 1;
          break;
        }
        t_last_exit_inside = stepped.t_exit;
      }
      INFO("grid " << g.res[0] << "x" << g.res[1] << "x" << g.res[2] << " ray " << i << " radius " << radius);
      ++jumps;
      REQUIRE(jump_lands == step_lands);
      if (!jump_lands) continue;
      ++landed;
      REQUIRE(same_walk(jumped, stepped));
      // No voxel inside the cube ends later than the crossing that leaves it.
      REQUIRE(t_last_exit_inside <= t_cube_exit);
      REQUIRE(jumped.t_enter == std::max(t_cube_exit, start.t_enter));
    }
  }
  INFO("jumps " << jumps << ", landed " << landed);
  CHECK(landed > 5000);
  CHECK(jumps - landed > 1000);  // walks that end inside the cube are covered too
}
