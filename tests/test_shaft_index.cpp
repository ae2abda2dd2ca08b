// The shaft numbering of common/portable/shaft_index.h, enumerated completely.
#include <catch2/catch.hpp>

#include <vector>

#include "common/portable/shaft_index.h"

TEST_CASE("face pair index: the 15 unordered face pairs in lexicographic order", "[shaft]") {
  int expected = 0;
  for (int fa = 0; fa < 6; ++fa) {
    CHECK(ls_face_pair_index(fa, fa) == -1);
    for (int fb = fa + 1; fb < 6; ++fb) {
      CHECK(ls_face_pair_index(fa, fb) == expected);
      CHECK(ls_face_pair_index(fb, fa) == expected);
      ls_i32 ra = -1, rb = -1;
      ls_face_pair_faces(expected, &ra, &rb);
      CHECK(ra == fa);
      CHECK(rb == fb);
      ++expected;
    }
  }
  CHECK(expected == LS_FACE_PAIRS);
}

TEST_CASE("shaft id <-> patch pair is a bijection for N = 1..6", "[shaft]") {
  for (int n = 1; n <= 6; ++n) {
    INFO("N = " << n);
    const int nn = n * n, count = ls_shaft_count(n);
    REQUIRE(count == 15 * nn * nn);
    REQUIRE(ls_patch_count(n) == 6 * nn);
    // Every id -> two patches on different faces (front on the lower face) -> the same id.
    int bad = 0;
    for (int s = 0; s < count; ++s) {
      ls_i32 pa = -1, pb = -1;
      ls_shaft_patches(s, n, &pa, &pb);
      const int fa = ls_patch_face(pa, n), fb = ls_patch_face(pb, n);
      bool ok = pa >= 0 && pa < 6 * nn && pb >= 0 && pb < 6 * nn && fa < fb;
      ls_i32 ftb = -1;
      ok = ok && ls_shaft_id(pa, pb, n, &ftb) == s && ftb == 1;
      ok = ok && ls_shaft_id(pb, pa, n, &ftb) == s && ftb == 0;
      ok = ok && s / (nn * nn) == ls_face_pair_index(fa, fb);
      ok = ok && s % (nn * nn) == ls_patch_local(pa, n) * nn + ls_patch_local(pb, n);
      bad += !ok;
    }
    CHECK(bad == 0);
    // Every unordered pair of patches on different faces has exactly one id;
    // pairs on the same face have none.
    std::vector<int> seen(count, 0);
    int pairs = 0, same_face_ok = 0, same_face = 0;
    for (int p = 0; p < 6 * nn; ++p) {
      for (int q = p + 1; q < 6 * nn; ++q) {
        ls_i32 ftb = -1;
        const int id = ls_shaft_id(p, q, n, &ftb);
        if (ls_patch_face(p, n) == ls_patch_face(q, n)) {
          ++same_face;
          same_face_ok += id == -1 && ftb == 0;
          continue;
        }
        ++pairs;
        REQUIRE(id >= 0);
        REQUIRE(id < count);
        seen[id]++;
        // p < q means face(p) < face(q): (p, q) is front to back.
        CHECK(ftb == 1);
        ls_i32 pa, pb;
        ls_shaft_patches(id, n, &pa, &pb);
        CHECK(pa == p);
        CHECK(pb == q);
      }
    }
    CHECK(pairs == count);
    CHECK(same_face_ok == same_face);
    int once = 0;
    for (int s = 0; s < count; ++s) once += seen[s] == 1;
    CHECK(once == count);
  }
}

TEST_CASE("patch and shaft corners", "[shaft]") {
  // Hand-checked: N = 5, 100 units (patch edge 20), face 3 = high y face,
  // u = z (i), v = x (j); patch (i = 1, j = 2).
  ls_vec3l c[4];
  ls_patch_vertices(ls_patch_id(3, 1, 2, 5), 5, 100, ls_v3l(1000, 2000, 3000), c);
  CHECK((c[0].x == 1040 && c[0].y == 2100 && c[0].z == 3020));
  CHECK((c[1].x == 1040 && c[1].y == 2100 && c[1].z == 3040));
  CHECK((c[2].x == 1060 && c[2].y == 2100 && c[2].z == 3040));
  CHECK((c[3].x == 1060 && c[3].y == 2100 && c[3].z == 3020));

  for (int n = 1; n <= 6; ++n) {
    const ls_i64 units = 12 * n, s = units / n;
    const ls_vec3l lo = ls_v3l(7 * units, 3 * units, 11 * units);
    int bad = 0;
    // Each patch: a square of side s on its face plane, at its (i, j) cell, cyclic order.
    for (int p = 0; p < ls_patch_count(n); ++p) {
      ls_vec3l v[4];
      ls_patch_vertices(p, n, units, lo, v);
      const int face = ls_patch_face(p, n), axis = ls_face_axis(face), side = ls_face_side(face);
      const int i = ls_patch_local(p, n) % n, j = ls_patch_local(p, n) / n;
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      const ls_i64 du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
      for (int k = 0; k < 4; ++k) {
        bad += ls_compl(v[k], axis) != ls_compl(lo, axis) + side * units;
        bad += ls_compl(v[k], u) != ls_compl(lo, u) + (i + du[k]) * s;
        bad += ls_compl(v[k], w) != ls_compl(lo, w) + (j + dv[k]) * s;
      }
    }
    // Each shaft: the corners of patch a, then those of patch b.
    for (int sh = 0; sh < ls_shaft_count(n); ++sh) {
      ls_vec3l v[8], va[4], vb[4];
      ls_shaft_vertices(sh, n, units, lo, v);
      ls_i32 pa, pb;
      ls_shaft_patches(sh, n, &pa, &pb);
      ls_patch_vertices(pa, n, units, lo, va);
      ls_patch_vertices(pb, n, units, lo, vb);
      for (int k = 0; k < 4; ++k) {
        bad += !(v[k].x == va[k].x && v[k].y == va[k].y && v[k].z == va[k].z);
        bad += !(v[k + 4].x == vb[k].x && v[k + 4].y == vb[k].y && v[k + 4].z == vb[k].z);
      }
    }
    INFO("N = " << n);
    CHECK(bad == 0);
  }
}
