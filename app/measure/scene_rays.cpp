// scene_rays.cpp: see scene_rays.h.
#include "scene_rays.h"

#include "common/camera_rays.h"

namespace ls {

SceneRays load_scene_rays(const std::string& argument, const SceneOverrides& overrides, const LineSpaceRule& line_space) {
  SceneRays s;
  s.scene = load_scene_with(argument, overrides, line_space);
  s.grid_scene = snap_to_lattice(s.scene, s.scene.grid, s.scene.patches);
  s.rays = primary_rays(s.scene.camera, s.grid_scene);
  return s;
}

}  // namespace ls
