// scene_options.h: the options every command shares to override a scene
// (--grid, --size, --patches, --camera, --no-shadows), parsed and applied in
// one place.
#ifndef LINESPACE_APP_SCENE_OPTIONS_H
#define LINESPACE_APP_SCENE_OPTIONS_H

#include <string>

#include <CLI/CLI.hpp>

#include "app/structure/render_options.h"
#include "common/scene.h"

namespace ls {

struct SceneOverrides {
  std::string grid;     // "R", "RXxRYxRZ" or "auto"; empty: keep the scene's
  std::string size;     // "WxH"
  std::string patches;  // "N" or "auto"; empty: keep the scene's
  std::string camera;   // a camera file {"camera": {...}} (common/scene_input/camera_file.h); empty: the scene's
  bool no_shadows = false;  // cast no shadow rays
  std::string max_memory;   // --max-memory: the builds' memory limit (common/host_memory.h); empty: the machine's
  std::string max_device_memory;  // --max-device-memory: the OpenCL device's, lowered; empty: the device's own
};

// Register --grid, --max-memory, --max-device-memory and --patches (under the name patches_flag: explain's
// --patches names two patches) on `cmd`, and for a command that traces a frame
// (with_frame) --size, --camera and --no-shadows.
void add_scene_options(CLI::App* cmd, SceneOverrides& overrides, bool with_frame = true,
                       const std::string& patches_flag = "--patches");

// load_scene(argument) with the overrides applied (a --camera replaces the
// scene's camera and leaves its lights where they are) and what is left "auto"
// (grid, patches) chosen by app/structure/auto_settings.h for the line-space rule
// `line_space` the command builds with; ls::Error on bad values. Prints the
// scene's load warnings on stderr, one line each ("warning: ..."), and the
// automatic choice ("auto settings: ...").
Scene load_scene_with(const std::string& argument, const SceneOverrides& overrides, const LineSpaceRule& line_space);

// "--grid 32", "--grid 32x16x8" or "--grid auto" (an empty, automatic request).
GridRequest parse_grid(const std::string& text);

// "--patches 5" (1..kMaxPatches) or "--patches auto" (kAutoPatches).
int parse_patches(const std::string& text);

}  // namespace ls

#endif
