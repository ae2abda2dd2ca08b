// shaft_geometry.cpp: see shaft_geometry.h.
#include "shaft_geometry.h"

#include <cmath>

namespace ls {

nlohmann::json polygon_json(const ls_sort_vec3d* points, int count) {
  nlohmann::json out = nlohmann::json::array();
  for (int i = 0; i < count; ++i) out.push_back({points[i].x, points[i].y, points[i].z});
  return out;
}

nlohmann::json shaft_json(const ExplainInput& in, int shaft) {
  const ls_grid& g = in.gs.grid;
  ls_vec3l corners[8];
  ls_shaft_vertices(shaft, g.patches, g.voxel_units, ls_v3l(0, 0, 0), corners);
  ls_sort_shaft sort_shaft;
  ls_sort_shaft_make(shaft, g.patches, g.voxel_units, &sort_shaft);
  nlohmann::json out = {{"units", g.voxel_units}, {"corners", nlohmann::json::array()}, {"rays", nlohmann::json::array()}};
  for (const ls_vec3l& c : corners) out["corners"].push_back({c.x, c.y, c.z});
  for (int r = 0; r < LS_SORT_RAYS; ++r)
    out["rays"].push_back({polygon_json(&sort_shaft.front[r], 1)[0], polygon_json(&sort_shaft.back[r], 1)[0]});
  return out;
}

nlohmann::json candidate_json(const ExplainInput& in, int shaft, uint32_t tri) {
  const ls_grid& g = in.gs.grid;
  const ExplainSubjects& s = in.subjects;
  const ls_vec3l lo = ls_voxel_lo(g, s.cell[0], s.cell[1], s.cell[2]);
  ls_vec3l a, b, c;
  in.gs.lattice_triangle(tri, a, b, c);
  a = ls_subl(a, lo);
  b = ls_subl(b, lo);
  c = ls_subl(c, lo);
  ls_sort_shaft sort_shaft;
  ls_sort_shaft_make(shaft, g.patches, g.voxel_units, &sort_shaft);
  ls_sort_vec3d clipped[LS_SORT_POLY_MAX];
  const int count = ls_sort_clipped_polygon(&sort_shaft, g.voxel_units, a, b, c, clipped);
  // Area of the clipped polygon: half the length of the sum of the fan's cross products.
  double sx = 0, sy = 0, sz = 0;
  for (int i = 1; i + 1 < count; ++i) {
    const ls_sort_vec3d p = ls_sort_sub(clipped[i], clipped[0]), q = ls_sort_sub(clipped[i + 1], clipped[0]);
    sx += p.y * q.z - p.z * q.y;
    sy += p.z * q.x - p.x * q.z;
    sz += p.x * q.y - p.y * q.x;
  }
  return {{"triangle", tri},
          {"vertices", {{a.x, a.y, a.z}, {b.x, b.y, b.z}, {c.x, c.y, c.z}}},
          {"shaft", polygon_json(clipped, count)},
          {"area", 0.5 * std::sqrt(sx * sx + sy * sy + sz * sz)}};
}

}  // namespace ls
