// step_line_space_buffers.cpp: step 8, the subject voxel's line space in its
// buffers, with real values: the thesis layout (§3.2.2, Figure 9:
// offset_LS, lineSpaces, offset_LSCandList, lsCandList) beside the compact
// layout (common/portable/compact_layout.h: one record per voxel in lsCompact).
#include <fmt/format.h>

#include "explain_steps.h"
#include "markdown_table.h"

namespace ls {
namespace {

constexpr int kShaftWindow = 2;        // shafts shown on each side of the subject shaft
constexpr uint32_t kEntriesShown = 24;

}  // namespace

ExplainSection explain_line_space_buffers(const ExplainInput& in) {
  ExplainSection section;
  const ExplainSubjects& s = in.subjects;
  const uint32_t v = s.voxel;
  const LineSpaceBuffers& ls = in.line_space;
  const int first = std::max(0, s.shaft - kShaftWindow), last = std::min(in.shafts() - 1, s.shaft + kShaftWindow);
  uint32_t begin, end;
  ls.shaft_range(v, s.shaft, begin, end);
  nlohmann::json figure = {{"file", "step8_buffers.png"}, {"shaft", s.shaft}};

  // The thesis layout.
  BufferTable thesis;
  const uint32_t base = ls.offset_LS[v];
  thesis.add("offset_LS", v, base, fmt::format("voxel {}: its line space starts at lineSpaces[{}] (= {} x 15 N^4)", v, base,
                                               base / static_cast<uint32_t>(in.shafts())));
  for (int shaft = first; shaft <= last; ++shaft)
    thesis.add("lineSpaces", base + shaft, ls.lineSpaces[base + shaft],
               fmt::format("shaft {}: prefix sum of the counts before it{}", shaft, shaft == s.shaft ? " (the subject)" : ""));
  thesis.add("offset_LSCandList", v, ls.offset_LSCandList[v], "the voxel's slice of lsCandList starts here");
  thesis.add("offset_LSCandList", v + 1, ls.offset_LSCandList[v + 1], "... and ends here");
  nlohmann::json thesis_entries = nlohmann::json::array();
  for (uint32_t at = begin; at < end && at < begin + kEntriesShown; ++at) {
    thesis.add("lsCandList", at, ls.lsCandList[at], fmt::format("shaft {}'s candidate {}: a triangle id", s.shaft, at - begin));
    thesis_entries.push_back(ls.lsCandList[at]);
  }
  nlohmann::json line_spaces = nlohmann::json::array();
  for (int shaft = first; shaft <= last; ++shaft) line_spaces.push_back({shaft, ls.lineSpaces[base + shaft]});
  figure["thesis"] = {{"offset_LS", base}, {"lineSpaces", line_spaces}, {"offset_LSCandList", {ls.offset_LSCandList[v], ls.offset_LSCandList[v + 1]}},
                      {"begin", begin}, {"lsCandList", thesis_entries}};
  const uint64_t thesis_bytes = (static_cast<uint64_t>(in.shafts()) + ls.offset_LSCandList[v + 1] - ls.offset_LSCandList[v]) * 4;

  // The compact layout: the record's header, the list ids of the same shafts,
  // the subject's list start and entries, and the triangles they name.
  BufferTable compact;
  const CompactLineSpace& c = in.compact;
  const uint32_t record = c.offset_LS[v];
  const ls_compact_record r = ls_compact_read_record(c.lsCompact.data(), record, in.shafts());
  const uint32_t voxel_candidates = in.grid.count(v);
  const ls_compact_list list = ls_compact_shaft_list(c.lsCompact.data(), record, s.shaft, in.shafts(), voxel_candidates);
  compact.add("compact:offset_LS", v, record, fmt::format("voxel {}: its record starts at byte {} of lsCompact", v, record));
  compact.add("lsCompact", record, r.lists, "L: distinct lists of the voxel", 4);
  compact.add("lsCompact", record + 4, r.total, "E: entries of all its lists", 4);
  nlohmann::json fields = nlohmann::json::array();
  fields.push_back({{"part", "header"}, {"at", record}, {"width", 4}, {"value", r.lists}, {"label", "L"}});
  fields.push_back({{"part", "header"}, {"at", record + 4}, {"width", 4}, {"value", r.total}, {"label", "E"}});
  uint32_t subject_id = 0;
  for (int shaft = first; shaft <= last; ++shaft) {
    const uint32_t at = r.ids + static_cast<uint32_t>(shaft) * r.id_width;
    const uint32_t id = ls_load_narrow(c.lsCompact.data(), at, r.id_width);
    if (shaft == s.shaft) subject_id = id;
    compact.add("lsCompact", at, id, fmt::format("shaft {}'s list number{}", shaft, shaft == s.shaft ? " (the subject)" : ""),
                static_cast<int>(r.id_width));
    fields.push_back({{"part", "list ids"}, {"at", at}, {"width", r.id_width}, {"value", id}, {"label", fmt::format("shaft {}", shaft)}});
  }
  const uint32_t start_at = r.starts + subject_id * r.start_width;
  const uint32_t list_start = ls_load_narrow(c.lsCompact.data(), start_at, r.start_width);
  compact.add("lsCompact", start_at, list_start, fmt::format("list {} starts at entry {}", subject_id, list_start),
              static_cast<int>(r.start_width));
  fields.push_back({{"part", "list starts"}, {"at", start_at}, {"width", r.start_width}, {"value", list_start}, {"label", fmt::format("list {}", subject_id)}});
  for (uint32_t k = 0; k < list.count && k < kEntriesShown; ++k) {
    const uint32_t at = list.entries + k * list.width;
    const uint32_t local = ls_load_narrow(c.lsCompact.data(), at, list.width);
    compact.add("lsCompact", at, local, fmt::format("entry {}: position {} in the voxel's list", k, local), static_cast<int>(list.width));
    compact.add("voxelCandList", in.grid.begin(v) + local, in.grid.voxelCandList[in.grid.begin(v) + local],
                fmt::format("... which is triangle {}", in.grid.voxelCandList[in.grid.begin(v) + local]));
    fields.push_back({{"part", "entries"}, {"at", at}, {"width", list.width}, {"value", local},
                      {"label", fmt::format("tri {}", in.grid.voxelCandList[in.grid.begin(v) + local])}});
  }
  figure["compact"] = {{"record", record}, {"fields", fields}};
  const uint64_t record_bytes = static_cast<uint64_t>(r.entries) + static_cast<uint64_t>(r.total) * list.width - record;

  MarkdownTable sizes({"layout", "bytes of this voxel's line space", "parts"});
  sizes.add({"thesis", std::to_string(thesis_bytes),
             fmt::format("{} lineSpaces entries and {} lsCandList entries, 4 bytes each", in.shafts(),
                         ls.offset_LSCandList[v + 1] - ls.offset_LSCandList[v])});
  sizes.add({"compact", std::to_string(record_bytes),
             fmt::format("header 8, {} list ids of {} byte(s), {} list starts of {}, {} entries of {}", in.shafts(), r.id_width,
                         r.lists, r.start_width, r.total, list.width)});
  figure["bytes"] = {thesis_bytes, record_bytes};

  section.markdown = fmt::format(
      "## 8. The voxel's line space in its buffers\n\n"
      "The thesis layout (§3.2.2, Figure 9) gives every voxel with a line space 15 N^4 entries in `lineSpaces` "
      "(the prefix sums of its shafts' counts, starting at `offset_LS[v]`) and its shafts' lists one after the other "
      "in `lsCandList` (from `offset_LSCandList[v]`). The compact layout (the default, `--layout compact`; "
      "common/portable/compact_layout.h, docs/compact_layout.md) stores the same lists in one record per voxel: each distinct "
      "list once, as positions in the voxel's list, every number only as wide as the voxel needs. Both hand the ray "
      "the same candidates in the same order. Shown: shafts {} to {} around the subject shaft {}.\n\n"
      "![the two layouts side by side](step8_buffers.png)\n\n"
      "Thesis layout:\n\n{}\n"
      "Compact layout (record at byte {}: list ids from byte {}, list starts from byte {}, entries from byte {}):\n\n{}\n{}\n",
      first, last, s.shaft, thesis.str(), record, r.ids, r.starts, r.entries, compact.str(), sizes.str());
  section.figures["buffers"] = figure;
  return section;
}

}  // namespace ls
