// ply.cpp: fuzz target for PLY meshes, ascii and binary (both byte orders):
// the bytes as a .ply file through ls::load_scene, as `render mesh.ply` reads
// it: the census (common/scene_input/ply_census.cpp), OpenMesh's reader behind
// the checking importer (mesh_loader.cpp: load_mesh), then frame_mesh.
#include "common/scene_input/scene_loader.h"
#include "fuzz_input.h"

LS_FUZZ_TARGET(ply) {
  const std::string path = ls::fuzz::write_input("input.ply", data, size);
  ls::fuzz::parse_or_refuse([&] { ls::load_scene(path); });
}
