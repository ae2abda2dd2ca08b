// step_ray.cpp: step 7, one pixel's primary ray (thesis §3.3.1, §3.3.2): the
// voxels its 3D-DDA visits, what each selects (the shaft of its entry and
// exit patches, the fallback to the voxel's list near a patch border, the
// list of a voxel without a line space), the candidates it tests and the hit;
// then what each trace method returns for the same ray.
#include <fmt/format.h>

#include "common/error.h"
#include "explain_steps.h"
#include "markdown_table.h"
#include "ray_walk_record.h"
#include "common/walk_structure.h"

namespace ls {
namespace {

constexpr size_t kTestsShown = 60;

std::string hit_text(const ls_hit& h) {
  return h.primitive == LS_NO_HIT ? "none" : fmt::format("triangle {} at t = {}", h.primitive, float_text(h.t));
}

std::string why(const VoxelVisit& visit) {
  switch (visit.selection) {
    case VoxelSelection::empty: return "no candidates: skipped";
    case VoxelSelection::voxel_list: return "no line space (fewer candidates than the rule's minimum): its whole list";
    case VoxelSelection::fallback:
      return "entry or exit point within the rounding margin of a patch border (or the line grazes the voxel): "
             "the voxel's whole list, exactly";
    case VoxelSelection::shaft:
      return fmt::format("shaft {} from its {}", visit.shaft, visit.front_to_back ? "front (patch a)" : "back (patch b)");
  }
  return "";
}

}  // namespace

ExplainSection explain_ray(const ExplainInput& in) {
  ExplainSection section;
  const ExplainSubjects& s = in.subjects;
  const size_t pixel = static_cast<size_t>(s.pixel[1]) * in.gs.width + s.pixel[0];
  const ls_ray& ray = in.rays[pixel];
  const ls_trace_method exact{LS_TRACE_CLOSEST, 2, 1, 0};
  const RayWalkRecord walk = record_ray_walk(in.walk(nullptr, exact), ray);
  if (walk.hit.primitive != in.frame.ids[pixel])
    throw Error("internal error: the recorded walk's hit differs from the frame's at the pixel");

  // The voxels visited and the candidates tested.
  MarkdownTable visits({"step", "voxel", "id", "t enter", "t exit", "selection", "why", "listed", "tested", "hits", "best after"});
  MarkdownTable tests({"step", "voxel id", "triangle", "hit", "t"});
  nlohmann::json drawn = nlohmann::json::array();  // the visits from the first non-empty voxel on
  size_t step = 0, shown = 0;
  for (const VoxelVisit& visit : walk.visits) {
    size_t hits = 0;
    for (const CandidateTest& t : visit.tests) {
      hits += t.hit;
      if (shown++ < kTestsShown)
        tests.add({std::to_string(step), std::to_string(visit.voxel), std::to_string(t.triangle), t.hit ? "yes" : "no",
                   t.hit ? float_text(t.t) : ""});
    }
    visits.add({std::to_string(step), cell_text(visit.cell[0], visit.cell[1], visit.cell[2]), std::to_string(visit.voxel),
                float_text(visit.t_enter), float_text(visit.t_exit), voxel_selection_name(visit.selection), why(visit),
                std::to_string(visit.listed), std::to_string(visit.tests.size()), std::to_string(hits),
                hit_text(visit.best_after)});
    drawn.push_back({{"cell", {visit.cell[0], visit.cell[1], visit.cell[2]}}, {"selection", voxel_selection_name(visit.selection)},
                     {"subject", visit.voxel == s.voxel}});
    ++step;
  }

  // Every trace method on the same ray.
  MarkdownTable methods({"structure / lists", "trace method", "returns", "triangle tests", "shaft lookups", "fallbacks"});
  auto add_method = [&](const std::string& lists, const std::string& name, const ls_structure& S) {
    const RayWalkRecord r = record_ray_walk(S, ray);
    methods.add({lists, name, hit_text(r.hit), std::to_string(r.counts.triangle_tests),
                 std::to_string(r.counts.shaft_lookups), std::to_string(r.counts.shaft_fallbacks)});
  };
  add_method("grid (voxel lists)", "closest", grid_walk_structure(in.gs, in.grid));
  add_method("line space, unsorted", "closest (exact)", in.walk(nullptr, exact));
  const SortedLineSpace& sorted = in.sorted.at(in.sort);
  const std::string lists = fmt::format("line space, sorted by {}", sort_method_name(in.sort));
  const struct {
    const char* name;
    ls_trace_method method;
  } approximate[] = {{"closest", exact},
                     {"first-candidate", {LS_TRACE_FIRST_CANDIDATE, 2, 1, 0}},
                     {"first-candidate --plane", {LS_TRACE_FIRST_CANDIDATE, 2, 1, 1}},
                     {"first-nk (k = 2, at least 2)", {LS_TRACE_FIRST_NK, 2, 2, 0}},
                     {"first-nk --plane (k = 2, at least 2)", {LS_TRACE_FIRST_NK, 2, 2, 1}},
                     {"first-hit", {LS_TRACE_FIRST_HIT, 2, 1, 0}}};
  for (const auto& m : approximate) add_method(lists, m.name, in.walk(&sorted, m.method));

  const ls_hit& h = walk.hit;
  section.markdown = fmt::format(
      "## 7. One ray: the primary ray of pixel ({}, {})\n\n"
      "The tracer walks the grid with the 3D-DDA (thesis §3.3.1; common/portable/dda.h). In each voxel with a line space "
      "the ray's line meets the voxel's box in an entry and an exit point; their patches give the shaft and "
      "whether it is walked from its front or its back (common/portable/linespace_layout.h, `ls_choose_shaft_between`). Where "
      "either point lies within its rounding margin of a patch border the shaft is not certain, and the voxel's "
      "whole list is tested instead (the fallback). The walk stops after a voxel once its best hit lies within that "
      "voxel. These are the steps of common/portable/trace_walk.h, the code both backends run, recorded on the way.\n\n"
      "![the voxels the ray visits](step7_ray.png)\n\n"
      "Ray (grid space): origin ({}, {}, {}), direction ({}, {}, {}). It {}; {} voxels visited, {} triangle tests, "
      "{} shaft lookups, {} fallbacks; hit: {} (the frame's id at this pixel is the same).\n\n{}\n"
      "The candidate tests, in order{}:\n\n{}\n"
      "What each trace method returns for this ray (thesis §3.3.2; the sorted lists are `--sort {}`'s; the "
      "approximate methods may miss or return a farther triangle, a plane variant a triangle whose plane it "
      "meets):\n\n{}\n",
      s.pixel[0], s.pixel[1], float_text(ray.o.x), float_text(ray.o.y), float_text(ray.o.z), float_text(ray.d.x),
      float_text(ray.d.y), float_text(ray.d.z), walk.enters_grid ? "enters the grid" : "misses the grid",
      walk.visits.size(), walk.counts.triangle_tests, walk.counts.shaft_lookups, walk.counts.shaft_fallbacks,
      hit_text(h), visits.rows() ? visits.str() : "(no voxel visited)\n",
      shown > kTestsShown ? fmt::format(" (the first {} of {})", kTestsShown, shown) : "",
      tests.rows() ? tests.str() : "(none)\n", sort_method_name(in.sort), methods.str());
  const float t_end = h.primitive != LS_NO_HIT ? h.t : (walk.visits.empty() ? 0.0f : walk.visits.back().t_exit);
  // The picture starts at the first voxel that holds candidates (the empty ones before it are only counted).
  float t_begin = walk.visits.empty() ? 0.0f : walk.visits.front().t_enter;
  size_t skipped = 0;
  for (const VoxelVisit& visit : walk.visits) {
    if (visit.selection != VoxelSelection::empty) {
      t_begin = visit.t_enter;
      break;
    }
    ++skipped;
  }
  if (skipped == walk.visits.size()) skipped = 0;
  auto at = [&ray](float t) { return nlohmann::json{ray.o.x + ray.d.x * t, ray.o.y + ray.d.y * t, ray.o.z + ray.d.z * t}; };
  section.figures["ray"] = {{"file", "step7_ray.png"}, {"units", in.gs.grid.voxel_units}, {"visits", drawn},
                            {"from", at(t_begin)}, {"to", at(t_end)}, {"hit", h.primitive != LS_NO_HIT},
                            {"skipped", skipped}};
  return section;
}

}  // namespace ls
