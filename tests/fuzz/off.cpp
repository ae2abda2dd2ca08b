// off.cpp: fuzz target for OFF meshes (ascii, and the header of binary OFF):
// the bytes as a .off file through ls::load_scene, as `render mesh.off` reads
// it: the census (common/scene_input/off_census.cpp), then OpenMesh's reader
// behind the checking importer (mesh_loader.cpp: load_mesh).
#include "common/scene_input/scene_loader.h"
#include "fuzz_input.h"

LS_FUZZ_TARGET(off) {
  const std::string path = ls::fuzz::write_input("input.off", data, size);
  ls::fuzz::parse_or_refuse([&] { ls::load_scene(path); });
}
