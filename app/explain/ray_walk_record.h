// ray_walk_record.h: one ray's walk through the line space, step by step, as
// `explain` shows it (thesis §3.3.1): the voxels the 3D-DDA visits, what each
// selects (a shaft, the fallback to the voxel's list, the list of a voxel
// without a line space, nothing in an empty voxel), every candidate tested
// and the hit. It walks with the steps of common/portable/trace_walk.h (ls_dda_*,
// ls_voxel_candidates, ls_test_candidate, ls_walk_done) and checks that its
// answer and counters equal ls_trace_closest's on the same ray. It steps
// through every voxel, where the tracers jump over cubes of empty voxels
// (ls_walk_next): the voxels with candidates, and the walk's state in them,
// are the same either way (common/portable/dda.h, ls_dda_jump).
#ifndef LINESPACE_APP_EXPLAIN_RAY_WALK_RECORD_H
#define LINESPACE_APP_EXPLAIN_RAY_WALK_RECORD_H

#include <cstdint>
#include <vector>

#include "common/portable/trace_walk.h"

namespace ls {

enum class VoxelSelection { empty, voxel_list, shaft, fallback };

// The name index.md uses for a selection: "empty", "voxel list", "shaft", "fallback".
const char* voxel_selection_name(VoxelSelection selection);

struct CandidateTest {
  uint32_t triangle;
  bool hit;
  float t;  // where, when hit
};

struct VoxelVisit {
  int cell[3];
  uint32_t voxel;
  float t_enter, t_exit;
  VoxelSelection selection;
  int shaft = -1;             // the shaft chosen (selection == shaft)
  bool front_to_back = true;  // ... walked from its front (patch a)
  uint32_t listed = 0;        // candidates in the selected list (before the trace method's cut)
  std::vector<CandidateTest> tests;
  ls_hit best_after;          // the best hit once this voxel is done
};

struct RayWalkRecord {
  bool enters_grid = false;
  std::vector<VoxelVisit> visits;
  ls_hit hit{LS_FLOAT_INF, LS_NO_HIT};
  ls_counts counts{};
};

// Walk `ray` through `S` and record every step; throws ls::Error if the
// record's hit or counters differ from ls_trace_closest's.
RayWalkRecord record_ray_walk(const ls_structure& S, const ls_ray& ray);

}  // namespace ls

#endif
