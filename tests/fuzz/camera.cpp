// camera.cpp: fuzz target for camera files ({"camera": {...}}, what `render
// --camera FILE` takes and `view` saves): the bytes through
// ls::load_camera_file (common/scene_input/camera_file.cpp, json_keys.cpp).
#include "common/scene_input/camera_file.h"
#include "fuzz_input.h"

LS_FUZZ_TARGET(camera) {
  const std::string path = ls::fuzz::write_input("input.json", data, size);
  ls::fuzz::parse_or_refuse([&] { ls::load_camera_file(path); });
}
