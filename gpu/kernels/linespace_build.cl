#pragma OPENCL FP_CONTRACT OFF
// linespace_build.cl: thesis §3.2.2, the line space of every non-empty voxel,
// in parallel; mirrors reference/linespace_build.cpp pass for pass:
//   1. offset_LS (mark_nonempty, prefix sum, assign_line_spaces): the non-empty
//      voxels, in ascending voxel id, get consecutive line spaces of 15 N^4
//      shaft entries; empty voxels get LS_NO_LINESPACE;
//   2. count_shafts: one work-item per (non-empty voxel, shaft) tests the
//      voxel's candidates in ascending order against its shaft, exactly, with
//      the int64 separating-axis test of common/shaft_predicates.h
//      (ls_triangle_overlaps_shaft_pre, equal to ls_triangle_overlaps_shaft and
//      to the reference's exact CGAL clipping), the triangle taken relative to
//      the voxel's lower corner (a - voxel_lo) exactly as the reference does;
//      it writes the count and one bit per candidate;
//   3. prefix sums (prefix_sum.cl): per line space into lineSpaces, and of the
//      line spaces' totals into offset_LSCandList (V+1 entries);
//   4. fill_shafts: one work-item per (non-empty voxel, shaft) writes the
//      candidates whose bit is set, in ascending candidate order, so the
//      result does not depend on thread timing.
// The host runs passes 2-4 over chunks of consecutive non-empty voxels so
// that every buffer fits the device (gpu/opencl_build.cpp).
//
// Bits layout of a chunk: voxel k of the chunk with c candidates has
// W = ceil(c / 32) words per shaft, at bits[bit_base[k] + w * S + s] for word
// w of shaft s.
#include "grid_layout.h"
#include "linespace_layout.h"
#include "shaft_index.h"
#include "shaft_predicates.h"

__kernel void mark_nonempty(__global const uint* offset_VoxelCandList, uint voxel_count, __global uint* flags) {
  const uint v = (uint)get_global_id(0);
  if (v >= voxel_count) return;
  flags[v] = offset_VoxelCandList[v + 1] > offset_VoxelCandList[v] ? 1u : 0u;
}

// index: the exclusive prefix sums of mark_nonempty's flags.
__kernel void assign_line_spaces(__global const uint* offset_VoxelCandList, __global const uint* index,
                                 uint voxel_count, uint shafts, __global uint* offset_LS,
                                 __global uint* nonempty_voxels) {
  const uint v = (uint)get_global_id(0);
  if (v >= voxel_count) return;
  if (offset_VoxelCandList[v + 1] > offset_VoxelCandList[v]) {
    offset_LS[v] = index[v] * shafts;
    nonempty_voxels[index[v]] = v;
  } else {
    offset_LS[v] = LS_NO_LINESPACE;
  }
}

// The bytes of ls_shaft_sat on this device (the host sizes the table with it).
__kernel void shaft_sat_size(__global uint* out) { out[0] = (uint)sizeof(ls_shaft_sat); }

// Shafts relative to a voxel's lower corner (the same in every voxel up to
// translation), prepared once for the separating-axis test.
__kernel void init_shaft_table(int patches, int voxel_units, __global ls_shaft_sat* table) {
  const int s = (int)get_global_id(0);
  if (s >= ls_shaft_count(patches)) return;
  ls_vec3l pts[8];
  ls_shaft_vertices(s, patches, voxel_units, ls_v3l(0, 0, 0), pts);
  ls_shaft_sat sat;
  ls_shaft_sat_init(pts, &sat);
  table[s] = sat;
}

// The voxel of the chunk's k-th non-empty voxel, its lower corner and candidate range.
void ls_chunk_voxel(uint k, uint chunk_first, __global const uint* nonempty_voxels,
                    __global const uint* offset_VoxelCandList, int rx, int ry, int voxel_units, ls_vec3l* lo,
                    uint* first, uint* count) {
  const uint v = nonempty_voxels[chunk_first + k];
  const uint x = v % (uint)rx, y = (v / (uint)rx) % (uint)ry, z = v / ((uint)rx * (uint)ry);
  *lo = ls_v3l((ls_i64)x * voxel_units, (ls_i64)y * voxel_units, (ls_i64)z * voxel_units);
  *first = offset_VoxelCandList[v];
  *count = offset_VoxelCandList[v + 1] - *first;
}

