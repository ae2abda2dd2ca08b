// scene.cpp: the world-space bounding box of a scene.
//
// The box encloses the vertices that the triangles use (a mesh file may hold
// vertices that no face refers to; they do not belong to the geometry). The
// loaders keep only used vertices anyway, so for a loaded scene this is the box
// of all positions. Coordinates are accumulated as double, exactly: the min and
// max of floats are floats.
#include <algorithm>

#include "common/scene.h"

namespace ls {

Bounds scene_bounds(const Scene& scene) {
  Bounds b;
  bool first = true;
  for (const auto& triangle : scene.triangles)
    for (uint32_t v : triangle) {
      if (v >= scene.positions.size()) continue;  // a malformed hand-made scene; ignore the index
      const ls_vec3f& p = scene.positions[v];
      const double c[3] = {p.x, p.y, p.z};
      for (int k = 0; k < 3; ++k) {
        b.lo[k] = first ? c[k] : std::min(b.lo[k], c[k]);
        b.hi[k] = first ? c[k] : std::max(b.hi[k], c[k]);
      }
      first = false;
    }
  return b;  // a scene without triangles has the empty box at the origin
}

}  // namespace ls
