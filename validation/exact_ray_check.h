// exact_ray_check.h: an independent exact answer for one ray and one triangle.
//
// When two backends disagree on a pixel, this decides who is right: the float
// ray (origin and direction are exact binary fractions) and the lattice
// triangle are handed to CGAL with exact predicates and constructions, and the
// verdict says whether the ray meets the closed triangle, and whether it does
// so only on its boundary (an edge or a vertex, where float tests may differ).
#ifndef LINESPACE_VALIDATION_EXACT_RAY_CHECK_H
#define LINESPACE_VALIDATION_EXACT_RAY_CHECK_H

#include "common/portable/ray_triangle.h"

namespace ls {

enum class ExactVerdict { miss, interior, boundary };

ExactVerdict exact_ray_triangle(const ls_ray& ray, ls_vec3f a, ls_vec3f b, ls_vec3f c);

const char* to_string(ExactVerdict v);

}  // namespace ls

#endif