__kernel void count_shafts(uint chunk_first, uint chunk_voxels, __global const uint* nonempty_voxels,
                           __global const uint* offset_VoxelCandList, __global const uint* voxelCandList,
                           __global const int* tri, int rx, int ry, int voxel_units, uint shafts,
                           __global const ls_shaft_sat* table, __global const ulong* bit_base,
                           __global uint* bits, __global uint* counts) {
  const size_t gid = get_global_id(0);
  if (gid >= (size_t)chunk_voxels * shafts) return;
  const uint k = (uint)(gid / shafts), s = (uint)(gid % shafts);
  ls_vec3l lo;
  uint first, count;
  ls_chunk_voxel(k, chunk_first, nonempty_voxels, offset_VoxelCandList, rx, ry, voxel_units, &lo, &first, &count);
  const ls_shaft_sat shaft = table[s];
  __global uint* word_out = bits + bit_base[k] + s;
  uint hits = 0, word = 0;
  for (uint c = 0; c < count; ++c) {
    __global const int* p = tri + 9 * (size_t)voxelCandList[first + c];
    ls_vec3l a = ls_subl(ls_v3l(p[0], p[1], p[2]), lo);
    ls_vec3l b = ls_subl(ls_v3l(p[3], p[4], p[5]), lo);
    ls_vec3l t = ls_subl(ls_v3l(p[6], p[7], p[8]), lo);
    // The bounding-box test that ls_triangle_overlaps_shaft_pre starts with,
    // done before preparing the triangle (most pairs end here).
    uint hit = 0;
    if (!(ls_max3l(a.x, b.x, t.x) < shaft.lo.x || ls_min3l(a.x, b.x, t.x) > shaft.hi.x ||
          ls_max3l(a.y, b.y, t.y) < shaft.lo.y || ls_min3l(a.y, b.y, t.y) > shaft.hi.y ||
          ls_max3l(a.z, b.z, t.z) < shaft.lo.z || ls_min3l(a.z, b.z, t.z) > shaft.hi.z)) {
      ls_tri_sat tsat;
      ls_tri_sat_init(a, b, t, &tsat);
      hit = ls_triangle_overlaps_shaft_pre(&tsat, &shaft) ? 1u : 0u;
    }
    hits += hit;
    word |= hit << (c & 31);
    if ((c & 31) == 31 || c + 1 == count) {
      word_out[(size_t)(c / 32) * shafts] = word;
      word = 0;
    }
  }
  counts[gid] = hits;
}

// line_spaces: the chunk's counts after the per-line-space prefix sums;
// list_base[k]: the start of voxel k's slice in the chunk's part of
// lsCandList; out: the part of lsCandList for chunk voxels [k_begin, k_end),
// whose first entry is list_base[k_begin].
__kernel void fill_shafts(uint chunk_first, uint k_begin, uint k_end, __global const uint* nonempty_voxels,
                          __global const uint* offset_VoxelCandList, __global const uint* voxelCandList, uint shafts,
                          __global const ulong* bit_base, __global const uint* bits,
                          __global const uint* line_spaces, __global const ulong* list_base, __global uint* out) {
  const size_t gid = get_global_id(0);
  if (gid >= (size_t)(k_end - k_begin) * shafts) return;
  const uint k = k_begin + (uint)(gid / shafts), s = (uint)(gid % shafts);
  const uint v = nonempty_voxels[chunk_first + k];
  const uint first = offset_VoxelCandList[v], count = offset_VoxelCandList[v + 1] - first;
  __global const uint* word_in = bits + bit_base[k] + s;
  __global uint* dst = out + (list_base[k] - list_base[k_begin]) + line_spaces[(size_t)k * shafts + s];
  for (uint w = 0; w * 32 < count; ++w) {
    uint word = word_in[(size_t)w * shafts];
    while (word != 0) {
      const uint bit = 31 - clz(word & (0u - word));  // lowest set bit
      *dst++ = voxelCandList[first + w * 32 + bit];
      word &= word - 1;
    }
  }
}

// voxel_totals[v] = the list length of the line space of chunk voxel k (its
// segment total from the per-line-space prefix sums).
__kernel void scatter_totals(uint chunk_first, uint chunk_voxels, __global const uint* nonempty_voxels,
                             __global const ulong* totals, __global uint* voxel_totals) {
  const uint k = (uint)get_global_id(0);
  if (k >= chunk_voxels) return;
  voxel_totals[nonempty_voxels[chunk_first + k]] = (uint)totals[k];
}
