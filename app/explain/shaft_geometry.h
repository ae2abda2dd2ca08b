// shaft_geometry.h: the geometry `explain` draws for a shaft of the subject
// voxel, relative to the voxel's lower corner: its 8 corners, its five sort
// rays, and a candidate clipped by the voxel box and the shaft (the
// double-precision plane sequence of common/portable/sort_keys.h, the polygon the
// projection keys are taken from).
#ifndef LINESPACE_APP_EXPLAIN_SHAFT_GEOMETRY_H
#define LINESPACE_APP_EXPLAIN_SHAFT_GEOMETRY_H

#include <nlohmann/json.hpp>

#include "common/portable/sort_keys.h"
#include "explain_input.h"

namespace ls {

// [[x, y, z], ...] of a polygon.
nlohmann::json polygon_json(const ls_sort_vec3d* points, int count);

// corners (8, patch a then b), rays (5 x [front, back]), units.
nlohmann::json shaft_json(const ExplainInput& in, int shaft);

// Triangle `tri` relative to the subject voxel: its "vertices", and "shaft"
// (clipped by the voxel box and the shaft) with its `area`.
nlohmann::json candidate_json(const ExplainInput& in, int shaft, uint32_t tri);

}  // namespace ls

#endif
