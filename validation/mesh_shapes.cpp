// mesh_shapes.cpp: the unit sphere as a subdivided octahedron (mesh_shapes.h).
// Each level replaces every face by its four corner and centre triangles,
// the edge midpoints normalized onto the sphere.
#include "mesh_shapes.h"

namespace ls {

std::vector<std::array<ls_vec3f, 3>> unit_sphere_faces(int subdivisions) {
  // The octahedron: one face per octant.
  std::vector<std::array<ls_vec3f, 3>> faces;
  const ls_vec3f X = ls_v3f(1, 0, 0), Y = ls_v3f(0, 1, 0), Z = ls_v3f(0, 0, 1);
  const ls_vec3f nx = ls_v3f(-1, 0, 0), ny = ls_v3f(0, -1, 0), nz = ls_v3f(0, 0, -1);
  const ls_vec3f octa[8][3] = {{X, Y, Z}, {Y, nx, Z}, {nx, ny, Z}, {ny, X, Z},
                               {Y, X, nz}, {nx, Y, nz}, {ny, nx, nz}, {X, ny, nz}};
  for (const auto& f : octa) faces.push_back({f[0], f[1], f[2]});
  // Split every face into four, the midpoints on the sphere.
  for (int level = 0; level < subdivisions; ++level) {
    std::vector<std::array<ls_vec3f, 3>> finer;
    for (const auto& f : faces) {
      const ls_vec3f m01 = ls_normalize(ls_add(f[0], f[1])), m12 = ls_normalize(ls_add(f[1], f[2])),
                     m20 = ls_normalize(ls_add(f[2], f[0]));
      finer.push_back({f[0], m01, m20});
      finer.push_back({m01, f[1], m12});
      finer.push_back({m20, m12, f[2]});
      finer.push_back({m01, m12, m20});
    }
    faces = finer;
  }
  return faces;
}

}  // namespace ls
