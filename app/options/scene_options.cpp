// scene_options.cpp: parse --grid, --size and --patches, apply them to a scene
// and resolve what is left "auto" (auto_settings.h).
#include "scene_options.h"

#include <cstdio>
#include <optional>
#include <regex>

#include <fmt/format.h>

#include "app/structure/auto_settings.h"
#include "common/host_memory.h"
#include "common/scene_input/camera_file.h"
#include "common/error.h"
#include "common/grid_scene.h"
#include "common/scene_input/scene_loader.h"

namespace ls {
namespace {

// "1000000", "512K", "300M", "2G" (powers of 1024; bytes without a suffix) for
// --max-memory and --max-device-memory; ls::Error naming `option` otherwise.
uint64_t parse_memory_size(const std::string& text, const std::string& option) {
  std::smatch m;
  if (!std::regex_match(text, m, std::regex("([0-9]{1,15})([KMG]?)")) || std::stoull(m[1]) == 0)
    throw Error(option + " expects a positive size in bytes or with K, M or G (e.g. 512M, 16G), got '" + text + "'");
  const std::string unit = m[2];
  const int shift = unit == "K" ? 10 : unit == "M" ? 20 : unit == "G" ? 30 : 0;
  return std::stoull(m[1]) << shift;
}

}  // namespace

GridRequest parse_grid(const std::string& text) {
  std::smatch m;
  GridRequest g;
  if (text == "auto") return g;
  if (std::regex_match(text, m, std::regex("([0-9]{1,6})"))) {
    g.longest_axis = std::stoi(m[1]);
    if (g.longest_axis < 1) throw Error("--grid must be positive, got '" + text + "'");
  } else if (std::regex_match(text, m, std::regex("([0-9]{1,6})x([0-9]{1,6})x([0-9]{1,6})"))) {
    for (int k = 0; k < 3; ++k) {
      g.per_axis[k] = std::stoi(m[k + 1]);
      if (g.per_axis[k] < 1) throw Error("--grid resolutions must be positive, got '" + text + "'");
    }
  } else {
    throw Error("--grid expects R, RXxRYxRZ or auto (e.g. 32 or 32x16x8), got '" + text + "'");
  }
  return g;
}

int parse_patches(const std::string& text) {
  if (text == "auto") return kAutoPatches;
  std::smatch m;
  if (!std::regex_match(text, m, std::regex("[0-9]{1,6}")) || std::stoi(text) < 1 || std::stoi(text) > kMaxPatches)
    throw Error(fmt::format("--patches expects N from 1 to {} or auto, got '{}'", kMaxPatches, text));
  return std::stoi(text);
}

void add_scene_options(CLI::App* cmd, SceneOverrides& o, bool with_frame, const std::string& patches_flag) {
  cmd->add_option("--grid", o.grid, "Voxels along the longest axis (R), per axis (RXxRYxRZ) or auto");
  cmd->add_option(patches_flag, o.patches, "Patches per voxel face edge (N, 1..24) or auto");
  cmd->add_option("--max-memory", o.max_memory,
                  "Refuse a build whose buffers need more than this (e.g. 512M, 16G; default: the machine's available memory)");
  cmd->add_option("--max-device-memory", o.max_device_memory,
                  "Treat the OpenCL device as having at most this memory, in all and per buffer (e.g. 2G; default: "
                  "what the device reports)");
  if (!with_frame) return;
  cmd->add_option("--size", o.size, "Image size WxH (default from the scene, 850x850)");
  cmd->add_option("--camera", o.camera, "Camera file {\"camera\": {...}} replacing the scene's camera (lights stay)");
  cmd->add_flag("--no-shadows", o.no_shadows, "Cast no shadow rays: every light facing a surface reaches it");
}

Scene load_scene_with(const std::string& argument, const SceneOverrides& o, const LineSpaceRule& line_space) {
  // Refuse bad option values before the (possibly large) mesh is loaded.
  const GridRequest grid = o.grid.empty() ? GridRequest{} : parse_grid(o.grid);
  const int patches = o.patches.empty() ? 0 : parse_patches(o.patches);
  if (!o.max_memory.empty()) set_host_memory_limit(parse_memory_size(o.max_memory, "--max-memory"));
  if (!o.max_device_memory.empty())
    set_device_memory_limit(parse_memory_size(o.max_device_memory, "--max-device-memory"));
  const std::optional<Camera> camera = o.camera.empty() ? std::nullopt : std::optional(load_camera_file(o.camera));
  Scene scene = load_scene(argument);
  if (camera) scene.camera = *camera;
  scene.shadows = !o.no_shadows;
  if (!o.grid.empty()) scene.grid = grid;
  if (!o.size.empty()) {
    std::smatch m;
    if (!std::regex_match(o.size, m, std::regex("([0-9]{1,5})x([0-9]{1,5})")) || std::stoi(m[1]) < 1 ||
        std::stoi(m[2]) < 1)
      throw Error("--size expects WxH with positive sizes (e.g. 850x850), got '" + o.size + "'");
    scene.width = std::stoi(m[1]);
    scene.height = std::stoi(m[2]);
  }
  if (!o.patches.empty()) scene.patches = patches;
  // The scene is usable: say what the loader worked around.
  for (const LoadWarning& w : scene.warnings) std::fprintf(stderr, "warning: %s\n", w.message.c_str());
  resolve_auto_settings(scene, line_space.min_candidates());
  return scene;
}

}  // namespace ls
