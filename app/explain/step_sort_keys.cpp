// step_sort_keys.cpp: step 6, the sort keys of the subject shaft's
// candidates for each sort method (thesis §3.2.3, Figures 10-13), read from
// the sorted buffers (reference/sort_candidates.h; keys: common/portable/sort_keys.h).
#include <fmt/format.h>

#include "explain_steps.h"
#include "markdown_table.h"
#include "shaft_geometry.h"

namespace ls {
namespace {

constexpr uint32_t kEntriesShown = 24;

// The sorted slice of the shaft in one list: (triangle, key) in list order.
nlohmann::json sorted_slice(const std::vector<uint32_t>& list, const std::vector<float>& keys, uint32_t begin,
                            uint32_t end) {
  nlohmann::json out = nlohmann::json::array();
  for (uint32_t at = begin; at < end && at < begin + kEntriesShown; ++at) out.push_back({list[at], keys[at]});
  return out;
}

}  // namespace

ExplainSection explain_sort_keys(const ExplainInput& in) {
  ExplainSection section;
  const ExplainSubjects& s = in.subjects;
  uint32_t begin, end;
  in.line_space.shaft_range(s.voxel, s.shaft, begin, end);

  // Per sort: the buffers' entries, and the order for the picture.
  BufferTable buffers;
  MarkdownTable order({"sort", "list", "order (triangle id: key)"});
  nlohmann::json methods = nlohmann::json::array();
  for (const auto& [method, sorted] : in.sorted) {
    const std::string name = sort_method_name(method);
    std::vector<std::pair<std::string, std::pair<const std::vector<uint32_t>*, const std::vector<float>*>>> lists = {
        {"lsCandList_sorted", {&sorted.lsCandList, &sorted.distances}}};
    if (!sorted.lsCandListBack.empty()) lists.push_back({"lsCandListBack", {&sorted.lsCandListBack, &sorted.distancesBack}});
    for (const auto& [list_name, list] : lists) {
      const bool back = list_name == "lsCandListBack";
      const std::string key_name = back ? "distancesBack" : "distances";
      std::string text;
      for (uint32_t at = begin; at < end && at < begin + kEntriesShown; ++at) {
        buffers.add(name + ":" + list_name, at, (*list.first)[at], fmt::format("{} entry {} of the shaft", back ? "back" : "front", at - begin));
        buffers.add_float(name + ":" + key_name, at, (*list.second)[at], fmt::format("its key (triangle {})", (*list.first)[at]));
        text += fmt::format("{}: {}; ", (*list.first)[at], float_text((*list.second)[at]));
      }
      order.add({name, back ? "from the back (patch b)" : "from the front (patch a)", text.empty() ? "(empty)" : text});
      methods.push_back({{"sort", name}, {"back", back}, {"entries", sorted_slice(*list.first, *list.second, begin, end)}});
    }
  }
  nlohmann::json candidates = nlohmann::json::array();
  for (uint32_t tri : in.shaft_candidates(s.shaft)) {
    if (candidates.size() >= kEntriesShown) break;
    candidates.push_back(candidate_json(in, s.shaft, tri));
  }

  section.markdown = fmt::format(
      "## 6. The sort keys of the shaft\n\n"
      "Each sort (thesis §3.2.3) orders a shaft's candidates by a distance from the shaft's front (patch a), "
      "measured along five rays: the centre ray between the patches' centres and the four corner rays between "
      "corresponding corners (the picture; common/portable/sort_keys.h defines them). *intersection*: the mean of the five "
      "distances at which the rays' lines meet the candidate's plane (thesis Fig. 10); *projection*: the candidate "
      "clipped to the shaft (step 5), its vertices projected onto each ray, the smallest distance, averaged "
      "(Fig. 11); it differs seen from the back (Fig. 12), so it keeps a second list sorted by the distance from "
      "patch b; *mean-projection*: the mean of the projected distances instead of the smallest (Fig. 13), read "
      "backwards from the back. The keys are stored beside the list entries as float (`distances`). Each list in "
      "order, nearest first:\n\n"
      "![the five rays and the keys of each sort](step6_sort_keys.png)\n\n{}\n"
      "The sorted buffers' entries of this shaft (entry e of the shaft lies at the same position in every list):\n\n{}\n",
      order.str(), buffers.str());
  section.figures["sort_keys"] = {{"file", "step6_sort_keys.png"}, {"shaft", shaft_json(in, s.shaft)},
                                  {"candidates", candidates}, {"methods", methods}};
  return section;
}

}  // namespace ls
