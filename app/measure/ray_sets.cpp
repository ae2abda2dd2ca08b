// ray_sets.cpp: the ray sets of ray_sets.h.
#include "ray_sets.h"

#include <algorithm>
#include <chrono>

#include "common/elapsed.h"
#include "reference/trace_grid.h"
#include "reference/voxelize.h"

namespace ls {
namespace {

// Median of a list of timings (sorted in place).
double median(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

std::vector<RaySet> make_ray_sets(const std::vector<RayKind>& kinds, const GridScene& gs,
                                  const std::vector<ls_ray>& primary) {
  std::vector<RaySet> sets;
  Frame exact;
  for (RayKind kind : kinds) {
    if (kind == RayKind::primary_shadow) continue;
    if (exact.ids.empty()) {
      // The exact primary hits, from the reference grid.
      const VoxelGridBuffers grid = voxelize(gs);
      exact = render_frame(gs, primary, GridTracer(gs, grid));
    }
    sets.push_back({kind, secondary_rays(gs, primary, exact, kind), {}});
  }
  return sets;
}

nlohmann::json trace_ray_set(RaySet& set, const Tracer& tracer, int frames, bool is_truth, RayBatch* answers) {
  std::vector<double> times, kernel_times;
  // One untimed batch of a work-group first: a device compiles its kernel for
  // a work-group size at the first launch.
  tracer.trace_batch(std::vector<ls_ray>(set.rays.begin(), set.rays.begin() + std::min<size_t>(64, set.rays.size())),
                     is_any_hit(set.kind));
  RayBatch batch;
  for (int i = 0; i < frames; ++i) {
    const auto start = std::chrono::steady_clock::now();
    batch = tracer.trace_batch(set.rays, is_any_hit(set.kind));
    times.push_back(ms_since(start));
    kernel_times.push_back(batch.kernel_ms);
  }
  if (is_truth) set.truth = batch;
  if (answers) *answers = batch;
  // Answers that differ from Embree's, ray for ray (ids for bounce, blocked for ao).
  uint64_t differ = 0;
  const bool any_hit = is_any_hit(set.kind);
  const size_t truth_size = any_hit ? set.truth.blocked.size() : set.truth.hits.size();
  for (size_t r = 0; r < truth_size; ++r)
    differ += any_hit ? batch.blocked[r] != set.truth.blocked[r] : batch.hits[r].primitive != set.truth.hits[r].primitive;
  const double ms = median(times), kernel_ms = median(kernel_times);
  nlohmann::json row = {{"ray_kind", ray_kind_name(set.kind)},
                        {"frame_ms", ms},
                        {"rays", batch.counters.rays},
                        {"rays_per_s", batch.counters.rays / (ms / 1000.0)},
                        {"triangle_tests_per_ray", batch.counters.rays ? static_cast<double>(batch.counters.triangle_tests) /
                                                                             batch.counters.rays
                                                                       : 0.0},
                        {"kernel_ms", kernel_ms >= 0 ? nlohmann::json(kernel_ms) : nlohmann::json(nullptr)},
                        {"transfer_ms", kernel_ms >= 0 ? nlohmann::json(ms - kernel_ms) : nlohmann::json(nullptr)}};
  if (truth_size > 0) {
    row["differ_from_embree"] = differ;
    row["differ_pct"] = 100.0 * static_cast<double>(differ) / static_cast<double>(truth_size);
  }
  return row;
}

}  // namespace ls
