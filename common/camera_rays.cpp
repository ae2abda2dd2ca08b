// camera_rays.cpp: pinhole camera rays in grid space.
#include "camera_rays.h"

#include <cmath>
#include <string>
#include <utility>

#include "error.h"

namespace ls {
namespace {

struct Vec3d {
  double x, y, z;
};
Vec3d operator-(Vec3d a, Vec3d b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3d operator+(Vec3d a, Vec3d b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3d operator*(Vec3d a, double s) { return {a.x * s, a.y * s, a.z * s}; }
Vec3d cross(Vec3d a, Vec3d b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double length(Vec3d a) { return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }
Vec3d normalized(Vec3d a) { return a * (1.0 / length(a)); }
Vec3d from(ls_vec3f v) { return {v.x, v.y, v.z}; }

// The camera's frame: eye, forward, right and up, with the image plane at
// distance 1 spanning [-half_width, half_width] x [-half_height, half_height].
struct CameraFrame {
  Vec3d eye, forward, right, up;
  double half_width, half_height;
};

CameraFrame camera_frame(const Camera& camera, const GridScene& gs) {
  // Non-finite input would make NaN rays: refuse it before anything is traced.
  for (const auto& [what, v] : {std::pair<const char*, ls_vec3f>{"eye", camera.eye}, {"target", camera.target}, {"up", camera.up}})
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
      throw Error(std::string("camera ") + what + " has a non-finite coordinate (" + std::to_string(v.x) + ", " +
                  std::to_string(v.y) + ", " + std::to_string(v.z) + ")");
  if (gs.width < 1 || gs.height < 1) throw Error("image size must be positive");
  CameraFrame f;
  f.eye = from(camera.eye);
  const Vec3d view = from(camera.target) - f.eye;
  if (!(length(view) > 0.0)) throw Error("camera eye and target coincide");
  f.forward = normalized(view);
  const Vec3d right_raw = cross(f.forward, from(camera.up));
  if (!(length(right_raw) > 0.0)) throw Error("camera up is parallel to the view direction");
  f.right = normalized(right_raw);
  f.up = cross(f.right, f.forward);
  if (!(camera.fov_y_degrees > 0.0f && camera.fov_y_degrees < 180.0f))
    throw Error("camera fov_y must be in (0, 180) degrees");
  f.half_height = std::tan(camera.fov_y_degrees * M_PI / 360.0);
  f.half_width = f.half_height * gs.width / gs.height;
  return f;
}

double dot(Vec3d a, Vec3d b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

}  // namespace

std::vector<ls_ray> primary_rays(const Camera& camera, const GridScene& gs) {
  const CameraFrame frame = camera_frame(camera, gs);
  const Vec3d eye = frame.eye, forward = frame.forward, right = frame.right, up = frame.up;
  const double half_width = frame.half_width, half_height = frame.half_height;

  // Eye in grid space, once.
  const double eye_grid[3] = {(eye.x - gs.world_lo[0]) * gs.units_per_world[0],
                              (eye.y - gs.world_lo[1]) * gs.units_per_world[1],
                              (eye.z - gs.world_lo[2]) * gs.units_per_world[2]};

  std::vector<ls_ray> rays(static_cast<size_t>(gs.width) * gs.height);
  for (int y = 0; y < gs.height; ++y)
    for (int x = 0; x < gs.width; ++x) {
      // Direction through the pixel centre, world space, then grid space.
      const double sx = (2.0 * (x + 0.5) / gs.width - 1.0) * half_width;
      const double sy = (1.0 - 2.0 * (y + 0.5) / gs.height) * half_height;
      const Vec3d d = normalized(forward + right * sx + up * sy);
      ls_ray& r = rays[static_cast<size_t>(y) * gs.width + x];
      r.o = ls_v3f(static_cast<float>(eye_grid[0]), static_cast<float>(eye_grid[1]), static_cast<float>(eye_grid[2]));
      r.d = ls_v3f(static_cast<float>(d.x * gs.units_per_world[0]), static_cast<float>(d.y * gs.units_per_world[1]),
                   static_cast<float>(d.z * gs.units_per_world[2]));
      r.tmin = 0.0f;
      r.tmax = LS_FLOAT_INF;
      if (!std::isfinite(r.o.x) || !std::isfinite(r.o.y) || !std::isfinite(r.o.z) || !std::isfinite(r.d.x) ||
          !std::isfinite(r.d.y) || !std::isfinite(r.d.z) || (r.d.x == 0.0f && r.d.y == 0.0f && r.d.z == 0.0f))
        throw Error("camera ray of pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                    ") is not finite in grid space: the camera is too far from the scene");
    }
  return rays;
}

bool project_to_image(const Camera& camera, const GridScene& gs, const std::array<double, 3>& grid_point, double& x,
                      double& y) {
  const CameraFrame f = camera_frame(camera, gs);
  // Grid space to world space (grid_scene.h), then into the camera's frame.
  const Vec3d world{grid_point[0] / gs.units_per_world[0] + gs.world_lo[0],
                    grid_point[1] / gs.units_per_world[1] + gs.world_lo[1],
                    grid_point[2] / gs.units_per_world[2] + gs.world_lo[2]};
  const Vec3d d = world - f.eye;
  const double depth = dot(d, f.forward);
  if (!(depth > 0.0)) return false;
  // The inverse of the pixel-centre mapping of primary_rays.
  const double sx = dot(d, f.right) / depth, sy = dot(d, f.up) / depth;
  x = (sx / f.half_width + 1.0) * 0.5 * gs.width;
  y = (1.0 - sy / f.half_height) * 0.5 * gs.height;
  return true;
}

}  // namespace ls
