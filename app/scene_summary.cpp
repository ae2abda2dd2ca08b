// scene_summary.cpp: see scene_summary.h.
#include "scene_summary.h"

namespace ls {

nlohmann::json scene_summary(const std::string& name, const GridScene& scene) {
  nlohmann::json j;
  j["scene"] = name;
  j["triangles"] = scene.triangle_count();
  j["grid"] = {scene.grid.res[0], scene.grid.res[1], scene.grid.res[2]};
  j["patches"] = scene.grid.patches;
  j["size"] = {scene.width, scene.height};
  return j;
}

}  // namespace ls
