// The reference voxel grid against Embree on whole images: the primary-hit ids
// must agree on at least 99.99% of the pixels, and every difference must be a
// ray through an edge or vertex (a tie between two triangles at the same depth,
// or a ray the exact check puts on a hit triangle's boundary).
#include <catch2/catch.hpp>

#include "render_comparison.h"

using namespace ls;

namespace {
void check_agreement(const std::string& scene, int size) {
  const Comparison c = compare_backends(scene, size, RenderOptions{"reference", "grid"}, RenderOptions{"embree", "grid"});
  WARN(scene << " at " << size << "x" << size << ": " << c.id_differs << " of " << c.pixels
             << " pixels differ in id from Embree (" << c.tie_differs << " ties at the same depth, " << c.edge_differs
             << " through a triangle's edge or vertex by the exact check; exact check: grid wrong on " << c.first_wrong
             << ", Embree wrong on " << c.second_wrong << "), "
             << c.shadow_differs << " differ in shadow state, " << c.rgb_differs << " in colour;" << c.non_ties);
  CHECK(c.agreement() >= 0.9999);
  CHECK(c.explained == c.id_differs);
  CHECK(c.first_wrong == 0);
}
}  // namespace

TEST_CASE("grid and Embree agree on the Cornell box", "[grid][embree]") { check_agreement("cornell", 850); }

TEST_CASE("grid and Embree agree on the teapot", "[grid][embree]") {
  const std::string scene = checkout_scene("teapot", "teapot.obj");
  if (scene.empty()) {
    WARN("teapot.obj not found under ../shared/scenes: skipped");
    return;
  }
  check_agreement(scene, 400);
}
