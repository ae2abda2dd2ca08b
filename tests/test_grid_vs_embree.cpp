// The reference voxel grid against Embree on whole images: the primary-hit ids
// must agree on at least 99.99% of the pixels, the exact judgement of every
// differing pixel (validation/hit_judgement.h) may never prove the grid wrong,
// and where only the shadow state differs the grid's own shadow ray must be
// answered right.
#include <catch2/catch.hpp>

#include "render_comparison.h"
#include "test_inputs.h"

using namespace ls;

namespace {
void check_agreement(const std::string& scene, int size) {
  const Comparison c = compare_backends(scene, size, render_options(Backend::reference, StructureKind::grid),
                                        render_options(Backend::embree, StructureKind::grid));
  WARN(scene << " at " << size << "x" << size << ": " << c.id_differs << " of " << c.pixels
             << " pixels differ in id from Embree (" << c.ties << " ties at an edge or vertex or at the same depth, "
             << c.near_ties << " within float resolution; proven wrong: grid " << c.first_wrong << ", Embree "
             << c.second_wrong << "), " << c.shadow_differs << " differ in shadow state (" << c.shadow_ties
             << " ties; shadow ray answered wrong: grid " << c.shadow_first_wrong << ", Embree "
             << c.shadow_second_wrong << "), " << c.rgb_differs << " in colour;" << c.non_ties);
  CHECK(c.agreement() >= 0.9999);
  CHECK(c.first_wrong == 0);
  CHECK(c.ties_without_cause == 0);
  CHECK(c.shadow_first_wrong == 0);
}

// The thesis' five scenes at their full 850 x 850 (about 9 s for all five);
// a scene whose mesh is not under ../shared/scenes is skipped (tests/test_inputs.h).
void check_scene(const std::string& name, const std::string& mesh) {
  const std::string scene = checkout_scene(name, mesh);
  LS_SKIP_UNLESS(!scene.empty(), mesh << " under ../shared/scenes");
  check_agreement(scene, 850);
}

}  // namespace

TEST_CASE("grid and Embree agree on the Cornell box", "[grid][embree]") { check_agreement("cornell", 850); }
TEST_CASE("grid and Embree agree on the teapot", "[grid][embree]") { check_scene("teapot", "teapot.obj"); }
TEST_CASE("grid and Embree agree on the bunny", "[grid][embree]") { check_scene("bunny", "bun_zipper.ply"); }
TEST_CASE("grid and Embree agree on the dragon", "[grid][embree]") { check_scene("dragon", "dragon_vrip_res2.ply"); }
TEST_CASE("grid and Embree agree on the sponza", "[grid][embree]") { check_scene("sponza", "sponza_dabrovic.obj"); }

// The full Stanford dragon (871k triangles) as a bare mesh: automatic grid,
// framed camera, light at the camera.
TEST_CASE("grid and Embree agree on the full dragon", "[grid][embree]") {
  const std::string mesh = ls::test::shared_scene_file("dragon_full_draco11.ply");
  LS_SKIP_UNLESS(!mesh.empty(), "dragon_full_draco11.ply under ../shared/scenes");
  check_agreement(mesh, 850);
}
