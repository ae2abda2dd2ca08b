// compact_line_space.cpp: encode the thesis layout's shaft lists in the
// compact layout (compact_layout.h), voxel by voxel.
//
// For each voxel with a line space:
//   1. translate each shaft's triangles into local indices (positions in the
//      voxel's list), at the voxel's entry width;
//   2. number the distinct lists in the order of the first shaft holding
//      each, and give every shaft the number of its list;
//   3. write the record: header, list numbers, list starts, entries.
// The result depends only on the buffers it reads, so the reference and the
// OpenCL backend, whose thesis buffers are byte-identical, get the same bytes.
#include "common/compact_line_space.h"

#include <algorithm>
#include <string>
#include <unordered_map>
#include <utility>

#include <fmt/format.h>

#include "common/error.h"
#include "common/host_memory.h"

namespace ls {
namespace {

// Append `value` as `width` little-endian bytes.
void append_narrow(std::vector<uint8_t>& out, uint32_t value, uint32_t width) {
  for (uint32_t b = 0; b < width; ++b) out.push_back(static_cast<uint8_t>(value >> (8 * b)));
}

}  // namespace

void add_compact_buffer_bytes(const CompactLineSpace& lists, const CompactLineSpace* back,
                              std::map<std::string, uint64_t>& bytes) {
  bytes["offset_LS"] = lists.offset_LS.size() * sizeof(uint32_t);
  bytes["lsCompact"] = lists.lsCompact.size();
  if (!back) return;
  bytes["offset_LSBack"] = back->offset_LS.size() * sizeof(uint32_t);
  bytes["lsCompactBack"] = back->lsCompact.size();
}

CompactLineSpace compact_line_space(const LineSpaceBuffers& ls, const std::vector<uint32_t>& list,
                                    const VoxelGridBuffers& grid) {
  if (list.size() != ls.lsCandList.size()) throw Error("compact layout: the list does not belong to the line space");
  const uint32_t voxels = static_cast<uint32_t>(ls.offset_LS.size());
  const int32_t shafts = ls.shafts_per_voxel;
  CompactLineSpace out;
  out.offset_LS.assign(voxels, LS_NO_LINESPACE);

  // local[t]: triangle t's position in the current voxel's list (kNotInVoxel elsewhere).
  constexpr uint32_t kNotInVoxel = 0xFFFFFFFFu;
  uint32_t triangles = 0;
  for (uint32_t t : grid.voxelCandList) triangles = std::max(triangles, t + 1);
  std::vector<uint32_t> local(triangles, kNotInVoxel);
  std::unordered_map<std::string, uint32_t> list_number;  // a list's entry bytes -> its number
  std::vector<uint32_t> shaft_list(static_cast<size_t>(shafts));
  std::vector<uint8_t> distinct;  // the distinct lists' entry bytes, one after the other
  std::vector<uint32_t> starts;   // where each distinct list begins, in entries
  std::string key, previous_key;
  // What is held while the records grow: the thesis layout, the list encoded
  // (when it is a sort's own), the voxel grid and this encoding's own arrays.
  auto words = [](const std::vector<uint32_t>& w) { return static_cast<uint64_t>(w.size()) * 4; };
  const uint64_t held = words(ls.offset_LS) + words(ls.lineSpaces) + words(ls.offset_LSCandList) +
                        words(ls.lsCandList) + (list.data() == ls.lsCandList.data() ? 0 : words(list)) +
                        words(grid.offset_VoxelCandList) + words(grid.voxelCandList) + grid.emptyDistance.size() +
                        words(out.offset_LS) + words(local) + words(shaft_list);
  for (uint32_t v = 0; v < voxels; ++v) {
    if (!ls.has_line_space(v)) {
      out.offset_LS[v] = ls.offset_LS[v];  // LS_VOXEL_LIST or LS_NO_LINESPACE, as in the thesis layout
      continue;
    }
    const uint32_t first = grid.begin(v), count = grid.count(v);
    const uint32_t entry_width = ls_narrow_width(count - 1);

    // Step 1: the voxel's triangles' local indices.
    for (uint32_t c = 0; c < count; ++c) local[grid.voxelCandList[first + c]] = c;

    // Step 2: number the distinct lists, shaft by shaft.
    list_number.clear();
    distinct.clear();
    starts.clear();
    uint32_t entries = 0;
    for (int32_t s = 0; s < shafts; ++s) {
      uint32_t begin, end;
      ls.shaft_range(v, s, begin, end);
      key.clear();
      for (uint32_t i = begin; i < end; ++i) {
        const uint32_t c = list[i] < triangles ? local[list[i]] : kNotInVoxel;
        if (c == kNotInVoxel)
          throw Error("compact layout: a shaft of voxel " + std::to_string(v) + " holds triangle " +
                      std::to_string(list[i]) + ", which is not in the voxel's list");
        for (uint32_t b = 0; b < entry_width; ++b) key.push_back(static_cast<char>(c >> (8 * b)));
      }
      // Neighbouring shafts often hold the same list: compare with the last one first.
      if (s > 0 && key == previous_key) {
        shaft_list[s] = shaft_list[s - 1];
        continue;
      }
      std::swap(previous_key, key);
      const auto [found, inserted] = list_number.try_emplace(previous_key, static_cast<uint32_t>(starts.size()));
      if (inserted) {
        starts.push_back(entries);
        distinct.insert(distinct.end(), previous_key.begin(), previous_key.end());
        entries += end - begin;
      }
      shaft_list[s] = found->second;
    }

    // Step 3: the record (compact_layout.h).
    const uint32_t lists = static_cast<uint32_t>(starts.size());
    const uint32_t id_width = ls_narrow_width(lists - 1), start_width = ls_narrow_width(entries);
    const uint64_t record = out.lsCompact.size();
    const uint64_t record_bytes =
        LS_COMPACT_HEADER_BYTES + uint64_t{id_width} * shafts + uint64_t{start_width} * lists + distinct.size();
    if (record + record_bytes > LS_VOXEL_LIST)
      throw Error("compact line space exceeds 4 GiB; use a coarser grid or fewer patches");
    require_host_memory(held + record + record_bytes + distinct.size(),
                        fmt::format("the compact layout's records ({} of {} voxels encoded)", v, voxels));
    out.offset_LS[v] = static_cast<uint32_t>(record);
    append_narrow(out.lsCompact, lists, 4);
    append_narrow(out.lsCompact, entries, 4);
    for (int32_t s = 0; s < shafts; ++s) append_narrow(out.lsCompact, shaft_list[s], id_width);
    for (uint32_t start : starts) append_narrow(out.lsCompact, start, start_width);
    out.lsCompact.insert(out.lsCompact.end(), distinct.begin(), distinct.end());
    for (uint32_t c = 0; c < count; ++c) local[grid.voxelCandList[first + c]] = kNotInVoxel;
    out.distinct_lists += lists;
    out.distinct_entries += entries;
  }
  return out;
}

}  // namespace ls
