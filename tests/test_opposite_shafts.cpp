// The shafts between opposite faces decided a row at a time
// (common/portable/opposite_shafts.h) against the pair-by-pair separating-axis test
// (ls_triangle_overlaps_shaft, common/portable/shaft_predicates.h) and, on a sample,
// CGAL's exact clipping: every shaft of the three opposite face pairs, for
// triangles of every kind, at N from 1 to 24 and at the lattice's extremes.
#include <catch2/catch.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "common/portable/exact_predicates.h"
#include "common/portable/opposite_shafts.h"
#include "common/portable/shaft_index.h"
#include "common/portable/shaft_predicates.h"
#include "reference/shaft_clipping.h"
#include "lattice_random.h"

namespace {

using Rng = ls::test::LatticeRandom;
using ls::test::add;

ls_vec3l clamp_to_lattice(ls_vec3l p) {
  auto c = [](ls_i64 x) { return x < 0 ? 0 : (x > LS_LATTICE_MAX_UNITS ? LS_LATTICE_MAX_UNITS : x); };
  return ls_v3l(c(p.x), c(p.y), c(p.z));
}

// The hits of the opposite pairs from the rows: out[s] = 1 (other pairs untouched).
void rows_of_opposite_pairs(int n, ls_i64 H, ls_vec3l a, ls_vec3l b, ls_vec3l c, std::vector<uint8_t>& out) {
  for (int pair = 0; pair < LS_FACE_PAIRS; ++pair) {
    if (!ls_face_pair_is_opposite(pair)) continue;
    ls_i32 fa, fb;
    ls_face_pair_faces(pair, &fa, &fb);
    ls_opposite_triangle t;
    ls_opposite_triangle_init(a, b, c, ls_face_axis(fa), n, &t);
    if (!ls_opposite_pair_reached(&t, H)) continue;
    for (int dj = 1 - n; dj < n; ++dj)
      for (int di = 1 - n; di < n; ++di) {
        ls_i32 ilo, ihi, jlo, jhi;
        ls_opposite_index_range(&t, t.nu3, n, H, di, &ilo, &ihi);
        ls_opposite_index_range(&t, t.nv3, n, H, dj, &jlo, &jhi);
        if (ilo > ihi || jlo > jhi) continue;
        ls_opposite_direction d;
        ls_opposite_direction_init(&t, n, H, di, dj, &d);
        for (int ja = jlo; ja <= jhi; ++ja) {
          ls_i32 lo, hi;
          ls_opposite_row(&d, ja, ilo, ihi, &lo, &hi);
          for (int ia = lo; ia <= hi; ++ia) out[ls_opposite_shaft_id(pair, n, ia, ja, di, dj)] = 1;
        }
      }
  }
}

struct Tally {
  long shafts = 0, hits = 0, mismatches = 0, clipped = 0;
  std::vector<std::string> failures;
};

// The opposite shafts of the voxel (lower corner lo, edge H, N = n) for the
// triangle (absolute lattice points): the rows, the clipper's per-voxel
// routine (when `clipper` is given) and the pair test must agree; CGAL clips
// every `clip_every`-th. Where N is large, `stride` > 1 tests every
// stride-th shaft from a random start.
void check_triangle(Tally& tally, Rng& r, int n, ls_i64 H, const ls::ShaftClipper* clipper, ls_vec3l lo, ls_vec3l a,
                    ls_vec3l b, ls_vec3l c, int clip_every, int stride = 1) {
  const int count = ls_shaft_count(n);
  const ls_vec3l ra = ls_subl(a, lo), rb = ls_subl(b, lo), rc = ls_subl(c, lo);
  std::vector<uint8_t> rows(count, 0), routine;
  rows_of_opposite_pairs(n, H, ra, rb, rc, rows);
  if (clipper) {
    routine.assign(count, 0);
    clipper->intersecting_shafts_relative(ra, rb, rc, routine.data());
  }
  const int start = (int)r.in(0, stride - 1);
  for (int s = 0; s < count; ++s) {
    if (!ls_face_pair_is_opposite(s / (n * n * n * n))) continue;
    if (s % stride != start) continue;
    ls_vec3l v[8];
    ls_shaft_vertices(s, n, H, lo, v);
    const int sat = ls_triangle_overlaps_shaft(a, b, c, v);
    int truth = sat;
    if (clip_every > 0 && tally.shafts % clip_every == 0) {
      truth = ls::triangle_intersects_shaft_clipped(a, b, c, v);
      tally.clipped++;
    }
    tally.shafts++;
    tally.hits += sat;
    const bool routine_ok = !clipper || (routine[s] != 0) == (sat != 0);
    if (rows[s] != sat || !routine_ok || truth != sat) {
      tally.mismatches++;
      if (tally.failures.size() < 8) {
        char line[300];
        std::snprintf(line, sizeof line,
                      "N=%d H=%lld shaft %d tri (%lld,%lld,%lld) (%lld,%lld,%lld) (%lld,%lld,%lld): rows %d "
                      "routine %d sat %d cgal-or-sat %d",
                      n, (long long)H, s, (long long)ra.x, (long long)ra.y, (long long)ra.z, (long long)rb.x,
                      (long long)rb.y, (long long)rb.z, (long long)rc.x, (long long)rc.y, (long long)rc.z, rows[s],
                      clipper ? routine[s] : -1, sat, truth);
        tally.failures.push_back(line);
      }
    }
  }
}

void report(const Tally& t, const char* what) {
  std::printf("%s: %ld opposite shafts, %ld hits, %ld clipped by CGAL, %ld mismatches\n", what, t.shafts, t.hits,
              t.clipped, t.mismatches);
  for (const auto& f : t.failures) FAIL_CHECK(f);
  CHECK(t.mismatches == 0);
  CHECK(t.hits > 0);
  CHECK(t.hits < t.shafts);
}

}  // namespace

