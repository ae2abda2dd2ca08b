// step_shaft.cpp: step 5, one shaft of the subject voxel (thesis §2.3.1,
// §3.2.2): its two patches and 8 corners, its slice of the line space
// buffers, and each candidate with the part of it inside the shaft.
#include <fmt/format.h>

#include "explain_steps.h"
#include "markdown_table.h"
#include "shaft_geometry.h"

namespace ls {
namespace {

constexpr size_t kCandidatesShown = 24;

}  // namespace

ExplainSection explain_shaft(const ExplainInput& in) {
  ExplainSection section;
  const ExplainSubjects& s = in.subjects;
  const int n = in.patches(), nn = n * n;
  const uint32_t v = s.voxel;
  int pa, pb, fa, fb;
  ls_shaft_patches(s.shaft, n, &pa, &pb);
  const int pair = s.shaft / (nn * nn);
  ls_face_pair_faces(pair, &fa, &fb);
  const std::vector<uint32_t> candidates = in.shaft_candidates(s.shaft);
  const nlohmann::json shaft = shaft_json(in, s.shaft);

  MarkdownTable facts({"property", "value"});
  facts.add({"shaft id", fmt::format("{} = pair {} x N^4 + local(a) x N^2 + local(b) = {} x {} + {} x {} + {}", s.shaft,
                                     pair, pair, nn * nn, ls_patch_local(pa, n), nn, ls_patch_local(pb, n))});
  facts.add({"faces", fmt::format("{} and {} ({})", fa, fb, ls_face_axis(fa) == ls_face_axis(fb) ? "opposite" : "adjacent")});
  facts.add({"patch a (front)", std::to_string(pa)});
  facts.add({"patch b (back)", std::to_string(pb)});
  std::string corners;
  for (const auto& c : shaft["corners"]) corners += fmt::format("({}, {}, {}) ", c[0].get<int64_t>(), c[1].get<int64_t>(), c[2].get<int64_t>());
  facts.add({"corners (relative to the voxel's lower corner)", corners});
  facts.add({"candidates", std::to_string(candidates.size())});

  // The shaft's slice: offset_LS, lineSpaces, offset_LSCandList, lsCandList.
  BufferTable buffers;
  const uint32_t base = in.line_space.offset_LS[v];
  buffers.add("offset_LS", v, base, fmt::format("voxel {}'s first entry in lineSpaces", v));
  buffers.add("offset_LSCandList", v, in.line_space.offset_LSCandList[v], fmt::format("voxel {}'s first entry in lsCandList", v));
  buffers.add("lineSpaces", base + s.shaft, in.line_space.lineSpaces[base + s.shaft],
              fmt::format("shaft {}'s start within the voxel's slice", s.shaft));
  if (s.shaft + 1 < in.shafts())
    buffers.add("lineSpaces", base + s.shaft + 1, in.line_space.lineSpaces[base + s.shaft + 1],
                fmt::format("shaft {}'s start: the end of shaft {}", s.shaft + 1, s.shaft));
  else
    buffers.add("offset_LSCandList", v + 1, in.line_space.offset_LSCandList[v + 1], "the end of the voxel's (and the last shaft's) list");
  uint32_t begin, end;
  in.line_space.shaft_range(v, s.shaft, begin, end);
  MarkdownTable table({"triangle", "vertices (relative to the voxel)", "clipped polygon: vertices", "area (lattice units^2)"});
  nlohmann::json drawn = nlohmann::json::array();
  for (size_t k = 0; k < candidates.size() && k < kCandidatesShown; ++k) {
    buffers.add("lsCandList", begin + k, in.line_space.lsCandList[begin + k], fmt::format("candidate {} of the shaft", k));
    const nlohmann::json c = candidate_json(in, s.shaft, candidates[k]);
    std::string vertices;
    for (const auto& p : c["vertices"]) vertices += fmt::format("({}, {}, {}) ", p[0].get<int64_t>(), p[1].get<int64_t>(), p[2].get<int64_t>());
    table.add({std::to_string(candidates[k]), vertices, std::to_string(c["shaft"].size()), float_text(c["area"].get<double>())});
    drawn.push_back(c);
  }

  section.markdown = fmt::format(
      "## 5. One shaft\n\n"
      "A shaft is the convex hull of two patches on different faces (thesis §2.3.1); its candidate list holds every "
      "triangle that meets it, decided exactly (§3.2.2: the thesis clips with 3D Sutherland-Hodgman; here int64 "
      "predicates and CGAL's exact clipping, reference/shaft_clipping.h, and the same predicates on the device). "
      "The picture shows the shaft's two patches (a: green, b: orange) joined by the lines of their "
      "corresponding corners, zoomed to the shaft (black: the voxel's edges), and the part of each candidate inside "
      "the shaft (coloured, the legend names the triangle): the polygon of the double-precision plane sequence of "
      "common/portable/sort_keys.h, from which the projection sort keys of step 6 are taken.\n\n"
      "![the shaft and its candidates](step5_shaft.png)\n\n{}\n"
      "Its slice of the buffers (thesis layout, §3.2.2: the shaft's candidates are `lsCandList[offset_LSCandList[v] + "
      "lineSpaces[offset_LS[v] + s]]` up to the next shaft's start):\n\n{}\n"
      "The candidates{}:\n\n{}\n",
      facts.str(), buffers.str(),
      candidates.size() > kCandidatesShown ? fmt::format(" (the first {} of {})", kCandidatesShown, candidates.size()) : "",
      table.rows() ? table.str() : "(none: this shaft is empty)\n");
  section.figures["shaft"] = {{"file", "step5_shaft.png"}, {"shaft", shaft}, {"candidates", drawn}};
  return section;
}

}  // namespace ls
