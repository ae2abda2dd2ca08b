// obj.cpp: fuzz target for OBJ meshes: the bytes as a .obj file through
// ls::load_scene, as `render mesh.obj` reads it: the census
// (common/scene_input/obj_census.cpp), then OpenMesh's reader behind the
// checking importer (mesh_loader.cpp: load_mesh). Beside it lies a fixed
// material library m.mtl (materials red, white, light), so that `mtllib m.mtl`
// and `usemtl` reach the material code; the library itself is fuzzed by mtl.cpp.
#include "common/scene_input/scene_loader.h"
#include "fuzz_input.h"

LS_FUZZ_TARGET(obj) {
  static const std::string library = ls::fuzz::write_input(
      "m.mtl", "newmtl red\nKd 0.8 0.1 0.1\nnewmtl white\nKd 0.8 0.8 0.8\nnewmtl light\nKd 1 1 1\nKe 5 5 5\n");
  (void)library;
  const std::string path = ls::fuzz::write_input("input.obj", data, size);
  ls::fuzz::parse_or_refuse([&] { ls::load_scene(path); });
}
