// camera_rays.h: the primary rays of a frame, the same for every backend.
//
// A pinhole camera: pixel (x, y), y counted from the top, gets the ray through
// the centre of the pixel. The rays are made in world space in double, then
// mapped to grid space and rounded to float once, so every backend traces
// exactly the same float rays (grid_scene.h explains grid space). The ray of
// one pixel is pinhole.h's ls_pinhole_ray, which the host runs here and the
// OpenCL kernels run on the device from the same ls_pinhole.
#ifndef LINESPACE_CAMERA_RAYS_H
#define LINESPACE_CAMERA_RAYS_H

#include <array>
#include <vector>

#include "common/grid_scene.h"
#include "common/portable/pinhole.h"
#include "common/portable/ray_triangle.h"

namespace ls {

// The camera's frame of `gs`'s image (its size, its grid space), for
// ls_pinhole_ray. Throws ls::Error for a camera that makes no image: a
// non-finite or coincident eye and target, an up along the view, a field of
// view outside (0, 180) degrees or an empty image.
ls_pinhole pinhole_camera(const Camera& camera, const GridScene& gs);
// The same for an image of another size (a preview: view's moving frames).
ls_pinhole pinhole_camera(const Camera& camera, const GridScene& gs, ImageSize size);

// The ls::Error of a pixel whose ray is not ls_camera_ray_ok.
[[noreturn]] void throw_bad_camera_ray(int x, int y);

// Rays in row-major order from the top-left pixel; width * height of them.
// Throws as pinhole_camera, and for a pixel whose ray is not ls_camera_ray_ok.
std::vector<ls_ray> primary_rays(const Camera& camera, const GridScene& grid_scene);
std::vector<ls_ray> primary_rays(const Camera& camera, const GridScene& grid_scene, ImageSize size);

// Where a grid-space point appears in the image of `camera`: (x, y) in pixel
// units from the image's top-left corner (pixel (i, j) covers [i, i+1) x
// [j, j+1)); false when the point is not in front of the camera.
bool project_to_image(const Camera& camera, const GridScene& grid_scene, const std::array<double, 3>& grid_point,
                      double& x, double& y);

}  // namespace ls

#endif
