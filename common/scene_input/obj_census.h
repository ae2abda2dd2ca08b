// obj_census.h: the census of an OBJ file and its MTL material libraries (mesh_census.h).
#ifndef LINESPACE_OBJ_CENSUS_H
#define LINESPACE_OBJ_CENSUS_H

#include <string>
#include <string_view>

#include "common/scene_input/mesh_census.h"

namespace ls::mesh_input {

// OBJ: `v` lines are vertices, `f` lines faces (indices from 1; negative ones
// count back from the last vertex so far). `mtllib` names a file next to the
// mesh, `usemtl` one of its materials; faces whose material is not there get
// the default albedo (OpenMesh gives them no colour). The statements that
// OpenMesh reads or that do not change the image (texture coordinates,
// normals: shading is flat; groups, objects, smoothing and merging groups)
// are taken silently; any other is ignored and counted (lines, points,
// free-form curves and surfaces, the obsolete `fo`, ...).
Census census_obj(const std::string& path, std::string_view text);

}  // namespace ls::mesh_input

#endif
