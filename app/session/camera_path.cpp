// camera_path.cpp: see camera_path.h.
#include "camera_path.h"

#include <cmath>
#include <regex>

#include <fmt/format.h>

#include "camera_moves.h"
#include "common/scene_input/camera_file.h"
#include "common/error.h"
#include "common/scene_input/json_keys.h"

namespace ls {
namespace {

constexpr int kMaxFrames = 100000;

ls_vec3f lerp(ls_vec3f a, ls_vec3f b, double u) {
  auto mix = [u](float x, float y) { return static_cast<float>(x + (static_cast<double>(y) - x) * u); };
  return ls_v3f(mix(a.x, b.x), mix(a.y, b.y), mix(a.z, b.z));
}

Camera interpolate(const Camera& a, const Camera& b, double u) {
  if (u == 0.0) return a;
  Camera c;
  c.eye = lerp(a.eye, b.eye, u);
  c.target = lerp(a.target, b.target, u);
  c.up = lerp(a.up, b.up, u);
  c.fov_y_degrees = static_cast<float>(a.fov_y_degrees + (static_cast<double>(b.fov_y_degrees) - a.fov_y_degrees) * u);
  return c;
}

CameraPath read_path_file(const std::string& path) {
  const KeyReader keys("path file", path);
  const nlohmann::json root = keys.read_object();
  keys.only_keys(root, {"frames", "keyframes"}, "");
  if (!root.contains("frames")) keys.fail_file("needs the key 'frames' (the number of frames)");
  if (!root.contains("keyframes")) keys.fail_file("needs the key 'keyframes' (an array of camera blocks)");
  CameraPath p;
  p.description = path;
  p.frames = keys.integer(root["frames"], "frames", 1, kMaxFrames);
  const nlohmann::json& list = root["keyframes"];
  if (!list.is_array() || list.empty()) keys.fail("keyframes", "must be a non-empty array of camera blocks");
  for (size_t i = 0; i < list.size(); ++i) p.keyframes.push_back(read_camera(list[i], fmt::format("keyframes[{}]", i), keys));
  return p;
}

}  // namespace

CameraPath parse_camera_path(const std::string& argument) {
  std::smatch m;
  if (std::regex_match(argument, m, std::regex("orbit:([0-9]{1,7})"))) {
    CameraPath p;
    p.description = argument;
    p.orbit = true;
    p.frames = std::stoi(m[1]);
    if (p.frames < 1 || p.frames > kMaxFrames)
      throw Error(fmt::format("--path orbit:F needs F from 1 to {}, got '{}'", kMaxFrames, argument));
    return p;
  }
  if (argument.rfind("orbit", 0) == 0)
    throw Error(fmt::format("--path expects orbit:F (e.g. orbit:36) or a .json path file, got '{}'", argument));
  return read_path_file(argument);
}

std::vector<Camera> path_cameras(const CameraPath& path, const Scene& scene) {
  std::vector<Camera> cameras;
  if (path.orbit) {
    // One turn about the axis through the bounds' centre along the scene camera's up.
    const Bounds b = scene_bounds(scene);
    const std::array<double, 3> centre{0.5 * (b.lo[0] + b.hi[0]), 0.5 * (b.lo[1] + b.hi[1]), 0.5 * (b.lo[2] + b.hi[2])};
    const std::array<double, 3> axis{scene.camera.up.x, scene.camera.up.y, scene.camera.up.z};
    for (int k = 0; k < path.frames; ++k)
      cameras.push_back(rotate_camera(scene.camera, centre, axis, 2.0 * M_PI * k / path.frames));
    return cameras;
  }
  // Keyframes spread evenly over the frames, linear in between.
  const int last = static_cast<int>(path.keyframes.size()) - 1;
  for (int k = 0; k < path.frames; ++k) {
    const double s = path.frames == 1 ? 0.0 : static_cast<double>(k) * last / (path.frames - 1);
    const int i = std::min(static_cast<int>(std::floor(s)), std::max(0, last - 1));
    const Camera c = last == 0 ? path.keyframes[0] : interpolate(path.keyframes[i], path.keyframes[i + 1], s - i);
    const ls_vec3f view = ls_sub(c.target, c.eye);
    if (!(ls_dot(view, view) > 0.0f) || is_parallel(view, c.up))
      throw Error(fmt::format("path file {}: the camera of frame {} (between keyframes {} and {}) has its eye on the "
                              "target or its up along the view",
                              path.description, k, i, std::min(i + 1, last)));
    cameras.push_back(c);
  }
  return cameras;
}

}  // namespace ls
