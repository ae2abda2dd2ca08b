// scene_loader.h: turn the SCENE argument of a command into a Scene.
//
// SCENE is one of
//   * a built-in name: "cornell" (the classic Cornell box, made in code);
//   * a JSON scene file (*.json), format documented in scenes/README.md;
//   * a bare mesh file (OBJ, PLY, OFF, STL): camera framing its bounds, one
//     light at the camera, automatic grid resolution.
// Mesh paths are searched in: the scene file's folder, each folder of
// LINESPACE_SCENE_PATH (colon separated), then ../shared/scenes of the checkout.
// Every problem throws ls::Error naming it.
#ifndef LINESPACE_SCENE_LOADER_H
#define LINESPACE_SCENE_LOADER_H

#include <string>

#include "common/scene.h"

namespace ls {

Scene load_scene(const std::string& scene_argument);

// The built-in Cornell box.
Scene make_cornell_box();

// Camera, light and grid for a scene that has only a mesh (a bare mesh file).
void frame_mesh(Scene& scene);

}  // namespace ls

#endif
