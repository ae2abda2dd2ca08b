// ply_census.h: the census of a PLY file, ascii or binary (mesh_census.h).
#ifndef LINESPACE_PLY_CENSUS_H
#define LINESPACE_PLY_CENSUS_H

#include <string>
#include <string_view>

#include "common/scene_input/mesh_census.h"

namespace ls::mesh_input {


Census census_ply(const std::string& path, std::string_view text);

}  // namespace ls::mesh_input

#endif
