// camera_rays.cpp: pinhole camera rays in grid space.
#include "common/camera_rays.h"

#include <cmath>
#include <string>
#include <utility>

#include "common/error.h"

namespace ls {
namespace {

ls_vec3d operator-(ls_vec3d a, ls_vec3d b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
ls_vec3d operator*(ls_vec3d a, double s) { return {a.x * s, a.y * s, a.z * s}; }
ls_vec3d cross(ls_vec3d a, ls_vec3d b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot(ls_vec3d a, ls_vec3d b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double length(ls_vec3d a) { return std::sqrt(dot(a, a)); }
ls_vec3d normalized(ls_vec3d a) { return a * (1.0 / length(a)); }
ls_vec3d from(ls_vec3f v) { return {v.x, v.y, v.z}; }

}  // namespace

ls_pinhole pinhole_camera(const Camera& camera, const GridScene& gs) { return pinhole_camera(camera, gs, gs.image_size()); }

ls_pinhole pinhole_camera(const Camera& camera, const GridScene& gs, ImageSize size) {
  // Non-finite input would make NaN rays: refuse it before anything is traced.
  for (const auto& [what, v] : {std::pair<const char*, ls_vec3f>{"eye", camera.eye}, {"target", camera.target}, {"up", camera.up}})
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
      throw Error(std::string("camera ") + what + " has a non-finite coordinate (" + std::to_string(v.x) + ", " +
                  std::to_string(v.y) + ", " + std::to_string(v.z) + ")");
  if (size.width < 1 || size.height < 1) throw Error("image size must be positive");
  ls_pinhole c;
  c.eye = from(camera.eye);
  const ls_vec3d view = from(camera.target) - c.eye;
  if (!(length(view) > 0.0)) throw Error("camera eye and target coincide");
  c.forward = normalized(view);
  const ls_vec3d right_raw = cross(c.forward, from(camera.up));
  if (!(length(right_raw) > 0.0)) throw Error("camera up is parallel to the view direction");
  c.right = normalized(right_raw);
  c.up = cross(c.right, c.forward);
  if (!(camera.fov_y_degrees > 0.0f && camera.fov_y_degrees < 180.0f))
    throw Error("camera fov_y must be in (0, 180) degrees");
  c.half_height = std::tan(camera.fov_y_degrees * M_PI / 360.0);
  c.half_width = c.half_height * size.width / size.height;
  c.units_per_world = {gs.units_per_world[0], gs.units_per_world[1], gs.units_per_world[2]};
  // The eye in grid space, once.
  c.eye_grid = ls_v3f(static_cast<float>((c.eye.x - gs.world_lo[0]) * gs.units_per_world[0]),
                      static_cast<float>((c.eye.y - gs.world_lo[1]) * gs.units_per_world[1]),
                      static_cast<float>((c.eye.z - gs.world_lo[2]) * gs.units_per_world[2]));
  c.width = size.width;
  c.height = size.height;
  return c;
}

void throw_bad_camera_ray(int x, int y) {
  throw Error("camera ray of pixel (" + std::to_string(x) + ", " + std::to_string(y) +
              ") is not finite in grid space: the camera is too far from the scene");
}

std::vector<ls_ray> primary_rays(const Camera& camera, const GridScene& gs) {
  return primary_rays(camera, gs, gs.image_size());
}

std::vector<ls_ray> primary_rays(const Camera& camera, const GridScene& gs, ImageSize size) {
  const ls_pinhole c = pinhole_camera(camera, gs, size);
  std::vector<ls_ray> rays(static_cast<size_t>(size.width) * size.height);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) {
      ls_ray& r = rays[static_cast<size_t>(y) * size.width + x];
      r = ls_pinhole_ray(&c, x, y);
      if (!ls_camera_ray_ok(r)) throw_bad_camera_ray(x, y);
    }
  return rays;
}

bool project_to_image(const Camera& camera, const GridScene& gs, const std::array<double, 3>& grid_point, double& x,
                      double& y) {
  const ls_pinhole c = pinhole_camera(camera, gs);
  // Grid space to world space (grid_scene.h), then into the camera's frame.
  const ls_vec3d world{grid_point[0] / gs.units_per_world[0] + gs.world_lo[0],
                       grid_point[1] / gs.units_per_world[1] + gs.world_lo[1],
                       grid_point[2] / gs.units_per_world[2] + gs.world_lo[2]};
  const ls_vec3d d = world - c.eye;
  const double depth = dot(d, c.forward);
  if (!(depth > 0.0)) return false;
  // The inverse of the pixel-centre mapping of ls_pinhole_ray.
  const double sx = dot(d, c.right) / depth, sy = dot(d, c.up) / depth;
  x = (sx / c.half_width + 1.0) * 0.5 * gs.width;
  y = (1.0 - sy / c.half_height) * 0.5 * gs.height;
  return true;
}

}  // namespace ls
