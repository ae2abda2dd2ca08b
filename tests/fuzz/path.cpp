// path.cpp: fuzz target for `play --path FILE.json` path files (keyframes):
// the bytes through ls::parse_camera_path, then ls::path_cameras on the
// built-in Cornell box, as `play` reads and expands them
// (app/session/camera_path.cpp).
#include "app/session/camera_path.h"
#include "common/scene_input/scene_loader.h"
#include "fuzz_input.h"

LS_FUZZ_TARGET(path) {
  static const ls::Scene scene = ls::make_cornell_box();
  const std::string path = ls::fuzz::write_input("input.json", data, size);
  ls::fuzz::parse_or_refuse([&] { ls::path_cameras(ls::parse_camera_path(path), scene); });
}
