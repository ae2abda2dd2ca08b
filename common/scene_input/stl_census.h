// stl_census.h: the census of an STL file, ascii or binary (mesh_census.h).
#ifndef LINESPACE_STL_CENSUS_H
#define LINESPACE_STL_CENSUS_H

#include <string>
#include <string_view>

#include "common/scene_input/mesh_census.h"

namespace ls::mesh_input {

// STL: binary when the size is exactly 84 + 50 * facets (OpenMesh's own test),
// else ascii "solid ... facet ... vertex x y z ... endfacet". OpenMesh merges
// corners at equal positions, so a facet with two equal corners uses one
// vertex twice: OpenMesh skips it, and it is counted as a dropped face. A
// non-finite corner would upset the ordering it merges by.
Census census_stl(const std::string& path, std::string_view text);

}  // namespace ls::mesh_input

#endif
