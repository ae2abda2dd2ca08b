// compact_layout.h: the compact line space layout (beside the thesis layout
// of linespace_layout.h) and the lookup of a shaft's candidates in it, for
// every backend.
//
// The thesis layout spends 4 bytes per shaft (lineSpaces) and 4 bytes per
// shaft candidate (a global triangle index in lsCandList). The compact layout
// stores the same lists, with three observations:
//   - many shafts of a voxel hold the same list (neighbouring shafts see the
//     same few triangles): each distinct list is stored once, and a shaft
//     stores only the number of its list;
//   - a candidate of voxel v is one of v's C voxel candidates: it is stored as
//     its position in v's voxel list (voxelCandList), a local index < C;
//   - every number is stored as narrow as its voxel allows: 1, 2 or 4 bytes
//     (ls_narrow_width), little-endian, without alignment.
//
// offset_LS holds, per voxel, the byte offset of its record in lsCompact
// (or LS_NO_LINESPACE / LS_VOXEL_LIST as in the thesis layout). The record of
// a voxel with C voxel candidates, S = 15 N^4 shafts and L distinct lists
// with E entries in all:
//
//   +-----+-----+------------------+----------------------+----------------+
//   |  L  |  E  | list id, S times | list start, L times  | entries,       |
//   | u32 | u32 | width(L - 1)     | width(E)             | width(C - 1)   |
//   +-----+-----+------------------+----------------------+----------------+
//
// List l runs from its start up to the start of list l + 1 (the last to E);
// its entries are local indices, in the order of the list they encode (the
// thesis' ascending triangle index, or a sort's order). Lists are numbered in
// the order of the first shaft that holds them, so the record is a function
// of the thesis buffers alone: every backend encodes the same bytes
// (compact_line_space.h).
#ifndef LINESPACE_COMPACT_LAYOUT_H
#define LINESPACE_COMPACT_LAYOUT_H

#include "portable.h"

#define LS_LAYOUT_THESIS 0
#define LS_LAYOUT_COMPACT 1

// Bytes of the narrowest unsigned integer that holds every value in [0, largest].
LS_FN ls_u32 ls_narrow_width(ls_u32 largest) { return largest < 256u ? 1u : (largest < 65536u ? 2u : 4u); }

// The little-endian unsigned integer of `width` bytes at byte `at`.
LS_FN ls_u32 ls_load_narrow(LS_GLOBAL const ls_u8* bytes, ls_u32 at, ls_u32 width) {
  ls_u32 value = bytes[at];
  if (width >= 2u) value |= (ls_u32)bytes[at + 1u] << 8;
  if (width == 4u) value |= ((ls_u32)bytes[at + 2u] << 16) | ((ls_u32)bytes[at + 3u] << 24);
  return value;
}

// Bytes of the fixed part of a record (L and E).
#define LS_COMPACT_HEADER_BYTES 8u

// Where the parts of one voxel's record lie (byte offsets in lsCompact) and
// how wide their numbers are.
typedef struct {
  ls_u32 lists, total;           // L and E
  ls_u32 id_width, start_width;  // bytes per list id, per list start
  ls_u32 ids, starts, entries;   // first byte of the list ids, the list starts, the entries
} ls_compact_record;

// The record starting at byte `record` of a voxel with S = shaft_count shafts.
LS_FN ls_compact_record ls_compact_read_record(LS_GLOBAL const ls_u8* lsCompact, ls_u32 record, ls_i32 shaft_count) {
  ls_compact_record r;
  r.lists = ls_load_narrow(lsCompact, record, 4u);
  r.total = ls_load_narrow(lsCompact, record + 4u, 4u);
  r.id_width = ls_narrow_width(r.lists - 1u);
  r.start_width = ls_narrow_width(r.total);
  r.ids = record + LS_COMPACT_HEADER_BYTES;
  r.starts = r.ids + (ls_u32)shaft_count * r.id_width;
  r.entries = r.starts + r.lists * r.start_width;
  return r;
}

// Where a shaft's list lies in lsCompact: `count` local indices of `width`
// bytes each, the first at byte `entries`.
typedef struct {
  ls_u32 entries;
  ls_u32 count;
  ls_u32 width;
} ls_compact_list;

// Shaft `shaft` of the voxel whose record starts at byte `record` and which
// has `voxel_candidates` voxel candidates (> 0).
LS_FN ls_compact_list ls_compact_shaft_list(LS_GLOBAL const ls_u8* lsCompact, ls_u32 record, ls_i32 shaft,
                                            ls_i32 shaft_count, ls_u32 voxel_candidates) {
  const ls_compact_record r = ls_compact_read_record(lsCompact, record, shaft_count);
  // The shaft's list number, then that list's range.
  const ls_u32 id = ls_load_narrow(lsCompact, r.ids + (ls_u32)shaft * r.id_width, r.id_width);
  const ls_u32 begin = ls_load_narrow(lsCompact, r.starts + id * r.start_width, r.start_width);
  const ls_u32 end =
      id + 1u < r.lists ? ls_load_narrow(lsCompact, r.starts + (id + 1u) * r.start_width, r.start_width) : r.total;
  ls_compact_list out;
  out.width = ls_narrow_width(voxel_candidates - 1u);
  out.entries = r.entries + begin * out.width;
  out.count = end - begin;
  return out;
}

// Triangle i of a shaft's list: the local index, looked up in the voxel's
// list (voxelCandList from the voxel's first candidate on).
LS_FN ls_u32 ls_compact_candidate(LS_GLOBAL const ls_u8* lsCompact, ls_compact_list list, ls_u32 i,
                                  LS_GLOBAL const ls_u32* voxel_list) {
  return voxel_list[ls_load_narrow(lsCompact, list.entries + i * list.width, list.width)];
}

#endif
