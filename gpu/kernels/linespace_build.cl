#pragma OPENCL FP_CONTRACT OFF
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
// linespace_build.cl: thesis §3.2.2, the line space of every non-empty voxel,
// in parallel; mirrors reference/linespace_build.cpp pass for pass:
//   1. offset_LS (mark_nonempty, prefix sum, assign_line_spaces): the non-empty
//      voxels with at least min_candidates candidates, in ascending voxel id,
//      get consecutive line spaces of 15 N^4 shaft entries; the other
//      non-empty voxels LS_VOXEL_LIST, empty voxels LS_NO_LINESPACE;
//   2. count (cull_blocks, count_shafts), output-sensitive, the reference's
//      block walk (ShaftClipper::intersecting_shafts_relative, blocks of
//      common/portable/shaft_blocks.h) done level by level: cull_blocks(k), one
//      work-item per (non-empty voxel, block of level k), for k = L down to 1,
//      takes the candidates its parent block (level k + 1; all candidates at
//      level L) left open and tests each against the block's hull with the
//      exact int64 separating-axis test of common/portable/shaft_predicates.h: a miss
//      drops the candidate for every shaft of the block; a hit that covers the
//      block (ls_triangle_covers_block) is a sure hit for every shaft of it.
//      Candidates sure in the parent stay sure without a test. count_shafts,
//      one work-item per (non-empty voxel, shaft), launched once per phase
//      (common/portable/shaft_blocks.h, LINES OF SHAFTS), takes the sure candidates of
//      its level-1 block as hits, decides the open ones from the shaft's lines
//      where that is proven (a hit between two hits, a miss beyond a hit and a
//      miss) and tests the others in ascending order against its shaft (ls_triangle_overlaps_shaft_pre, equal to
//      ls_triangle_overlaps_shaft and to the reference's exact decision), the
//      triangle taken relative to the voxel's lower corner (a - voxel_lo)
//      exactly as the reference does; it writes the count and one bit per
//      candidate. The block steps are proofs, so they change no answer;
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
// w of shaft s; and per block h (levels 1..L in ascending level, h =
// level_first(k) + block) W words of open-or-sure candidates at
// hull_bits[hull_base[k] + h * W + w] and W words of sure ones at
// hull_bits[hull_base[k] + (B + h) * W + w], B the number of blocks of all
// levels 1..L.
// (fp64 is enabled because linespace_layout.h brings in ray_triangle.h, whose
// tracing helpers use double; this file's own arithmetic is integer.)
#include "grid_layout.h"
#include "linespace_layout.h"
#include "opposite_shafts.h"
#include "shaft_blocks.h"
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

// The blocks of levels 1..L relative to a voxel's lower corner, level after
// level (h = level_first(k) + block), prepared once for the separating-axis test.
__kernel void init_block_table(int patches, int voxel_units, uint blocks_total, __global ls_shaft_sat* table) {
  const uint h = (uint)get_global_id(0);
  if (h >= blocks_total) return;
  int k = 1;
  uint first = 0;
  while (h >= first + (uint)ls_block_count(patches, k)) first += (uint)ls_block_count(patches, k++);
  ls_vec3l pts[8];
  ls_block_vertices((int)(h - first), k, patches, voxel_units, ls_v3l(0, 0, 0), pts);
  ls_shaft_sat sat;
  ls_shaft_sat_init(pts, &sat);
  table[h] = sat;
}

// A prepared hull from its table, copying only the entries it uses: the
// record is sized for the largest hull (12 facets, 18 edge directions), a
// shaft uses about half of it, and the whole copy was an eighth of the build.
void ls_load_hull(__global const ls_shaft_sat* src, ls_shaft_sat* dst) {
  dst->lo = src->lo;
  dst->hi = src->hi;
  dst->npts = src->npts;
  dst->nfaces = src->nfaces;
  dst->nedges = src->nedges;
  dst->edge_pairs = src->edge_pairs;
  for (int i = 0; i < dst->npts; ++i) dst->pts[i] = src->pts[i];
  for (int f = 0; f < dst->nfaces; ++f) {
    dst->face_n[f] = src->face_n[f];
    dst->face_max[f] = src->face_max[f];
    dst->face_min[f] = src->face_min[f];
  }
  for (int e = 0; e < dst->nedges; ++e) dst->edge_d[e] = src->edge_d[e];
}

