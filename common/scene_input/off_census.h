// off_census.h: the census of an ascii OFF file (mesh_census.h).
#ifndef LINESPACE_OFF_CENSUS_H
#define LINESPACE_OFF_CENSUS_H

#include <string>
#include <string_view>

#include "common/scene_input/mesh_census.h"

namespace ls::mesh_input {

// OFF (ascii): "[ST][C][N]OFF", then "vertices faces edges", then one vertex
// per line and one face per line ("k i0 i1 ... [colour]"); '#' starts a comment.
// Binary OFF is refused (OpenMesh's reader does not check it).
Census census_off(const std::string& path, std::string_view text);

}  // namespace ls::mesh_input

#endif
