// camera_file.h: a camera as a scene file writes it, read and written alone.
//
// The camera block of a scene file (scenes/README.md),
//   "camera": {"eye": [x, y, z], "target": [x, y, z], "up": [x, y, z], "fov_y": degrees}
// with eye and target required, up [0, 1, 0] and fov_y 40 by default, is read
// here for scene files, for camera files ({"camera": {...}}, what `--camera
// FILE` takes and what `view` saves) and for the keyframes of a camera path.
// Written back, the block holds the camera's floats exactly (JSON numbers of
// the float's double value), so a written camera reads back bit for bit.
#ifndef LINESPACE_CAMERA_FILE_H
#define LINESPACE_CAMERA_FILE_H

#include <string>

#include <nlohmann/json.hpp>

#include "common/scene_input/json_keys.h"
#include "common/scene.h"

namespace ls {

// The camera block `block`, found at `key` ("camera", "keyframes[2]") of the
// file `keys` reads; ls::Error naming the key on a bad value.
Camera read_camera(const nlohmann::json& block, const std::string& key, const KeyReader& keys);

// A camera file: one JSON object {"camera": {...}}.
Camera load_camera_file(const std::string& path);

// The camera block of `camera`, and the text of a camera file holding it.
nlohmann::json camera_json(const Camera& camera);
std::string camera_file_text(const Camera& camera);

// True when `up` is (nearly) parallel to `direction`, so that it cannot
// orient the image.
bool is_parallel(ls_vec3f direction, ls_vec3f up);

}  // namespace ls

#endif
