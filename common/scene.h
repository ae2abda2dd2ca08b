// scene.h: a scene as the user describes it, in world space.
//
// A scene comes from a JSON scene file, a bare mesh file or a built-in name
// (scene_loader.h). Everything here is world space and float, exactly as
// loaded; snapping onto the lattice of grid space happens in grid_scene.h.
#ifndef LINESPACE_SCENE_H
#define LINESPACE_SCENE_H

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/load_warning.h"
#include "common/portable/portable.h"

namespace ls {

struct Camera {
  ls_vec3f eye{0, 0, 1};
  ls_vec3f target{0, 0, 0};
  ls_vec3f up{0, 1, 0};
  float fov_y_degrees = 45.0f;
};

struct PointLight {
  ls_vec3f position{0, 0, 0};
  ls_vec3f color{1, 1, 1};
};

// Grid resolution as requested: either voxels along the longest axis of the
// scene bounds (cubic voxels), or an explicit count per axis. 0 means "auto":
// chosen by the cost model of app/structure/auto_settings.h before the scene is snapped.
struct GridRequest {
  int longest_axis = 0;
  std::array<int, 3> per_axis{0, 0, 0};
  bool is_per_axis() const { return per_axis[0] > 0; }
  bool is_automatic() const { return longest_axis == 0 && !is_per_axis(); }
};

// Patches per voxel face edge "auto": chosen with the grid (app/structure/auto_settings.h).
constexpr int kAutoPatches = -1;

// What the automatic settings chose and what their cost model expects of it
// (app/structure/auto_settings.h); `grid_auto` and `patches_auto` both false when the
// scene gave its settings explicitly.
struct AutoSettingsChoice {
  bool grid_auto = false, patches_auto = false;
  int longest_axis = 0;                     // voxels along the longest axis
  std::array<int, 3> resolution{0, 0, 0};   // voxels per axis
  int patches = 0;
  double expected_tests_per_ray = 0.0;      // triangle tests of one ray
  double expected_cost_per_ray = 0.0;       // in triangle tests: tests + voxel steps + shaft lookups
  double expected_bytes = 0.0;              // all buffers
  double expected_build_ms = 0.0;           // reference build, single thread
  double line_space_voxels = 0.0, shafts = 0.0, shaft_candidates = 0.0;
  bool any() const { return grid_auto || patches_auto; }
};

struct Scene {
  std::string name;                                // for reports: file stem or built-in name
  std::string mesh;                                // for reports: the mesh file's name, "built-in" for cornell
  std::vector<ls_vec3f> positions;                 // mesh vertices, world space
  std::vector<std::array<uint32_t, 3>> triangles;  // the triangulated mesh; index = primitive id
  std::vector<ls_vec3f> albedo;                    // diffuse colour per triangle
  Camera camera;
  std::vector<PointLight> lights;
  ls_vec3f background{0.0f, 0.0f, 0.0f};
  GridRequest grid;
  int patches = 5;                                 // or kAutoPatches
  int width = 850, height = 850;
  bool shadows = true;                             // one shadow ray per light (--no-shadows: none)
  AutoSettingsChoice auto_settings;                // filled when grid or patches were "auto"
  std::vector<LoadWarning> warnings;               // problems of the files the loader worked around
};

// World-space bounding box of the scene's vertices.
struct Bounds {
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
};
Bounds scene_bounds(const Scene& scene);

}  // namespace ls

#endif
