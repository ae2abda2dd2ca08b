// ray_sets.h: the secondary rays a command traces besides its frames
// (common/secondary_rays.h), made once from the exact primary hits and traced
// by every configuration, with Embree's answers to compare against. bench and
// accuracy (--rays) share them.
#ifndef LINESPACE_APP_RAY_SETS_H
#define LINESPACE_APP_RAY_SETS_H

#include <vector>

#include <nlohmann/json.hpp>

#include "common/grid_scene.h"
#include "common/secondary_rays.h"
#include "common/tracer.h"

namespace ls {

struct RaySet {
  RayKind kind;
  std::vector<ls_ray> rays;
  RayBatch truth;  // Embree's answers, once trace_ray_set has run it
};

// One set per kind asked for (primary+shadow is the frame and makes none),
// from the primary hits of the reference grid: exact, whoever traces them.
std::vector<RaySet> make_ray_sets(const std::vector<RayKind>& kinds, const GridScene& scene,
                                  const std::vector<ls_ray>& primary);

// Trace `set` `frames` times with `tracer` (after one untimed warm-up batch);
// the fields of a result row: ray_kind, frame_ms (median), rays, rays_per_s,
// triangle_tests_per_ray, kernel_ms / transfer_ms (null on the host), and
// differ_from_embree / differ_pct (answers unlike Embree's: the primitive for
// bounce, blocked or not for ao) once the truth is known. is_truth: this is
// Embree, keep its answers. `answers`, when given, receives the tracer's
// answers (for accuracy's exact judgement of those unlike Embree's).
nlohmann::json trace_ray_set(RaySet& set, const Tracer& tracer, int frames, bool is_truth, RayBatch* answers = nullptr);

}  // namespace ls

#endif
