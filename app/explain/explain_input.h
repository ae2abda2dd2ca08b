// explain_input.h: what every step of `linespace explain` reads: the scene,
// the buffers the chosen backend built, the exact frame, and the voxel,
// shaft and pixel the walkthrough follows (choose_subjects.h).
#ifndef LINESPACE_APP_EXPLAIN_EXPLAIN_INPUT_H
#define LINESPACE_APP_EXPLAIN_EXPLAIN_INPUT_H

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/compact_line_space.h"
#include "common/frame.h"
#include "common/grid_scene.h"
#include "common/linespace_buffers.h"
#include "common/scene.h"
#include "common/portable/trace_walk.h"
#include "common/voxel_grid_buffers.h"
#include "reference/sort_candidates.h"

namespace ls {

// The voxel, shaft and pixel the walkthrough follows, and why each was taken.
struct ExplainSubjects {
  std::array<int, 3> cell{};
  uint32_t voxel = 0;
  int shaft = 0;
  std::array<int, 2> pixel{};
  std::string voxel_reason, shaft_reason, pixel_reason;
};

struct ExplainInput {
  Scene scene;
  GridScene gs;
  std::vector<ls_ray> rays;  // the primary rays, row-major
  std::string backend;       // reference | opencl: who built the buffers
  std::string line_space_rule;
  SortMethod sort = SortMethod::mean_projection;  // the sorted lists step 7's trace methods walk
  VoxelGridBuffers grid;
  LineSpaceBuffers line_space;                   // the thesis layout
  CompactLineSpace compact;                      // the compact layout of the unsorted lists
  std::map<SortMethod, SortedLineSpace> sorted;  // intersection, projection, mean-projection
  Frame frame;                                   // the exact frame (closest hit, unsorted)
  ExplainSubjects subjects;

  // The walk over the thesis buffers: unsorted with the exact method, or a
  // sort's lists with a trace method.
  ls_structure walk(const SortedLineSpace* sorted_lists, ls_trace_method method) const;
  int patches() const { return gs.grid.patches; }
  int shafts() const { return line_space.shafts_per_voxel; }
  // Candidates of shaft s of the subject voxel, in the unsorted list.
  std::vector<uint32_t> shaft_candidates(int shaft) const;
};

// One step's part of the walkthrough: its markdown section and the data of
// its figures (drawn by explain_figures.py).
struct ExplainSection {
  std::string markdown;
  nlohmann::json figures = nlohmann::json::object();
};

}  // namespace ls

#endif
