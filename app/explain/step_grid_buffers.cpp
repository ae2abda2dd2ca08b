// step_grid_buffers.cpp: step 2, the voxel grid's buffers (thesis §3.2.1,
// Figures 7 and 8): the candidate counts of a few neighbouring voxels, their
// exclusive prefix sums (offset_VoxelCandList) and the candidates they point
// to in voxelCandList.
#include <fmt/format.h>

#include "explain_steps.h"
#include "markdown_table.h"

namespace ls {
namespace {

constexpr int kNeighbours = 2;          // voxels on each side of the subject, along x
constexpr uint32_t kListShown = 40;     // voxelCandList entries shown at most

}  // namespace

ExplainSection explain_grid_buffers(const ExplainInput& in) {
  ExplainSection section;
  const ls_grid& g = in.gs.grid;
  const ExplainSubjects& s = in.subjects;
  // The subject's row: voxels x - 2 .. x + 2 (ids are consecutive along x).
  const int x0 = std::max(0, s.cell[0] - kNeighbours), x1 = std::min(g.res[0] - 1, s.cell[0] + kNeighbours);
  const uint32_t first = static_cast<uint32_t>(ls_voxel_index(g, x0, s.cell[1], s.cell[2]));
  const uint32_t last = static_cast<uint32_t>(ls_voxel_index(g, x1, s.cell[1], s.cell[2]));

  MarkdownTable counts({"voxel", "id", "count", "offset_VoxelCandList"});
  BufferTable buffers;
  nlohmann::json voxels = nlohmann::json::array();
  for (uint32_t v = first; v <= last; ++v) {
    const int x = x0 + static_cast<int>(v - first);
    counts.add({cell_text(x, s.cell[1], s.cell[2]) + (v == s.voxel ? " (subject)" : ""), std::to_string(v),
                std::to_string(in.grid.count(v)), std::to_string(in.grid.begin(v))});
    buffers.add("offset_VoxelCandList", v, in.grid.begin(v),
                fmt::format("start of voxel {}'s candidates (sum of the counts before it)", v));
    voxels.push_back({{"id", v}, {"x", x}, {"offset", in.grid.begin(v)}, {"count", in.grid.count(v)},
                      {"subject", v == s.voxel}});
  }
  buffers.add("offset_VoxelCandList", last + 1, in.grid.begin(last + 1), fmt::format("end of voxel {}'s candidates", last));
  const uint32_t shown = std::min(in.grid.count(s.voxel), kListShown);
  nlohmann::json list = nlohmann::json::array();
  for (uint32_t i = 0; i < shown; ++i) {
    const uint32_t at = in.grid.begin(s.voxel) + i;
    buffers.add("voxelCandList", at, in.grid.voxelCandList[at], fmt::format("candidate {} of voxel {}: a triangle id", i, s.voxel));
  }
  // The figure shows the list entries of the neighbours too (up to the same number).
  const uint32_t list_begin = in.grid.begin(first), list_end = std::min(in.grid.begin(last + 1), list_begin + 3 * kListShown);
  for (uint32_t at = list_begin; at < list_end; ++at) list.push_back({at, in.grid.voxelCandList[at]});

  section.markdown = fmt::format(
      "## 2. The voxel grid's buffers\n\n"
      "The grid is built in two passes (thesis §3.2.1): count each voxel's candidates, take the exclusive prefix "
      "sums of the counts (`offset_VoxelCandList`, one more entry than voxels), then fill the flat array "
      "`voxelCandList`: the candidates of voxel v are `voxelCandList[offset_VoxelCandList[v] .. "
      "offset_VoxelCandList[v+1])`, in ascending triangle id (common/portable/grid_layout.h; the thesis' Figures 7 and 8). "
      "Below, the subject voxel and its neighbours along x (voxel ids run x fastest, so their slices are adjacent).\n\n"
      "![the grid's buffers for these voxels](step2_grid_buffers.png)\n\n{}\n"
      "The buffers' values ({} of the subject's {} candidates listed):\n\n{}\n",
      counts.str(), shown, in.grid.count(s.voxel), buffers.str());
  section.figures["grid_buffers"] = {{"file", "step2_grid_buffers.png"}, {"voxels", voxels},
                                     {"end", in.grid.begin(last + 1)}, {"list", list}};
  return section;
}

}  // namespace ls
