// any_hit_judgement.cpp: see any_hit_judgement.h.
#include "validation/any_hit_judgement.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "validation/exact_kernel.h"
#include "validation/exact_ray_check.h"
#include "validation/hit_judgement.h"

namespace ls {
namespace {

constexpr double kFloatResolution = 1.0 / 262144.0;  // 2^-18, as hit_judgement.h

// The triangles of every voxel that the box [lo, hi] overlaps: each once, ascending.
std::vector<uint32_t> triangles_near(const VoxelGridBuffers& grid, const double lo[3], const double hi[3]) {
  const ls_grid& g = grid.grid;
  int first[3], last[3];
  for (int k = 0; k < 3; ++k) {
    first[k] = static_cast<int>(std::floor(lo[k] / g.voxel_units));
    last[k] = static_cast<int>(std::floor(hi[k] / g.voxel_units));
    first[k] = std::max(first[k], 0);
    last[k] = std::min(last[k], g.res[k] - 1);
    if (first[k] > last[k]) return {};  // the segment stays outside the grid: nothing to meet
  }
  std::vector<uint32_t> out;
  for (int z = first[2]; z <= last[2]; ++z)
    for (int y = first[1]; y <= last[1]; ++y)
      for (int x = first[0]; x <= last[0]; ++x) {
        const uint32_t v = static_cast<uint32_t>((static_cast<int64_t>(z) * g.res[1] + y) * g.res[0] + x);
        out.insert(out.end(), grid.voxelCandList.begin() + grid.begin(v), grid.voxelCandList.begin() + grid.end(v));
      }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// The segment against one triangle (the classes of any_hit_judgement.h).
SegmentTruth against_triangle(const GridScene& scene, const ls_ray& ray, uint32_t id, double span) {
  const ls_vec3f* p = &scene.triangle_vertices[3 * static_cast<size_t>(id)];
  const ExactVerdict v = exact_ray_triangle(ray, p[0], p[1], p[2]);
  if (v == ExactVerdict::boundary) return SegmentTruth::touches;
  // Where the ray's line crosses the triangle's plane (none: no area, or the
  // ray runs parallel to it; a segment inside the plane meets it only as a tie).
  exact::K::FT t_exact;
  const bool plane = exact::hit_parameter(ray, p, t_exact);
  if (!plane) return v == ExactVerdict::miss && !ray_near_boundary(scene, ray, id) ? SegmentTruth::free
                                                                                      : SegmentTruth::touches;
  const double t = CGAL::to_double(t_exact);
  const bool near_end = std::fabs(t - ray.tmin) <= span || std::fabs(t - ray.tmax) <= span;
  const bool near_boundary = ray_near_boundary(scene, ray, id);
  if (v == ExactVerdict::interior) return near_boundary || near_end ? SegmentTruth::near : SegmentTruth::blocked;
  // A miss within float resolution: the line passes that close to the
  // boundary where the plane is crossed on (or just beyond) the segment, or
  // crosses the triangle just beyond an end.
  const bool on_widened = t >= ray.tmin - span && t <= ray.tmax + span;
  if (near_boundary && on_widened) return SegmentTruth::near;
  if (near_end) {
    ls_ray widened = ray;
    widened.tmin = std::nextafter(static_cast<float>(ray.tmin - span), -std::numeric_limits<float>::infinity());
    widened.tmax = std::nextafter(static_cast<float>(ray.tmax + span), std::numeric_limits<float>::infinity());
    if (exact_ray_triangle(widened, p[0], p[1], p[2]) != ExactVerdict::miss) return SegmentTruth::near;
  }
  return SegmentTruth::free;
}

}  // namespace

SegmentTruth segment_truth(const GridScene& scene, const VoxelGridBuffers& grid, const ls_ray& ray) {
  // The segment's ends, its box widened by float resolution of the magnitudes.
  const double o[3] = {ray.o.x, ray.o.y, ray.o.z}, d[3] = {ray.d.x, ray.d.y, ray.d.z};
  double lo[3], hi[3], magnitude = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double a = o[k] + ray.tmin * d[k], b = o[k] + ray.tmax * d[k];
    lo[k] = std::min(a, b);
    hi[k] = std::max(a, b);
    magnitude = std::max({magnitude, std::fabs(o[k]), std::fabs(a), std::fabs(b)});
  }
  const double margin = 4.0 * kFloatResolution * magnitude + 1e-9;
  double box_lo[3], box_hi[3];
  for (int k = 0; k < 3; ++k) box_lo[k] = lo[k] - margin, box_hi[k] = hi[k] + margin;
  const double span = kFloatResolution * std::max(std::fabs(ray.tmin), std::fabs(ray.tmax));

  SegmentTruth truth = SegmentTruth::free;
  for (uint32_t id : triangles_near(grid, box_lo, box_hi)) {
    // Skip triangles whose box lies apart from the segment's.
    const ls_vec3f* p = &scene.triangle_vertices[3 * static_cast<size_t>(id)];
    bool apart = false;
    for (int k = 0; k < 3 && !apart; ++k) {
      auto at = [k](ls_vec3f v) { return static_cast<double>(k == 0 ? v.x : k == 1 ? v.y : v.z); };
      apart = std::max({at(p[0]), at(p[1]), at(p[2])}) < box_lo[k] || std::min({at(p[0]), at(p[1]), at(p[2])}) > box_hi[k];
    }
    if (apart) continue;
    truth = std::max(truth, against_triangle(scene, ray, id, span));
    if (truth == SegmentTruth::blocked) break;
  }
  return truth;
}

AnyHitJudgement judge_any_hits(const GridScene& scene, const VoxelGridBuffers& grid, const std::vector<ls_ray>& rays,
                               const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  if (a.size() != rays.size() || b.size() != rays.size())
    throw Error("any-hit judgement: " + std::to_string(rays.size()) + " rays but " + std::to_string(a.size()) +
                " and " + std::to_string(b.size()) + " answers");
  AnyHitJudgement j;
  j.rays = rays.size();
  auto wrong = [](size_t& count, std::vector<size_t>& examples, size_t r) {
    ++count;
    if (examples.size() < AnyHitJudgement::kExamples) examples.push_back(r);
  };
  for (size_t r = 0; r < rays.size(); ++r) {
    if (!a[r] == !b[r]) continue;
    ++j.differ;
    const SegmentTruth truth = segment_truth(scene, grid, rays[r]);
    if (truth == SegmentTruth::blocked) {
      if (a[r]) wrong(j.b_proven_wrong, j.b_wrong_examples, r);  // b says free
      else wrong(j.a_proven_wrong, j.a_wrong_examples, r);
    } else if (truth == SegmentTruth::near) {
      ++j.near_ties;
    } else if (truth == SegmentTruth::touches) {
      ++j.ties;
    } else {
      if (a[r]) wrong(j.a_proven_wrong, j.a_wrong_examples, r);  // a says blocked, nothing is there
      else wrong(j.b_proven_wrong, j.b_wrong_examples, r);
    }
  }
  return j;
}

}  // namespace ls
