// scene_summary.h: the description of the traced scene that every command's
// JSON output starts with (scene name, triangle count, grid, patches, image
// size, what the automatic settings chose, and the warnings of loading it).
#ifndef LINESPACE_APP_SCENE_SUMMARY_H
#define LINESPACE_APP_SCENE_SUMMARY_H

#include <string>

#include <nlohmann/json.hpp>

#include "common/grid_scene.h"
#include "common/scene.h"

namespace ls {

// `scene` as loaded (name, warnings), `grid_scene` as traced.
nlohmann::json scene_summary(const Scene& scene, const GridScene& grid_scene);

}  // namespace ls

#endif
