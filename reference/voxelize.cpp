// voxelize.cpp: thesis §3.2.1, the voxel grid and its candidate lists.
//
// The thesis voxelizes by conservative rasterization on the GPU; the reference
// decides each (triangle, voxel) pair with the exact triangle-box test of
// common/portable/exact_predicates.h instead, which gives the same set without holes:
// a triangle belongs to every closed voxel box it touches, even in one point.
#include "voxelize.h"

#include <algorithm>
#include <string>

#include "common/portable/empty_space.h"
#include "common/portable/exact_predicates.h"

namespace ls {
namespace {

// Range of voxel indices along `axis` whose closed slab touches [lo, hi]. A
// coordinate on a voxel boundary touches the voxels on both sides of it.
void voxel_range(const ls_grid& g, int axis, ls_i64 lo, ls_i64 hi, int& first, int& last) {
  const ls_i64 u = g.voxel_units;
  first = static_cast<int>(std::max<ls_i64>(0, lo % u == 0 ? lo / u - 1 : lo / u));
  last = static_cast<int>(std::min<ls_i64>(g.res[axis] - 1, hi / u));
}

// Call visit(voxel) for every voxel that triangle t overlaps.
template <class Visit>
void for_each_overlapped_voxel(const GridScene& scene, size_t t, Visit visit) {
  const ls_grid& g = scene.grid;
  ls_vec3l a, b, c;
  scene.lattice_triangle(t, a, b, c);
  int first[3], last[3];
  for (int k = 0; k < 3; ++k) {
    const ls_i64 lo = std::min({ls_compl(a, k), ls_compl(b, k), ls_compl(c, k)});
    const ls_i64 hi = std::max({ls_compl(a, k), ls_compl(b, k), ls_compl(c, k)});
    voxel_range(g, k, lo, hi, first[k], last[k]);
  }
  for (int z = first[2]; z <= last[2]; ++z)
    for (int y = first[1]; y <= last[1]; ++y)
      for (int x = first[0]; x <= last[0]; ++x)
        if (ls_triangle_overlaps_box(a, b, c, ls_voxel_lo(g, x, y, z), ls_voxel_hi(g, x, y, z)))
          visit(static_cast<uint32_t>(ls_voxel_index(g, x, y, z)));
}

}  // namespace

std::vector<uint8_t> empty_distances(const ls_grid& g, const std::vector<uint32_t>& offsets) {
  const size_t voxels = static_cast<size_t>(ls_voxel_count(g));
  std::vector<uint8_t> in(voxels), out(voxels);
  for (size_t v = 0; v < voxels; ++v) in[v] = ls_empty_distance_seed(offsets[v + 1] - offsets[v]);
  for (int axis = 0; axis < 3; ++axis) {
    for (int z = 0; z < g.res[2]; ++z)
      for (int y = 0; y < g.res[1]; ++y)
        for (int x = 0; x < g.res[0]; ++x)
          out[static_cast<size_t>(ls_voxel_index(g, x, y, z))] = ls_empty_distance_pass(g, in.data(), axis, x, y, z);
    in.swap(out);
  }
  return in;
}

VoxelGridBuffers voxelize(const GridScene& scene) {
  VoxelGridBuffers out;
  out.grid = scene.grid;
  const size_t voxels = static_cast<size_t>(ls_voxel_count(scene.grid));

  // Pass 1: count the candidates of each voxel (its offsets and cursors, and
  // the empty distances after: refused first if they exceed the memory limit).
  constexpr uint64_t kVoxelBytes = 4 + 4 + 4 + 2;  // offsets, cursors, empty distances and their pass
  require_voxel_grid_memory(voxels, kVoxelBytes, 0);
  std::vector<uint32_t> offsets(voxels, 0);
  for (size_t t = 0; t < scene.triangle_count(); ++t)
    for_each_overlapped_voxel(scene, t, [&](uint32_t v) { ++offsets[v]; });

  // Exclusive prefix sums: the start of each voxel's slice.
  const uint32_t total = exclusive_prefix_sum(offsets);

  // Pass 2: fill in ascending triangle order, so each slice is sorted.
  require_voxel_grid_memory(voxels, kVoxelBytes, total);
  out.voxelCandList.resize(total);
  std::vector<uint32_t> cursor(offsets.begin(), offsets.end() - 1);
  for (size_t t = 0; t < scene.triangle_count(); ++t)
    for_each_overlapped_voxel(scene, t, [&](uint32_t v) { out.voxelCandList[cursor[v]++] = static_cast<uint32_t>(t); });
  // Pass 3: how far the empty space around each voxel reaches.
  out.emptyDistance = empty_distances(scene.grid, offsets);
  out.offset_VoxelCandList = std::move(offsets);
  return out;
}

}  // namespace ls
