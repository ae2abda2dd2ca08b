// secondary_rays.h: ray kinds beyond a frame's primary and shadow rays (the
// thesis' open question: how do the line space and its approximations behave
// on incoherent rays?).
//
// Both kinds start at the primary hits of a frame, moved off the surface along
// the normal that faces the camera by the shadow rays' offset (shading.h), and
// leave in cosine-weighted directions about that normal (world space, then
// mapped to grid space), drawn from a seeded integer hash of (seed, pixel,
// sample): the same rays on every machine and backend, whatever traces them.
//   ao      ambient-occlusion rays: `samples` per hit, any-hit queries up to a
//           radius of 1/8 of the grid's largest lattice extent;
//   bounce  one diffuse bounce per hit: closest-hit queries, unbounded.
// The rays are made once from one frame and then traced by every structure
// and method, so their answers compare ray for ray.
#ifndef LINESPACE_SECONDARY_RAYS_H
#define LINESPACE_SECONDARY_RAYS_H

#include <cstdint>
#include <string>
#include <vector>

#include "common/frame.h"
#include "common/grid_scene.h"
#include "common/portable/ray_triangle.h"

namespace ls {

enum class RayKind { primary_shadow, ao, bounce };

// "primary+shadow", "ao", "bounce" (also --rays' spellings, parsed by app/options/ray_kind_option.h).
const char* ray_kind_name(RayKind kind);
// Does the kind ask whether anything blocks the ray (ao) rather than for the closest hit?
inline bool is_any_hit(RayKind kind) { return kind == RayKind::ao; }

// The rays of `kind` (ao or bounce) from the hits of `frame`, whose primary
// rays were `primary`; pixels without a hit send none.
std::vector<ls_ray> secondary_rays(const GridScene& scene, const std::vector<ls_ray>& primary, const Frame& frame,
                                   RayKind kind, uint32_t seed = 1, int ao_samples = 4);

}  // namespace ls

#endif
