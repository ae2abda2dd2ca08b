// Triangle-vs-shaft membership: the int64 separating-axis test
// (common/portable/shaft_predicates.h, simple and precomputed) against the CGAL exact
// clipping (reference/shaft_clipping.h, full clipping and the ShaftClipper).
// Two independent exact formulations must agree on every case.
#include <catch2/catch.hpp>

#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/portable/exact_predicates.h"
#include "common/portable/shaft_index.h"
#include "common/portable/shaft_predicates.h"
#include "reference/shaft_clipping.h"
#include "lattice_random.h"

namespace {

using ls::test::add;
ls_vec3l mul(ls_vec3l a, ls_i64 s) { return ls_v3l(a.x * s, a.y * s, a.z * s); }

std::string str(ls_vec3l p) {
  std::ostringstream o;
  o << "(" << p.x << "," << p.y << "," << p.z << ")";
  return o.str();
}

// One voxel: its shafts in every form the predicates take.
struct Voxel {
  int n;
  ls_i64 units;
  ls_vec3l lo;
  std::unique_ptr<ls::ShaftClipper> clipper;
  std::vector<ls_shaft_sat> pre;  // relative to lo

  Voxel(int n_, ls_i64 units_, ls_vec3l lo_) : n(n_), units(units_), lo(lo_) {
    clipper = std::make_unique<ls::ShaftClipper>(n, units);
    pre.resize(ls_shaft_count(n));
    for (int s = 0; s < ls_shaft_count(n); ++s) {
      ls_vec3l v[8];
      ls_shaft_vertices(s, n, units, ls_v3l(0, 0, 0), v);
      ls_shaft_sat_init(v, &pre[s]);
    }
  }
  int shafts() const { return ls_shaft_count(n); }
  void corners(int shaft, ls_vec3l out[8]) const { ls_shaft_vertices(shaft, n, units, lo, out); }
};

// Runs every formulation on a case and tallies the results per kind.
struct Harness {
  struct Tally {
    long cases = 0, hits = 0, full = 0;
  };
  std::map<std::string, Tally> kinds;
  long mismatches = 0;
  std::vector<std::string> failures;
  ls::ShaftClipStats stats;

  // Returns the common answer (the clipper's when they disagree).
  bool check(const std::string& kind, const Voxel& vx, int shaft, ls_vec3l a, ls_vec3l b, ls_vec3l c, bool full,
             int expected = -1) {
    ls_vec3l v[8];
    vx.corners(shaft, v);
    const int sat = ls_triangle_overlaps_shaft(a, b, c, v);
    ls_tri_sat t;
    ls_tri_sat_init(ls_subl(a, vx.lo), ls_subl(b, vx.lo), ls_subl(c, vx.lo), &t);
    const int pre = ls_triangle_overlaps_shaft_pre(&t, &vx.pre[shaft]);
    const int clip = vx.clipper->intersects(shaft, a, b, c, vx.lo, &stats);
    const int ref = full ? ls::triangle_intersects_shaft_clipped(a, b, c, v) : clip;
    Tally& k = kinds[kind];
    k.cases++;
    k.hits += clip;
    k.full += full;
    const bool ok = sat == pre && pre == clip && clip == ref && (expected < 0 || expected == ref);
    if (!ok) {
      ++mismatches;
      if (failures.size() < 10) {
        std::ostringstream o;
        o << kind << ": N=" << vx.n << " units=" << vx.units << " lo=" << str(vx.lo) << " shaft=" << shaft
          << " tri " << str(a) << " " << str(b) << " " << str(c) << " -> sat " << sat << " pre " << pre << " clipper "
          << clip << " full " << ref << " expected " << expected;
        failures.push_back(o.str());
      }
    }
    return clip;
  }

