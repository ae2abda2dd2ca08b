#pragma OPENCL FP_CONTRACT OFF
// voxelize.cl: thesis §3.2.1, the voxel grid and its candidate lists, in
// parallel; mirrors reference/voxelize.cpp.
//
//   count_voxels      one work-item per triangle: for every voxel it overlaps
//                     (exact int64 test of common/portable/exact_predicates.h, over the
//                     same voxel range as the reference) one atomic increment;
//   (prefix_sum.cl)   exclusive prefix sums of the counts: offset_VoxelCandList;
//   fill_voxels       one work-item per triangle again, each overlapped voxel's
//                     next slot taken with an atomic increment of a cursor;
//   sort_voxel_slices one work-item per voxel sorts its slice ascending, so the
//                     result is the reference's "ascending triangle index per
//                     voxel" whatever order the atomics handed out the slots;
//   empty_distance_seed, empty_distance_pass
//                     one work-item per voxel: its empty distance
//                     (common/portable/empty_space.h), seeded from the counts, then one
//                     pass along each axis.
// Triangles come as 9 lattice integers each (int32, absolute grid space).
#include "empty_space.h"
#include "exact_predicates.h"
#include "grid_layout.h"

// The lattice corners of triangle t.
void ls_load_lattice_triangle(__global const int* tri, uint t, ls_vec3l* a, ls_vec3l* b, ls_vec3l* c) {
  __global const int* p = tri + 9 * (size_t)t;
  *a = ls_v3l(p[0], p[1], p[2]);
  *b = ls_v3l(p[3], p[4], p[5]);
  *c = ls_v3l(p[6], p[7], p[8]);
}

// Range of voxel indices along `axis` whose closed slab touches [lo, hi]: a
// coordinate on a voxel boundary touches the voxels on both sides of it.
// (reference/voxelize.cpp: voxel_range)
void ls_voxel_range(ls_grid g, int axis, ls_i64 lo, ls_i64 hi, int* first, int* last) {
  const ls_i64 u = g.voxel_units;
  ls_i64 f = lo % u == 0 ? lo / u - 1 : lo / u;
  ls_i64 l = hi / u;
  *first = (int)(f > 0 ? f : 0);
  *last = (int)(l < g.res[axis] - 1 ? l : g.res[axis] - 1);
}

ls_grid ls_make_grid(int rx, int ry, int rz, int voxel_units, int patches) {
  ls_grid g;
  g.res[0] = rx;
  g.res[1] = ry;
  g.res[2] = rz;
  g.voxel_units = voxel_units;
  g.patches = patches;
  return g;
}

// The overlapped voxels of triangle t, in the reference's order (z, y, x);
// fill == 0: count them; fill == 1: write t into each one's next slot.
void ls_visit_voxels(__global const int* tri, uint t, ls_grid g, __global uint* counts_or_cursor,
                     __global uint* list, int fill) {
  ls_vec3l a, b, c;
  ls_load_lattice_triangle(tri, t, &a, &b, &c);
  int first[3], last[3];
  for (int k = 0; k < 3; ++k) {
    ls_i64 pa = ls_compl(a, k), pb = ls_compl(b, k), pc = ls_compl(c, k);
    ls_i64 lo = pa < pb ? (pa < pc ? pa : pc) : (pb < pc ? pb : pc);
    ls_i64 hi = pa > pb ? (pa > pc ? pa : pc) : (pb > pc ? pb : pc);
    ls_voxel_range(g, k, lo, hi, &first[k], &last[k]);
  }
  for (int z = first[2]; z <= last[2]; ++z)
    for (int y = first[1]; y <= last[1]; ++y)
      for (int x = first[0]; x <= last[0]; ++x)
        if (ls_triangle_overlaps_box(a, b, c, ls_voxel_lo(g, x, y, z), ls_voxel_hi(g, x, y, z))) {
          uint v = (uint)ls_voxel_index(g, x, y, z);
          uint slot = atomic_inc(&counts_or_cursor[v]);
          if (fill) list[slot] = t;
        }
}

__kernel void count_voxels(__global const int* tri, uint triangle_count, int rx, int ry, int rz, int voxel_units,
                           int patches, __global uint* counts) {
  const uint t = (uint)get_global_id(0);
  if (t >= triangle_count) return;
  ls_visit_voxels(tri, t, ls_make_grid(rx, ry, rz, voxel_units, patches), counts, counts, 0);
}

// cursor: a copy of the first V entries of offset_VoxelCandList.
__kernel void fill_voxels(__global const int* tri, uint triangle_count, int rx, int ry, int rz, int voxel_units,
                          int patches, __global uint* cursor, __global uint* voxelCandList) {
  const uint t = (uint)get_global_id(0);
  if (t >= triangle_count) return;
  ls_visit_voxels(tri, t, ls_make_grid(rx, ry, rz, voxel_units, patches), cursor, voxelCandList, 1);
}

// Heapsort of list[0 .. n) ascending, in place (O(n log n), no extra memory).
void ls_sift_down(__global uint* list, uint root, uint n) {
  uint value = list[root];
  for (;;) {
    uint child = 2 * root + 1;
    if (child >= n) break;
    if (child + 1 < n && list[child + 1] > list[child]) ++child;
    if (list[child] <= value) break;
    list[root] = list[child];
    root = child;
  }
  list[root] = value;
}

__kernel void sort_voxel_slices(__global const uint* offset_VoxelCandList, uint voxel_count,
                                __global uint* voxelCandList) {
  const uint v = (uint)get_global_id(0);
  if (v >= voxel_count) return;
  __global uint* list = voxelCandList + offset_VoxelCandList[v];
  const uint n = offset_VoxelCandList[v + 1] - offset_VoxelCandList[v];
  if (n < 2) return;
  if (n <= 16) {  // insertion sort for the usual short slices
    for (uint i = 1; i < n; ++i) {
      uint value = list[i], j = i;
      while (j > 0 && list[j - 1] > value) {
        list[j] = list[j - 1];
        --j;
      }
      list[j] = value;
    }
    return;
  }
  for (uint i = n / 2; i-- > 0;) ls_sift_down(list, i, n);
  for (uint end = n - 1; end > 0; --end) {
    uint top = list[0];
    list[0] = list[end];
    list[end] = top;
    ls_sift_down(list, 0, end);
  }
}

__kernel void empty_distance_seed(__global const uint* offset_VoxelCandList, uint voxel_count,
                                  __global uchar* emptyDistance) {
  const uint v = (uint)get_global_id(0);
  if (v >= voxel_count) return;
  emptyDistance[v] = ls_empty_distance_seed(offset_VoxelCandList[v + 1] - offset_VoxelCandList[v]);
}

__kernel void empty_distance_pass(int rx, int ry, int rz, int voxel_units, int patches, int axis,
                                  __global const uchar* in, __global uchar* out) {
  const ls_grid g = ls_make_grid(rx, ry, rz, voxel_units, patches);
  const uint v = (uint)get_global_id(0);
  if (v >= (uint)ls_voxel_count(g)) return;
  const int x = (int)(v % (uint)rx), y = (int)((v / (uint)rx) % (uint)ry), z = (int)(v / ((uint)rx * (uint)ry));
  out[v] = ls_empty_distance_pass(g, in, axis, x, y, z);
}
