// grid_scene.cpp: choose the lattice of grid space and snap the scene onto it.
#include "common/grid_scene.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/error.h"
#include "common/portable/exact_predicates.h"

namespace ls {

std::array<int, 3> cubic_grid_resolution(const std::array<double, 3>& extent, int longest_axis) {
  const double voxel = std::max({extent[0], extent[1], extent[2]}) / longest_axis;
  std::array<int, 3> res;
  for (int k = 0; k < 3; ++k) res[k] = std::max(1, static_cast<int>(std::ceil(extent[k] / voxel - 1e-9)));
  return res;
}

void GridScene::lattice_triangle(size_t t, ls_vec3l& a, ls_vec3l& b, ls_vec3l& c) const {
  auto corner = [&](uint32_t v) {
    const auto& p = lattice_vertices[v];
    return ls_v3l(p[0], p[1], p[2]);
  };
  a = corner(triangles[t][0]);
  b = corner(triangles[t][1]);
  c = corner(triangles[t][2]);
}

std::vector<int32_t> GridScene::packed_lattice_triangles() const {
  std::vector<int32_t> out;
  out.reserve(9 * triangle_count());
  for (const auto& tri : triangles)
    for (uint32_t v : tri) out.insert(out.end(), lattice_vertices[v].begin(), lattice_vertices[v].end());
  return out;
}

ls_vec3f GridScene::to_grid(ls_vec3f world) const {
  const double w[3] = {world.x, world.y, world.z};
  double g[3];
  for (int k = 0; k < 3; ++k) g[k] = (w[k] - world_lo[k]) * units_per_world[k];
  return ls_v3f(static_cast<float>(g[0]), static_cast<float>(g[1]), static_cast<float>(g[2]));
}

GridScene snap_to_lattice(const Scene& scene, const GridRequest& request, int patches) {
  if (scene.triangles.empty()) throw Error("scene '" + scene.name + "' has no triangles");
  if (request.is_automatic() || patches == kAutoPatches)
    throw Error("scene '" + scene.name + "': grid and patches 'auto' must be chosen (resolve_auto_settings) before snapping");
  if (patches < 1 || patches > kMaxPatches)
    throw Error(fmt::format("patches must be in 1..{}, got {}", kMaxPatches, patches));
  // A scene made in code has not been through the loaders' checks: every index
  // in range, every used vertex and every light finite, one albedo per triangle.
  if (scene.albedo.size() != scene.triangles.size())
    throw Error(fmt::format("scene '{}' has {} albedo colours for {} triangles", scene.name, scene.albedo.size(),
                            scene.triangles.size()));
  for (size_t t = 0; t < scene.triangles.size(); ++t)
    for (uint32_t v : scene.triangles[t]) {
      if (v >= scene.positions.size())
        throw Error(fmt::format("scene '{}': triangle {} uses vertex {}, but there are only {} vertices", scene.name,
                                t, v, scene.positions.size()));
      const ls_vec3f& p = scene.positions[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw Error(fmt::format("scene '{}': vertex {} of triangle {} has a non-finite coordinate ({}, {}, {})",
                                scene.name, v, t, p.x, p.y, p.z));
    }
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const ls_vec3f& p = scene.lights[i].position;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error(fmt::format("scene '{}': light {} has a non-finite position ({}, {}, {})", scene.name, i, p.x, p.y, p.z));
  }
  const Bounds bounds = scene_bounds(scene);
  std::array<double, 3> extent;
  for (int k = 0; k < 3; ++k) extent[k] = bounds.hi[k] - bounds.lo[k];
  const double longest = std::max({extent[0], extent[1], extent[2]});
  if (!std::isfinite(longest)) throw Error("scene '" + scene.name + "' is too large: its extent overflows");
  if (!(longest > 0.0)) throw Error("scene '" + scene.name + "' has no extent: all vertices coincide");

  // Resolve the voxel counts and the world size of a voxel along each axis.
  std::array<int, 3> res;
  std::array<double, 3> voxel_world;
  if (request.is_per_axis()) {
    for (int k = 0; k < 3; ++k) {
      res[k] = request.per_axis[k];
      if (res[k] < 1) throw Error(fmt::format("grid resolution must be positive, got {}", res[k]));
      // A flat axis keeps the voxel size of the longest axis.
      voxel_world[k] = extent[k] > 0.0 ? extent[k] / res[k] : longest / res[k];
    }
  } else {
    const int r = request.longest_axis;
    if (r < 1) throw Error(fmt::format("grid resolution must be positive, got {}", r));
    res = cubic_grid_resolution(extent, r);
    for (int k = 0; k < 3; ++k) voxel_world[k] = longest / r;
  }

  // Voxel ids are int32 (grid_layout.h).
  if (static_cast<long long>(res[0]) * res[1] * res[2] > 0x7FFFFFFFLL)
    throw Error(fmt::format("grid of {}x{}x{} voxels has more than 2^31 - 1 voxels", res[0], res[1], res[2]));

  // Lattice units per voxel: a multiple of N, with the whole grid within 2^20 units.
  const int r_max = std::max({res[0], res[1], res[2]});
  const long long per_voxel = (static_cast<long long>(LS_LATTICE_MAX_UNITS) / (static_cast<long long>(r_max) * patches)) * patches;
  if (per_voxel < patches)
    throw Error(fmt::format("grid of {} voxels with {} patches is too fine for the 2^20 lattice", r_max, patches));

  GridScene gs;
  gs.grid.res[0] = res[0];
  gs.grid.res[1] = res[1];
  gs.grid.res[2] = res[2];
  gs.grid.voxel_units = static_cast<ls_i32>(per_voxel);
  gs.grid.patches = patches;
  for (int k = 0; k < 3; ++k) {
    gs.world_lo[k] = bounds.lo[k];
    gs.units_per_world[k] = static_cast<double>(per_voxel) / voxel_world[k];
    // The shading keeps both scales as float: they must be finite and nonzero there.
    const float up = static_cast<float>(gs.units_per_world[k]), down = static_cast<float>(1.0 / gs.units_per_world[k]);
    if (!std::isfinite(up) || !std::isfinite(down) || up == 0.0f || down == 0.0f)
      throw Error(fmt::format("scene '{}' of size {} is too small or too large for float grid space", scene.name,
                              longest));
  }

  // Snap every vertex to its nearest lattice point, clamped into the grid.
  gs.lattice_vertices.resize(scene.positions.size());
  for (size_t v = 0; v < scene.positions.size(); ++v) {
    const double p[3] = {scene.positions[v].x, scene.positions[v].y, scene.positions[v].z};
    for (int k = 0; k < 3; ++k) {
      const double units = std::round((p[k] - gs.world_lo[k]) * gs.units_per_world[k]);
      const double top = static_cast<double>(res[k]) * per_voxel;
      gs.lattice_vertices[v][k] = static_cast<int32_t>(std::clamp(units, 0.0, top));
    }
  }

  // Triangles as floats for the tracers: the lattice integers, exactly.
  gs.triangles = scene.triangles;
  gs.albedo = scene.albedo;
  gs.triangle_vertices.resize(3 * scene.triangles.size());
  for (size_t t = 0; t < scene.triangles.size(); ++t)
    for (int i = 0; i < 3; ++i) {
      const auto& p = gs.lattice_vertices[scene.triangles[t][i]];
      gs.triangle_vertices[3 * t + i] =
          ls_v3f(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
    }

  // Lights and shading parameters in grid space.
  for (const PointLight& light : scene.lights) {
    if (gs.lights.size() == LS_MAX_LIGHTS) throw Error(fmt::format("at most {} lights are supported", LS_MAX_LIGHTS));
    gs.lights.push_back(ls_light{gs.to_grid(light.position), light.color});
  }
  gs.shading.units_per_world = ls_v3f(static_cast<float>(gs.units_per_world[0]), static_cast<float>(gs.units_per_world[1]),
                                      static_cast<float>(gs.units_per_world[2]));
  gs.shading.world_per_unit = ls_v3f(static_cast<float>(1.0 / gs.units_per_world[0]), static_cast<float>(1.0 / gs.units_per_world[1]),
                                     static_cast<float>(1.0 / gs.units_per_world[2]));
  gs.shading.background = scene.background;
  gs.shading.ambient = LS_AMBIENT;
  gs.shading.shadow_offset = static_cast<float>(r_max * per_voxel) * LS_SHADOW_OFFSET_FRACTION;
  gs.shading.cast_shadows = scene.shadows ? 1 : 0;
  gs.width = scene.width;
  gs.height = scene.height;
  return gs;
}

}  // namespace ls