  void report(const char* title) const {
    std::printf("%s\n", title);
    long total = 0, hits = 0, full = 0;
    for (const auto& kv : kinds) {
      std::printf("  %-27s %8ld cases %8ld intersecting %8ld with full clipping\n", kv.first.c_str(), kv.second.cases,
                  kv.second.hits, kv.second.full);
      total += kv.second.cases;
      hits += kv.second.hits;
      full += kv.second.full;
    }
    std::printf("  %-27s %8ld cases %8ld intersecting %8ld with full clipping, %ld mismatches\n", "total", total, hits,
                full, mismatches);
    std::printf(
        "  ShaftClipper paths: %lu bbox rejects, %lu plane rejects, %lu vertex accepts, %lu triangle-plane rejects, "
        "%lu slice rejects, %lu slice accepts, %lu edge accepts, %lu edge-axis rejects, %lu CGAL clippings "
        "(%lu intersecting)\n",
        (unsigned long)stats.bbox_rejects, (unsigned long)stats.plane_rejects, (unsigned long)stats.vertex_accepts,
        (unsigned long)stats.triangle_plane_rejects, (unsigned long)stats.slice_rejects,
        (unsigned long)stats.slice_accepts, (unsigned long)stats.edge_accepts, (unsigned long)stats.edge_axis_rejects,
        (unsigned long)stats.clipped, (unsigned long)stats.clipped_hits);
    for (const auto& f : failures) std::printf("  MISMATCH %s\n", f.c_str());
  }

