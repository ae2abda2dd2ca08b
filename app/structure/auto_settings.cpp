// auto_settings.cpp: the cost model of --grid auto / --patches auto and the
// search over its settings (auto_settings.h; model and measurements in
// docs/auto_settings.md).
#include "auto_settings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <fmt/format.h>

#include "common/error.h"
#include "common/grid_scene.h"
#include "common/portable/compact_layout.h"

namespace ls {
namespace {

// ---------------------------------------------------------------------------
// The model's constants, each calibrated in docs/auto_settings.md.

// Fraction of a voxel's 15 N^4 shafts that hold one candidate of size rho
// (its extent over the voxel edge, at most 1):
//   kShaftFraction * (1/N + kSizeWeight * rho)^2, at most 1.
// (A point at depth d between two faces lies in about 1/d^2 of the N^2 end
// patches of each start patch, a fraction ~1/N^2 of the shafts; a triangle
// widens that by about rho N patches per axis.)
constexpr double kShaftFraction = 0.83;
constexpr double kSizeWeight = 0.14;
// Non-empty voxels a ray (primary or shadow) visits: tests per ray of the plain
// grid = kVoxelsPerRay * mean candidates of a non-empty voxel.
constexpr double kVoxelsPerRay = 1.8;
// Cost of a shaft lookup and of one voxel step of the 3D-DDA, in triangle tests.
// A ray crosses about 6 V / A voxels of a grid box of V voxels and surface A
// (in voxel faces): Cauchy's mean chord 4 V / A, times 3/2 axis crossings per
// unit length for directions of every kind; R for a cube of R^3 voxels.
constexpr double kLookupCost = 16.0;
constexpr double kStepCost = 0.6;
// Reference build (single thread): milliseconds per shaft and per entry (the
// line space step, 2.05e-4 ms per entry, and the compact encoding, 1.1e-5).
constexpr double kBuildMsPerShaft = 2.5e-5;
constexpr double kBuildMsPerEntry = 2.16e-4;
// Budgets: bytes (compact layout, a bound) at most kBytesPerTriangleBudget per
// triangle (the target is 50 x 36 B; half of it leaves room for the model's
// error); the reference build at most kBuildMsFloor + kBuildMsPerTriangle per
// triangle (7 s at 100k triangles, under 10 s with the build constants' error
// of up to 1.21x), and at most kBuildMsCap.
constexpr double kBytesPerTriangleBudget = 25.0 * 36.0;
constexpr double kBytesFloor = 1.0e6;
constexpr double kBuildMsFloor = 1000.0;
constexpr double kBuildMsPerTriangle = 0.06;
constexpr double kBuildMsCap = 40000.0;
// Settings within this fraction of the cheapest ray count as equal; of those
// the one of fewest bytes wins.
constexpr double kCostTolerance = 0.03;
// The search: N from 1 to kMaxAutoPatches; R from kMinAutoGrid to
// kMaxAutoGrid in steps of about kGridStep (4, 5, 6, 7, 8, 10, 12, 14, 17, ...),
// up to kMaxVoxelsPerTriangle voxels per triangle (at least kMinVoxelBudget):
// a long thin mesh gets R up to its aspect ratio, cubic voxels around it.
constexpr int kMaxAutoPatches = 6;
constexpr int kMinAutoGrid = 4, kMaxAutoGrid = 1024;
constexpr double kGridStep = 1.2;
constexpr double kMaxVoxelsPerTriangle = 4.0;
constexpr double kMinVoxelBudget = 4096.0;

std::array<double, 3> extent_of(const Bounds& b) {
  return {b.hi[0] - b.lo[0], b.hi[1] - b.lo[1], b.hi[2] - b.lo[2]};
}

}  // namespace

VoxelOccupancy estimate_occupancy(const Scene& scene, int longest_axis) {
  const Bounds bounds = scene_bounds(scene);
  const std::array<double, 3> extent = extent_of(bounds);
  const double voxel = std::max({extent[0], extent[1], extent[2]}) / longest_axis;
  VoxelOccupancy occ;
  occ.resolution = cubic_grid_resolution(extent, longest_axis);
  const std::array<int, 3>& res = occ.resolution;
  const size_t voxels = static_cast<size_t>(res[0]) * res[1] * res[2];
  std::vector<uint32_t> count(voxels, 0);
  std::vector<float> size_sum(voxels, 0.0f), size_sq_sum(voxels, 0.0f);

  for (const auto& tri : scene.triangles) {
    double p[3][3];
    for (int i = 0; i < 3; ++i) {
      const ls_vec3f& v = scene.positions[tri[i]];
      p[i][0] = (v.x - bounds.lo[0]) / voxel;  // voxel units
      p[i][1] = (v.y - bounds.lo[1]) / voxel;
      p[i][2] = (v.z - bounds.lo[2]) / voxel;
    }
    // A non-finite corner is refused when the scene is snapped; not binned here.
    if (!std::all_of(&p[0][0], &p[0][0] + 9, [](double x) { return std::isfinite(x); })) continue;
    int lo[3], hi[3];
    double longest_side = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double a = std::min({p[0][k], p[1][k], p[2][k]}), b = std::max({p[0][k], p[1][k], p[2][k]});
      longest_side = std::max(longest_side, b - a);
      lo[k] = std::clamp(static_cast<int>(std::floor(a)), 0, res[k] - 1);
      hi[k] = std::clamp(static_cast<int>(std::floor(b)), 0, res[k] - 1);
    }
    const float rho = static_cast<float>(std::min(1.0, longest_side));
    // The plane n . x = d of the triangle; it must cross a voxel's box.
    const double e1[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const double e2[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    const double d = n[0] * p[0][0] + n[1] * p[0][1] + n[2] * p[0][2];
    const double reach = 0.5 * (std::fabs(n[0]) + std::fabs(n[1]) + std::fabs(n[2])) * (1.0 + 1e-9);
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) {
          const double centre = n[0] * (x + 0.5) + n[1] * (y + 0.5) + n[2] * (z + 0.5);
          if (std::fabs(centre - d) > reach) continue;
          const size_t v = (static_cast<size_t>(z) * res[1] + y) * res[0] + x;
          ++count[v];
          size_sum[v] += rho;
          size_sq_sum[v] += rho * rho;
        }
  }
  for (size_t v = 0; v < voxels; ++v)
    if (count[v] > 0) {
      occ.candidates.push_back(count[v]);
      occ.size_sum.push_back(size_sum[v]);
      occ.size_sq_sum.push_back(size_sq_sum[v]);
    }
  return occ;
}

double predicted_grid_bytes(size_t triangles, const std::array<int, 3>& resolution, double voxel_candidates) {
  const double voxels = static_cast<double>(resolution[0]) * resolution[1] * resolution[2];
  const double triangle_bytes = 36.0 * static_cast<double>(triangles);
  const double voxel_grid = 4.0 * (voxels + 1) + voxels + 4.0 * voxel_candidates;  // offsets, emptyDistance, lists
  return triangle_bytes + voxel_grid + 4.0 * voxels;                                // offset_LS
}

double compact_record_bytes_bound(double candidates, double shafts, double entries) {
  // The record | L | E | list number of each shaft | list starts | entries |
  // (common/portable/compact_layout.h) with L distinct lists of E entries in
  // all: L <= shafts and E <= entries.
  auto width = [](double largest) {  // of an estimate, as the encoder's width of a count
    return static_cast<double>(ls_narrow_width(static_cast<ls_u32>(std::clamp(largest, 0.0, 4294967295.0))));
  };
  return LS_COMPACT_HEADER_BYTES + shafts * width(shafts - 1.0) + shafts * width(entries) +
         entries * width(candidates - 1.0);
}

double bytes_budget(size_t triangles) {
  return std::max(kBytesFloor, kBytesPerTriangleBudget * static_cast<double>(triangles));
}

double build_ms_budget(size_t triangles) {
  return std::min(kBuildMsCap, kBuildMsFloor + kBuildMsPerTriangle * static_cast<double>(triangles));
}

AutoSettingsChoice predict_settings(const Scene& scene, const VoxelOccupancy& occ, int longest_axis, int patches,
                                    uint32_t min_candidates) {
  AutoSettingsChoice p;
  p.longest_axis = longest_axis;
  p.resolution = occ.resolution;
  p.patches = patches;
  const double n = patches, shafts_per_voxel = 15.0 * n * n * n * n;
  double voxel_candidates = 0.0, tests = 0.0, lookups = 0.0, record_bytes = 0.0;
  for (size_t i = 0; i < occ.candidates.size(); ++i) {
    const double c = occ.candidates[i];
    voxel_candidates += c;
    if (occ.candidates[i] < min_candidates) {
      tests += c;  // the voxel keeps its list: the ray tests it whole
      continue;
    }
    // Mean candidates of a shaft: the sum over the candidates of the fraction
    // of shafts each lies in.
    const double per_shaft = std::min(
        c, kShaftFraction * (c / (n * n) + 2.0 * kSizeWeight * occ.size_sum[i] / n +
                             kSizeWeight * kSizeWeight * occ.size_sq_sum[i]));
    p.line_space_voxels += 1.0;
    p.shafts += shafts_per_voxel;
    p.shaft_candidates += shafts_per_voxel * per_shaft;
    record_bytes += compact_record_bytes_bound(c, shafts_per_voxel, shafts_per_voxel * per_shaft);
    tests += per_shaft;
    lookups += 1.0;
  }
  const double nonempty = std::max<size_t>(1, occ.candidates.size());
  p.expected_tests_per_ray = kVoxelsPerRay * tests / nonempty;
  const std::array<int, 3>& r = occ.resolution;
  const double volume = static_cast<double>(r[0]) * r[1] * r[2];
  const double surface = 2.0 * (static_cast<double>(r[0]) * r[1] + static_cast<double>(r[1]) * r[2] +
                                static_cast<double>(r[2]) * r[0]);
  const double steps = 6.0 * volume / surface;
  p.expected_cost_per_ray = p.expected_tests_per_ray + kVoxelsPerRay * kLookupCost * lookups / nonempty + kStepCost * steps;
  p.expected_bytes = predicted_grid_bytes(scene.triangles.size(), r, voxel_candidates) + record_bytes;
  p.expected_build_ms = kBuildMsPerShaft * p.shafts + kBuildMsPerEntry * p.shaft_candidates;
  return p;
}

AutoSettingsChoice choose_auto_settings(const Scene& scene, uint32_t min_candidates) {
  const bool grid_auto = scene.grid.is_automatic(), patches_auto = scene.patches == kAutoPatches;
  if (scene.triangles.empty()) throw Error("scene '" + scene.name + "' has no triangles");
  const std::array<double, 3> extent = extent_of(scene_bounds(scene));
  const double longest = std::max({extent[0], extent[1], extent[2]});
  if (!std::isfinite(longest)) throw Error("scene '" + scene.name + "' is too large: its extent overflows");
  if (!(longest > 0.0)) throw Error("scene '" + scene.name + "' has no extent: all vertices coincide");
  if (scene.grid.is_per_axis() && patches_auto)
    throw Error("--patches auto needs a grid given as R (voxels along the longest axis) or auto, not RXxRYxRZ");

  std::vector<int> grids;
  if (!grid_auto) {
    grids.push_back(scene.grid.longest_axis);
  } else {
    const double voxel_budget = std::max(kMinVoxelBudget, kMaxVoxelsPerTriangle * scene.triangles.size());
    for (int r = kMinAutoGrid; r <= kMaxAutoGrid; r = std::max(r + 1, static_cast<int>(std::lround(r * kGridStep)))) {
      const std::array<int, 3> res = cubic_grid_resolution(extent, r);
      if (!grids.empty() && static_cast<double>(res[0]) * res[1] * res[2] > voxel_budget) break;
      grids.push_back(r);
    }
  }
  std::vector<int> patch_counts;
  if (!patches_auto) patch_counts.push_back(scene.patches);
  else
    for (int n = 1; n <= kMaxAutoPatches; ++n) patch_counts.push_back(n);

  // Every prediction, each with the plain grid's ray on the same grid; then
  // the cheapest ray among the settings within the budgets whose line space
  // is no slower than that plain grid (if none is, the fewest bytes), and of
  // the near-cheapest the fewest bytes.
  std::vector<AutoSettingsChoice> all;
  std::vector<double> grid_cost;
  for (int r : grids) {
    const VoxelOccupancy occ = estimate_occupancy(scene, r);
    const double plain = predict_settings(scene, occ, r, 1, std::numeric_limits<uint32_t>::max()).expected_cost_per_ray;
    for (int n : patch_counts) {
      all.push_back(predict_settings(scene, occ, r, n, min_candidates));
      grid_cost.push_back(plain);
    }
  }
  const double max_bytes = bytes_budget(scene.triangles.size()), max_ms = build_ms_budget(scene.triangles.size());
  auto within = [&](const AutoSettingsChoice& p) {
    return p.expected_bytes <= max_bytes && p.expected_build_ms <= max_ms &&
           p.expected_cost_per_ray <= grid_cost[&p - all.data()];
  };
  double best_cost = std::numeric_limits<double>::infinity();
  for (const AutoSettingsChoice& p : all)
    if (within(p)) best_cost = std::min(best_cost, p.expected_cost_per_ray);
  const AutoSettingsChoice* chosen = nullptr;
  for (const AutoSettingsChoice& p : all) {
    const bool candidate = std::isfinite(best_cost) ? within(p) && p.expected_cost_per_ray <= best_cost * (1.0 + kCostTolerance)
                                                    : true;
    if (candidate && (!chosen || p.expected_bytes < chosen->expected_bytes)) chosen = &p;
  }
  AutoSettingsChoice choice = *chosen;
  choice.grid_auto = grid_auto;
  choice.patches_auto = patches_auto;
  return choice;
}

void resolve_auto_settings(Scene& scene, uint32_t min_candidates) {
  if (!scene.grid.is_automatic() && scene.patches != kAutoPatches) return;
  scene.auto_settings = choose_auto_settings(scene, min_candidates);
  const AutoSettingsChoice& c = scene.auto_settings;
  scene.grid = GridRequest{};
  scene.grid.longest_axis = c.longest_axis;
  scene.patches = c.patches;
  std::fprintf(stderr,
               "auto settings: grid %dx%dx%d, patches %d (expected %.1f tests/ray, %.0f voxels with a line space, "
               "%.1f MB, reference build %.1f s)\n",
               c.resolution[0], c.resolution[1], c.resolution[2], c.patches, c.expected_tests_per_ray,
               c.line_space_voxels, c.expected_bytes / 1e6, c.expected_build_ms / 1e3);
}

}  // namespace ls
