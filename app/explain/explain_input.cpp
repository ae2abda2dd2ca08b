// explain_input.cpp: see explain_input.h.
#include "explain_input.h"

#include "common/walk_structure.h"

namespace ls {

ls_structure ExplainInput::walk(const SortedLineSpace* sorted_lists, ls_trace_method method) const {
  return thesis_walk_structure(gs, grid, line_space, sorted_lists, method);
}

std::vector<uint32_t> ExplainInput::shaft_candidates(int shaft) const {
  uint32_t begin, end;
  line_space.shaft_range(subjects.voxel, shaft, begin, end);
  return std::vector<uint32_t>(line_space.lsCandList.begin() + begin, line_space.lsCandList.begin() + end);
}

}  // namespace ls
