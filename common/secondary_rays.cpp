// secondary_rays.cpp: the ao and bounce rays of secondary_rays.h.
#include "common/secondary_rays.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "common/portable/shading.h"

namespace ls {

const char* ray_kind_name(RayKind kind) {
  switch (kind) {
    case RayKind::primary_shadow: return "primary+shadow";
    case RayKind::ao: return "ao";
    case RayKind::bounce: return "bounce";
  }
  return "primary+shadow";
}

namespace {

// An integer hash with good avalanche (the "lowbias32" constants of
// C. Wellons' hash prospector).
uint32_t hash32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

// A uniform number in [0, 1) from (seed, pixel, sample, dimension).
float uniform(uint32_t seed, uint32_t pixel, uint32_t sample, uint32_t dimension) {
  const uint32_t h = hash32(hash32(hash32(hash32(seed) ^ pixel) ^ sample) ^ dimension);
  return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

// A cosine-weighted direction about the unit normal n: a point on the unit
// disc lifted onto the hemisphere, in a frame built from n.
ls_vec3f cosine_direction(ls_vec3f n, float u1, float u2) {
  const float r = std::sqrt(u1), phi = 6.2831853f * u2;
  const float x = r * std::cos(phi), y = r * std::sin(phi), z = std::sqrt(std::max(0.0f, 1.0f - u1));
  const ls_vec3f helper = std::fabs(n.x) > 0.9f ? ls_v3f(0, 1, 0) : ls_v3f(1, 0, 0);
  const ls_vec3f t = ls_normalize(ls_cross(helper, n)), b = ls_cross(n, t);
  return ls_add(ls_add(ls_scale(t, x), ls_scale(b, y)), ls_scale(n, z));
}

}  // namespace

std::vector<ls_ray> secondary_rays(const GridScene& scene, const std::vector<ls_ray>& primary, const Frame& frame,
                                   RayKind kind, uint32_t seed, int ao_samples) {
  if (kind == RayKind::primary_shadow) throw Error("secondary_rays: primary+shadow is a frame, not a ray set");
  if (frame.ids.size() != primary.size()) throw Error("secondary_rays: the frame does not belong to the rays");
  const ls_shading& s = scene.shading;
  const int samples = kind == RayKind::ao ? std::max(1, ao_samples) : 1;
  const int extent = std::max({scene.grid.res[0], scene.grid.res[1], scene.grid.res[2]}) * scene.grid.voxel_units;
  const float ao_radius = static_cast<float>(extent) / 8.0f;  // lattice units
  std::vector<ls_ray> rays;
  for (size_t p = 0; p < primary.size(); ++p) {
    if (frame.ids[p] == LS_NO_HIT) continue;
    // The hit's surface frame, as shading makes it, and the start off the surface.
    const ls_surface surf = pixel_surface(scene, primary[p], frame, p);
    const ls_vec3f origin = ls_add(surf.point, ls_scale(surf.normal_grid, s.shadow_offset));
    for (int k = 0; k < samples; ++k) {
      // A world-space direction about the world normal, mapped to grid space.
      const uint32_t pixel = static_cast<uint32_t>(p), sample = static_cast<uint32_t>(k);
      const ls_vec3f world = cosine_direction(surf.normal_world, uniform(seed, pixel, sample, 0),
                                              uniform(seed, pixel, sample, 1));
      ls_vec3f d = ls_normalize(ls_mul(world, s.units_per_world));
      if (kind == RayKind::ao) d = ls_scale(d, ao_radius);
      rays.push_back(ls_ray{origin, d, 0.0f, kind == RayKind::ao ? 1.0f : LS_FLOAT_INF});
    }
  }
  return rays;
}

}  // namespace ls
