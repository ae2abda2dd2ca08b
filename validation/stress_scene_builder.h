// stress_scene_builder.h: what a stress case definition (stress_cases.cpp)
// builds its scene and rays with. A Lattice gives the voxel edge u, patch
// border s and grid extent T of a cubic grid whose world space is the lattice
// itself; a Builder adds triangles (single ones, tiled parallelograms, boxes,
// spheres, rotated cubes), the camera and lights, and marks closed meshes; the
// ray helpers aim rays through lattice points, mesh vertices and edge
// midpoints, or along the axes with both signs of zero; finish() snaps the
// scene, appends the case's own rays to the camera's, validates them, and
// derives each closed mesh's inner body (ClosedBody) from the snapped triangles.
#ifndef LINESPACE_VALIDATION_STRESS_SCENE_BUILDER_H
#define LINESPACE_VALIDATION_STRESS_SCENE_BUILDER_H

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/grid_scene.h"
#include "common/portable/ray_triangle.h"
#include "common/scene.h"
#include "validation/stress_cases.h"

namespace ls::stress {

using V = ls_vec3f;
inline V v3(double x, double y, double z) {
  return ls_v3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}

// The lattice of a cubic grid of r voxels per axis and n patches, and a
// scene whose world space *is* that lattice (one unit per world unit, origin
// at the grid corner): voxel edges at multiples of u, patch borders at
// multiples of s, the grid spans [0, T] on every axis.
struct Lattice {
  int r, n;
  double u, s, T;
};
Lattice lattice(int r, int n);

// A closed mesh as the builder knows it: triangles [first, first + count).
struct ClosedSpec {
  std::string name;
  uint32_t first, count;
  bool ball;                    // its inner body is a ball (else a box)
  bool origins_inside = false;  // every ray of the case starts inside it
};

// A scene made triangle by triangle, in world space.
class Builder {
 public:
  Scene s;
  std::vector<ClosedSpec> closed;

  // One triangle with a colour of its own; returns its id.
  uint32_t tri(V a, V b, V c);
  void quad(V a, V b, V c, V d) {
    tri(a, b, c);
    tri(a, c, d);
  }
  // A k x k tiling of the parallelogram o + [0,1] e1 + [0,1] e2 (2 k^2 triangles).
  void tiles(V o, V e1, V e2, int k);
  // Two degenerate point triangles at the grid's corners (0,0,0) and top: they
  // fix the scene bounds, hence the lattice, to [0, top] (and are themselves
  // degenerate triangles on the grid's outer corners).
  void anchors(V top);
  // An axis-aligned box [lo, hi] with each face tiled k x k, outward normals.
  uint32_t box(V lo, V hi, int k);
  // A sphere: the octahedron subdivided `level` times, vertices on the sphere.
  uint32_t sphere(std::array<double, 3> c, double r, int level);
  // A cube of side `side` centred at c, rotated (Euler angles), faces tiled k x k.
  uint32_t rotated_cube(std::array<double, 3> c, double side, double ax, double ay, double az, int k);
  uint32_t count() const { return static_cast<uint32_t>(s.triangles.size()); }
  // Marks triangles [first, count()) as one closed mesh.
  void close(const std::string& name, uint32_t first, bool ball, bool origins_inside = false);
  void camera(V eye, V target, float fov = 50.0f, V up = ls_v3f(0, 1, 0));
  void light(V p);
};

// A builder for a scene on lattice L (image x image pixels), anchored to the
// grid [0, T]^3 (or [0, T]^2 x {0} when flat_z).
Builder lattice_builder(const std::string& name, const Lattice& L, int image, bool flat_z = false);

ls_ray ray_od(V o, V d);
// The ray from o through p (exactly through p at t = 1 when p - o is exact,
// as for lattice points and half-integers below 2^23).
ls_ray ray_through(V o, V p);

// A case's own rays, in grid space, appended after the camera's.
using OwnRays = std::function<void(const GridScene&, std::vector<ls_ray>&)>;

// Rays from each eye through every vertex and every edge midpoint of the
// snapped triangles [first, first + count): rays exactly through shared
// vertices and shared edges.
void rays_through_mesh(const GridScene& gs, uint32_t first, uint32_t count, const std::vector<V>& eyes,
                       std::vector<ls_ray>& out);

// The 24 axis directions with every sign of zero: (+-0, +-0, +-1) and permutations.
std::vector<V> axis_directions();

// Everything a case definition makes, for finish().
struct CaseParts {
  Builder b;
  std::string aim;
  OwnRays own;
  bool check_shadows = false;
  bool world_is_lattice = true;  // finish() checks that the snapped world space is the lattice
};

// The case: the scene snapped, the camera's rays then the case's own
// (validated), and the inner body of every closed mesh.
StressCase finish(const std::string& name, CaseParts parts);

}  // namespace ls::stress

#endif
