// walk_structure.h: the host's side of common/portable/trace_walk.h, the walk
// every backend shares: the host buffers as an ls_structure, filled here once
// for every tracer (the reference tracers walk it; the OpenCL tracer passes
// its scalars to the kernels, gpu/kernels/trace_arguments.h), and the walk's
// hit and counters in the host's types (common/tracer.h).
#ifndef LINESPACE_WALK_STRUCTURE_H
#define LINESPACE_WALK_STRUCTURE_H

#include <type_traits>

#include "common/compact_line_space.h"
#include "common/grid_scene.h"
#include "common/linespace_buffers.h"
#include "common/portable/trace_walk.h"
#include "common/tracer.h"
#include "common/voxel_grid_buffers.h"
#include "common/sorted_line_space.h"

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
  S.emptyDistance = grid.emptyDistance.empty() ? nullptr : grid.emptyDistance.data();
  S.triangles = reinterpret_cast<const float*>(scene.triangle_vertices.data());
  S.method = {LS_TRACE_CLOSEST, 2, 1, 0};
  return S;
}

// The thesis layout's line space on top of the grid, with a sort's lists in
// place of the unsorted ones when `sorted` is given.
inline ls_structure thesis_walk_structure(const GridScene& scene, const VoxelGridBuffers& grid,
                                          const LineSpaceBuffers& line_space, const SortedLineSpace* sorted,
                                          ls_trace_method method) {
  ls_structure S = grid_walk_structure(scene, grid);
  S.structure = any_line_space(line_space.offset_LS) ? LS_STRUCTURE_LINE_SPACE : LS_STRUCTURE_GRID;
  S.layout = LS_LAYOUT_THESIS;
  S.shafts = line_space.shafts_per_voxel;
  S.offset_LS = line_space.offset_LS.data();
  S.lineSpaces = line_space.lineSpaces.data();
  S.offset_LSCandList = line_space.offset_LSCandList.data();
  S.lsCandList = sorted ? sorted->lsCandList.data() : line_space.lsCandList.data();
  S.sorted = sorted != nullptr;
  S.has_back = sorted && !sorted->lsCandListBack.empty();
  S.lsCandListBack = S.has_back ? sorted->lsCandListBack.data() : nullptr;
  S.method = method;
  return S;
}

// The compact layout's records (common/portable/compact_layout.h) on top of
// the grid: `lists`, and for a sort with back lists their `back` records;
// `sorted_lists` says whether `lists` come from a sort.
inline ls_structure compact_walk_structure(const GridScene& scene, const VoxelGridBuffers& grid,
                                           const CompactLineSpace& lists, bool sorted_lists,
                                           const CompactLineSpace* back, ls_trace_method method) {
  ls_structure S = grid_walk_structure(scene, grid);
  S.structure = any_line_space(lists.offset_LS) ? LS_STRUCTURE_LINE_SPACE : LS_STRUCTURE_GRID;
  S.layout = LS_LAYOUT_COMPACT;
  S.shafts = ls_shaft_count(scene.grid.patches);
  S.offset_LS = lists.offset_LS.data();
  S.lsCompact = lists.lsCompact.data();
  S.sorted = sorted_lists;
  S.has_back = back != nullptr;
  S.offset_LSBack = back ? back->offset_LS.data() : nullptr;
  S.lsCompactBack = back ? back->lsCompact.data() : nullptr;
  S.method = method;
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
