// camera_moves.cpp: see camera_moves.h.
#include "camera_moves.h"

#include <cmath>

#include "common/scene_input/camera_file.h"

namespace ls {
namespace {

using V = std::array<double, 3>;

V from(ls_vec3f v) { return {v.x, v.y, v.z}; }
ls_vec3f to_float(const V& v) {
  return ls_v3f(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
}
V add(const V& a, const V& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V sub(const V& a, const V& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V scale(const V& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V cross(const V& a, const V& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
V normalized(const V& a) { return scale(a, 1.0 / std::sqrt(dot(a, a))); }

// Rodrigues' rotation of the vector v by `radians` about the unit axis k.
V rotate(const V& v, const V& k, double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  return add(add(scale(v, c), scale(cross(k, v), s)), scale(k, dot(k, v) * (1.0 - c)));
}

// The camera, or `fallback` when it cannot orient an image.
Camera usable_or(const Camera& camera, const Camera& fallback) {
  const ls_vec3f view = ls_sub(camera.target, camera.eye);
  const bool usable = ls_dot(view, view) > 0.0f && ls_dot(camera.up, camera.up) > 0.0f && !is_parallel(view, camera.up);
  return usable ? camera : fallback;
}

}  // namespace

Camera rotate_camera(const Camera& camera, const std::array<double, 3>& centre, const std::array<double, 3>& axis,
                     double radians) {
  if (radians == 0.0) return camera;
  const V k = normalized(axis);
  Camera moved = camera;
  moved.eye = to_float(add(centre, rotate(sub(from(camera.eye), centre), k, radians)));
  moved.target = to_float(add(centre, rotate(sub(from(camera.target), centre), k, radians)));
  moved.up = to_float(rotate(from(camera.up), k, radians));
  return usable_or(moved, camera);
}

Camera orbit_camera(const Camera& camera, double yaw, double pitch) {
  // Yaw about the camera's up through the target, then pitch about the new
  // right axis; the up vector itself stays, so the horizon stays level.
  const V target = from(camera.target);
  const V up = from(camera.up);
  Camera moved = camera;
  moved.eye = to_float(add(target, rotate(sub(from(camera.eye), target), normalized(up), yaw)));
  const V forward = sub(target, from(moved.eye));
  const V right = cross(forward, up);
  if (dot(right, right) == 0.0) return camera;
  const V pitched = rotate(sub(from(moved.eye), target), normalized(right), pitch);
  // Stop short of the pole: the view must not pass through the up vector.
  const double cos_to_up = dot(normalized(pitched), normalized(up));
  if (std::fabs(cos_to_up) > 0.995) return usable_or(moved, camera);
  moved.eye = to_float(add(target, pitched));
  return usable_or(moved, camera);
}

Camera fly_camera(const Camera& camera, double forward, double right, double up) {
  // The view's frame: forward towards the target, right, and up orthogonal to both.
  const V f = normalized(sub(from(camera.target), from(camera.eye)));
  const V r = normalized(cross(f, from(camera.up)));
  const V u = cross(r, f);
  const V step = add(add(scale(f, forward), scale(r, right)), scale(u, up));
  Camera moved = camera;
  moved.eye = to_float(add(from(camera.eye), step));
  moved.target = to_float(add(from(camera.target), step));
  return usable_or(moved, camera);
}

Camera zoom_camera(const Camera& camera, double factor) {
  const V target = from(camera.target);
  Camera moved = camera;
  moved.eye = to_float(add(target, scale(sub(from(camera.eye), target), factor)));
  return usable_or(moved, camera);
}

}  // namespace ls
