// sort_candidates.h: the reference sorting of the shaft candidate lists
// (thesis §3.2.3). The keys, rays, front/back and order are defined once in
// common/portable/sort_keys.h.
#ifndef LINESPACE_REFERENCE_SORT_CANDIDATES_H
#define LINESPACE_REFERENCE_SORT_CANDIDATES_H

#include <cstdint>

#include "common/grid_scene.h"
#include "common/linespace_buffers.h"
#include "common/sorted_line_space.h"

namespace ls {

// Sort every shaft's candidates of the line space `ls` of `scene` by `method`.
// Throws ls::Error when the line space was not built for the scene's grid.
SortedLineSpace sort_line_space(const GridScene& scene, const LineSpaceBuffers& ls, SortMethod method);

}  // namespace ls

#endif
