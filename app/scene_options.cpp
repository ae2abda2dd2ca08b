// scene_options.cpp: parse --grid, --size and --patches and apply them to a scene.
#include "scene_options.h"

#include <cstdio>
#include <regex>

#include "common/error.h"
#include "common/scene_loader.h"

namespace ls {

GridRequest parse_grid(const std::string& text) {
  std::smatch m;
  GridRequest g;
  if (std::regex_match(text, m, std::regex("([0-9]{1,6})"))) {
    g.longest_axis = std::stoi(m[1]);
    if (g.longest_axis < 1) throw Error("--grid must be positive, got '" + text + "'");
  } else if (std::regex_match(text, m, std::regex("([0-9]{1,6})x([0-9]{1,6})x([0-9]{1,6})"))) {
    for (int k = 0; k < 3; ++k) {
      g.per_axis[k] = std::stoi(m[k + 1]);
      if (g.per_axis[k] < 1) throw Error("--grid resolutions must be positive, got '" + text + "'");
    }
  } else {
    throw Error("--grid expects R or RXxRYxRZ (e.g. 32 or 32x16x8), got '" + text + "'");
  }
  return g;
}

void add_scene_options(CLI::App* cmd, SceneOverrides& o, bool with_size) {
  cmd->add_option("--grid", o.grid, "Voxels along the longest axis (R) or per axis (RXxRYxRZ)");
  cmd->add_option("--patches", o.patches, "Patches per voxel face edge (N, 1..24)");
  if (with_size) cmd->add_option("--size", o.size, "Image size WxH (default from the scene, 850x850)");
}

Scene load_scene_with(const std::string& argument, const SceneOverrides& o) {
  Scene scene = load_scene(argument);
  if (!o.grid.empty()) scene.grid = parse_grid(o.grid);
  if (!o.size.empty()) {
    std::smatch m;
    if (!std::regex_match(o.size, m, std::regex("([0-9]{1,5})x([0-9]{1,5})")) || std::stoi(m[1]) < 1 ||
        std::stoi(m[2]) < 1)
      throw Error("--size expects WxH with positive sizes (e.g. 850x850), got '" + o.size + "'");
    scene.width = std::stoi(m[1]);
    scene.height = std::stoi(m[2]);
  }
  if (o.patches != 0) scene.patches = o.patches;
  // The scene is usable: say what the loader worked around.
  for (const LoadWarning& w : scene.warnings) std::fprintf(stderr, "warning: %s\n", w.message.c_str());
  return scene;
}

}  // namespace ls
