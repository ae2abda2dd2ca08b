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
#include <vector>

#include "common/portable/ray_triangle.h"

namespace ls {

struct TraceCounters {
  uint64_t rays = 0;
  uint64_t triangle_tests = 0;
  uint64_t shaft_lookups = 0;    // line space: voxels where a shaft was chosen
  uint64_t shaft_fallbacks = 0;  // ... and where the voxel's list served instead (near a patch border)
  TraceCounters& operator+=(const TraceCounters& o) {
    rays += o.rays;
    triangle_tests += o.triangle_tests;
    shaft_lookups += o.shaft_lookups;
    shaft_fallbacks += o.shaft_fallbacks;
    return *this;
  }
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

// The answers for a batch of rays (Tracer::trace_batch): `hits` for closest
// hits, `blocked` (1 or 0 per ray) for any-hit queries.
struct RayBatch {
  std::vector<Hit> hits;
  std::vector<uint8_t> blocked;
  TraceCounters counters;
  double kernel_ms = -1.0;  // device backends: the kernel's part of the batch
};

class Tracer {
 public:
  virtual ~Tracer() = default;
  virtual Hit closest_hit(const ls_ray& ray, TraceCounters& counters) const = 0;
  virtual bool occluded(const ls_ray& ray, TraceCounters& counters) const = 0;
  // Every ray of `rays`: closest hits, or (any_hit) whether something blocks
  // it. Host tracers answer ray by ray; device tracers in one launch.
  virtual RayBatch trace_batch(const std::vector<ls_ray>& rays, bool any_hit) const {
    RayBatch batch;
    if (any_hit) batch.blocked.reserve(rays.size());
    else batch.hits.reserve(rays.size());
    for (const ls_ray& r : rays) {
      if (any_hit) batch.blocked.push_back(occluded(r, batch.counters) ? 1 : 0);
      else batch.hits.push_back(closest_hit(r, batch.counters));
    }
    return batch;
  }
  // Bytes of each buffer of the structure, by name (for --json).
  virtual std::map<std::string, uint64_t> buffer_bytes() const = 0;
};

}  // namespace ls

#endif
