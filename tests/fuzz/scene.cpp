// scene.cpp: fuzz target for scene files (scenes/README.md): the bytes as a
// .json file through ls::load_scene, as `render scene.json` reads it
// (common/scene_input/scene_loader.cpp: the keys, the camera block of
// camera_file.cpp, the mesh found and loaded). Beside it lie two small meshes,
// m.obj and m.off, that "mesh" can name. The fuzz build points the shared
// scenes at a folder that does not exist (tests/fuzz/CMakeLists.txt) and
// clears LINESPACE_SCENE_PATH, so no large mesh is found.
#include <cstdlib>

#include "common/scene_input/scene_loader.h"
#include "fuzz_input.h"

LS_FUZZ_TARGET(scene) {
  static const bool meshes = [] {
    ls::fuzz::write_input("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 3 4\n");
    ls::fuzz::write_input("m.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
#ifdef LINESPACE_FUZZ_ENTRY
    unsetenv("LINESPACE_SCENE_PATH");
#endif
    return true;
  }();
  (void)meshes;
  const std::string path = ls::fuzz::write_input("input.json", data, size);
  ls::fuzz::parse_or_refuse([&] { ls::load_scene(path); });
}
