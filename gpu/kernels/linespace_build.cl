#pragma OPENCL FP_CONTRACT OFF
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
// linespace_build.cl: thesis §3.2.2, the line space of every non-empty voxel,
// in parallel; mirrors reference/linespace_build.cpp pass for pass:
//   1. offset_LS (mark_nonempty, prefix sum, assign_line_spaces): the non-empty
//      voxels with at least min_candidates candidates, in ascending voxel id,
//      get consecutive line spaces of 15 N^4 shaft entries; the other
//      non-empty voxels LS_VOXEL_LIST, empty voxels LS_NO_LINESPACE;
//   2. count_shafts: one work-item per (non-empty voxel, shaft) tests the
//      voxel's candidates in ascending order against its shaft, exactly, with
//      the int64 separating-axis test of common/shaft_predicates.h
//      (ls_triangle_overlaps_shaft_pre, equal to ls_triangle_overlaps_shaft and
//      to the reference's exact CGAL clipping), the triangle taken relative to
//      the voxel's lower corner (a - voxel_lo) exactly as the reference does;
//      it writes the count and one bit per candidate. Before it, cull_hulls
//      (one work-item per (non-empty voxel, hull)) tests the candidates
//      against the row and column hulls that the reference culls with
//      (reference/shaft_clipping.h): shaft (pair, a, b) lies inside
//      row (pair, a) = conv(patch a, face fb) and column (pair, b) =
//      conv(face fa, patch b), so a candidate that misses either (exact test,
//      the same function) misses the shaft, and count_shafts tests only the
//      candidates inside both. This skips work, it changes no answer;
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
// w of shaft s; and W words per hull at hull_bits[hull_base[k] + h * W + w].
// Hulls: h = pair * N^2 + local a for the rows, 15 N^2 + pair * N^2 + local b
// for the columns.
// (fp64 is enabled because linespace_layout.h brings in ray_triangle.h, whose
// tracing helpers use double; this file's own arithmetic is integer.)
#include "grid_layout.h"
#include "linespace_layout.h"
#include "shaft_index.h"
#include "shaft_predicates.h"

// flags[v]: 1 when voxel v gets a line space (ls_voxel_gets_line_space).
__kernel void mark_nonempty(__global const uint* offset_VoxelCandList, uint voxel_count, uint min_candidates,
                            __global uint* flags) {
  const uint v = (uint)get_global_id(0);
  if (v >= voxel_count) return;
  flags[v] = (uint)ls_voxel_gets_line_space(offset_VoxelCandList[v + 1] - offset_VoxelCandList[v], min_candidates);
}

