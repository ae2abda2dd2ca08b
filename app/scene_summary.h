// scene_summary.h: the description of the traced scene that every command's
// JSON output starts with (scene name, triangle count, grid, patches, image size).
#ifndef LINESPACE_APP_SCENE_SUMMARY_H
#define LINESPACE_APP_SCENE_SUMMARY_H

#include <string>

#include <nlohmann/json.hpp>

#include "common/grid_scene.h"

namespace ls {

nlohmann::json scene_summary(const std::string& name, const GridScene& scene);

}  // namespace ls

#endif
