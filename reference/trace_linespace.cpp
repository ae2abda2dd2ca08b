// trace_linespace.cpp: thesis §3.3.1 and §3.3.2: walk the grid with 3D-DDA and
// test, in each voxel, the candidates of the shaft the ray passes through.
//
// In each non-empty voxel the ray's entry and exit points give the entry and
// exit patches, hence the shaft and the direction it is walked in
// (ls_choose_shaft in common/linespace_layout.h). The exact segment of the
// ray inside the voxel lies in that shaft, so the shaft's list holds every
// triangle whose closed geometry meets it, and the closest-hit method tests
// them all. It can still differ from the grid by a near tie: where the float
// test reports a triangle the exact ray misses that only the voxel's whole
// list holds (README, "The exact line space").
// Where the float entry or exit point lies within its rounding margin of a
// patch border, the neighbouring shaft could be the true one; there the
// voxel's whole list (a superset of every shaft's) is tested instead, and
// counted as a fallback. A voxel the build left without a line space (fewer
// candidates than its min_candidates: LS_VOXEL_LIST) is tested whole too, as
// the grid tests it. Closest hit and termination follow the grid tracer
// (trace_grid.cpp). The approximate methods of §3.3.2 (common/trace_methods.h)
// test only part of a sorted shaft list, or stop at the first hit.
// The lists come from the thesis layout or from the compact layout
// (common/compact_layout.h: distinct lists once per voxel, local indices);
// both give the same candidates in the same order.
#include "trace_linespace.h"

