// camera_file.cpp: see camera_file.h.
#include "common/scene_input/camera_file.h"

#include <cmath>

namespace ls {
namespace {

double length(ls_vec3f v) { return std::sqrt(double(v.x) * v.x + double(v.y) * v.y + double(v.z) * v.z); }

}  // namespace

bool is_parallel(ls_vec3f direction, ls_vec3f up) {
  ls_vec3f c = ls_cross(direction, up);
  return length(c) <= 1e-6 * length(direction) * length(up);
}

Camera read_camera(const nlohmann::json& c, const std::string& key, const KeyReader& keys) {
  // Eye and target required, up and fov_y optional.
  if (!c.is_object()) keys.fail(key, "must be an object {\"eye\": ..., \"target\": ...}");
  keys.only_keys(c, {"eye", "target", "up", "fov_y"}, key + ".");
  if (!c.contains("eye")) keys.fail(key + ".eye", "is missing");
  if (!c.contains("target")) keys.fail(key + ".target", "is missing");
  Camera camera;
  camera.eye = keys.vec3(c["eye"], key + ".eye");
  camera.target = keys.vec3(c["target"], key + ".target");
  camera.up = c.contains("up") ? keys.vec3(c["up"], key + ".up") : ls_v3f(0, 1, 0);
  camera.fov_y_degrees = c.contains("fov_y") ? static_cast<float>(keys.number(c["fov_y"], key + ".fov_y")) : 40.0f;
  // A camera that can orient an image.
  ls_vec3f direction = ls_sub(camera.target, camera.eye);
  if (length(direction) == 0.0) keys.fail(key + ".target", "must differ from '" + key + ".eye'");
  if (length(camera.up) == 0.0) keys.fail(key + ".up", "must not be the zero vector");
  if (is_parallel(direction, camera.up)) keys.fail(key + ".up", "must not be parallel to the view direction");
  if (!(camera.fov_y_degrees > 0.0f && camera.fov_y_degrees < 180.0f))
    keys.fail(key + ".fov_y", "must be between 0 and 180 degrees (exclusive)");
  return camera;
}

Camera load_camera_file(const std::string& path) {
  const KeyReader keys("camera file", path);
  const nlohmann::json root = keys.read_object();
  keys.only_keys(root, {"camera"}, "");
  if (!root.contains("camera")) keys.fail_file("needs the key 'camera'");
  return read_camera(root["camera"], "camera", keys);
}

nlohmann::json camera_json(const Camera& camera) {
  auto vec = [](ls_vec3f v) { return nlohmann::json::array({double(v.x), double(v.y), double(v.z)}); };
  return {{"eye", vec(camera.eye)}, {"target", vec(camera.target)}, {"up", vec(camera.up)},
          {"fov_y", double(camera.fov_y_degrees)}};
}

std::string camera_file_text(const Camera& camera) {
  return nlohmann::json{{"camera", camera_json(camera)}}.dump(2) + "\n";
}

}  // namespace ls
