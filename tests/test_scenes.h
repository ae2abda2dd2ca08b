// test_scenes.h: small hand-made scenes in lattice coordinates for the tests.
#ifndef LINESPACE_TESTS_TEST_SCENES_H
#define LINESPACE_TESTS_TEST_SCENES_H

#include <array>
#include <memory>
#include <random>
#include <vector>

#include "common/grid_scene.h"
#include "reference/linespace_build.h"
#include "reference/trace_grid.h"
#include "reference/trace_linespace.h"
#include "reference/voxelize.h"

namespace ls {

// A GridScene made directly from lattice triangles (no world space: one lattice
// unit per world unit), with its voxel grid and a grid tracer.
struct TestScene {
  GridScene scene;
  std::unique_ptr<VoxelGridBuffers> grid;
  std::unique_ptr<GridTracer> tracer;
  std::unique_ptr<LineSpaceBuffers> line_space;
  std::unique_ptr<LineSpaceTracer> ls_tracer;

  // Build the line space on top of the grid (not done by make_test_scene).
  void build_line_space() {
    line_space = std::make_unique<LineSpaceBuffers>(ls::build_line_space(scene, *grid));
    ls_tracer = std::make_unique<LineSpaceTracer>(scene, *grid, *line_space);
  }
  Hit trace_line_space(const ls_ray& r, TraceCounters* counters = nullptr) const {
    TraceCounters c;
    return ls_tracer->closest_hit(r, counters ? *counters : c);
  }

  Hit trace_grid(const ls_ray& r) const {
    TraceCounters c;
    return tracer->closest_hit(r, c);
  }
  // Closest hit over all triangles, no structure: what every tracer must find.
  Hit trace_brute_force(const ls_ray& r) const {
    Hit best;
    const ls_ray_shear shear = ls_make_shear(r.d);
    for (size_t t = 0; t < scene.triangle_count(); ++t) {
      float d;
      const ls_vec3f* p = &scene.triangle_vertices[3 * t];
      if (ls_intersect_triangle(r, shear, p[0], p[1], p[2], &d) && closer(d, static_cast<uint32_t>(t), best)) {
        best.t = d;
        best.primitive = static_cast<uint32_t>(t);
      }
    }
    return best;
  }
};

using LatticeTriangle = std::array<std::array<int, 3>, 3>;
inline LatticeTriangle tri(std::array<int, 3> a, std::array<int, 3> b, std::array<int, 3> c) { return {a, b, c}; }

// `count` triangles with random lattice vertices in [0, top]^3 (seeded).
inline std::vector<LatticeTriangle> random_lattice_triangles(unsigned seed, int count, int top) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> coord(0, top);
  std::vector<LatticeTriangle> tris;
  for (int i = 0; i < count; ++i)
    tris.push_back(tri({coord(rng), coord(rng), coord(rng)}, {coord(rng), coord(rng), coord(rng)},
                       {coord(rng), coord(rng), coord(rng)}));
  return tris;
}

inline TestScene make_test_scene(const std::vector<LatticeTriangle>& triangles, int resolution, int voxel_units,
                                 int patches = 5) {
  TestScene s;
  GridScene& g = s.scene;
  g.grid.res[0] = g.grid.res[1] = g.grid.res[2] = resolution;
  g.grid.voxel_units = voxel_units;
  g.grid.patches = patches;
  const int top = resolution * voxel_units;
  for (const LatticeTriangle& tri : triangles) {
    std::array<uint32_t, 3> idx;
    for (int i = 0; i < 3; ++i) {
      std::array<int32_t, 3> p;
      for (int k = 0; k < 3; ++k) p[k] = std::min(std::max(tri[i][k], 0), top);  // lattice is clamped to the grid
      idx[i] = static_cast<uint32_t>(g.lattice_vertices.size());
      g.lattice_vertices.push_back(p);
      g.triangle_vertices.push_back(ls_v3f(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])));
    }
    g.triangles.push_back(idx);
    g.albedo.push_back(ls_v3f(0.8f, 0.8f, 0.8f));
  }
  g.shading.units_per_world = g.shading.world_per_unit = ls_v3f(1, 1, 1);
  g.shading.shadow_offset = 0.01f;
  g.shading.ambient = LS_AMBIENT;
  g.shading.cast_shadows = 1;
  s.grid = std::make_unique<VoxelGridBuffers>(voxelize(g));
  s.tracer = std::make_unique<GridTracer>(s.scene, *s.grid);
  return s;
}

}  // namespace ls

#endif
