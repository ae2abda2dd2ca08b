// step_patches.cpp: step 3, one voxel's patches (thesis §2.3.1,
// common/portable/shaft_index.h): its 6 faces, each split into N x N patches, with the
// patch ids the shaft numbering uses.
#include <fmt/format.h>

#include "explain_steps.h"
#include "markdown_table.h"

namespace ls {

ExplainSection explain_patches(const ExplainInput& in) {
  ExplainSection section;
  const int n = in.patches();
  const ls_grid& g = in.gs.grid;
  const ExplainSubjects& s = in.subjects;
  const ls_vec3l lo = ls_voxel_lo(g, s.cell[0], s.cell[1], s.cell[2]);
  const char* axis_name = "xyz";

  // Each face: its plane, its (u, v) axes and its patch ids, by (i, j).
  MarkdownTable faces({"face", "plane", "u (index i)", "v (index j)", "patch ids"});
  nlohmann::json face_ids = nlohmann::json::array();
  for (int f = 0; f < LS_VOXEL_FACES; ++f) {
    const int axis = ls_face_axis(f), side = ls_face_side(f);
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    faces.add({std::to_string(f), fmt::format("{} = {}", axis_name[axis], ls_compl(lo, axis) + side * g.voxel_units),
               std::string(1, axis_name[u]), std::string(1, axis_name[v]),
               fmt::format("{} .. {}", ls_patch_id(f, 0, 0, n), ls_patch_id(f, n - 1, n - 1, n))});
    nlohmann::json rows = nlohmann::json::array();
    for (int j = 0; j < n; ++j) {
      nlohmann::json row = nlohmann::json::array();
      for (int i = 0; i < n; ++i) row.push_back(ls_patch_id(f, i, j, n));
      rows.push_back(row);
    }
    face_ids.push_back({{"face", f}, {"axis", std::string(1, axis_name[axis])}, {"side", side},
                        {"u", std::string(1, axis_name[u])}, {"v", std::string(1, axis_name[v])}, {"ids", rows}});
  }
  int pa, pb;
  ls_shaft_patches(s.shaft, n, &pa, &pb);
  auto describe = [n](int p) {
    const int local = ls_patch_local(p, n);
    return fmt::format("patch {} on face {}, (i, j) = ({}, {})", p, ls_patch_face(p, n), local % n, local / n);
  };

  section.markdown = fmt::format(
      "## 3. One voxel's patches\n\n"
      "Each of the voxel's 6 faces (face f = 2 axis + side) is split into N x N = {} x {} patches; patch (i, j) "
      "of face f has the id f N^2 + j N + i, so the voxel has 6 N^2 = {} patches (thesis §2.3.1; the numbering "
      "is common/portable/shaft_index.h's, which every backend uses). i runs along the face's u axis, j along its v axis. "
      "The voxel {} spans lattice units {} .. {} along each axis from its lower corner ({}, {}, {}).\n\n"
      "![the 6 faces unfolded, with their patch ids](step3_patches.png)\n\n{}\n"
      "The shaft this walkthrough follows (step 5) joins {} (its front, patch a) and {} (patch b); both are marked "
      "in the picture.\n",
      n, n, ls_patch_count(n), cell_text(s.cell[0], s.cell[1], s.cell[2]), 0, g.voxel_units, lo.x, lo.y, lo.z,
      faces.str(), describe(pa), describe(pb));
  section.figures["patches"] = {{"file", "step3_patches.png"}, {"n", n}, {"faces", face_ids}, {"pa", pa}, {"pb", pb}};
  return section;
}

}  // namespace ls
