// sorted_line_space.h: the sorted candidate lists of a line space (thesis
// §3.2.3), the buffers both backends fill (reference/sort_candidates.h,
// gpu/opencl_sort.h) and both tracers read. The keys themselves are defined
// in common/portable/sort_keys.h.
#ifndef LINESPACE_SORTED_LINE_SPACE_H
#define LINESPACE_SORTED_LINE_SPACE_H

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/linespace_buffers.h"

namespace ls {

// The thesis' three sorts, and depth_bound: the exact early-out's order
// (common/portable/early_out.h), a front and a back list like projection's.
enum class SortMethod { none, intersection, projection, mean_projection, depth_bound };

// The method's name in messages and outputs: "none", "intersection",
// "projection", "mean-projection", "depth-bound" (also --sort's spellings,
// parsed by app/options/sort_option.h).
const char* sort_method_name(SortMethod method);
// Does the sort keep a second list for rays that walk a shaft from the back?
bool has_back_lists(SortMethod method);

// The sorted lists of a line space. The slices are those of the unsorted
// LineSpaceBuffers (offset_LS, lineSpaces and offset_LSCandList are unchanged
// and shared): entry e of shaft s of voxel v lies at the same position in
// lsCandList, distances, lsCandListBack and distancesBack.
struct SortedLineSpace {
  SortMethod method = SortMethod::none;
  // Each shaft's slice sorted front-to-back: ascending key, equal keys by
  // ascending triangle index (for none: the unsorted list, a copy).
  std::vector<uint32_t> lsCandList;
  // The key of each entry of lsCandList as float (the double key rounded once);
  // empty for none.
  std::vector<float> distances;
  // Projection and depth-bound only (empty otherwise): each slice sorted by ascending back key
  // (nearest to patch b first, equal keys by ascending triangle index), read
  // forwards by a ray that enters the shaft through patch b; and its keys.
  std::vector<uint32_t> lsCandListBack;
  std::vector<float> distancesBack;

  // Bytes of each buffer held here, by name, for --json: "lsCandList" (the
  // same size as, and in place of, the unsorted LineSpaceBuffers::lsCandList),
  // "distances", and with back lists "lsCandListBack" and "distancesBack".
  std::map<std::string, uint64_t> buffer_bytes() const;
};

// The exact early-out walks only lists in its own order: throws ls::Error when
// `method` is exact-early-out and `sorted` holds another sort's lists (no
// lists at all is fine: it then tests every candidate, as closest).
void require_lists_of_method(int trace_method, const SortedLineSpace* sorted);

// Refuse (common/host_memory.h) a sort whose lists, with the line space's
// buffers still held, exceed the memory limit: each list entry and its
// distance, twice for the methods with back lists.
void require_sort_memory(const LineSpaceBuffers& line_space, SortMethod method);

}  // namespace ls

#endif