  // Kinds whose triangles touch the shaft by construction must all intersect
  // (checked per case by `expected`); every other kind must see both outcomes.
  void require_both_outcomes(const std::vector<std::string>& always_hit) const {
    for (const auto& kv : kinds) {
      INFO("kind " << kv.first);
      CHECK(kv.second.hits > 0);
      bool all = false;
      for (const auto& k : always_hit) all |= k == kv.first;
      if (!all) CHECK(kv.second.hits < kv.second.cases);
    }
  }
};

using Rng = ls::test::LatticeRandom;

ls_i64 gcd(ls_i64 a, ls_i64 b) { return ls_gcdl(a, b); }

// A lattice point on the segment p..q (both ends included).
ls_vec3l point_on_segment(Rng& r, ls_vec3l p, ls_vec3l q) {
  const ls_vec3l d = ls_subl(q, p);
  const ls_i64 g = gcd(gcd(d.x, d.y), d.z);
  if (g == 0) return p;
  return add(p, mul(ls_v3l(d.x / g, d.y / g, d.z / g), r.in(0, g)));
}

// A point inside the shaft (rounded convex combination of its corners), relative.
ls_vec3l point_in_shaft(Rng& r, const ls_vec3l v[8]) {
  double w[8], sum = 0;
  for (double& x : w) sum += x = std::uniform_real_distribution<double>(0, 1)(r.g);
  double p[3] = {0, 0, 0};
  for (int i = 0; i < 8; ++i) {
    p[0] += w[i] / sum * v[i].x;
    p[1] += w[i] / sum * v[i].y;
    p[2] += w[i] / sum * v[i].z;
  }
  return ls_v3l((ls_i64)std::llround(p[0]), (ls_i64)std::llround(p[1]), (ls_i64)std::llround(p[2]));
}

// All adversarial and random kinds for one voxel.
void run_kinds(Harness& h, const Voxel& vx, Rng& r, int scale) {
  const ls_i64 L = vx.units, s = L / vx.n;
  const ls_i64 q = L / 4 > 2 ? L / 4 : 2;  // typical triangle size: a quarter voxel
  const ls_i64 e = q / 2;
  const ls_vec3l lo = vx.lo;
  auto rel = [&](ls_vec3l p) { return add(p, lo); };
  auto around = [&](ls_vec3l p, ls_i64 rad) { return add(p, r.box(-rad, rad)); };
  const int S = vx.shafts();
  ls_vec3l v[8];

  for (int i = 0; i < 2 * scale; ++i) {  // random triangles of typical size near the voxel
    const int sh = (int)r.in(0, S - 1);
    const ls_vec3l c = rel(r.box(-L / 4, L + L / 4));
    h.check("random", vx, sh, around(c, e), around(c, e), around(c, e), true);
  }
  for (int i = 0; i < 2 * scale; ++i) {  // random triangles near a point of the shaft
    const int sh = (int)r.in(0, S - 1);
    vx.corners(sh, v);
    const ls_vec3l c = point_in_shaft(r, v);
    h.check("random near shaft", vx, sh, around(c, e), around(c, e), around(c, e), true);
  }
  for (int i = 0; i < 3 * scale / 2; ++i) {  // vertices on patch-corner lattice points
    const int sh = (int)r.in(0, S - 1);
    auto lat = [&] { return rel(mul(r.box(-1, vx.n + 1), s)); };
    h.check("patch corner lattice", vx, sh, lat(), lat(), lat(), true);
  }
  for (int i = 0; i < scale; ++i) {  // one vertex exactly on a shaft corner
    const int sh = (int)r.in(0, S - 1);
    vx.corners(sh, v);
    const ls_vec3l p = v[r.in(0, 7)];
    h.check("touch shaft corner", vx, sh, p, around(p, q), around(p, q), true, 1);
    const ls_vec3l p1 = add(p, r.box(-1, 1));  // or one lattice unit beside it
    h.check("near shaft corner (+-1)", vx, sh, p1, around(p1, q), around(p1, q), true);
  }
  for (int i = 0; i < scale; ++i) {  // one vertex exactly on a segment between shaft corners
    const int sh = (int)r.in(0, S - 1);
    vx.corners(sh, v);
    const ls_vec3l p = point_on_segment(r, v[r.in(0, 7)], v[r.in(0, 7)]);
    h.check("touch shaft edge", vx, sh, p, around(p, q), around(p, q), true, 1);
    const ls_vec3l p1 = add(p, r.box(-1, 1));
    h.check("near shaft edge (+-1)", vx, sh, p1, around(p1, q), around(p1, q), true);
  }
  for (int i = 0; i < scale / 2; ++i) {  // a triangle edge through a shaft corner
    const int sh = (int)r.in(0, S - 1);
    vx.corners(sh, v);
    const ls_vec3l p = v[r.in(0, 7)], d = r.box(-e / 2 - 1, e / 2 + 1);
    h.check("edge through corner", vx, sh, add(p, d), add(p, mul(d, -r.in(1, 3))), around(p, q), true, 1);
    const ls_vec3l p1 = add(p, r.box(-1, 1));
    h.check("edge near corner (+-1)", vx, sh, add(p1, d), add(p1, mul(d, -r.in(1, 3))), around(p1, q), true);
  }
  for (int i = 0; i < scale / 2; ++i) {  // the shaft corner is the triangle's centroid
    const int sh = (int)r.in(0, S - 1);
    vx.corners(sh, v);
    const ls_vec3l p = v[r.in(0, 7)], a = around(p, e), b = around(p, e);
    h.check("centroid on corner", vx, sh, a, b, ls_subl(mul(p, 3), add(a, b)), true, 1);
    const ls_vec3l p1 = add(p, r.box(-1, 1));
    h.check("centroid near corner (+-1)", vx, sh, a, b, ls_subl(mul(p1, 3), add(a, b)), true);
  }
  for (int i = 0; i < scale / 2; ++i) {  // the centroid on a shaft edge point
    const int sh = (int)r.in(0, S - 1);
    vx.corners(sh, v);
    const ls_vec3l p = point_on_segment(r, v[r.in(0, 7)], v[r.in(0, 7)]), a = around(p, e), b = around(p, e);
    h.check("centroid on edge", vx, sh, a, b, ls_subl(mul(p, 3), add(a, b)), true, 1);
    const ls_vec3l p1 = add(p, r.box(-1, 1));
    h.check("centroid near edge (+-1)", vx, sh, a, b, ls_subl(mul(p1, 3), add(a, b)), true);
  }
  for (int i = 0; i < scale; ++i) {  // in a voxel face plane or a patch grid plane
    const int sh = (int)r.in(0, S - 1), axis = (int)r.in(0, 2);
    const ls_i64 plane = r.coin() ? (r.coin() ? 0 : L) : s * r.in(0, vx.n);
    ls_vec3l t[3];
    const ls_vec3l c = r.box(-L / 4, L + L / 4);
    for (ls_vec3l& p : t) {
      p = around(c, e);
      if (r.in(0, 3) == 0) p = mul(r.box(0, vx.n), s);  // sometimes a patch corner
      if (axis == 0) p.x = plane;
      if (axis == 1) p.y = plane;
      if (axis == 2) p.z = plane;
      p = rel(p);
    }
    h.check("in face/patch plane", vx, sh, t[0], t[1], t[2], true);
  }
  for (int i = 0; i < scale; ++i) {  // degenerate: collinear, repeated, single point
    const int sh = (int)r.in(0, S - 1);
    vx.corners(sh, v);
    const int mode = (int)r.in(0, 4);
    ls_vec3l a = r.coin() ? rel(r.box(-L / 4, L + L / 4)) : point_in_shaft(r, v);
    if (r.in(0, 3) == 0) a = v[r.in(0, 7)];
    const ls_vec3l d = r.box(-e / 2 - 1, e / 2 + 1);
    if (mode == 0) h.check("degenerate collinear", vx, sh, a, add(a, mul(d, r.in(-3, 3))), add(a, d), true);
    if (mode == 1) h.check("degenerate collinear", vx, sh, add(a, mul(d, -2)), add(a, mul(d, 2)), a, true);
    if (mode == 2) h.check("degenerate repeated", vx, sh, a, a, around(a, q), true);
    if (mode == 3) h.check("degenerate repeated", vx, sh, a, around(a, q), a, true);
    if (mode == 4) h.check("degenerate point", vx, sh, a, a, a, true);
  }
  for (int i = 0; i < scale; ++i) {  // outside the voxel, touching a face, edge or corner of it
    const int sh = (int)r.in(0, S - 1), axis = (int)r.in(0, 2), side = (int)r.in(0, 1);
    vx.corners(sh, v);
    // A point of the voxel (relative): a shaft corner, a patch corner or any.
    ls_vec3l p = r.coin() ? ls_subl(v[r.in(0, 7)], lo) : (r.coin() ? mul(r.box(0, vx.n), s) : r.box(0, L));
    p.x = p.x < 0 ? 0 : (p.x > L ? L : p.x);
    p.y = p.y < 0 ? 0 : (p.y > L ? L : p.y);
    p.z = p.z < 0 ? 0 : (p.z > L ? L : p.z);
    if (axis == 0) p.x = side * L;
    if (axis == 1) p.y = side * L;
    if (axis == 2) p.z = side * L;
    ls_vec3l t[2];
    for (ls_vec3l& u : t) {
      u = around(p, q);
      ls_i64 out = r.in(r.coin() ? 0 : 1, q);  // sometimes also in the face plane
      if (axis == 0) u.x = side ? L + out : -out;
      if (axis == 1) u.y = side ? L + out : -out;
      if (axis == 2) u.z = side ? L + out : -out;
    }
    h.check("outside touching voxel", vx, sh, rel(p), rel(t[0]), rel(t[1]), true);
  }
  for (int i = 0; i < scale / 2; ++i) {  // slivers: long and thin
    const int sh = (int)r.in(0, S - 1);
    const ls_vec3l a = rel(r.box(-L / 4, L + L / 4)), b = rel(r.box(-L / 4, L + L / 4));
    const ls_i64 k = r.in(0, 16);
    ls_vec3l m = ls_v3l(a.x + (b.x - a.x) * k / 16, a.y + (b.y - a.y) * k / 16, a.z + (b.z - a.z) * k / 16);
    h.check("sliver", vx, sh, a, b, add(m, r.box(-1, 1)), true);
  }
}

}  // namespace

