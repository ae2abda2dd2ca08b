// embree_tracer.h: Embree 3 as the ground truth.
//
// Embree traces the same snapped grid-space triangles and the same float rays
// as every other backend, in robust mode (RTC_SCENE_FLAG_ROBUST: watertight,
// no culling shortcuts). It reports no triangle test counts (Embree's BVH does
// not expose them); triangle_tests stays 0 for it.
//
// The distance of a hit is Embree's own by default. With
// EmbreeHitDistance::plane it is taken from the hit triangle's plane, as every
// tracer of this project takes it (common/portable/ray_triangle.h ls_plane_distance):
// the truth then differs from an exact method only where the choice of the
// hit differs, not by the last bit of t (which moves a shaded pixel by one
// 8-bit level). The accuracy report compares against that truth.
#ifndef LINESPACE_VALIDATION_EMBREE_TRACER_H
#define LINESPACE_VALIDATION_EMBREE_TRACER_H

#include <embree3/rtcore.h>

#include <string>

#include "common/grid_scene.h"
#include "common/tracer.h"

namespace ls {

enum class EmbreeHitDistance { embree, plane };

class EmbreeTracer : public Tracer {
 public:
  explicit EmbreeTracer(const GridScene& scene, EmbreeHitDistance distance = EmbreeHitDistance::embree);
  ~EmbreeTracer() override;
  EmbreeTracer(const EmbreeTracer&) = delete;
  EmbreeTracer& operator=(const EmbreeTracer&) = delete;

  Hit closest_hit(const ls_ray& ray, TraceCounters& counters) const override;
  bool occluded(const ls_ray& ray, TraceCounters& counters) const override;
  std::map<std::string, uint64_t> buffer_bytes() const override;

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  const GridScene* grid_scene_ = nullptr;  // for the plane distance
  EmbreeHitDistance distance_ = EmbreeHitDistance::embree;
  uint64_t vertex_bytes_ = 0, index_bytes_ = 0;
  std::string error_;  // first error Embree reported
};

}  // namespace ls

#endif
