// mtl.cpp: fuzz target for OBJ material libraries (MTL): the bytes as
// fuzz.mtl, named by `mtllib` in a fixed OBJ beside it whose faces use the
// materials red, white and light and one the library may not define; read
// through ls::load_scene as `render mesh.obj` reads it: the census's pass over
// the library (common/scene_input/obj_census.cpp), OpenMesh's MTL and OBJ
// readers, and the colours the checking importer records (mesh_loader.cpp).
#include "common/scene_input/scene_loader.h"
#include "fuzz_input.h"

LS_FUZZ_TARGET(mtl) {
  static const std::string mesh = ls::fuzz::write_input(
      "mtl.obj",
      "mtllib fuzz.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
      "usemtl red\nf 1 2 3\nusemtl white\nf 2 4 3\nusemtl light\nf 1 2 4\nusemtl other\nf 1 4 3\n");
  ls::fuzz::write_input("fuzz.mtl", data, size);
  ls::fuzz::parse_or_refuse([&] { ls::load_scene(mesh); });
}
