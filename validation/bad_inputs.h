// bad_inputs.h: inputs that must be refused before anything is traced, and
// the check of ray arrays. bad_inputs() lists scenes broken in one way each
// (non-finite vertices, camera or light, indices out of range, missing
// albedo, no extent, extents float cannot hold, patch counts and grids out of
// range, a mesh file with a NaN vertex) and rays with non-finite or zero
// directions or bad bounds; each must make the path of every scene (snap,
// camera rays, validate_rays) throw an ls::Error whose message names the fault.
#ifndef LINESPACE_VALIDATION_BAD_INPUTS_H
#define LINESPACE_VALIDATION_BAD_INPUTS_H

#include <functional>
#include <string>
#include <vector>

#include "common/portable/ray_triangle.h"

namespace ls {

// Inputs that must be refused with an ls::Error before anything is traced.
struct BadInput {
  std::string name;
  std::string expected;           // a part of the error message
  std::function<void()> run;      // snaps, makes rays, validates: must throw ls::Error
};
std::vector<BadInput> bad_inputs();

// Throws ls::Error naming the first ray with a non-finite origin or direction,
// a zero direction, or NaN / reversed bounds. Every case's rays pass it.
void validate_rays(const std::vector<ls_ray>& rays);

}  // namespace ls

#endif
