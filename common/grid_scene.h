// grid_scene.h: the scene snapped onto the integer lattice of grid space.
//
// This is the scene every backend traces (reference, Embree, OpenCL). Grid space
// maps the scene's bounds onto lattice units (exact_predicates.h explains why):
//   grid = (world - lo) * units_per_world          (per axis)
// A voxel is `voxel_units` lattice units wide, voxel_units a multiple of the
// patch count N, and the grid spans at most 2^20 units along every axis:
//   voxel_units = floor(2^20 / (R_max * N)) * N,  R_max = most voxels on one axis.
// Each mesh vertex is rounded once to the nearest lattice point (moving it by at
// most half a unit, about 5e-7 of the scene size). From then on the integer
// triangles *are* the scene: the exact predicates decide membership on them, and
// the tracers intersect the same triangles as floats (integers below 2^24 are
// exact in float). An affine map keeps the ray parameter t, so a hit distance
// in grid space is the same t as in world space.
#ifndef LINESPACE_GRID_SCENE_H
#define LINESPACE_GRID_SCENE_H

#include <array>
#include <vector>

#include "common/portable/grid_layout.h"
#include "common/scene.h"
#include "common/portable/shading.h"

namespace ls {

// The largest patch count N per voxel face edge. The reference build keeps the
// bounding planes of all 15 N^4 shafts of a voxel (about 0.6 KB each): N = 24
// needs 4.3 GB, and every non-empty voxel holds 15 N^4 shaft entries (20 MB at
// N = 24). Larger N is refused at load rather than failing mid-build.
constexpr int kMaxPatches = 24;

// The size of a traced image, in pixels.
struct ImageSize {
  int width = 0, height = 0;
};

struct GridScene {
  ls_grid grid{};
  std::array<double, 3> world_lo{0, 0, 0};         // world point mapped to grid origin
  std::array<double, 3> units_per_world{1, 1, 1};  // lattice units per world unit, per axis
  std::vector<std::array<int32_t, 3>> lattice_vertices;  // snapped mesh vertices
  std::vector<std::array<uint32_t, 3>> triangles;        // as in the Scene: index = primitive id
  std::vector<ls_vec3f> triangle_vertices;               // 3 per triangle, grid space, float (exact)
  std::vector<ls_vec3f> albedo;                          // per triangle
  std::vector<ls_light> lights;                          // grid-space positions
  ls_shading shading{};                                  // parameters of the shade function
  int width = 0, height = 0;  // the image's size, which a frame may override (ImageSize)

  ImageSize image_size() const { return {width, height}; }
  size_t triangle_count() const { return triangles.size(); }
  // The lattice corners of triangle t, as int64 for the exact predicates.
  void lattice_triangle(size_t t, ls_vec3l& a, ls_vec3l& b, ls_vec3l& c) const;
  // All lattice corners, 9 integers per triangle (a, b, c): the device's copy.
  std::vector<int32_t> packed_lattice_triangles() const;
  ls_vec3f to_grid(ls_vec3f world) const;
};

// Resolve the grid resolution, choose the lattice and snap the scene onto it.
// Throws ls::Error on impossible requests, and on "auto" grid or patches: those
// are chosen first by app/structure/auto_settings.h (resolve_auto_settings).
GridScene snap_to_lattice(const Scene& scene, const GridRequest& grid, int patches);

// Voxels per axis of a grid of cubic voxels with `longest_axis` voxels along
// the longest side of a box of this `extent` (a flat axis gets one voxel).
std::array<int, 3> cubic_grid_resolution(const std::array<double, 3>& extent, int longest_axis);

}  // namespace ls

#endif
