// The output-sensitive line space build (common/portable/shaft_blocks.h and
// ShaftClipper::intersecting_shafts_relative): the block hierarchy is a
// partition of the shafts, and the block walk gives, bit for bit, the answer
// of the per-pair decisions (the ShaftClipper's, the simple int64
// separating-axis test, and on a sample the full CGAL clipping) on random and
// extreme triangles.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include "common/portable/exact_predicates.h"
#include "common/portable/shaft_blocks.h"
#include "common/portable/shaft_index.h"
#include "common/portable/shaft_predicates.h"
#include "reference/shaft_clipping.h"
#include "lattice_random.h"

namespace {

bool same(const ls_vec3l& a, const ls_vec3l& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

using Rng = ls::test::LatticeRandom;
using ls::test::add;

// A voxel's patches and lattice units, how many random triangles, and full
// CGAL clipping on every k-th shaft.
struct Config {
  int n;
  ls_i64 units;
  int triangles;
  int full_every;
};

struct Counts {
  long triangles = 0, pairs = 0, hits = 0, full_checked = 0, mismatches = 0;
};

// Runs the block walk for one triangle (absolute coordinates, voxel at lo)
// and compares every shaft with the per-pair decisions.
void compare_all_shafts(const ls::ShaftClipper& clipper, ls_vec3l lo, ls_vec3l a, ls_vec3l b, ls_vec3l c,
                        int full_every, Counts& counts, ls::ShaftClipStats& stats) {
  const int n = clipper.patches();
  const int shafts = clipper.shaft_count();
  std::vector<uint8_t> out(shafts, 7);
  const ls_vec3l ra = ls_subl(a, lo), rb = ls_subl(b, lo), rc = ls_subl(c, lo);
  const int hits = clipper.intersecting_shafts_relative(ra, rb, rc, out.data(), &stats);
  int set = 0;
  for (int s = 0; s < shafts; ++s) {
    ls_vec3l v[8];
    ls_shaft_vertices(s, n, clipper.voxel_units(), lo, v);
    const bool sat = ls_triangle_overlaps_shaft(a, b, c, v) != 0;
    const bool pair = clipper.intersects_relative(s, ra, rb, rc);
    bool ok = out[s] <= 1 && (out[s] == 1) == sat && sat == pair;
    if (full_every > 0 && s % full_every == static_cast<int>(counts.triangles % full_every)) {
      ok &= ls::triangle_intersects_shaft_clipped(a, b, c, v) == sat;
      ++counts.full_checked;
    }
    if (!ok) {
      if (counts.mismatches < 5)
        std::printf("MISMATCH N=%d shaft %d tri (%lld,%lld,%lld) (%lld,%lld,%lld) (%lld,%lld,%lld): walk %d sat %d pair %d\n",
                    n, s, (long long)a.x, (long long)a.y, (long long)a.z, (long long)b.x, (long long)b.y,
                    (long long)b.z, (long long)c.x, (long long)c.y, (long long)c.z, out[s], sat, pair);
      ++counts.mismatches;
    }
    set += out[s] == 1;
  }
  counts.mismatches += set != hits;
  counts.hits += hits;
  counts.pairs += shafts;
  counts.triangles++;
}

}  // namespace

TEST_CASE("shaft blocks: levels partition the shafts, level 0 is the shafts", "[shaft][blocks]") {
  for (int n = 1; n <= 9; ++n) {
    INFO("N = " << n);
    const int levels = ls_block_levels(n);
    CHECK((1 << levels) >= n);
    CHECK((levels == 0 || (1 << (levels - 1)) < n));
    CHECK(ls_block_count(n, 0) == ls_shaft_count(n));
    CHECK(ls_block_count(n, levels) == LS_FACE_PAIRS);
    const ls_i64 units = 6 * n;
    const ls_vec3l lo = ls_v3l(12 * n, 6 * n, 18 * n);
    // Level 0 is the shafts, corner for corner.
    bool corners_equal = true;
    for (int s = 0; s < ls_shaft_count(n); ++s) {
      ls_vec3l v[8], w[8];
      ls_shaft_vertices(s, n, units, lo, v);
      ls_block_vertices(s, 0, n, units, lo, w);
      for (int i = 0; i < 8; ++i) corners_equal &= same(v[i], w[i]);
    }
    CHECK(corners_equal);
    // Children and parents agree, every block of level k - 1 has exactly one
    // parent, and a child's tiles lie inside its parent's (bounding boxes of
    // the corners, which for tiles on one face are the tiles).
    for (int k = 1; k <= levels; ++k) {
      std::vector<int> seen(ls_block_count(n, k - 1), 0);
      bool consistent = true;
      for (int b = 0; b < ls_block_count(n, k); ++b) {
        int children[16];
        const int count = ls_block_children(b, k, n, children);
        consistent &= count >= 1 && count <= 16;
        ls_vec3l p[8];
        ls_block_vertices(b, k, n, units, lo, p);
        for (int i = 0; i < count; ++i) {
          seen[children[i]]++;
          consistent &= ls_block_parent(children[i], k - 1, n) == b;
          ls_vec3l q[8];
          ls_block_vertices(children[i], k - 1, n, units, lo, q);
          for (int side = 0; side < 2; ++side)
            for (int m = 0; m < 4; ++m)
              for (int axis = 0; axis < 3; ++axis) {
                ls_i64 mn = ls_compl(p[4 * side], axis), mx = mn;
                for (int j = 1; j < 4; ++j) {
                  mn = std::min(mn, ls_compl(p[4 * side + j], axis));
                  mx = std::max(mx, ls_compl(p[4 * side + j], axis));
                }
                const ls_i64 x = ls_compl(q[4 * side + m], axis);
                consistent &= x >= mn && x <= mx;
              }
        }
      }
      CHECK(consistent);
      bool once = true;
      for (const int s : seen) once &= s == 1;
      CHECK(once);
    }
  }
}

TEST_CASE("shaft blocks: the block walk equals the per-pair decisions on random triangles", "[shaft][blocks]") {
  Rng r(20261216);
  Counts counts;
  ls::ShaftClipStats stats;
  const Config configs[] = {{1, 16380, 150, 1}, {2, 16380, 120, 3}, {3, 16380, 60, 17}, {5, 16380, 40, 97}, {4, 8, 80, 11},
                 {5, 15, 60, 97}};
  for (const auto& cfg : configs) {
    const ls_i64 L = cfg.units;
    const ls_vec3l lo = ls_v3l(3 * L, 2 * L, 4 * L);
    const ls::ShaftClipper clipper(cfg.n, L);
    for (int t = 0; t < cfg.triangles; ++t) {
      // Sizes from a fraction of a patch to several voxels (the big ones cover
      // whole blocks), some degenerate, some in a face plane, some with corners
      // on the patch lattice.
      const ls_i64 size = std::vector<ls_i64>{L / 40 + 1, L / 6 + 1, L, 3 * L}[t % 4];
      const ls_vec3l centre = add(lo, r.box(-L / 4, L + L / 4));
      ls_vec3l a = add(centre, r.box(-size, size)), b = add(centre, r.box(-size, size)),
               c = add(centre, r.box(-size, size));
      if (t % 9 == 4) b = a;
      if (t % 9 == 5) c = add(a, ls_subl(b, a));
      if (t % 9 == 6) a.x = b.x = c.x = lo.x + (r.in(0, 1) ? L : 0);  // in a face plane
      if (t % 9 == 7) {
        const ls_i64 s = L / cfg.n;
        a = add(lo, ls_v3l(s * r.in(0, cfg.n), s * r.in(0, cfg.n), s * r.in(0, cfg.n)));
      }
      compare_all_shafts(clipper, lo, a, b, c, cfg.full_every, counts, stats);
    }
  }
  std::printf(
      "block walk, random triangles: %ld triangles, %ld pairs, %ld intersecting, %ld also fully clipped, "
      "%ld mismatches; %lu block hulls tested, %lu pairs accepted with a block, %lu skipped with a block, %lu "
      "decided one by one\n",
      counts.triangles, counts.pairs, counts.hits, counts.full_checked, counts.mismatches,
      (unsigned long)stats.block_tests, (unsigned long)stats.block_accepts, (unsigned long)stats.hull_skips,
      (unsigned long)stats.pairs);
  CHECK(counts.mismatches == 0);
  // Both block decisions must have been exercised, or the test proves nothing.
  CHECK(stats.block_accepts > 0);
  CHECK(stats.hull_skips > 0);
  CHECK(counts.hits > 0);
  CHECK(counts.hits < counts.pairs);
}

TEST_CASE("shaft blocks: the block walk equals the per-pair decisions at extreme lattice coordinates",
          "[shaft][blocks]") {
  const ls_i64 M = LS_LATTICE_MAX_UNITS;
  Rng r(11);
  Counts counts;
  ls::ShaftClipStats stats;
  const struct {
    int n;
    ls_i64 units;
    ls_vec3l lo;
  } configs[] = {{5, M - 1, ls_v3l(0, 0, 0)},
                 {4, M, ls_v3l(0, 0, 0)},
                 {5, 16380, ls_v3l(M - 16380, M - 16380, M - 16380)},
                 {2, 16380, ls_v3l(0, M - 16380, 0)}};
  for (const auto& cfg : configs) {
    const ls::ShaftClipper clipper(cfg.n, cfg.units);
    for (int t = 0; t < 25; ++t) {
      ls_vec3l p[3];
      for (ls_vec3l& q : p) {
        const int mode = static_cast<int>(r.in(0, 2));
        if (mode == 0) q = ls_v3l(r.in(0, 1) * M, r.in(0, 1) * M, r.in(0, 1) * M);  // lattice corners
        if (mode == 1) q = r.box(0, M);
        if (mode == 2) q = ls_v3l(r.in(0, 1) ? r.in(0, 2) : M - r.in(0, 2), r.in(0, M), r.in(0, 1) * M);
      }
      compare_all_shafts(clipper, cfg.lo, p[0], p[1], p[2], 0, counts, stats);
    }
  }
  std::printf("block walk, extreme coordinates: %ld triangles, %ld pairs, %ld intersecting, %ld mismatches, %lu "
              "pairs accepted with a block\n",
              counts.triangles, counts.pairs, counts.hits, counts.mismatches, (unsigned long)stats.block_accepts);
  CHECK(counts.mismatches == 0);
  CHECK(stats.block_accepts > 0);
  CHECK(counts.hits > 0);
}

// The ShaftClipper compares bounding boxes in patch units (floor and ceil of
// the triangle's extent divided by the patch size): at the borders of that
// rounding (a triangle's extreme exactly on a patch line, one lattice unit
// before or after it, on either side of the voxel, so also at negative
// voxel-relative coordinates) every decision must still equal the simple
// int64 test's.
TEST_CASE("shaft blocks: bounding boxes in patch units at patch lines and one unit off them inside and outside the voxel",
          "[shaft][blocks]") {
  Rng r(7);
  Counts counts;
  ls::ShaftClipStats stats;
  const Config configs[] = {{5, 16380, 0, 0}, {3, 15, 0, 0}, {4, 8, 0, 0}};
  for (const auto& cfg : configs) {
    const ls_i64 L = cfg.units, s = L / cfg.n;
    const ls_vec3l lo = ls_v3l(2 * L, 3 * L, 2 * L);
    const ls::ShaftClipper clipper(cfg.n, L);
    const uint64_t before = stats.bbox_rejects;
    for (int t = 0; t < 120; ++t) {
      // Each coordinate of each vertex: a patch line k s (k from -1 to N + 1)
      // moved by -1, 0 or +1 lattice units.
      ls_vec3l p[3];
      for (ls_vec3l& q : p) {
        ls_i64 x[3];
        for (ls_i64& v : x) v = s * r.in(-1, cfg.n + 1) + r.in(-1, 1);
        q = add(lo, ls_v3l(x[0], x[1], x[2]));
      }
      if (t % 5 == 1) p[2] = p[1];  // a segment
      compare_all_shafts(clipper, lo, p[0], p[1], p[2], 0, counts, stats);
    }
    CHECK(stats.bbox_rejects > before);  // the box decided some pairs here
  }
  std::printf("patch-unit boxes: %ld triangles, %ld pairs, %ld intersecting, %ld mismatches\n", counts.triangles,
              counts.pairs, counts.hits, counts.mismatches);
  CHECK(counts.mismatches == 0);
  CHECK(counts.hits > 0);
  CHECK(counts.hits < counts.pairs);
}

// LINES OF SHAFTS (common/portable/shaft_blocks.h): along each of a shaft's 4 patch
// coordinates the hits are consecutive, and the walk's line decisions (a hit
// between two hits, a miss beyond a hit and a miss) equal the per-pair int64
// test and CGAL's clipping, on random and adversarial triangles: degenerate
// (a point, a segment, a sliver), in a patch plane, on patch borders, with an
// edge along a shaft edge or a vertex at a shaft corner.
TEST_CASE("shaft lines: hits along a line are consecutive, and line decisions equal CGAL on adversarial triangles",
          "[shaft][blocks]") {
  Rng r(4117);
  long triangles = 0, lines = 0, not_consecutive = 0, mismatches = 0, cgal = 0;
  const Config configs[] = {{2, 16380, 150, 1}, {3, 16380, 120, 1}, {3, 6, 80, 1}, {4, 16380, 50, 5}, {5, 16380, 50, 13},
                 {5, 15, 50, 13}};
  for (const auto& cfg : configs) {
    const int n = cfg.n;
    const ls_i64 L = cfg.units, s = L / n;
    const ls_vec3l lo = ls_v3l(2 * L, 5 * L, 3 * L);
    const ls::ShaftClipper clipper(n, L);
    ls::ShaftClipStats stats;
    const int shafts = clipper.shaft_count();
    // A point of the patch lattice of the voxel's closed box (and a little beyond).
    auto lattice = [&](int spread) {
      return add(lo, ls_v3l(s * r.in(-spread, n + spread), s * r.in(-spread, n + spread), s * r.in(-spread, n + spread)));
    };
    for (int t = 0; t < cfg.triangles; ++t) {
      const ls_i64 size = std::vector<ls_i64>{s / 3 + 1, s + 1, L, 2 * L}[t % 4];
      const ls_vec3l centre = add(lo, r.box(-L / 4, L + L / 4));
      ls_vec3l a = add(centre, r.box(-size, size)), b = add(centre, r.box(-size, size)),
               c = add(centre, r.box(-size, size));
      ls_vec3l corners[8];
      ls_shaft_vertices(static_cast<int>(r.in(0, shafts - 1)), n, L, lo, corners);
      switch (t % 10) {
        case 0: b = a; c = a; break;                          // a point
        case 1: c = add(a, ls_v3l((b.x - a.x) / 2, (b.y - a.y) / 2, (b.z - a.z) / 2)); break;  // a segment
        case 2: c = add(add(a, ls_v3l((b.x - a.x) / 3, (b.y - a.y) / 3, (b.z - a.z) / 3)), r.box(-1, 1)); break;  // sliver
        case 3: {  // in a patch plane (a face of the voxel or a plane between patches)
          const int axis = static_cast<int>(r.in(0, 2));
          const ls_i64 x = ls_compl(lo, axis) + s * r.in(0, n);
          ls_vec3l* p[3] = {&a, &b, &c};
          for (ls_vec3l* q : p) (axis == 0 ? q->x : axis == 1 ? q->y : q->z) = x;
          break;
        }
        case 4: a = lattice(1); b = lattice(1); c = lattice(1); break;  // vertices on the patch lattice
        case 5: {  // on patch borders: two coordinates on the lattice, one free
          ls_vec3l* p[3] = {&a, &b, &c};
          for (ls_vec3l* q : p) {
            const ls_vec3l g = lattice(0);
            const int free_axis = static_cast<int>(r.in(0, 2));
            *q = ls_v3l(free_axis == 0 ? q->x : g.x, free_axis == 1 ? q->y : g.y, free_axis == 2 ? q->z : g.z);
          }
          break;
        }
        case 6: a = corners[r.in(0, 7)]; b = corners[r.in(0, 7)]; break;  // an edge along a shaft edge (or diagonal)
        case 7: a = corners[r.in(0, 7)]; break;                          // a vertex at a shaft corner
        case 8: {  // an edge along a shaft edge, extended beyond it, the third vertex in a face plane
          const ls_vec3l p = corners[r.in(0, 3)], q = corners[4 + r.in(0, 3)];
          a = add(p, ls_v3l(p.x - q.x, p.y - q.y, p.z - q.z));
          b = add(q, ls_v3l(q.x - p.x, q.y - p.y, q.z - p.z));
          c.z = lo.z + L * r.in(0, 1);
          break;
        }
        default: break;  // random
      }
      ++triangles;
      std::vector<uint8_t> out(shafts, 7), sat(shafts);
      clipper.intersecting_shafts_relative(ls_subl(a, lo), ls_subl(b, lo), ls_subl(c, lo), out.data(), &stats);
      for (int q = 0; q < shafts; ++q) {
        ls_vec3l v[8];
        ls_shaft_vertices(q, n, L, lo, v);
        sat[q] = static_cast<uint8_t>(ls_triangle_overlaps_shaft(a, b, c, v));
        bool ok = out[q] == sat[q];
        if ((q + t) % cfg.full_every == 0) {
          ok &= ls::triangle_intersects_shaft_clipped(a, b, c, v) == (sat[q] != 0);
          ++cgal;
        }
        if (!ok && mismatches++ < 5)
          std::printf("MISMATCH N=%d shaft %d tri (%lld,%lld,%lld) (%lld,%lld,%lld) (%lld,%lld,%lld): walk %d sat %d\n",
                      n, q, (long long)a.x, (long long)a.y, (long long)a.z, (long long)b.x, (long long)b.y,
                      (long long)b.z, (long long)c.x, (long long)c.y, (long long)c.z, out[q], sat[q]);
      }
      // The theorem itself, on the per-pair answers: every line's hits are consecutive.
      for (int q = 0; q < shafts; ++q)
        for (int axis = 0; axis < 4; ++axis) {
          if (ls_shaft_coordinate(q, n, axis) != 0) continue;  // one shaft per line: its first
          const int stride = ls_shaft_axis_stride(n, axis);
          int runs = 0;
          for (int i = 0; i < n; ++i) runs += sat[q + i * stride] && (i == 0 || !sat[q + (i - 1) * stride]);
          ++lines;
          not_consecutive += runs > 1;
        }
    }
    INFO("N = " << n << ", units " << L);
    // The rules must have been used, or the test proves nothing: a hit needs
    // decided shafts on both sides of an odd coordinate (N >= 3), a miss two
    // on one side (N >= 4).
    if (n >= 3) CHECK(stats.line_accepts > 0);
    if (n >= 4) CHECK(stats.line_rejects > 0);
  }
  std::printf("shaft lines: %ld triangles, %ld lines (%ld not consecutive), %ld pairs also clipped by CGAL, %ld "
              "mismatches\n",
              triangles, lines, not_consecutive, cgal, mismatches);
  CHECK(not_consecutive == 0);
  CHECK(mismatches == 0);
}