namespace ls {

LineSpaceTracer::Selection LineSpaceTracer::voxel_list(uint32_t voxel) const {
  Selection sel;
  sel.list = grid_.voxelCandList.data();
  sel.first = grid_.begin(voxel);
  sel.count = grid_.count(voxel);
  sel.exact = true;
  return sel;
}

LineSpaceTracer::Selection LineSpaceTracer::compact_shaft(uint32_t voxel, int32_t shaft, bool front_to_back) const {
  // From the back, the projection sort has lists of its own.
  const bool back_lists = !front_to_back && compact_back_ != nullptr;
  const CompactLineSpace& lists = back_lists ? *compact_back_ : *compact_;
  Selection sel;
  sel.list = nullptr;
  sel.compact = lists.lsCompact.data();
  sel.compact_list = ls_compact_shaft_list(sel.compact, lists.offset_LS[voxel], shaft,
                                           ls_shaft_count(scene_.grid.patches), grid_.count(voxel));
  sel.voxel_list = &grid_.voxelCandList[grid_.begin(voxel)];
  sel.count = ls_candidates_to_test(method_, sel.compact_list.count);
  sel.exact = !sorted_lists_ && method_.method == LS_TRACE_CLOSEST;
  // A sorted list walked from the back without lists of its own: backwards.
  if (sorted_lists_ && !front_to_back && !back_lists) {
    sel.first = static_cast<int64_t>(sel.compact_list.count) - 1;
    sel.step = -1;
  }
  return sel;
}

LineSpaceTracer::Selection LineSpaceTracer::select(const ls_ray& ray, const ls_dda& walk, uint32_t voxel,
                                                   TraceCounters& counters) const {
  // A voxel left without a line space: its whole list, exactly.
  if (offset_LS_[voxel] == LS_VOXEL_LIST) return voxel_list(voxel);
  ++counters.shaft_lookups;
  const ls_shaft_choice choice = ls_choose_shaft(scene_.grid, ray, walk.cell[0], walk.cell[1], walk.cell[2]);
  if (choice.shaft < 0) {
    // Near a patch border: the voxel's whole list, exactly.
    ++counters.shaft_fallbacks;
    return voxel_list(voxel);
  }
  if (compact_) return compact_shaft(voxel, choice.shaft, choice.front_to_back != 0);
  uint32_t begin, end;
  ls_->shaft_range(voxel, choice.shaft, begin, end);
  Selection sel;
  sel.first = begin;
  sel.count = ls_candidates_to_test(method_, end - begin);
  if (!sorted_) {
    sel.list = ls_->lsCandList.data();
    sel.exact = method_.method == LS_TRACE_CLOSEST;
    return sel;
  }
  // Walked from the front: the sorted list forwards. From the back: the
  // projection sort's back list forwards, or the sorted list backwards.
  sel.list = sorted_->lsCandList.data();
  if (choice.front_to_back) return sel;
  if (!sorted_->lsCandListBack.empty()) {
    sel.list = sorted_->lsCandListBack.data();
    return sel;
  }
  sel.first = static_cast<int64_t>(end) - 1;
  sel.step = -1;
  return sel;
}

bool LineSpaceTracer::hit_candidate(const ls_ray& ray, const ls_ray_shear& shear, const ls_dda& walk,
                                    const Selection& sel, uint32_t triangle, float& t) const {
  const ls_vec3f* p = &scene_.triangle_vertices[3 * static_cast<size_t>(triangle)];
  if (!sel.exact && ls_uses_planes(method_)) return ls_intersect_plane(ray, p[0], p[1], p[2], walk.t_enter, &t);
  return ls_intersect_triangle(ray, shear, p[0], p[1], p[2], &t);
}

Hit LineSpaceTracer::closest_hit(const ls_ray& ray, TraceCounters& counters) const {
  ++counters.rays;
  Hit best;
  ls_dda walk;
  if (!ls_dda_begin(scene_.grid, ray, &walk)) return best;
  const ls_ray_shear shear = ls_make_shear(ray.d);
  const bool stop_at_first_hit = method_.method == LS_TRACE_FIRST_HIT;
  do {
    const uint32_t v = static_cast<uint32_t>(ls_dda_voxel(scene_.grid, &walk));
    if (offset_LS_[v] == LS_NO_LINESPACE) continue;
    // Test the selected candidates of the ray's shaft in this voxel.
    const Selection sel = select(ray, walk, v, counters);
    for (uint32_t i = 0; i < sel.count; ++i) {
      const uint32_t tri = sel.triangle(i);
      float t;
      ++counters.triangle_tests;
      if (!hit_candidate(ray, shear, walk, sel, tri, t)) continue;
      if (stop_at_first_hit && !sel.exact) return Hit{t, tri};
      if (closer(t, tri, best)) {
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
    if (offset_LS_[v] == LS_NO_LINESPACE) continue;
    const Selection sel = select(ray, walk, v, counters);
    for (uint32_t i = 0; i < sel.count; ++i) {
      float t;
      ++counters.triangle_tests;
      if (hit_candidate(ray, shear, walk, sel, sel.triangle(i), t)) return true;
    }
  } while (ls_dda_next(scene_.grid, ray, &walk));
  return false;
}

std::map<std::string, uint64_t> LineSpaceTracer::buffer_bytes() const {
  std::map<std::string, uint64_t> bytes = {
      {"offset_VoxelCandList", grid_.offset_VoxelCandList.size() * sizeof(uint32_t)},
      {"voxelCandList", grid_.voxelCandList.size() * sizeof(uint32_t)},
      {"triangles", scene_.triangle_vertices.size() * sizeof(ls_vec3f)}};
  if (compact_) {
    // The compact layout: what the tracer reads, nothing else.
    bytes["offset_LS"] = compact_->offset_LS.size() * sizeof(uint32_t);
    bytes["lsCompact"] = compact_->lsCompact.size();
    if (compact_back_) {
      bytes["offset_LSBack"] = compact_back_->offset_LS.size() * sizeof(uint32_t);
      bytes["lsCompactBack"] = compact_back_->lsCompact.size();
    }
    return bytes;
  }
  bytes["offset_LS"] = ls_->offset_LS.size() * sizeof(uint32_t);
  bytes["lineSpaces"] = ls_->lineSpaces.size() * sizeof(uint32_t);
  bytes["offset_LSCandList"] = ls_->offset_LSCandList.size() * sizeof(uint32_t);
  bytes["lsCandList"] = ls_->lsCandList.size() * sizeof(uint32_t);
  // A sorted list replaces the unsorted one (same size); its distance buffers
  // and the projection sort's second pair come on top.
  if (sorted_)
    for (const auto& [name, b] : sorted_->buffer_bytes())
      if (name != "lsCandList") bytes[name] = b;
  return bytes;
}

}  // namespace ls
