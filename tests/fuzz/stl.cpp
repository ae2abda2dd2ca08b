// stl.cpp: fuzz target for STL meshes, ascii and binary: the bytes as a .stl
// file through ls::load_scene, as `render mesh.stl` reads it: the census
// (common/scene_input/stl_census.cpp), then OpenMesh's reader behind the
// checking importer (mesh_loader.cpp: load_mesh).
#include "common/scene_input/scene_loader.h"
#include "fuzz_input.h"

LS_FUZZ_TARGET(stl) {
  const std::string path = ls::fuzz::write_input("input.stl", data, size);
  ls::fuzz::parse_or_refuse([&] { ls::load_scene(path); });
}
