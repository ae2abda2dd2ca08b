// sort_candidates.h: the reference sorting of the shaft candidate lists
// (thesis §3.2.3). The keys, rays, front/back and order are defined once in
// common/sort_keys.h.
#ifndef LINESPACE_REFERENCE_SORT_CANDIDATES_H
#define LINESPACE_REFERENCE_SORT_CANDIDATES_H

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/grid_scene.h"
#include "common/linespace_buffers.h"

namespace ls {

enum class SortMethod { none, intersection, projection, mean_projection };

// "none", "intersection", "projection", "mean-projection"; ls::Error otherwise.
SortMethod parse_sort_method(const std::string& name);
// The command line name of a method (the inverse of parse_sort_method).
const char* sort_method_name(SortMethod method);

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
  // Projection only (empty otherwise): each slice sorted by ascending back key
  // (nearest to patch b first, equal keys by ascending triangle index), read
  // forwards by a ray that enters the shaft through patch b; and its keys.
  std::vector<uint32_t> lsCandListBack;
  std::vector<float> distancesBack;

  // Bytes of each buffer held here, by name, for --json: "lsCandList" (the
  // same size as, and in place of, the unsorted LineSpaceBuffers::lsCandList),
  // "distances", and for projection "lsCandListBack" and "distancesBack".
  std::map<std::string, uint64_t> buffer_bytes() const;
};

// Sort every shaft's candidates of the line space `ls` of `scene` by `method`.
// Throws ls::Error when the line space was not built for the scene's grid.
SortedLineSpace sort_line_space(const GridScene& scene, const LineSpaceBuffers& ls, SortMethod method);

}  // namespace ls

#endif
