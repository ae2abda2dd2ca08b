// trace_linespace.cpp: walk the grid with 3D-DDA and test, in each voxel, only
// the candidates of the shaft the ray passes through.
//
// In each non-empty voxel the ray's entry and exit points give the entry and
// exit patches, hence the shaft and the direction it is walked in
// (ls_choose_shaft in common/linespace_layout.h). Every triangle that the ray
// hits inside the voxel meets the ray's segment there, and that segment lies
// in the shaft, so the shaft's list holds it: the method is exact. Where the
// float entry or exit point lies within its rounding margin of a patch border,
// the neighbouring shaft could be the true one; there the voxel's whole list
// (a superset of every shaft's) is tested instead, and counted as a fallback.
// Closest hit and termination follow the grid tracer (trace_grid.cpp).
#include "trace_linespace.h"

namespace ls {

void LineSpaceTracer::candidates(const ls_ray& ray, const ls_dda& walk, uint32_t voxel, const uint32_t*& list,
                                 uint32_t& begin, uint32_t& end, TraceCounters& counters) const {
  ++counters.shaft_lookups;
  const ls_shaft_choice choice = ls_choose_shaft(scene_.grid, ray, walk.cell[0], walk.cell[1], walk.cell[2]);
  if (choice.shaft < 0) {
    ++counters.shaft_fallbacks;
    list = grid_.voxelCandList.data();
    begin = grid_.begin(voxel);
    end = grid_.end(voxel);
    return;
  }
  list = ls_.lsCandList.data();
  ls_.shaft_range(voxel, choice.shaft, begin, end);
}

Hit LineSpaceTracer::closest_hit(const ls_ray& ray, TraceCounters& counters) const {
  ++counters.rays;
  Hit best;
  ls_dda walk;
  if (!ls_dda_begin(scene_.grid, ray, &walk)) return best;
  const ls_ray_shear shear = ls_make_shear(ray.d);
  do {
    const uint32_t v = static_cast<uint32_t>(ls_dda_voxel(scene_.grid, &walk));
    if (!ls_.has_line_space(v)) continue;
    // Test the candidates of the ray's shaft in this voxel.
    const uint32_t* list;
    uint32_t begin, end;
    candidates(ray, walk, v, list, begin, end, counters);
    for (uint32_t i = begin; i < end; ++i) {
      const uint32_t tri = list[i];
      const ls_vec3f* p = &scene_.triangle_vertices[3 * static_cast<size_t>(tri)];
      float t;
      ++counters.triangle_tests;
      if (ls_intersect_triangle(ray, shear, p[0], p[1], p[2], &t) && closer(t, tri, best)) {
        best.t = t;
        best.primitive = tri;
      }
    }
    if (best.t <= walk.t_exit) break;
  } while (ls_dda_next(scene_.grid, ray, &walk));
  return best;
}

bool LineSpaceTracer::occluded(const ls_ray& ray, TraceCounters& counters) const {
  ++counters.rays;
  ls_dda walk;
  if (!ls_dda_begin(scene_.grid, ray, &walk)) return false;
  const ls_ray_shear shear = ls_make_shear(ray.d);
  do {
    const uint32_t v = static_cast<uint32_t>(ls_dda_voxel(scene_.grid, &walk));
    if (!ls_.has_line_space(v)) continue;
    const uint32_t* list;
    uint32_t begin, end;
    candidates(ray, walk, v, list, begin, end, counters);
    for (uint32_t i = begin; i < end; ++i) {
      const ls_vec3f* p = &scene_.triangle_vertices[3 * static_cast<size_t>(list[i])];
      float t;
      ++counters.triangle_tests;
      if (ls_intersect_triangle(ray, shear, p[0], p[1], p[2], &t)) return true;
    }
  } while (ls_dda_next(scene_.grid, ray, &walk));
  return false;
}

std::map<std::string, uint64_t> LineSpaceTracer::buffer_bytes() const {
  return {{"offset_VoxelCandList", grid_.offset_VoxelCandList.size() * sizeof(uint32_t)},
          {"voxelCandList", grid_.voxelCandList.size() * sizeof(uint32_t)},
          {"offset_LS", ls_.offset_LS.size() * sizeof(uint32_t)},
          {"lineSpaces", ls_.lineSpaces.size() * sizeof(uint32_t)},
          {"offset_LSCandList", ls_.offset_LSCandList.size() * sizeof(uint32_t)},
          {"lsCandList", ls_.lsCandList.size() * sizeof(uint32_t)},
          {"triangles", scene_.triangle_vertices.size() * sizeof(ls_vec3f)}};
}

}  // namespace ls
