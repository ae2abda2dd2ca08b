// stress_cases.h: generated hard cases for every backend (issue 6). The checks
// that judge a frame traced on them are in stress_checks.h, the inputs that
// must be refused in bad_inputs.h.
//
// Each case is a scene made in code (camera, lights, grid, patches, image
// size), snapped onto the lattice like any scene, with the rays aimed at its
// difficulty: the camera's rays, then (where the case has them) rays of its
// own in grid space, e.g. axis rays with -0.0 components, rays exactly through
// patch corners, voxel edges, voxel corners, mesh vertices and shared edges,
// rays lying in a voxel face plane or grazing a triangle's plane. Every case
// exists in two sizes: `small` (CI) and `full`.
#ifndef LINESPACE_VALIDATION_STRESS_CASES_H
#define LINESPACE_VALIDATION_STRESS_CASES_H

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/grid_scene.h"
#include "common/portable/ray_triangle.h"
#include "common/scene.h"

namespace ls {

enum class StressSize { small, full };

// A closed mesh of a case: its triangles and a body certainly inside it, in grid space.
struct ClosedBody {
  std::string name;
  uint32_t first = 0, count = 0;  // triangles [first, first + count) of the scene
  bool ball = true;               // inner body: a ball (centre, radius) or a box (lo, hi)
  std::array<double, 3> centre{0, 0, 0};
  double radius = 0;
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
  bool origins_inside = false;    // every ray of the case starts inside this mesh: any miss is a hole
};

struct StressExactCache;  // exact shadow truths, computed once per case (stress_checks.cpp)

struct StressCase {
  std::string name;
  std::string aim;                // the difficulty, one line
  Scene scene;                    // world space: camera, lights, grid request, patches, image size
  GridScene grid_scene;           // the scene snapped; width = number of rays, height = 1
  std::vector<ls_ray> rays;       // grid space: the camera's rays, then the case's own
  size_t camera_rays = 0;         // how many of `rays` come from the camera
  std::vector<ClosedBody> closed;
  bool check_shadows = false;     // count acne and leaks (exact, per pixel and light)
  std::string base;               // a transformed copy of case `base` (same camera rays): compared with it too
  double base_scale = 1.0;        // world scale relative to the base: depths compare after dividing by it
  mutable std::shared_ptr<StressExactCache> exact;
};

// Every case (in this order), or those whose name contains `filter`.
std::vector<StressCase> make_stress_cases(StressSize size, const std::string& filter = "");

}  // namespace ls

#endif