// Does candidate triangle t meet the hull (a shaft or a block)?
// The triangle is taken relative to the voxel's lower corner. The bounding-box
// test that ls_triangle_overlaps_shaft_pre starts with is done first, before
// preparing the triangle (most pairs end there).
// With corners (the block's 8 corners) not null, *covers = whether the
// triangle covers the block (ls_triangle_covers_block), when it meets it.
int ls_candidate_meets(__global const int* tri, uint t, ls_vec3l lo, const ls_shaft_sat* hull,
                       const ls_vec3l* corners, int* covers) {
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
  if (!ls_triangle_overlaps_shaft_pre(&tsat, hull)) return 0;
  if (corners) *covers = ls_triangle_covers_block(a, b, c, tsat.n, corners);
  return 1;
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

// One work-item per (chunk voxel, block of level `level`): which of the
// candidates its parent left open meet the block's hull, and which cover it.
__kernel void cull_blocks(uint chunk_first, uint chunk_voxels, __global const uint* nonempty_voxels,
                          __global const uint* offset_VoxelCandList, __global const uint* voxelCandList,
                          __global const int* tri, int rx, int ry, int voxel_units, int patches, int level,
                          uint level_first, uint parent_first, uint blocks_total,
                          __global const ls_shaft_sat* block_table, __global const ulong* hull_base,
                          __global uint* hull_bits) {
  const uint blocks = (uint)ls_block_count(patches, level);
  const size_t gid = get_global_id(0);
  if (gid >= (size_t)chunk_voxels * blocks) return;
  const uint k = (uint)(gid / blocks), blk = (uint)(gid % blocks);
  // The opposite face pairs are decided a row at a time (count_opposite_shafts).
  {
    const int t = ls_tiles_per_side(patches, level);
    if (ls_face_pair_is_opposite((int)blk / (t * t * t * t))) return;
  }
  ls_vec3l lo;
  uint first, count;
  ls_chunk_voxel(k, chunk_first, nonempty_voxels, offset_VoxelCandList, rx, ry, voxel_units, &lo, &first, &count);
  ls_shaft_sat hull;  // the block's hull and corners, at the first open candidate
  ls_vec3l corners[8];
  int loaded = 0;
  const uint words = (count + 31) / 32;
  __global uint* base = hull_bits + hull_base[k];
  __global uint* maybe_out = base + (size_t)(level_first + blk) * words;
  __global uint* sure_out = base + (size_t)(blocks_total + level_first + blk) * words;
  const int top = level == ls_block_levels(patches);  // the face pairs: no parent
  const uint parent = top ? 0u : parent_first + (uint)ls_block_parent((int)blk, level, patches);
  for (uint w = 0; w < words; ++w) {
    const uint all = (w + 1 < words || count % 32 == 0) ? 0xFFFFFFFFu : (1u << (count % 32)) - 1u;
    const uint parent_maybe = top ? all : base[(size_t)parent * words + w];
    const uint parent_sure = top ? 0u : base[(size_t)(blocks_total + parent) * words + w];
    uint open = parent_maybe & ~parent_sure, maybe = parent_sure, sure = parent_sure;
    while (open != 0) {  // ascending candidate order
      const uint bit = 31 - clz(open & (0u - open));
      if (!loaded) {
        ls_load_hull(block_table + level_first + blk, &hull);
        ls_block_vertices((int)blk, level, patches, voxel_units, ls_v3l(0, 0, 0), corners);
        loaded = 1;
      }
      int covers = 0;
      if (ls_candidate_meets(tri, voxelCandList[first + w * 32 + bit], lo, &hull, corners, &covers)) {
        maybe |= 1u << bit;
        if (covers) sure |= 1u << bit;
      }
      open &= open - 1;
    }
    maybe_out[w] = maybe;
    sure_out[w] = sure;
  }
}

// One work-item per (chunk voxel, shaft of phase `phase`): the shafts
// phase_order[phase_first .. phase_first + phase_size) (by phase, then by id;
// common/portable/shaft_blocks.h, LINES OF SHAFTS). The candidates its level-1 block
// left open are decided from the shaft's 4 lines where that is proven (their
// shafts of even coordinate were decided in the launches of earlier phases)
// and tested otherwise, as the reference does.
__kernel void count_shafts(uint chunk_first, uint chunk_voxels, __global const uint* nonempty_voxels,
                           __global const uint* offset_VoxelCandList, __global const uint* voxelCandList,
                           __global const int* tri, int rx, int ry, int voxel_units, int patches, uint shafts,
                           uint phase_first, uint phase_size, __global const uint* phase_order, uint blocks_total,
                           __global const ls_shaft_sat* table, __global const ulong* hull_base,
                           __global const uint* hull_bits, __global const ulong* bit_base, __global uint* bits,
                           __global uint* counts) {
  const size_t gid = get_global_id(0);
  if (gid >= (size_t)chunk_voxels * phase_size) return;
  const uint k = (uint)(gid / phase_size), s = phase_order[phase_first + (uint)(gid % phase_size)];
  ls_vec3l lo;
  uint first, count;
  ls_chunk_voxel(k, chunk_first, nonempty_voxels, offset_VoxelCandList, rx, ry, voxel_units, &lo, &first, &count);
  ls_shaft_sat shaft;  // copied from the table at the first open candidate (most shafts have none)
  int loaded = 0;
  // The shaft's level-1 block (none for N = 1: every candidate is open).
  const int has_parent = ls_block_levels(patches) >= 1;
  const uint parent = has_parent ? (uint)ls_block_parent((int)s, 0, patches) : 0u;
  const uint words = (count + 31) / 32;
  __global const uint* base = hull_bits + hull_base[k];
  __global uint* word_base = bits + bit_base[k];
  uint hits = 0;
  for (uint w = 0; w < words; ++w) {
    const uint all = (w + 1 < words || count % 32 == 0) ? 0xFFFFFFFFu : (1u << (count % 32)) - 1u;
    const uint maybe = has_parent ? base[(size_t)parent * words + w] : all;
    const uint sure = has_parent ? base[(size_t)(blocks_total + parent) * words + w] : 0u;
    uint open = maybe & ~sure, word = sure;
    if (open != 0) {  // the shaft's lines: the shafts of even coordinate are decided
      uint sure_hit = 0, sure_miss = 0, hit[32];
      for (int axis = 0; axis < 4; ++axis) {
        const int coord = ls_shaft_coordinate((int)s, patches, axis);
        if ((coord & 1) == 0) continue;
        const int stride = ls_shaft_axis_stride(patches, axis);
        for (int t = 0; t < patches; t += 2) hit[t] = word_base[(size_t)w * shafts + (uint)((int)s + (t - coord) * stride)];
        ls_line_inference(hit, patches, coord, &sure_hit, &sure_miss);
      }
      word |= open & sure_hit;
      open &= ~(sure_hit | sure_miss);
    }
    while (open != 0) {  // candidates left open, in ascending order
      const uint bit = 31 - clz(open & (0u - open));
      if (!loaded) {
        ls_load_hull(table + s, &shaft);
        loaded = 1;
      }
      if (ls_candidate_meets(tri, voxelCandList[first + w * 32 + bit], lo, &shaft, 0, 0)) word |= 1u << bit;
      open &= open - 1;
    }
    hits += popcount(word);
    word_base[(size_t)w * shafts + s] = word;
  }
  counts[(size_t)k * shafts + s] = hits;
}

// One work-item per (chunk voxel, opposite face pair, direction (di, dj)):
// the shafts (ia, ja; ia + di, ja + dj) of the 3 pairs of opposite faces, a
// row at a time, as the reference decides them (common/portable/opposite_shafts.h:
// such shafts are boxes in sheared coordinates, a row's hits one run of ia).
// Per candidate the triangle, its column and row ranges and the direction are
// prepared once, then every row of the direction is read from them (one
// work-item per row, as before, prepared them again for each of the N rows).
// Each shaft belongs to one direction, so the work-item writes its shafts'
// bits and counts alone; count_shafts and cull_blocks leave these pairs out.
__kernel void count_opposite_shafts(uint chunk_first, uint chunk_voxels, __global const uint* nonempty_voxels,
                                    __global const uint* offset_VoxelCandList, __global const uint* voxelCandList,
                                    __global const int* tri, int rx, int ry, int voxel_units, int patches,
                                    uint shafts, __global const ulong* bit_base, __global uint* bits,
                                    __global uint* counts) {
  const int n = patches, sides = 2 * patches - 1;
  const uint per_voxel = 3u * (uint)(sides * sides);
  const size_t gid = get_global_id(0);
  if (gid >= (size_t)chunk_voxels * per_voxel) return;
  const uint k = (uint)(gid / per_voxel);
  uint rest = (uint)(gid % per_voxel);
  const int di = (int)(rest % (uint)sides) - (n - 1);
  rest /= (uint)sides;
  const int dj = (int)(rest % (uint)sides) - (n - 1);
  const int axis = (int)(rest / (uint)sides);  // the pair of faces 2 axis and 2 axis + 1
  // The direction's valid shafts: both ends on their faces.
  int ia_first, ia_last, ja_first, ja_last;
  ls_opposite_valid_range(n, di, &ia_first, &ia_last);
  ls_opposite_valid_range(n, dj, &ja_first, &ja_last);
  const int pair = ls_face_pair_index(2 * axis, 2 * axis + 1);
  ls_vec3l lo;
  uint first, count;
  ls_chunk_voxel(k, chunk_first, nonempty_voxels, offset_VoxelCandList, rx, ry, voxel_units, &lo, &first, &count);
  __global uint* word_base = bits + bit_base[k];
  __global uint* count_base = counts + (size_t)k * shafts;
  for (int ja = ja_first; ja <= ja_last; ++ja)
    for (int ia = ia_first; ia <= ia_last; ++ia) count_base[ls_opposite_shaft_id(pair, n, ia, ja, di, dj)] = 0;
  const uint words = (count + 31) / 32;
  for (uint w = 0; w < words; ++w) {
    uint word[LS_OPPOSITE_MAX_PATCHES * LS_OPPOSITE_MAX_PATCHES];  // bit of each candidate, shaft (ia, ja) at ja n + ia
    for (int ja = ja_first; ja <= ja_last; ++ja)
      for (int ia = ia_first; ia <= ia_last; ++ia) word[ja * n + ia] = 0;
    const uint end = (w + 1) * 32 < count ? 32 : count - w * 32;
    for (uint bit = 0; bit < end; ++bit) {  // ascending candidate order
      __global const int* p = tri + 9 * (size_t)voxelCandList[first + w * 32 + bit];
      const ls_vec3l a = ls_subl(ls_v3l(p[0], p[1], p[2]), lo);
      const ls_vec3l b = ls_subl(ls_v3l(p[3], p[4], p[5]), lo);
      const ls_vec3l c = ls_subl(ls_v3l(p[6], p[7], p[8]), lo);
      ls_opposite_triangle t;
      ls_opposite_triangle_init(a, b, c, axis, n, &t);
      if (!ls_opposite_pair_reached(&t, voxel_units)) continue;
      int jlo, jhi, ilo, ihi;
      ls_opposite_index_range(&t, t.nv3, n, voxel_units, dj, &jlo, &jhi);
      if (jlo > jhi) continue;
      ls_opposite_index_range(&t, t.nu3, n, voxel_units, di, &ilo, &ihi);
      if (ilo > ihi) continue;
      ls_opposite_direction d;
      ls_opposite_direction_init(&t, n, voxel_units, di, dj, &d);
      for (int ja = jlo; ja <= jhi; ++ja) {
        int rlo, rhi;
        ls_opposite_row(&d, ja, ilo, ihi, &rlo, &rhi);
        for (int ia = rlo; ia <= rhi; ++ia) word[ja * n + ia] |= 1u << bit;
      }
    }
    for (int ja = ja_first; ja <= ja_last; ++ja)
      for (int ia = ia_first; ia <= ia_last; ++ia) {
        const uint id = (uint)ls_opposite_shaft_id(pair, n, ia, ja, di, dj);
        word_base[(size_t)w * shafts + id] = word[ja * n + ia];
        count_base[id] += popcount(word[ja * n + ia]);
      }
  }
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
