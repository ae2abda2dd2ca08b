// The line space of every stress case (validation/stress_cases.h: the stiff
// and extreme scenes of issue 6), built by the reference, shaft by shaft
// against the plain exact decision: each shaft's candidate list must be
// exactly the voxel's candidates that the simple int64 separating-axis test
// (ls_triangle_overlaps_shaft, all 28 segments of the shaft; checked against
// CGAL in test_shaft_membership.cpp) finds in the shaft, and on a sample of
// the pairs CGAL's full clipping must agree. So the build's shortcuts (the
// block walk, the line inference, the opposite faces' rows, the slice test,
// the table of the patch lattice) change no shaft on these cases (issue 23).
// OpenCL's buffers equal the reference's on the same cases (test_stress.cpp).
//
// The reduced cases run with the suite; the full-size ones on request:
//   build/linespace_tests "[stress-membership-full]"
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "common/portable/shaft_index.h"
#include "common/portable/shaft_predicates.h"
#include "reference/linespace_build.h"
#include "reference/shaft_clipping.h"
#include "reference/voxelize.h"
#include "validation/stress_cases.h"

namespace {

struct MembershipCounts {
  uint64_t pairs = 0, members = 0, cgal_checked = 0, mismatches = 0;
};

// Every (candidate, shaft) pair of every line space of the case against the plain
// decision; CGAL on every `cgal_every`-th pair.
void check_case(const ls::StressCase& stress_case, uint64_t cgal_every, MembershipCounts& total) {
  const ls::GridScene& scene = stress_case.grid_scene;
  const ls::VoxelGridBuffers grid = ls::voxelize(scene);
  const ls::LineSpaceBuffers built = ls::build_line_space(scene, grid);
  const ls_grid& g = scene.grid;
  const int n = g.patches;
  MembershipCounts counts;
  std::vector<uint32_t> expected;
  for (int z = 0; z < g.res[2]; ++z)
    for (int y = 0; y < g.res[1]; ++y)
      for (int x = 0; x < g.res[0]; ++x) {
        const uint32_t v = static_cast<uint32_t>(ls_voxel_index(g, x, y, z));
        if (!built.has_line_space(v)) continue;
        const ls_vec3l lo = ls_voxel_lo(g, x, y, z);
        for (int32_t s = 0; s < built.shafts_per_voxel; ++s) {
          // The voxel's candidates in the shaft, by the plain decision.
          ls_vec3l corners[8];
          ls_shaft_vertices(s, n, g.voxel_units, lo, corners);
          expected.clear();
          for (uint32_t i = grid.begin(v); i < grid.end(v); ++i) {
            const uint32_t t = grid.voxelCandList[i];
            ls_vec3l a, b, c;
            scene.lattice_triangle(t, a, b, c);
            const bool in = ls_triangle_overlaps_shaft(a, b, c, corners) != 0;
            if (cgal_every > 0 && counts.pairs % cgal_every == 0) {
              ++counts.cgal_checked;
              if (ls::triangle_intersects_shaft_clipped(a, b, c, corners) != in) ++counts.mismatches;
            }
            ++counts.pairs;
            if (in) expected.push_back(t);
          }
          // The built list: the same triangles in the same (ascending) order.
          uint32_t begin, end;
          built.shaft_range(v, s, begin, end);
          const bool same = end - begin == expected.size() &&
                            std::equal(expected.begin(), expected.end(), built.lsCandList.begin() + begin);
          if (!same) {
            if (counts.mismatches < 3)
              std::printf("MISMATCH %s: voxel (%d, %d, %d) shaft %d: built %u candidates, plain decision %zu\n",
                          stress_case.name.c_str(), x, y, z, s, end - begin, expected.size());
            ++counts.mismatches;
          }
          counts.members += expected.size();
        }
      }
  INFO(stress_case.name << ": " << counts.pairs << " pairs, " << counts.members << " in their shaft, " << counts.cgal_checked
              << " also clipped by CGAL");
  CHECK(counts.mismatches == 0);
  total.pairs += counts.pairs;
  total.members += counts.members;
  total.cgal_checked += counts.cgal_checked;
  total.mismatches += counts.mismatches;
}

void check_all_cases(ls::StressSize size, uint64_t cgal_every) {
  const std::vector<ls::StressCase> cases = ls::make_stress_cases(size);
  REQUIRE(cases.size() >= 35);
  MembershipCounts total;
  for (const ls::StressCase& stress_case : cases) check_case(stress_case, cgal_every, total);
  std::printf("stress membership: %zu cases, %llu pairs, %llu in their shaft, %llu also clipped by CGAL, %llu mismatches\n",
              cases.size(), static_cast<unsigned long long>(total.pairs), static_cast<unsigned long long>(total.members),
              static_cast<unsigned long long>(total.cgal_checked), static_cast<unsigned long long>(total.mismatches));
  // Both answers must occur, or the comparison proves nothing.
  CHECK(total.members > 0);
  CHECK(total.members < total.pairs);
  CHECK(total.cgal_checked > 0);
}

}  // namespace

TEST_CASE("stress cases: every shaft's list is the plain exact decision's", "[stress-membership][shaft]") {
  check_all_cases(ls::StressSize::small, 101);
}

TEST_CASE("stress cases, full size: every shaft's list is the plain exact decision's", "[.][stress-membership-full]") {
  check_all_cases(ls::StressSize::full, 1009);
}
