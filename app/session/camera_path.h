// camera_path.h: the cameras of `play`'s frames, from `--path`.
//
//   --path orbit:F   F frames of one full turn about the vertical axis through
//                    the centre of the scene's bounds. "Vertical" is the scene
//                    camera's up; frame k turns the scene camera's eye, target
//                    and up by 360 deg * k / F about that axis (camera_moves.h:
//                    rotate_camera). So frame 0 is the scene's camera, and the
//                    orbit's radius and height are those of the scene camera's
//                    eye: its distance from the axis and its height along it.
//   --path FILE.json keyframes, one camera block each (the keys of a scene
//                    file's camera, common/scene_input/camera_file.h):
//                      {"frames": F, "keyframes": [{"eye": [...], "target": [...],
//                                                   "up": [...], "fov_y": 40}, ...]}
//                    The keyframes are spread evenly over the F frames: frame k
//                    sits at s = k (K - 1) / (F - 1) along the K keyframes
//                    (frame 0 is the first keyframe, frame F - 1 the last), and
//                    eye, target, up and fov_y are interpolated linearly
//                    between keyframes floor(s) and floor(s) + 1. One keyframe
//                    gives F frames of the same camera.
// The path is read and checked (parse_camera_path) before the scene is
// loaded, so a bad path costs no mesh load.
#ifndef LINESPACE_APP_CAMERA_PATH_H
#define LINESPACE_APP_CAMERA_PATH_H

#include <string>
#include <vector>

#include "common/scene.h"

namespace ls {

struct CameraPath {
  std::string description;      // "orbit:36" or the file's path, for the JSON
  int frames = 0;
  bool orbit = false;           // else keyframes
  std::vector<Camera> keyframes;
};

// "orbit:F" (F from 1 to 100000) or a path file; ls::Error naming the problem.
CameraPath parse_camera_path(const std::string& argument);

// The camera of every frame of `path` in `scene`; ls::Error naming the frame
// whose interpolated camera cannot orient an image.
std::vector<Camera> path_cameras(const CameraPath& path, const Scene& scene);

}  // namespace ls

#endif
