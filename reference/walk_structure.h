// walk_structure.h: the reference tracers' side of common/trace_walk.h, the
// walk every backend shares: the host buffers as an ls_structure, and the
// walk's hit and counters in the host's types (common/tracer.h).
#ifndef LINESPACE_REFERENCE_WALK_STRUCTURE_H
#define LINESPACE_REFERENCE_WALK_STRUCTURE_H

#include <type_traits>

#include "common/grid_scene.h"
#include "common/trace_walk.h"
#include "common/tracer.h"
#include "common/voxel_grid_buffers.h"

namespace ls {

static_assert(sizeof(ls_vec3f) == 3 * sizeof(float) && std::is_standard_layout_v<ls_vec3f>,
              "the walk reads a triangle's vertices as 9 consecutive floats");

// The grid's buffers; the line space's fields stay empty (a line space tracer fills them).
inline ls_structure grid_walk_structure(const GridScene& scene, const VoxelGridBuffers& grid) {
  ls_structure S{};
  S.g = scene.grid;
  S.structure = LS_STRUCTURE_GRID;
  S.offset_VoxelCandList = grid.offset_VoxelCandList.data();
  S.voxelCandList = grid.voxelCandList.data();
  S.triangles = reinterpret_cast<const float*>(scene.triangle_vertices.data());
  S.method = {LS_TRACE_CLOSEST, 2, 1, 0};
  return S;
}

inline void add_counts(TraceCounters& counters, const ls_counts& c) {
  counters.rays += c.rays;
  counters.triangle_tests += c.triangle_tests;
  counters.shaft_lookups += c.shaft_lookups;
  counters.shaft_fallbacks += c.shaft_fallbacks;
}

inline Hit walk_closest_hit(const ls_structure& S, const ls_ray& ray, TraceCounters& counters) {
  ls_counts c{};
  const ls_hit h = ls_trace_closest(&S, ray, &c);
  add_counts(counters, c);
  return Hit{h.t, h.primitive};
}

inline bool walk_occluded(const ls_structure& S, const ls_ray& ray, TraceCounters& counters) {
  ls_counts c{};
  const bool blocked = ls_trace_occluded(&S, ray, &c) != 0;
  add_counts(counters, c);
  return blocked;
}

}  // namespace ls

#endif
