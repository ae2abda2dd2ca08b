// explain_steps.h: the eight steps of `linespace explain`, one file each, in
// the order of the thesis: the grid (§3.2.1), the patches and shafts of one
// voxel (§2.3.1), its candidate lists (§3.2.2), their sort keys (§3.2.3),
// one ray's walk (§3.3.1, §3.3.2) and the buffers (Fig. 9, and the compact
// layout). Each returns its markdown section and its figures' data.
#ifndef LINESPACE_APP_EXPLAIN_EXPLAIN_STEPS_H
#define LINESPACE_APP_EXPLAIN_EXPLAIN_STEPS_H

#include "explain_input.h"

namespace ls {

ExplainSection explain_scene_and_grid(const ExplainInput& in);      // 1. step_scene_grid.cpp
ExplainSection explain_grid_buffers(const ExplainInput& in);        // 2. step_grid_buffers.cpp
ExplainSection explain_patches(const ExplainInput& in);             // 3. step_patches.cpp
ExplainSection explain_shaft_matrix(const ExplainInput& in);        // 4. step_shaft_matrix.cpp
ExplainSection explain_shaft(const ExplainInput& in);               // 5. step_shaft.cpp
ExplainSection explain_sort_keys(const ExplainInput& in);           // 6. step_sort_keys.cpp
ExplainSection explain_ray(const ExplainInput& in);                 // 7. step_ray.cpp
ExplainSection explain_line_space_buffers(const ExplainInput& in);  // 8. step_line_space_buffers.cpp

}  // namespace ls

#endif
