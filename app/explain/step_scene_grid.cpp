// step_scene_grid.cpp: step 1, the scene and its voxel grid (thesis §2.2.2,
// §3.2.1): the frame with the non-empty voxels outlined, a slice of the
// candidate counts, and which voxels got a line space under the
// --line-space rule (app/options/line_space_rule.h) and which kept their list.
#include <set>
#include <tuple>

#include <fmt/format.h>

#include "common/camera_rays.h"
#include "explain_steps.h"
#include "markdown_table.h"

namespace ls {
namespace {

// What a voxel is in the walk: 0 empty, 1 keeps its voxel list, 2 has a line space.
int voxel_kind(const ExplainInput& in, uint32_t v) {
  if (in.line_space.is_empty(v)) return 0;
  return in.line_space.has_line_space(v) ? 2 : 1;
}

// The edges of the non-empty voxels, each once, projected into the frame:
// [x0, y0, x1, y1, kind] with kind as voxel_kind, 3 for the subject voxel's.
nlohmann::json projected_voxel_edges(const ExplainInput& in) {
  const ls_grid& g = in.gs.grid;
  std::map<std::tuple<int, int, int, int>, int> edges;  // (corner x, y, z, axis) -> kind
  for (int z = 0; z < g.res[2]; ++z)
    for (int y = 0; y < g.res[1]; ++y)
      for (int x = 0; x < g.res[0]; ++x) {
        const uint32_t v = static_cast<uint32_t>(ls_voxel_index(g, x, y, z));
        int kind = voxel_kind(in, v);
        if (kind == 0) continue;
        if (v == in.subjects.voxel) kind = 3;
        // The 12 edges: along each axis, from the 4 corners at its low end.
        for (int axis = 0; axis < 3; ++axis)
          for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b) {
              int c[3] = {x, y, z};
              c[(axis + 1) % 3] += a;
              c[(axis + 2) % 3] += b;
              int& stored = edges[{c[0], c[1], c[2], axis}];
              stored = std::max(stored, kind);
            }
      }
  nlohmann::json out = nlohmann::json::array();
  const double u = g.voxel_units;
  for (const auto& [key, kind] : edges) {
    const auto [x, y, z, axis] = key;
    std::array<double, 3> p{x * u, y * u, z * u}, q = p;
    q[axis] += u;
    double px, py, qx, qy;
    if (project_to_image(in.scene.camera, in.gs, p, px, py) && project_to_image(in.scene.camera, in.gs, q, qx, qy))
      out.push_back({px, py, qx, qy, kind});
  }
  return out;
}

// The axis of the slice through the subject voxel with the most non-empty voxels.
int slice_axis(const ExplainInput& in) {
  const ls_grid& g = in.gs.grid;
  int best = 2;
  uint32_t most = 0;
  for (int axis = 2; axis >= 0; --axis) {
    uint32_t nonempty = 0;
    for (int z = 0; z < g.res[2]; ++z)
      for (int y = 0; y < g.res[1]; ++y)
        for (int x = 0; x < g.res[0]; ++x) {
          const int c[3] = {x, y, z};
          if (c[axis] == in.subjects.cell[axis])
            nonempty += in.grid.count(static_cast<uint32_t>(ls_voxel_index(g, x, y, z))) > 0;
        }
    if (nonempty > most) {
      most = nonempty;
      best = axis;
    }
  }
  return best;
}

}  // namespace

