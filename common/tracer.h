// tracer.h: what a host backend offers the frame renderer.
//
// A tracer answers two questions about a grid-space ray: the closest hit
// (primary rays) and whether anything blocks it (shadow rays, any hit). Every
// backend counts the ray-triangle tests it makes, so structures can be compared
// on tests per ray.
#ifndef LINESPACE_TRACER_H
#define LINESPACE_TRACER_H

#include <cstdint>
#include <map>
#include <string>

#include "ray_triangle.h"

namespace ls {

struct TraceCounters {
  uint64_t rays = 0;
  uint64_t triangle_tests = 0;
  uint64_t shaft_lookups = 0;    // line space: voxels where a shaft was chosen
  uint64_t shaft_fallbacks = 0;  // ... and where the voxel's list served instead (near a patch border)
};

struct Hit {
  float t = LS_FLOAT_INF;
  uint32_t primitive = LS_NO_HIT;
  bool found() const { return primitive != LS_NO_HIT; }
};

// Among hits at the same distance the lower primitive index wins, so the
// closest hit does not depend on the order in which candidates are tested.
inline bool closer(float t, uint32_t primitive, const Hit& best) {
  return t < best.t || (t == best.t && primitive < best.primitive);
}

class Tracer {
 public:
  virtual ~Tracer() = default;
  virtual Hit closest_hit(const ls_ray& ray, TraceCounters& counters) const = 0;
  virtual bool occluded(const ls_ray& ray, TraceCounters& counters) const = 0;
  // Bytes of each buffer of the structure, by name (for --json).
  virtual std::map<std::string, uint64_t> buffer_bytes() const = 0;
};

}  // namespace ls

#endif
