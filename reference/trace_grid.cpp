// trace_grid.cpp: walk the voxel grid with 3D-DDA and test each voxel's candidates.
//
// Closest hit: a candidate can be hit beyond the voxel being walked (it reaches
// into later voxels). Such a hit is real, so it is kept as the best so far, but
// the walk stops only once the best hit lies within the current voxel's
// interval (t <= t_exit): no later voxel can then hold a closer one.
#include "trace_grid.h"

#include "common/dda.h"

namespace ls {

Hit GridTracer::closest_hit(const ls_ray& ray, TraceCounters& counters) const {
  ++counters.rays;
  Hit best;
  ls_dda walk;
  if (!ls_dda_begin(grid_.grid, ray, &walk)) return best;
  const ls_ray_shear shear = ls_make_shear(ray.d);
  do {
    // Test every candidate of the current voxel.
    const uint32_t v = static_cast<uint32_t>(ls_dda_voxel(grid_.grid, &walk));
    for (uint32_t i = grid_.begin(v); i < grid_.end(v); ++i) {
      const uint32_t tri = grid_.voxelCandList[i];
      const ls_vec3f* p = &scene_.triangle_vertices[3 * static_cast<size_t>(tri)];
      float t;
      ++counters.triangle_tests;
      if (ls_intersect_triangle(ray, shear, p[0], p[1], p[2], &t) && closer(t, tri, best)) {
        best.t = t;
        best.primitive = tri;
      }
    }
    // A hit inside this voxel's interval cannot be beaten by a later voxel.
    if (best.t <= walk.t_exit) break;
  } while (ls_dda_next(grid_.grid, ray, &walk));
  return best;
}

bool GridTracer::occluded(const ls_ray& ray, TraceCounters& counters) const {
  ++counters.rays;
  ls_dda walk;
  if (!ls_dda_begin(grid_.grid, ray, &walk)) return false;
  const ls_ray_shear shear = ls_make_shear(ray.d);
  do {
    const uint32_t v = static_cast<uint32_t>(ls_dda_voxel(grid_.grid, &walk));
    for (uint32_t i = grid_.begin(v); i < grid_.end(v); ++i) {
      const ls_vec3f* p = &scene_.triangle_vertices[3 * static_cast<size_t>(grid_.voxelCandList[i])];
      float t;
      ++counters.triangle_tests;
      if (ls_intersect_triangle(ray, shear, p[0], p[1], p[2], &t)) return true;
    }
  } while (ls_dda_next(grid_.grid, ray, &walk));
  return false;
}

std::map<std::string, uint64_t> GridTracer::buffer_bytes() const {
  return {{"offset_VoxelCandList", grid_.offset_VoxelCandList.size() * sizeof(uint32_t)},
          {"voxelCandList", grid_.voxelCandList.size() * sizeof(uint32_t)},
          {"triangles", scene_.triangle_vertices.size() * sizeof(ls_vec3f)}};
}

}  // namespace ls
