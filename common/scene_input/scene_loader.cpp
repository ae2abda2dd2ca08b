// scene_loader.cpp: turn the SCENE argument of a command into a Scene.
//
// SCENE is a built-in name ("cornell"), a JSON scene file (*.json, format in
// scenes/README.md) or a bare mesh file (*.obj, *.ply, *.off, *.stl). A scene
// file is read in two steps: first every key is checked (names, types, ranges)
// into a SceneFile, so that a typo is reported before a large mesh is loaded;
// then the scene is built: the geometry (mesh or built-in), the defaults of
// frame_mesh() or of the built-in, and on top of them what the file gives.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/scene_input/camera_file.h"
#include "common/error.h"
#include "common/grid_scene.h"  // kMaxPatches
#include "common/scene_input/json_keys.h"
#include "common/scene.h"
#include "common/scene_input/scene_loader.h"
#include "common/scene_input/mesh_loader.h"

namespace ls {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// Limits of the scene file values (documented in scenes/README.md).
constexpr int kMaxGrid = 1024;     // voxels along one axis
constexpr int kMaxImageSize = 16384;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// Everything a scene file can say, checked, before any geometry is loaded.
struct SceneFile {
  std::optional<std::string> mesh;     // as written, relative to the scene file's folder
  std::optional<std::string> builtin;  // "cornell"
  std::optional<Camera> camera;
  std::optional<std::vector<PointLight>> lights;
  std::optional<ls_vec3f> background;
  std::optional<GridRequest> grid;
  std::optional<int> patches;
  std::optional<std::array<int, 2>> size;
  std::optional<ls_vec3f> albedo;
};

SceneFile read_scene_file(const std::string& path) {
  const KeyReader keys("scene file", path);
  const json root = keys.read_object();
  keys.only_keys(root, {"mesh", "builtin", "camera", "lights", "background", "grid", "patches", "size", "albedo"}, "");

  SceneFile scene;

  // Geometry: exactly one of "mesh" and "builtin".
  if (root.contains("mesh") && root.contains("builtin")) keys.fail("builtin", "cannot be given together with 'mesh'");
  if (root.contains("mesh")) scene.mesh = keys.string(root["mesh"], "mesh");
  if (root.contains("builtin")) {
    scene.builtin = keys.string(root["builtin"], "builtin");
    if (*scene.builtin != "cornell")
      keys.fail("builtin", fmt::format("names no built-in scene ('{}'); the built-ins are: cornell", *scene.builtin));
  }
  if (!scene.mesh && !scene.builtin) keys.fail_file("needs the key 'mesh' (or 'builtin')");

  if (root.contains("camera")) scene.camera = read_camera(root["camera"], "camera", keys);

  // Lights: an array of {position, color}.
  if (root.contains("lights")) {
    const json& list = root["lights"];
    if (!list.is_array()) keys.fail("lights", "must be an array of {\"position\": ..., \"color\": ...}");
    std::vector<PointLight> lights;
    for (size_t i = 0; i < list.size(); ++i) {
      std::string prefix = fmt::format("lights[{}]", i);
      if (!list[i].is_object()) keys.fail(prefix, "must be an object {\"position\": ..., \"color\": ...}");
      keys.only_keys(list[i], {"position", "color"}, prefix + ".");
      if (!list[i].contains("position")) keys.fail(prefix + ".position", "is missing");
      PointLight light;
      light.position = keys.vec3(list[i]["position"], prefix + ".position");
      if (list[i].contains("color")) light.color = keys.vec3(list[i]["color"], prefix + ".color", 0.0);
      lights.push_back(light);
    }
    scene.lights = lights;
  }

  if (root.contains("background")) scene.background = keys.vec3(root["background"], "background", 0.0);

  // Grid: R along the longest axis, [rx, ry, rz], or "auto" (app/structure/auto_settings.h).
  if (root.contains("grid")) {
    const json& g = root["grid"];
    GridRequest grid;
    if (g.is_string()) {
      if (g.get<std::string>() != "auto") keys.fail("grid", "must be an integer, an array of 3 integers or \"auto\"");
    } else if (g.is_array()) {
      if (g.size() != 3) keys.fail("grid", "must be an integer, an array of 3 integers or \"auto\"");
      for (int k = 0; k < 3; ++k) grid.per_axis[k] = keys.integer(g[k], fmt::format("grid[{}]", k), 1, kMaxGrid);
    } else if (g.is_number()) {
      grid.longest_axis = keys.integer(g, "grid", 1, kMaxGrid);
    } else {
      keys.fail("grid", "must be an integer, an array of 3 integers or \"auto\"");
    }
    scene.grid = grid;
  }

  if (root.contains("patches")) {
    const json& p = root["patches"];
    if (p.is_string() && p.get<std::string>() == "auto")
      scene.patches = kAutoPatches;
    else if (p.is_string())
      keys.fail("patches", fmt::format("must be an integer between 1 and {} or \"auto\"", kMaxPatches));
    else
      scene.patches = keys.integer(p, "patches", 1, kMaxPatches);
  }

  if (root.contains("size")) {
    const json& s = root["size"];
    if (!s.is_array() || s.size() != 2) keys.fail("size", "must be an array of 2 integers [width, height]");
    scene.size = std::array<int, 2>{keys.integer(s[0], "size[0]", 1, kMaxImageSize),
                                    keys.integer(s[1], "size[1]", 1, kMaxImageSize)};
  }

  if (root.contains("albedo")) {
    if (scene.builtin) keys.fail("albedo", "has no effect with 'builtin' (the built-in scene has its own colours)");
    scene.albedo = keys.vec3(root["albedo"], "albedo", 0.0, 1.0);
  }
  return scene;
}

// ---------------------------------------------------------------------------
// Finding a mesh: next to the scene file (or in the current folder for a bare
// mesh), then in each folder of LINESPACE_SCENE_PATH, then in the checkout's
// shared scenes. An absolute path is taken as it is.

std::string find_mesh(const std::string& mesh, const fs::path& first_folder) {
  if (fs::path(mesh).is_absolute()) return mesh;
  std::vector<fs::path> candidates;
  candidates.push_back(first_folder / mesh);
  if (const char* search = std::getenv("LINESPACE_SCENE_PATH")) {
    std::string folders = search;
    size_t start = 0;
    while (start <= folders.size()) {
      size_t colon = std::min(folders.find(':', start), folders.size());
      std::string folder = folders.substr(start, colon - start);
      if (!folder.empty()) candidates.push_back(fs::path(folder) / mesh);
      start = colon + 1;
    }
  }
  candidates.push_back(fs::path(LINESPACE_SHARED_SCENES) / mesh);

  std::string looked;
  for (const fs::path& candidate : candidates) {
    std::error_code ec;
    if (fs::exists(candidate, ec)) return candidate.lexically_normal().string();
    looked += (looked.empty() ? "" : ", ") + candidate.lexically_normal().string();
  }
  throw Error(fmt::format("mesh '{}' not found; looked in: {}", mesh, looked));
}

// ---------------------------------------------------------------------------
// Building a scene from a checked scene file.

Scene build_scene(const std::string& path, const SceneFile& file) {
  Scene scene;
  if (file.builtin) {
    scene = make_cornell_box();
  } else {
    std::string mesh = find_mesh(*file.mesh, fs::path(path).parent_path());
    load_mesh(mesh, scene, file.albedo.value_or(kDefaultAlbedo));
    frame_mesh(scene);
    scene.mesh = fs::path(mesh).filename().string();
  }
  scene.name = fs::path(path).stem().string();

  // What the file gives replaces the defaults.
  if (file.camera) {
    scene.camera = *file.camera;
    // A mesh scene without lights of its own is lit from the (new) camera.
    if (!file.builtin && !file.lights) scene.lights = {PointLight{scene.camera.eye, ls_v3f(1, 1, 1)}};
  }
  if (file.lights) scene.lights = *file.lights;
  if (file.background) scene.background = *file.background;
  if (file.grid) scene.grid = *file.grid;
  if (file.patches) scene.patches = *file.patches;
  if (file.size) {
    scene.width = (*file.size)[0];
    scene.height = (*file.size)[1];
  }
  return scene;
}

}  // namespace

