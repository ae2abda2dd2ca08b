// scene_options.h: the options every command shares to override a scene
// (--grid, --size, --patches), parsed and applied in one place.
#ifndef LINESPACE_APP_SCENE_OPTIONS_H
#define LINESPACE_APP_SCENE_OPTIONS_H

#include <string>

#include <CLI/CLI.hpp>

#include "common/scene.h"

namespace ls {

struct SceneOverrides {
  std::string grid;  // "R" or "RXxRYxRZ"
  std::string size;  // "WxH"
  int patches = 0;   // 0: keep the scene's
};

// Register --grid, --size (if with_size) and --patches on `cmd`.
void add_scene_options(CLI::App* cmd, SceneOverrides& overrides, bool with_size = true);

// load_scene(argument) with the overrides applied; ls::Error on bad values.
// Prints the scene's load warnings on stderr, one line each ("warning: ...").
Scene load_scene_with(const std::string& argument, const SceneOverrides& overrides);

// "--grid 32" or "--grid 32x16x8".
GridRequest parse_grid(const std::string& text);

}  // namespace ls

#endif
