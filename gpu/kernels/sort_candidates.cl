#pragma OPENCL FP_CONTRACT OFF
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
// sort_candidates.cl: thesis §3.2.3, sorting the shaft candidate lists, in
// parallel; mirrors reference/sort_candidates.cpp (sort_line_space):
//   * init_sort_shafts: one work-item per shaft id makes the key geometry of
//     that shaft relative to a voxel's lower corner (ls_sort_shaft_make: the
//     five rays and the facet planes), once for all voxels, as the reference;
//   * sort_shafts: one work-item per (non-empty voxel, shaft) of a chunk
//     computes the double key of each of its candidates with the formulas of
//     common/portable/sort_keys.h (ls_sort_key_intersection; ls_sort_clipped_polygon then
//     ls_sort_keys_projection or ls_sort_key_mean_projection; the reference
//     clips by the voxel box once per voxel and copies that polygon, which is
//     the same sequence of operations, so the same bits), the triangle
//     translated by -voxel_lo in int64 exactly as the reference; then sorts
//     its slice in place by (double key, triangle index) ascending and stores
//     each key as float (one rounding of the double). Projection and the
//     depth bound (common/portable/early_out.h) sort a second copy of the slice by the
//     back key into lsCandListBack / distancesBack.
// (key, triangle index) is a strict total order on a slice (its triangle
// indices are distinct and every key is finite, see sort_keys.h), so the
// sorted slice is unique: any correct sort gives the reference's std::sort
// result, independent of thread timing. Slices are sorted in global memory
// (insertion sort for short ones, heapsort otherwise), so their length is not
// bounded by private memory.
//
// Private memory: the shaft geometry (~0.8 KB), the clipped polygon and its
// scratch copy (2 x 32 double points) and the clip step's plane values make
// about 2.6 KB per work-item; the host enqueues work-groups of 64 (PoCL's
// default work-group size of thousands overflows its stack with this).
//
// Chunk layout (gpu/opencl_sort.cpp): voxel k of the chunk (k < chunk_voxels)
// is voxel_ids[k]; its line space's S prefix sums are line_spaces[k * S ..];
// its candidates are list[list_offset[k] .. list_offset[k + 1]), positions
// relative to the chunk's first entry in lsCandList.
#include "grid_layout.h"
#include "early_out.h"
#include "sort_keys.h"

#define LS_SORT_KEY_INTERSECTION 1
#define LS_SORT_KEY_PROJECTION 2
#define LS_SORT_KEY_MEAN_PROJECTION 3
#define LS_SORT_KEY_DEPTH_BOUND 4  // the exact early-out's (common/portable/early_out.h)

// The bytes of ls_sort_shaft on this device (the host sizes the table with it).
__kernel void sort_shaft_size(__global uint* out) { out[0] = (uint)sizeof(ls_sort_shaft); }

__kernel void init_sort_shafts(int patches, int voxel_units, uint shafts, __global ls_sort_shaft* geometry) {
  const uint s = (uint)get_global_id(0);
  if (s >= shafts) return;
  ls_sort_shaft shaft;
  ls_sort_shaft_make((ls_i32)s, patches, (ls_i64)voxel_units, &shaft);
  geometry[s] = shaft;
}

// reference/sort_candidates.cpp: key_less.
int ls_keyed_less(double ka, uint ta, double kb, uint tb) { return ka < kb || (ka == kb && ta < tb); }

void ls_keyed_sift_down(__global uint* list, __global double* keys, uint root, uint n) {
  const uint value = list[root];
  const double key = keys[root];
  for (;;) {
    uint child = 2 * root + 1;
    if (child >= n) break;
    if (child + 1 < n && ls_keyed_less(keys[child], list[child], keys[child + 1], list[child + 1])) ++child;
    if (!ls_keyed_less(key, value, keys[child], list[child])) break;
    list[root] = list[child];
    keys[root] = keys[child];
    root = child;
  }
  list[root] = value;
  keys[root] = key;
}

