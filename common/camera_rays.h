// camera_rays.h: the primary rays of a frame, generated once for every backend.
//
// A pinhole camera: pixel (x, y), y counted from the top, gets the ray through
// the centre of the pixel. The rays are made in world space in double, then
// mapped to grid space and rounded to float once, so every backend traces
// exactly the same float rays (grid_scene.h explains grid space).
#ifndef LINESPACE_CAMERA_RAYS_H
#define LINESPACE_CAMERA_RAYS_H

#include <array>
#include <vector>

#include "grid_scene.h"
#include "ray_triangle.h"

namespace ls {

// Rays in row-major order from the top-left pixel; width * height of them.
std::vector<ls_ray> primary_rays(const Camera& camera, const GridScene& grid_scene);

// Where a grid-space point appears in the image of `camera`: (x, y) in pixel
// units from the image's top-left corner (pixel (i, j) covers [i, i+1) x
// [j, j+1)); false when the point is not in front of the camera.
bool project_to_image(const Camera& camera, const GridScene& grid_scene, const std::array<double, 3>& grid_point,
                      double& x, double& y);

}  // namespace ls

#endif
