// lattice_random.h: seeded random lattice integers and points for the tests of
// the exact predicates (shaft membership, blocks, opposite faces' rows).
#ifndef LINESPACE_TESTS_LATTICE_RANDOM_H
#define LINESPACE_TESTS_LATTICE_RANDOM_H

#include <cstdint>
#include <random>

#include "common/portable/portable.h"

namespace ls::test {

struct LatticeRandom {
  std::mt19937_64 g;
  explicit LatticeRandom(uint64_t seed) : g(seed) {}
  // An integer of [lo, hi], a point of [lo, hi]^3, a fair coin.
  ls_i64 in(ls_i64 lo, ls_i64 hi) { return std::uniform_int_distribution<ls_i64>(lo, hi)(g); }
  ls_vec3l box(ls_i64 lo, ls_i64 hi) { return ls_v3l(in(lo, hi), in(lo, hi), in(lo, hi)); }
  bool coin() { return in(0, 1) == 1; }
};

// a + b.
inline ls_vec3l add(ls_vec3l a, ls_vec3l b) { return ls_v3l(a.x + b.x, a.y + b.y, a.z + b.z); }

}  // namespace ls::test

#endif
