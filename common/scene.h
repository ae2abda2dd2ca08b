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

#include "load_warning.h"
#include "portable.h"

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
// scene bounds (cubic voxels), or an explicit count per axis. 0 means "choose".
struct GridRequest {
  int longest_axis = 0;
  std::array<int, 3> per_axis{0, 0, 0};
  bool is_per_axis() const { return per_axis[0] > 0; }
  bool is_automatic() const { return longest_axis == 0 && !is_per_axis(); }
};

struct Scene {
  std::string name;                                // for reports: file stem or built-in name
  std::vector<ls_vec3f> positions;                 // mesh vertices, world space
  std::vector<std::array<uint32_t, 3>> triangles;  // the triangulated mesh; index = primitive id
  std::vector<ls_vec3f> albedo;                    // diffuse colour per triangle
  Camera camera;
  std::vector<PointLight> lights;
  ls_vec3f background{0.0f, 0.0f, 0.0f};
  GridRequest grid;
  int patches = 5;
  int width = 850, height = 850;
  std::vector<LoadWarning> warnings;               // problems of the files the loader worked around
};

// World-space bounding box of the scene's vertices.
struct Bounds {
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
};
Bounds scene_bounds(const Scene& scene);

}  // namespace ls

#endif