TEST_CASE("shaft membership: hand-checked cases", "[shaft]") {
  Harness h;
  const Voxel vx(5, 100, ls_v3l(200, 300, 400));  // patch edge 20
  auto at = [&](ls_i64 x, ls_i64 y, ls_i64 z) { return ls_v3l(200 + x, 300 + y, 400 + z); };
  ls_i32 ftb;
  // Central patches (2, 2) of the low and high x faces: the box [0,100] x [40,60] x [40,60].
  const int centre = ls_shaft_id(ls_patch_id(0, 2, 2, 5), ls_patch_id(1, 2, 2, 5), 5, &ftb);
  CHECK(h.check("hand", vx, centre, at(45, 45, 50), at(55, 45, 50), at(50, 55, 50), true, 1));   // voxel centre
  CHECK(!h.check("hand", vx, centre, at(5, 5, 5), at(10, 5, 5), at(5, 10, 5), true, 0));         // corner region
  CHECK(h.check("hand", vx, centre, at(50, 60, 60), at(50, 80, 70), at(50, 70, 80), true, 1));   // one vertex on an edge
  CHECK(!h.check("hand", vx, centre, at(50, 61, 60), at(50, 80, 70), at(50, 70, 80), true, 0));  // one unit off
  CHECK(h.check("hand", vx, centre, at(0, 40, 40), at(-5, 35, 40), at(-5, 40, 35), true, 1));    // touches a corner
  CHECK(!h.check("hand", vx, centre, at(-1, 40, 40), at(-5, 35, 40), at(-5, 40, 35), true, 0));
  CHECK(h.check("hand", vx, centre, at(50, 30, 30), at(50, 70, 30), at(50, 30, 70), true, 1));   // crosses the shaft
  CHECK(h.check("hand", vx, centre, at(30, 50, 50), at(70, 50, 50), at(50, 50, 50), true, 1));   // collinear, inside
  CHECK(h.check("hand", vx, centre, at(50, 0, 60), at(50, 100, 60), at(50, 100, 60), true, 1));  // segment on a face
  CHECK(!h.check("hand", vx, centre, at(50, 0, 61), at(50, 100, 61), at(50, 100, 61), true, 0));
  CHECK(h.check("hand", vx, centre, at(50, 50, 50), at(50, 50, 50), at(50, 50, 50), true, 1));   // a point inside
  CHECK(!h.check("hand", vx, centre, at(50, 50, 39), at(50, 50, 39), at(50, 50, 39), true, 0));  // a point outside
  // A big triangle around the shaft, crossing it: it contains the segment x = 50, y = z = 50.
  CHECK(h.check("hand", vx, centre, at(50, -100, -100), at(50, 300, -100), at(50, -100, 300), true, 1));
  // Adjacent faces sharing an edge: low x patch (0, 0) (y, z in [0, 20]) and low y
  // patch (0, 0) (z, x in [0, 20]): the wedge x, y >= 0, x + y <= 20, z in [0, 20].
  const int wedge = ls_shaft_id(ls_patch_id(0, 0, 0, 5), ls_patch_id(2, 0, 0, 5), 5, &ftb);
  CHECK(h.check("hand", vx, wedge, at(10, 10, 10), at(12, 12, 10), at(11, 12, 12), true, 1));   // touches x + y = 20
  CHECK(!h.check("hand", vx, wedge, at(10, 11, 10), at(12, 12, 10), at(11, 12, 12), true, 0));  // just outside
  CHECK(h.check("hand", vx, wedge, at(0, 0, 0), at(0, 0, 0), at(0, 0, 0), true, 1));            // the shared corner
  CHECK(h.check("hand", vx, wedge, at(5, 5, 25), at(5, 5, 21), at(5, 5, 20), true, 1));         // touches the top
  CHECK(!h.check("hand", vx, wedge, at(5, 5, 25), at(5, 5, 21), at(6, 6, 21), true, 0));
  h.report("shaft membership, hand-checked:");
  CHECK(h.mismatches == 0);
}