ExplainSection explain_scene_and_grid(const ExplainInput& in) {
  ExplainSection section;
  const ls_grid& g = in.gs.grid;
  const uint32_t voxels = static_cast<uint32_t>(ls_voxel_count(g));
  uint32_t kinds[3] = {0, 0, 0}, most = 0;
  for (uint32_t v = 0; v < voxels; ++v) {
    ++kinds[voxel_kind(in, v)];
    most = std::max(most, in.grid.count(v));
  }
  const ExplainSubjects& s = in.subjects;
  const uint32_t m = in.line_space.min_candidates;

  MarkdownTable facts({"quantity", "value"});
  facts.add({"scene", in.scene.name});
  facts.add({"triangles", std::to_string(in.gs.triangle_count())});
  facts.add({"grid", fmt::format("{}x{}x{}", g.res[0], g.res[1], g.res[2])});
  facts.add({"voxel edge (lattice units)", std::to_string(g.voxel_units)});
  facts.add({"patches per face edge N", std::to_string(g.patches)});
  facts.add({"voxels", std::to_string(voxels)});
  facts.add({"non-empty voxels", std::to_string(kinds[1] + kinds[2])});
  facts.add({"voxels with a line space", std::to_string(kinds[2])});
  facts.add({"non-empty voxels keeping their voxel list", std::to_string(kinds[1])});
  facts.add({"empty voxels", std::to_string(kinds[0])});
  facts.add({"line space rule", fmt::format("--line-space {} (at least {} candidates)", in.line_space_rule, m)});
  facts.add({"most candidates in a voxel", std::to_string(most)});
  facts.add({"candidate entries (voxelCandList)", std::to_string(in.grid.voxelCandList.size())});

  MarkdownTable subjects({"subject", "value", "chosen because"});
  subjects.add({"voxel", fmt::format("{} = id {}", cell_text(s.cell[0], s.cell[1], s.cell[2]), s.voxel),
                s.voxel_reason});
  subjects.add({"shaft", std::to_string(s.shaft), s.shaft_reason});
  subjects.add({"pixel", fmt::format("({}, {})", s.pixel[0], s.pixel[1]), s.pixel_reason});

  section.markdown = fmt::format(
      "## 1. The scene and its voxel grid\n\n"
      "The scene's bounds are split into {}x{}x{} cubic voxels; each voxel lists the triangles that meet it "
      "(thesis §2.2.2, §3.2.1; exact triangle-box test). The frame below is the exact line space's image; the "
      "non-empty voxels are outlined (blue: with a line space, grey: keeping their voxel list, red: the voxel this "
      "walkthrough follows; the yellow circle marks its pixel). The heat map is the slice {} = {} of the grid through that "
      "voxel (of its three axis slices the one with the most non-empty voxels): candidates per voxel.\n\n"
      "![frame with the non-empty voxels](step1_scene.png)\n![candidates per voxel, slice {} = {}](step1_slice.png)\n\n"
      "{}\n"
      "Which voxels got a line space: a non-empty voxel gets one when it holds at least {} candidates "
      "(`--line-space {}`, app/options/line_space_rule.h; `all` is the thesis' rule, every non-empty voxel). {} voxels "
      "reach that and got one; {} non-empty voxels hold fewer, keep only their voxel list and are traced as the "
      "grid traces them, since there the shaft lookup costs more than it saves (docs/line_space_rule.md); {} "
      "voxels are empty and are skipped.\n\n"
      "The walkthrough follows:\n\n{}\n",
      g.res[0], g.res[1], g.res[2], "xyz"[slice_axis(in)], s.cell[slice_axis(in)], "xyz"[slice_axis(in)],
      s.cell[slice_axis(in)], facts.str(), m, in.line_space_rule, kinds[2], kinds[1],
      kinds[0], subjects.str());

  // Figures: the frame with the outlines, and the slice.
  nlohmann::json counts = nlohmann::json::array(), kind = nlohmann::json::array();
  const int axis = slice_axis(in), u = (axis + 1) % 3, v = (axis + 2) % 3;
  for (int j = 0; j < g.res[v]; ++j) {
    nlohmann::json row = nlohmann::json::array(), kind_row = nlohmann::json::array();
    for (int i = 0; i < g.res[u]; ++i) {
      std::array<int, 3> c = s.cell;
      c[u] = i;
      c[v] = j;
      const uint32_t voxel = static_cast<uint32_t>(ls_voxel_index(g, c[0], c[1], c[2]));
      row.push_back(in.grid.count(voxel));
      kind_row.push_back(voxel_kind(in, voxel));
    }
    counts.push_back(row);
    kind.push_back(kind_row);
  }
  section.figures["scene"] = {{"file", "step1_scene.png"}, {"render", "frame.png"}, {"width", in.gs.width},
                              {"height", in.gs.height}, {"edges", projected_voxel_edges(in)},
                              {"pixel", {s.pixel[0], s.pixel[1]}}};
  const char* names = "xyz";
  section.figures["slice"] = {{"file", "step1_slice.png"}, {"axis", std::string(1, names[axis])},
                              {"at", s.cell[axis]}, {"u", std::string(1, names[u])}, {"v", std::string(1, names[v])},
                              {"counts", counts}, {"kind", kind}, {"subject", {s.cell[u], s.cell[v]}},
                              {"min_candidates", m}};
  return section;
}

}  // namespace ls
