// scene_rays.h: the frame a command traces: the scene loaded with the command
// line's overrides (scene_options.h), snapped onto the lattice, and the primary
// ray of every pixel. `render` traces exactly these rays, so any command that
// rebuilds them (compare --judge) judges the rays `render` traced.
#ifndef LINESPACE_APP_SCENE_RAYS_H
#define LINESPACE_APP_SCENE_RAYS_H

#include <string>
#include <vector>

#include "common/grid_scene.h"
#include "common/portable/ray_triangle.h"
#include "common/scene.h"
#include "app/options/scene_options.h"

namespace ls {

struct SceneRays {
  Scene scene;
  GridScene grid_scene;
  std::vector<ls_ray> rays;  // row-major from the top-left pixel
};

// `line_space`: the line-space rule of the build, for the automatic settings.
SceneRays load_scene_rays(const std::string& argument, const SceneOverrides& overrides, const LineSpaceRule& line_space);

}  // namespace ls

#endif
