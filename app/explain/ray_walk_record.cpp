// ray_walk_record.cpp: see ray_walk_record.h.
#include "ray_walk_record.h"

#include "common/error.h"

namespace ls {

const char* voxel_selection_name(VoxelSelection selection) {
  switch (selection) {
    case VoxelSelection::empty: return "empty";
    case VoxelSelection::voxel_list: return "voxel list";
    case VoxelSelection::shaft: return "shaft";
    case VoxelSelection::fallback: return "fallback";
  }
  return "?";
}

namespace {

// What ls_voxel_candidates selected in the walk's current voxel (it returned
// `selected`, and counted a fallback when `fell_back`).
void classify(const ls_structure& S, const ls_ray& ray, const ls_dda& walk, int selected, bool fell_back,
              VoxelVisit& visit) {
  if (!selected) visit.selection = VoxelSelection::empty;
  else if (S.structure == LS_STRUCTURE_GRID || S.offset_LS[visit.voxel] == LS_VOXEL_LIST)
    visit.selection = VoxelSelection::voxel_list;
  else if (fell_back) visit.selection = VoxelSelection::fallback;
  else {
    visit.selection = VoxelSelection::shaft;
    const ls_shaft_choice choice = ls_choose_shaft_in_walk(S.g, ray, &walk);
    visit.shaft = choice.shaft;
    visit.front_to_back = choice.front_to_back != 0;
  }
}

// How many candidates the selected list holds (the trace method may test fewer).
uint32_t listed_candidates(const ls_structure& S, const VoxelVisit& visit, const ls_selection& sel) {
  if (visit.selection != VoxelSelection::shaft) return sel.count;
  if (sel.is_compact) return sel.compact_list.count;
  ls_u32 begin, end;
  ls_shaft_range(S.offset_LS, S.lineSpaces, S.offset_LSCandList, visit.voxel, visit.shaft, S.shafts, &begin, &end);
  return end - begin;
}

}  // namespace

RayWalkRecord record_ray_walk(const ls_structure& S, const ls_ray& ray) {
  RayWalkRecord record;
  ls_counts& c = record.counts;
  ++c.rays;
  ls_hit& best = record.hit;
  ls_dda walk;
  record.enters_grid = ls_dda_begin(S.g, ray, &walk) != 0;
  if (record.enters_grid) {
    const ls_ray_shear shear = ls_make_shear(ray.d);
    const int stop_at_first_hit = ls_stops_at_first_hit(&S);
    bool ended = false;
    do {
      // The voxel, what it selects, and the test of each selected candidate.
      VoxelVisit visit;
      for (int k = 0; k < 3; ++k) visit.cell[k] = walk.cell[k];
      visit.voxel = static_cast<uint32_t>(ls_dda_voxel(S.g, &walk));
      visit.t_enter = walk.t_enter;
      visit.t_exit = walk.t_exit;
      ls_selection sel;
      const uint32_t fallbacks_before = c.shaft_fallbacks;
      const int selected = ls_voxel_candidates(&S, ray, &walk, &sel, &c);
      classify(S, ray, walk, selected, c.shaft_fallbacks != fallbacks_before, visit);
      if (selected) {
        visit.listed = listed_candidates(S, visit, sel);
        for (uint32_t i = 0; i < sel.count && !ended; ++i) {
          const uint32_t tri = ls_selection_triangle(&sel, i);
          if (ls_early_out_here(&S, &sel, best, tri)) break;  // the exact early-out's stop
          float t = LS_FLOAT_INF;
          const int result = ls_test_candidate(&S, ray, shear, &walk, &sel, tri, stop_at_first_hit, &best, &t, &c);
          visit.tests.push_back({tri, result != LS_CANDIDATE_MISSED, t});
          ended = result == LS_CANDIDATE_ENDS_RAY;
        }
      }
      visit.best_after = best;
      record.visits.push_back(visit);
      if (ended || (selected && ls_walk_done(best, &walk))) break;
    } while (ls_dda_next(S.g, &walk));
  }

  // The record must be the walk every tracer makes.
  ls_counts check{};
  const ls_hit traced = ls_trace_closest(&S, ray, &check);
  if (traced.primitive != best.primitive || !(traced.t == best.t || traced.primitive == LS_NO_HIT) ||
      check.triangle_tests != c.triangle_tests || check.shaft_lookups != c.shaft_lookups ||
      check.shaft_fallbacks != c.shaft_fallbacks)
    throw Error("internal error: the recorded walk differs from the tracer's walk");
  return record;
}

}  // namespace ls