TEST_CASE("opposite shafts: rows agree with the pair test and CGAL", "[shaft][opposite]") {
  Rng r(20261221);
  Tally tally;
  const int configs[][2] = {{1, 16380}, {2, 16380}, {3, 999}, {5, 16380}, {5, 15}, {8, 4096}, {24, 24 * 683}};
  for (const auto& cfg : configs) {
    const int n = cfg[0];
    const ls_i64 H = cfg[1], s = H / n;
    // (The clipper's tables grow as N^4: its routine is checked up to N = 8.)
    std::unique_ptr<ls::ShaftClipper> clipper(n <= 8 ? new ls::ShaftClipper(n, H) : nullptr);
    const ls_vec3l lo = ls_v3l(3 * H, 5 * H, 2 * H);
    const int triangles = n >= 8 ? 30 : 120;
    for (int i = 0; i < triangles; ++i) {
      const int kind = i % 7;
      ls_vec3l a, b, c;
      if (kind == 0) {  // small, somewhere near the voxel
        const ls_vec3l m = add(lo, r.box(-H / 4, H + H / 4));
        a = add(m, r.box(-H / 8, H / 8));
        b = add(m, r.box(-H / 8, H / 8));
        c = add(m, r.box(-H / 8, H / 8));
      } else if (kind == 1) {  // large, crossing the voxel
        a = add(lo, r.box(-2 * H, 3 * H));
        b = add(lo, r.box(-2 * H, 3 * H));
        c = add(lo, r.box(-2 * H, 3 * H));
      } else if (kind == 2) {  // vertices on patch-corner lattice points (touching is the rule)
        a = add(lo, ls_v3l(r.in(0, n) * s, r.in(0, n) * s, r.in(0, n) * s));
        b = add(lo, ls_v3l(r.in(-1, n + 1) * s, r.in(-1, n + 1) * s, r.in(-1, n + 1) * s));
        c = add(lo, ls_v3l(r.in(-1, n + 1) * s, r.in(-1, n + 1) * s, r.in(-1, n + 1) * s));
      } else if (kind == 3) {  // degenerate: a segment or a point
        a = add(lo, r.box(-H / 4, H + H / 4));
        b = i % 12 == 3 ? a : add(lo, r.box(-H / 4, H + H / 4));
        c = i % 12 == 3 ? a : add(a, ls_v3l(2 * (b.x - a.x), 2 * (b.y - a.y), 2 * (b.z - a.z)));
      } else if (kind == 4) {  // in a face plane, or parallel to one
        const int axis = (int)r.in(0, 2);
        const ls_i64 w = r.coin() ? (r.coin() ? 0 : H) : r.in(0, H);
        a = r.box(-H / 2, H + H / 2);
        b = r.box(-H / 2, H + H / 2);
        c = r.box(-H / 2, H + H / 2);
        ls_vec3l* p[3] = {&a, &b, &c};
        for (ls_vec3l* q : p) {
          if (axis == 0) q->x = w;
          if (axis == 1) q->y = w;
          if (axis == 2) q->z = w;
          *q = add(lo, *q);
        }
      } else if (kind == 5) {  // tiny (unit edges), at most a unit from a patch corner
        a = add(lo, add(ls_v3l(r.in(0, n) * s, r.in(0, n) * s, r.in(0, n) * s), r.box(-1, 1)));
        b = add(a, r.box(-1, 1));
        c = add(a, r.box(-1, 1));
      } else {  // one unit beside patch lines
        a = add(lo, ls_v3l(r.in(0, n) * s + r.in(-1, 1), r.in(0, n) * s + r.in(-1, 1), r.in(0, H)));
        b = add(a, r.box(-s, s));
        c = add(a, r.box(-s, s));
      }
      check_triangle(tally, r, n, H, clipper.get(), lo, a, b, c, n <= 5 ? 53 : 0, n >= 8 ? 97 : 1);
    }
  }
  report(tally, "opposite shafts, random kinds");
}