void frame_mesh(Scene& scene) {
  // The bounding sphere of the bounds: centre and half diagonal.
  Bounds b = scene_bounds(scene);
  double centre[3], radius2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    centre[k] = 0.5 * (b.lo[k] + b.hi[k]);
    radius2 += 0.25 * (b.hi[k] - b.lo[k]) * (b.hi[k] - b.lo[k]);
  }
  double radius = std::sqrt(radius2);
  if (!(radius > 0.0)) radius = 1.0;  // a single point: any distance will do

  // Look at the centre from the +z side, a little from the right and above,
  // from the distance at which the sphere just fits the vertical field of view
  // (the image is square, so it fits horizontally too).
  const double fov_y_degrees = 40.0;
  const double direction[3] = {0.3, 0.4, 1.0};
  const double direction_length = std::sqrt(0.09 + 0.16 + 1.0);
  const double distance = radius / std::sin(0.5 * fov_y_degrees * M_PI / 180.0);
  ls_vec3f eye, target;
  double e[3];
  for (int k = 0; k < 3; ++k) e[k] = centre[k] + distance * direction[k] / direction_length;
  eye = ls_v3f(static_cast<float>(e[0]), static_cast<float>(e[1]), static_cast<float>(e[2]));
  target = ls_v3f(static_cast<float>(centre[0]), static_cast<float>(centre[1]), static_cast<float>(centre[2]));

  scene.camera.eye = eye;
  scene.camera.target = target;
  scene.camera.fov_y_degrees = static_cast<float>(fov_y_degrees);
  // +y is up unless the view is vertical (not with this direction, but a
  // different choice of direction above must not break the camera).
  scene.camera.up = is_parallel(ls_sub(target, eye), ls_v3f(0, 1, 0)) ? ls_v3f(0, 0, -1) : ls_v3f(0, 1, 0);

  scene.lights = {PointLight{eye, ls_v3f(1, 1, 1)}};
  scene.background = ls_v3f(0.1f, 0.1f, 0.1f);
  scene.grid = GridRequest{};  // both automatic: chosen by app/structure/auto_settings.h
  scene.patches = kAutoPatches;
  scene.width = scene.height = 850;
}

Scene load_scene(const std::string& scene_argument) {
  const std::string extension = lower(fs::path(scene_argument).extension().string());

  // A built-in name.
  if (scene_argument == "cornell") return make_cornell_box();

  // A scene file.
  if (extension == ".json") return build_scene(scene_argument, read_scene_file(scene_argument));

  // A bare mesh: searched like the mesh of a scene file, from the current folder.
  if (is_mesh_path(scene_argument)) {
    Scene scene;
    const std::string mesh = find_mesh(scene_argument, fs::path("."));
    load_mesh(mesh, scene);
    frame_mesh(scene);
    scene.mesh = fs::path(mesh).filename().string();
    scene.name = fs::path(scene_argument).stem().string();
    return scene;
  }

  throw Error(fmt::format("unknown scene '{}': not a built-in name (cornell), a .json scene file or a mesh file",
                          scene_argument));
}

}  // namespace ls
