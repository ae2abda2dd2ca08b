// step_shaft_matrix.cpp: step 4, one voxel's line space as a matrix (thesis
// §2.3.1, Figures 4b and 5b): entry (p, q) of the 6N^2 x 6N^2 matrix is the
// candidate count of the shaft between patches p and q, read from the line
// space's buffers. The matrix is symmetric (a shaft serves both directions),
// and the blocks on the diagonal (two patches of one face) are no shafts, so
// only the 15 N^4 entries above the diagonal blocks are stored.
#include <fmt/format.h>

#include "explain_steps.h"
#include "markdown_table.h"

namespace ls {

ExplainSection explain_shaft_matrix(const ExplainInput& in) {
  ExplainSection section;
  const int n = in.patches(), patches = ls_patch_count(n), nn = n * n;
  const uint32_t v = in.subjects.voxel;

  // The matrix (-1: same face), and per face pair the shafts' counts.
  nlohmann::json matrix = nlohmann::json::array();
  for (int p = 0; p < patches; ++p) {
    nlohmann::json row = nlohmann::json::array();
    for (int q = 0; q < patches; ++q) {
      int front_to_back;
      const int shaft = ls_shaft_id(p, q, n, &front_to_back);
      if (shaft < 0) {
        row.push_back(-1);
        continue;
      }
      uint32_t begin, end;
      in.line_space.shaft_range(v, shaft, begin, end);
      row.push_back(end - begin);
    }
    matrix.push_back(row);
  }
  MarkdownTable pairs({"pair", "faces", "kind", "shafts", "non-empty shafts", "candidate entries", "most in a shaft"});
  uint64_t nonempty_all = 0;
  for (int pair = 0; pair < LS_FACE_PAIRS; ++pair) {
    int fa, fb;
    ls_face_pair_faces(pair, &fa, &fb);
    uint32_t nonempty = 0, most = 0;
    uint64_t entries = 0;
    for (int shaft = pair * nn * nn; shaft < (pair + 1) * nn * nn; ++shaft) {
      uint32_t begin, end;
      in.line_space.shaft_range(v, shaft, begin, end);
      nonempty += end > begin;
      entries += end - begin;
      most = std::max(most, end - begin);
    }
    nonempty_all += nonempty;
    pairs.add({std::to_string(pair), fmt::format("{}, {}", fa, fb), ls_face_axis(fa) == ls_face_axis(fb) ? "opposite" : "adjacent",
               std::to_string(nn * nn), std::to_string(nonempty), std::to_string(entries), std::to_string(most)});
  }
  const uint32_t entries = in.line_space.offset_LSCandList[v + 1] - in.line_space.offset_LSCandList[v];
  const uint64_t n4 = static_cast<uint64_t>(nn) * nn;

  section.markdown = fmt::format(
      "## 4. One voxel's line space as a matrix\n\n"
      "Rows and columns are the voxel's {} patches (ids as in step 3); the colour of entry (p, q) is the number of "
      "candidates of the shaft between patches p and q, read from `lineSpaces` (thesis Figures 4b and 5b, here from "
      "the real buffers). Of the 36 N^4 = {} ordered pairs, the 6 N^4 = {} on the diagonal blocks join two patches "
      "of one face and are no shafts (hatched); the rest is symmetric, LS(p, q) = LS(q, p), so only the 15 N^4 = {} "
      "shafts above the diagonal blocks are stored (the upper half, outlined); the grid lines separate the faces.\n\n"
      "![shaft occupancy of the voxel](step4_matrix.png)\n\n"
      "Of the {} stored shafts {} hold candidates; the voxel's line space holds {} candidate entries in all "
      "(`offset_LSCandList[{}]` to `offset_LSCandList[{}]`), against {} candidates in its voxel list.\n\n{}\n",
      patches, 36 * n4, 6 * n4, 15 * n4, 15 * n4, nonempty_all, entries, v, v + 1, in.grid.count(v), pairs.str());
  section.figures["matrix"] = {{"file", "step4_matrix.png"}, {"n", n}, {"matrix", matrix}};
  int pa, pb;
  ls_shaft_patches(in.subjects.shaft, n, &pa, &pb);
  section.figures["matrix"]["subject"] = {pa, pb};
  return section;
}

}  // namespace ls