// The integer bounds of opposite_shafts.h at their limits: N = 24 and a
// voxel as large as the lattice allows, triangles with vertices at the
// lattice's corners 0 and 2^20 (an overflow would show as a disagreement).
TEST_CASE("opposite shafts: extreme lattice coordinates", "[shaft][opposite]") {
  Rng r(99);
  Tally tally;
  const ls_i64 M = LS_LATTICE_MAX_UNITS;
  const struct {
    int n;
    ls_i64 H;
    ls_vec3l lo;
  } configs[] = {{24, M - M % 24, ls_v3l(0, 0, 0)},
                 {24, M - M % 24, ls_v3l(M % 24, M % 24, M % 24)},
                 {23, M - M % 23, ls_v3l(0, 0, M % 23)},
                 {1, M, ls_v3l(0, 0, 0)},
                 {24, 24 * 100, ls_v3l(M - 2400, M - 2400, 0)},
                 {24, 24 * 100, ls_v3l(0, M - 2400, M - 2400)}};
  for (const auto& cfg : configs) {
    for (int i = 0; i < 20; ++i) {
      ls_vec3l t[3];
      for (ls_vec3l& p : t) {
        const int mode = (int)r.in(0, 2);
        if (mode == 0) p = ls_v3l(r.in(0, 1) * M, r.in(0, 1) * M, r.in(0, 1) * M);
        if (mode == 1) p = r.box(0, M);
        if (mode == 2) p = clamp_to_lattice(add(cfg.lo, r.box(-cfg.H / 2, cfg.H + cfg.H / 2)));
      }
      check_triangle(tally, r, cfg.n, cfg.H, nullptr, cfg.lo, t[0], t[1], t[2], 0, cfg.n > 8 ? 53 : 1);
    }
  }
  report(tally, "opposite shafts, extreme coordinates");
}