TEST_CASE("shaft membership: int64 separating axes agree with CGAL clipping", "[shaft]") {
  Harness h;
  Rng r(20240611);
  const ls_i64 big = 16380;
  // (N, voxel_units); voxels away from the origin so that triangles around them
  // stay on the lattice [0, 2^20].
  const int configs[][2] = {{1, (int)big}, {2, (int)big}, {5, (int)big}, {1, 3}, {2, 6}, {5, 15}};
  for (const auto& cfg : configs) {
    const ls_i64 L = cfg[1];
    const Voxel vx(cfg[0], L, ls_v3l(2 * L, 3 * L, 5 * L));
    run_kinds(h, vx, r, 3000);
  }
  // Whole line spaces: triangles of typical size against all 15 N^4 shafts of
  // a voxel (full clipping on every 97th pair), and the per-voxel routine
  // ShaftClipper::intersecting_shafts_relative against the pair-by-pair answers.
  long routine_mismatches = 0, routine_hits = 0;
  for (const int n : {5, 2}) {
    const Voxel vx(n, big, ls_v3l(7 * big, 2 * big, 4 * big));
    std::vector<uint8_t> out(vx.shafts());
    for (int t = 0; t < (n == 5 ? 100 : 400); ++t) {
      const ls_vec3l c = add(vx.lo, r.box(-big / 8, big + big / 8));
      ls_vec3l a = add(c, r.box(-big / 8, big / 8)), b = add(c, r.box(-big / 8, big / 8)),
               d = add(c, r.box(-big / 8, big / 8));
      if (t % 10 == 1) b = a;  // some degenerate ones
      if (t % 10 == 2) a = add(vx.lo, mul(r.box(0, n), big / n));  // some on patch corners
      const int hits = vx.clipper->intersecting_shafts_relative(ls_subl(a, vx.lo), ls_subl(b, vx.lo),
                                                                ls_subl(d, vx.lo), out.data());
      int count = 0;
      for (int sh = 0; sh < vx.shafts(); ++sh) {
        const bool hit = h.check("all shafts of a voxel", vx, sh, a, b, d, sh % 97 == t % 97);
        routine_mismatches += hit != (out[sh] != 0);
        count += out[sh] != 0;
      }
      routine_mismatches += count != hits;
      routine_hits += hits;
    }
  }
  std::printf("intersecting_shafts_relative: %ld intersecting pairs, %ld mismatches\n", routine_hits,
              routine_mismatches);
  CHECK(routine_mismatches == 0);
  h.report("shaft membership, agreement:");
  for (const auto& f : h.failures) FAIL_CHECK(f);
  CHECK(h.mismatches == 0);
  h.require_both_outcomes(
      {"touch shaft corner", "touch shaft edge", "edge through corner", "centroid on corner", "centroid on edge"});
}