// Sort list[0 .. n) with keys[0 .. n) by (key, triangle index) ascending, in place.
void ls_sort_keyed(__global uint* list, __global double* keys, uint n) {
  if (n < 2) return;
  if (n <= 32) {
    for (uint i = 1; i < n; ++i) {
      const uint value = list[i];
      const double key = keys[i];
      uint j = i;
      while (j > 0 && ls_keyed_less(key, value, keys[j - 1], list[j - 1])) {
        list[j] = list[j - 1];
        keys[j] = keys[j - 1];
        --j;
      }
      list[j] = value;
      keys[j] = key;
    }
    return;
  }
  for (uint i = n / 2; i-- > 0;) ls_keyed_sift_down(list, keys, i, n);
  for (uint end = n - 1; end > 0; --end) {
    const uint top = list[0];
    const double top_key = keys[0];
    list[0] = list[end];
    keys[0] = keys[end];
    list[end] = top;
    keys[end] = top_key;
    ls_keyed_sift_down(list, keys, 0, end);
  }
}

// list holds the chunk's unsorted candidates on entry and the sorted ones on
// exit; keys, distances (and for projection list_back, keys_back,
// distances_back) are written for every entry of a non-empty shaft.
__kernel void sort_shafts(uint chunk_voxels, __global const uint* voxel_ids, __global const uint* list_offset,
                          __global const uint* line_spaces, uint shafts, int rx, int ry, int voxel_units, int patches,
                          int method,
                          __global const int* tri, __global const ls_sort_shaft* geometry, __global uint* list,
                          __global double* keys, __global float* distances, __global uint* list_back,
                          __global double* keys_back, __global float* distances_back) {
  const size_t item = get_global_id(0);
  const uint k = (uint)(item / shafts), s = (uint)(item % shafts);
  if (k >= chunk_voxels) return;
  // This shaft's slice (ls_shaft_range on the chunk's copies).
  const uint base = list_offset[k];
  const uint begin = base + line_spaces[(size_t)k * shafts + s];
  const uint end = s + 1 < shafts ? base + line_spaces[(size_t)k * shafts + s + 1] : list_offset[k + 1];
  if (begin == end) return;

  const ls_sort_shaft shaft = geometry[s];
  const uint v = voxel_ids[k];
  const ls_i64 x = (ls_i64)(v % (uint)rx), y = (ls_i64)((v / (uint)rx) % (uint)ry),
               z = (ls_i64)(v / ((uint)rx * (uint)ry));
  const ls_vec3l lo = ls_v3l(x * voxel_units, y * voxel_units, z * voxel_units);

  // The key of every candidate, in the voxel's frame.
  for (uint e = begin; e < end; ++e) {
    const uint t = list[e];
    __global const int* p = tri + 9 * (size_t)t;
    const ls_vec3l a = ls_subl(ls_v3l(p[0], p[1], p[2]), lo);
    const ls_vec3l b = ls_subl(ls_v3l(p[3], p[4], p[5]), lo);
    const ls_vec3l c = ls_subl(ls_v3l(p[6], p[7], p[8]), lo);
    if (method == LS_SORT_KEY_INTERSECTION) {
      keys[e] = ls_sort_key_intersection(&shaft, a, b, c);
      continue;
    }
    if (method == LS_SORT_KEY_DEPTH_BOUND) {
      double front, back;
      ls_early_out_keys((ls_i32)s, patches, (ls_i64)voxel_units, a, b, c, &front, &back);
      keys[e] = front;
      keys_back[e] = back;
      list_back[e] = t;
      continue;
    }
    ls_sort_vec3d poly[LS_SORT_POLY_MAX];
    const ls_i32 count = ls_sort_clipped_polygon(&shaft, (ls_i64)voxel_units, a, b, c, poly);
    if (method == LS_SORT_KEY_PROJECTION) {
      double front, back;
      ls_sort_keys_projection(&shaft, poly, count, &front, &back);
      keys[e] = front;
      keys_back[e] = back;
      list_back[e] = t;
    } else {
      keys[e] = ls_sort_key_mean_projection(&shaft, poly, count);
    }
  }

  // Sort the slice front-to-back (and, for projection, the second list from the back).
  const uint n = end - begin;
  ls_sort_keyed(list + begin, keys + begin, n);
  for (uint e = begin; e < end; ++e) distances[e] = (float)keys[e];
  if (method == LS_SORT_KEY_PROJECTION || method == LS_SORT_KEY_DEPTH_BOUND) {
    ls_sort_keyed(list_back + begin, keys_back + begin, n);
    for (uint e = begin; e < end; ++e) distances_back[e] = (float)keys_back[e];
  }
}
