// auto_settings.h: `--grid auto` and `--patches auto`, the grid resolution and
// patch count N chosen for a mesh by a cost model (docs/auto_settings.md).
//
// For each candidate grid (R voxels along the longest axis, cubic voxels) the
// model bins the mesh's triangles into the voxels (bounding box and plane
// against the voxel box: an estimate of the exact candidate lists) and, for
// each N, predicts from those per-voxel counts, under the per-voxel rule of
// --line-space (voxels of fewer than `min_candidates` keep their list):
//   shafts, shaft candidate entries, bytes, the reference build time, triangle
//   tests per ray and the cost of a ray (tests + voxel steps + shaft lookups).
// It picks the cheapest ray among the settings whose bytes and build time are
// within the budgets of the mesh's size. Everything is derived from the mesh:
// triangle count, bounding box, triangle sizes against the voxel, occupancy.
#ifndef LINESPACE_APP_AUTO_SETTINGS_H
#define LINESPACE_APP_AUTO_SETTINGS_H

#include <array>
#include <cstdint>
#include <vector>

#include "common/scene.h"

namespace ls {

// What the binning of the mesh into one grid says, per non-empty voxel.
struct VoxelOccupancy {
  std::array<int, 3> resolution{0, 0, 0};
  std::vector<uint32_t> candidates;  // per non-empty voxel: triangles overlapping it
  std::vector<float> size_sum;       // per non-empty voxel: sum of the candidates' sizes rho
  std::vector<float> size_sq_sum;    // ... and of rho^2; rho = extent / voxel edge, at most 1
};

// Bin the scene's triangles into the grid of `longest_axis` cubic voxels.
VoxelOccupancy estimate_occupancy(const Scene& scene, int longest_axis);

// The model's prediction for one grid and N (fields as in AutoSettingsChoice).
AutoSettingsChoice predict_settings(const Scene& scene, const VoxelOccupancy& occupancy, int longest_axis,
                                    int patches, uint32_t min_candidates);

// Bytes of the compact layout (docs/compact_layout.md), the default: the
// triangles, the voxel grid and offset_LS; and a bound on one voxel's record
// of `shafts` shafts holding `entries` candidates in all, each one of the
// voxel's `candidates` (as if every shaft had a list of its own: the distinct
// lists are fewer).
double predicted_grid_bytes(size_t triangles, const std::array<int, 3>& resolution, double voxel_candidates);
double compact_record_bytes_bound(double candidates, double shafts, double entries);

// Budgets a setting must keep (docs/auto_settings.md): bytes and reference
// build time, both growing with the triangle count.
double bytes_budget(size_t triangles);
double build_ms_budget(size_t triangles);

// Choose what the scene leaves "auto" (grid, patches or both), keeping what it
// fixes; min_candidates is the --line-space rule's. Returns the choice with
// grid_auto / patches_auto set as the scene asked.
AutoSettingsChoice choose_auto_settings(const Scene& scene, uint32_t min_candidates);

// Replace the scene's "auto" grid and patches by the choice, record it in
// scene.auto_settings and print one line on stderr ("auto settings: ...").
// Does nothing when the scene fixes both.
void resolve_auto_settings(Scene& scene, uint32_t min_candidates);

}  // namespace ls

#endif