// The int64 bound: with coordinates at 0 and 2^20 every projection stays below
// 3 * 2^61 < 2^63, so the integer results equal CGAL's.
TEST_CASE("shaft membership: extreme lattice coordinates do not overflow", "[shaft]") {
  const ls_i64 M = LS_LATTICE_MAX_UNITS;  // 2^20
  // Largest projection the separating-axis test forms, computed in 128 bits.
  auto max_projection = [](ls_vec3l a, ls_vec3l b, ls_vec3l c, const ls_vec3l v[8]) {
    __int128 worst = 0;
    const ls_vec3l tri[3] = {a, b, c};
    std::vector<ls_vec3l> axes;
    for (int i = 0; i < 8; ++i)
      for (int j = i + 1; j < 8; ++j) {
        for (int k = j + 1; k < 8; ++k) axes.push_back(ls_crossl(ls_subl(v[j], v[i]), ls_subl(v[k], v[i])));
        for (int t = 0; t < 3; ++t) axes.push_back(ls_crossl(ls_subl(tri[(t + 1) % 3], tri[t]), ls_subl(v[j], v[i])));
      }
    axes.push_back(ls_crossl(ls_subl(b, a), ls_subl(c, a)));
    for (const ls_vec3l& ax : axes) {
      for (int p = 0; p < 11; ++p) {
        const ls_vec3l x = p < 8 ? v[p] : tri[p - 8];
        __int128 d = (__int128)ax.x * x.x + (__int128)ax.y * x.y + (__int128)ax.z * x.z;
        if (d < 0) d = -d;
        if (d > worst) worst = d;
      }
    }
    return worst;
  };
  Harness h;
  Rng r(7);
  __int128 worst = 0;
  const struct {
    int n;
    ls_i64 units;
    ls_vec3l lo;
  } configs[] = {{1, M, ls_v3l(0, 0, 0)},
                 {4, M, ls_v3l(0, 0, 0)},
                 {5, M - 1, ls_v3l(0, 0, 0)},
                 {5, M - 1, ls_v3l(1, 1, 1)},
                 {5, 16380, ls_v3l(M - 16380, M - 16380, M - 16380)},
                 {2, 16380, ls_v3l(0, M - 16380, 0)}};
  for (const auto& cfg : configs) {
    const Voxel vx(cfg.n, cfg.units, cfg.lo);
    ls_vec3l v[8];
    for (int i = 0; i < 600; ++i) {
      const int sh = (int)r.in(0, vx.shafts() - 1);
      vx.corners(sh, v);
      ls_vec3l t[3];
      for (ls_vec3l& p : t) {
        const int mode = (int)r.in(0, 3);
        if (mode == 0) p = ls_v3l(r.coin() * M, r.coin() * M, r.coin() * M);  // lattice corners
        if (mode == 1) p = r.box(0, M);
        if (mode == 2) p = v[r.in(0, 7)];
        if (mode == 3) p = ls_v3l(r.coin() ? r.in(0, 2) : M - r.in(0, 2), r.in(0, M), r.coin() * M);
      }
      h.check("extreme coordinates", vx, sh, t[0], t[1], t[2], true);
      const __int128 w = max_projection(t[0], t[1], t[2], v);
      worst = w > worst ? w : worst;
    }
  }
  // The worst case the bound allows is reached by these inputs within a factor of a few.
  const __int128 bound = (__int128)3 << 61;
  std::printf("extreme coordinates: largest |axis . p| = %.3e, bound 3 * 2^61 = %.3e, 2^63 = %.3e\n", (double)worst,
              (double)bound, 9.223372036854775808e18);
  CHECK(worst <= bound);
  CHECK(worst > ((__int128)1 << 58));
  h.report("shaft membership, extreme coordinates:");
  for (const auto& f : h.failures) FAIL_CHECK(f);
  CHECK(h.mismatches == 0);
}