// index: the exclusive prefix sums of mark_nonempty's flags.
// nonempty_voxels: the ids of the voxels that get a line space, ascending.
__kernel void assign_line_spaces(__global const uint* offset_VoxelCandList, __global const uint* index,
                                 uint voxel_count, uint shafts, uint min_candidates, __global uint* offset_LS,
                                 __global uint* nonempty_voxels) {
  const uint v = (uint)get_global_id(0);
  if (v >= voxel_count) return;
  const uint candidates = offset_VoxelCandList[v + 1] - offset_VoxelCandList[v];
  offset_LS[v] = ls_voxel_offset_LS(candidates, min_candidates, index[v] * shafts);
  if (ls_voxel_gets_line_space(candidates, min_candidates)) nonempty_voxels[index[v]] = v;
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

// The row and column hulls relative to a voxel's lower corner (30 N^2).
__kernel void init_hull_table(int patches, int voxel_units, __global ls_shaft_sat* table) {
  const int h = (int)get_global_id(0);
  const int nn = patches * patches, rows = LS_FACE_PAIRS * nn;
  if (h >= 2 * rows) return;
  const int pair = (h % rows) / nn, cell = h % nn;
  ls_i32 fa, fb;
  ls_face_pair_faces(pair, &fa, &fb);
  ls_vec3l pts[8];
  const ls_vec3l origin = ls_v3l(0, 0, 0);
  if (h < rows) {  // conv(patch `cell` of fa, face fb): a face is its one patch for n = 1
    ls_patch_vertices(fa * nn + cell, patches, voxel_units, origin, pts);
    ls_patch_vertices(fb, 1, voxel_units, origin, pts + 4);
  } else {  // conv(face fa, patch `cell` of fb)
    ls_patch_vertices(fa, 1, voxel_units, origin, pts);
    ls_patch_vertices(fb * nn + cell, patches, voxel_units, origin, pts + 4);
  }
  ls_shaft_sat sat;
  ls_shaft_sat_init(pts, &sat);
  table[h] = sat;
}

// Does candidate triangle t meet the hull (a shaft or a row or column hull)?
// The triangle is taken relative to the voxel's lower corner. The bounding-box
// test that ls_triangle_overlaps_shaft_pre starts with is done first, before
// preparing the triangle (most pairs end there).
int ls_candidate_meets(__global const int* tri, uint t, ls_vec3l lo, const ls_shaft_sat* hull) {
  __global const int* p = tri + 9 * (size_t)t;
  const ls_vec3l a = ls_subl(ls_v3l(p[0], p[1], p[2]), lo);
  const ls_vec3l b = ls_subl(ls_v3l(p[3], p[4], p[5]), lo);
  const ls_vec3l c = ls_subl(ls_v3l(p[6], p[7], p[8]), lo);
  if (ls_max3l(a.x, b.x, c.x) < hull->lo.x || ls_min3l(a.x, b.x, c.x) > hull->hi.x ||
      ls_max3l(a.y, b.y, c.y) < hull->lo.y || ls_min3l(a.y, b.y, c.y) > hull->hi.y ||
      ls_max3l(a.z, b.z, c.z) < hull->lo.z || ls_min3l(a.z, b.z, c.z) > hull->hi.z)
    return 0;
  ls_tri_sat tsat;
  ls_tri_sat_init(a, b, c, &tsat);
  return ls_triangle_overlaps_shaft_pre(&tsat, hull);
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

// One work-item per (chunk voxel, hull): which candidates meet the hull.
__kernel void cull_hulls(uint chunk_first, uint chunk_voxels, __global const uint* nonempty_voxels,
                         __global const uint* offset_VoxelCandList, __global const uint* voxelCandList,
                         __global const int* tri, int rx, int ry, int voxel_units, uint hulls,
                         __global const ls_shaft_sat* hull_table, __global const ulong* hull_base,
                         __global uint* hull_bits) {
  const size_t gid = get_global_id(0);
  if (gid >= (size_t)chunk_voxels * hulls) return;
  const uint k = (uint)(gid / hulls), h = (uint)(gid % hulls);
  ls_vec3l lo;
  uint first, count;
  ls_chunk_voxel(k, chunk_first, nonempty_voxels, offset_VoxelCandList, rx, ry, voxel_units, &lo, &first, &count);
  const ls_shaft_sat hull = hull_table[h];
  __global uint* word_out = hull_bits + hull_base[k] + (size_t)h * ((count + 31) / 32);
  uint word = 0;
  for (uint c = 0; c < count; ++c) {
    word |= (ls_candidate_meets(tri, voxelCandList[first + c], lo, &hull) ? 1u : 0u) << (c & 31);
    if ((c & 31) == 31 || c + 1 == count) {
      word_out[c / 32] = word;
      word = 0;
    }
  }
}

__kernel void count_shafts(uint chunk_first, uint chunk_voxels, __global const uint* nonempty_voxels,
                           __global const uint* offset_VoxelCandList, __global const uint* voxelCandList,
                           __global const int* tri, int rx, int ry, int voxel_units, int patches, uint shafts,
                           __global const ls_shaft_sat* table, __global const ulong* hull_base,
                           __global const uint* hull_bits, __global const ulong* bit_base, __global uint* bits,
                           __global uint* counts) {
  const size_t gid = get_global_id(0);
  if (gid >= (size_t)chunk_voxels * shafts) return;
  const uint k = (uint)(gid / shafts), s = (uint)(gid % shafts);
  ls_vec3l lo;
  uint first, count;
  ls_chunk_voxel(k, chunk_first, nonempty_voxels, offset_VoxelCandList, rx, ry, voxel_units, &lo, &first, &count);
  const ls_shaft_sat shaft = table[s];
  // The shaft's row and column hulls.
  const uint nn = (uint)(patches * patches), pair = s / (nn * nn);
  const uint row = pair * nn + (s / nn) % nn, column = LS_FACE_PAIRS * nn + pair * nn + s % nn;
  const uint words = (count + 31) / 32;
  __global const uint* row_bits = hull_bits + hull_base[k] + (size_t)row * words;
  __global const uint* column_bits = hull_bits + hull_base[k] + (size_t)column * words;
  __global uint* word_out = bits + bit_base[k] + s;
  uint hits = 0;
  for (uint w = 0; w < words; ++w) {
    uint maybe = row_bits[w] & column_bits[w], word = 0;
    while (maybe != 0) {  // candidates inside both hulls, in ascending order
      const uint bit = 31 - clz(maybe & (0u - maybe));
      if (ls_candidate_meets(tri, voxelCandList[first + w * 32 + bit], lo, &shaft)) word |= 1u << bit;
      maybe &= maybe - 1;
    }
    hits += popcount(word);
    word_out[(size_t)w * shafts] = word;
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
