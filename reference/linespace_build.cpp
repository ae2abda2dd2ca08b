// linespace_build.cpp: thesis §3.2.2, the line space of every non-empty voxel.
//
// The thesis' passes, in the readable single-threaded order:
//   1. offset_LS: the non-empty voxels get consecutive line spaces of 15 N^4
//      shaft entries each (empty voxels get none: the tracer never reads them).
//      A build may leave out the voxels with fewer than `min_candidates`
//      candidates, where testing the whole voxel list costs less than the
//      shaft lookup (ls_voxel_gets_line_space, common/portable/linespace_layout.h);
//      they are marked LS_VOXEL_LIST and get no shafts;
//   2. count: for each shaft of a line space, how many of the voxel's candidates
//      intersect it (exact: int64 shortcuts, CGAL clipping where they leave a
//      pair open), into lineSpaces; output-sensitive: per candidate a walk
//      over blocks of shafts rejects or accepts whole blocks where that is
//      proven (ShaftClipper::intersecting_shafts_relative, common/portable/shaft_blocks.h);
//   3. prefix sums: lineSpaces becomes the prefix sums of the counts within its
//      line space; offset_LSCandList the prefix sums of whole line spaces;
//   4. fill: each shaft's candidates, in ascending triangle index.
// Passes 2-4 run line space by line space; the membership found while counting
// is kept for that voxel (each candidate's list of shafts) so the fill need not
// clip again. The result is the same as with separate global passes.
#include "linespace_build.h"

#include <chrono>
#include <cstdio>
#include <cstring>

#include <fmt/format.h>

#include "common/error.h"
#include "common/host_memory.h"

namespace ls {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the fill reads bytes as the bits of little-endian words");

LineSpaceBuffers build_line_space(const GridScene& scene, const VoxelGridBuffers& grid, ShaftClipStats* stats,
                                  uint32_t min_candidates) {
  const ls_grid& g = scene.grid;
  const int n = g.patches;
  const int32_t shafts = ls_shaft_count(n);
  const uint32_t voxels = static_cast<uint32_t>(ls_voxel_count(g));
  const ShaftClipper clipper(n, g.voxel_units);

  LineSpaceBuffers ls;
  ls.grid = g;
  ls.shafts_per_voxel = shafts;
  ls.min_candidates = min_candidates;

  // Pass 1: a line space of 15 N^4 entries for each voxel that gets one.
  ls.offset_LS.assign(voxels, LS_NO_LINESPACE);
  uint64_t entries = 0;
  uint32_t nonempty = 0;
  for (uint32_t v = 0; v < voxels; ++v) {
    ls.offset_LS[v] = ls_voxel_offset_LS(grid.count(v), min_candidates, static_cast<uint32_t>(entries));
    if (!ls.has_line_space(v)) continue;
    if (entries + shafts > UINT32_MAX) throw Error("line space exceeds 2^32 shaft entries; use a coarser grid");
    entries += shafts;
    ++nonempty;
  }
  // The line space's entries and offsets: refused here if they exceed the memory limit.
  const uint64_t fixed_bytes = entries * 4 + static_cast<uint64_t>(voxels) * 8;
  require_host_memory(fixed_bytes, fmt::format("the line space of {} voxels ({} shafts each)", nonempty, shafts));
  ls.lineSpaces.assign(entries, 0);
  ls.offset_LSCandList.assign(voxels + 1, 0);

  const auto start = std::chrono::steady_clock::now();
  auto last_report = start;
  uint32_t done = 0;
  std::vector<uint8_t> row(shafts + 8);  // one candidate's shafts: row[s] = 1 when it intersects shaft s
  std::vector<uint32_t> cursor;        // pass 4: where shaft s's next candidate goes
  std::vector<int32_t> member;         // the shafts of every candidate of the voxel, candidate after candidate,
  std::vector<uint32_t> member_end;    // candidate c's from member_end[c - 1] (0 for c = 0) to member_end[c]
  uint64_t list_total = 0;
  for (uint32_t v = 0; v < voxels; ++v) {
    ls.offset_LSCandList[v] = static_cast<uint32_t>(list_total);
    if (!ls.has_line_space(v)) continue;
    const int32_t x = static_cast<int32_t>(v % g.res[0]);
    const int32_t y = static_cast<int32_t>((v / g.res[0]) % g.res[1]);
    const int32_t z = static_cast<int32_t>(v / (static_cast<uint32_t>(g.res[0]) * g.res[1]));
    const ls_vec3l lo = ls_voxel_lo(g, x, y, z);
    const uint32_t first = grid.begin(v), count = grid.count(v);

    // Pass 2: count each shaft's candidates, exactly (shaft_clipping.h: the
    // block walk, exact shortcuts per pair, CGAL for the pairs they leave open).
    member.clear();
    member_end.clear();
    uint32_t* counts = &ls.lineSpaces[ls.offset_LS[v]];
    for (uint32_t c = 0; c < count; ++c) {
      ls_vec3l a, b, t;
      scene.lattice_triangle(grid.voxelCandList[first + c], a, b, t);
      a = ls_subl(a, lo);
      b = ls_subl(b, lo);
      t = ls_subl(t, lo);
      clipper.intersecting_shafts_relative(a, b, t, row.data(), stats);
      // Its shafts, read from row[] 8 entries at a time (each 0 or 1, most 0;
      // row has room for a whole last word): a set byte is a set bit.
      for (int32_t s = 0; s < shafts; s += 8) {
        uint64_t word;
        std::memcpy(&word, &row[s], 8);
        for (; word != 0; word &= word - 1) {
          const int32_t hit = s + __builtin_ctzll(word) / 8;  // little-endian: byte k holds bit 8 k
          counts[hit]++;
          member.push_back(hit);
        }
      }
      member_end.push_back(static_cast<uint32_t>(member.size()));
    }

    // Pass 3: prefix sums within the line space, and of whole line spaces.
    uint32_t running = 0;
    for (int32_t s = 0; s < shafts; ++s) {
      const uint32_t k = counts[s];
      counts[s] = running;
      running += k;
    }
    if (list_total + running > UINT32_MAX) throw Error("shaft candidate list exceeds 2^32 entries; use a coarser grid");

    // Pass 4: fill: candidate after candidate, each appended to its shafts'
    // lists (a cursor per shaft from its prefix sum), so every shaft's list
    // is in ascending candidate order, which is ascending triangle index.
    require_host_memory(fixed_bytes + (list_total + running) * 4,
                        fmt::format("the line space's candidate lists ({} entries so far)", list_total + running));
    ls.lsCandList.resize(list_total + running);
    uint32_t* out = ls.lsCandList.data() + list_total;
    cursor.assign(counts, counts + shafts);
    for (uint32_t c = 0, m = 0; c < count; ++c)
      for (; m < member_end[c]; ++m) out[cursor[member[m]]++] = grid.voxelCandList[first + c];
    list_total += running;

    // Progress on long builds, every 5 seconds.
    ++done;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_report > std::chrono::seconds(5)) {
      const double elapsed = std::chrono::duration<double>(now - start).count();
      std::fprintf(stderr, "line space: %u of %u voxels, %.0f s, about %.0f s left\n", done, nonempty, elapsed,
                   elapsed / done * (nonempty - done));
      last_report = now;
    }
  }
  ls.offset_LSCandList[voxels] = static_cast<uint32_t>(list_total);
  return ls;
}

}  // namespace ls
