// mesh_shapes.h: simple closed meshes made in code, shared by the stress cases
// (stress_scene_builder.h) and the image tests. unit_sphere_faces computes the
// triangles of a unit sphere: the octahedron with vertices on the axes, each
// face split into four `subdivisions` times, the new vertices (edge midpoints)
// pushed onto the sphere in float. The order of the triangles and every float
// operation are fixed: scenes made from it are the same to the bit.
#ifndef LINESPACE_VALIDATION_MESH_SHAPES_H
#define LINESPACE_VALIDATION_MESH_SHAPES_H

#include <array>
#include <vector>

#include "common/portable/portable.h"

namespace ls {

// 8 * 4^subdivisions triangles (vertices a, b, c counter-clockwise seen from
// outside), centred at the origin with radius 1.
std::vector<std::array<ls_vec3f, 3>> unit_sphere_faces(int subdivisions);

}  // namespace ls

#endif
