// The exact judgement of any-hit (ao) answers (validation/any_hit_judgement.h)
// on hand-made segments against a lattice quad of two triangles: each class
// (blocked, free, touching an edge, within float resolution of an edge or of
// the segment's end) once, and the counts of judge_any_hits over them.
#include <catch2/catch.hpp>

#include "test_scenes.h"
#include "validation/any_hit_judgement.h"

using namespace ls;

namespace {

// The quad [10, 50]^2 at z = 30, split along its diagonal x = y.
TestScene quad_scene() {
  return make_test_scene({tri({10, 10, 30}, {50, 10, 30}, {50, 50, 30}), tri({10, 10, 30}, {50, 50, 30}, {10, 50, 30})},
                         2, 30);
}

// Straight up from (x, y, 10): the plane z = 30 is met at t = 20.
ls_ray up(float x, float y, float tmax) { return ls_ray{ls_v3f(x, y, 10), ls_v3f(0, 0, 1), 0.0f, tmax}; }

}  // namespace

TEST_CASE("any-hit judgement: each segment class against a quad", "[judge][rays]") {
  const TestScene s = quad_scene();
  auto truth = [&](const ls_ray& r) { return segment_truth(s.scene, *s.grid, r); };
  // Through the first triangle's interior, and short of it.
  CHECK(truth(up(40, 20, 40)) == SegmentTruth::blocked);
  CHECK(truth(up(40, 20, 10)) == SegmentTruth::free);
  // Through the shared diagonal: both triangles only on their boundary.
  CHECK(truth(up(30, 30, 40)) == SegmentTruth::touches);
  // Ending exactly on the plane, inside: a float test compares t with tmax.
  CHECK(truth(up(40, 20, 20)) == SegmentTruth::near);
  // Ending 2^-17 of the parameter short of it: still within float resolution of the end.
  CHECK(truth(up(40, 20, 20.0f - 20.0f / 131072.0f)) == SegmentTruth::free);
  CHECK(truth(up(40, 20, 20.0f - 20.0f / 1048576.0f)) == SegmentTruth::near);
  // Beside the outer edge x = 50: 1e-5 away is within float resolution, 1 is not.
  CHECK(truth(up(50.00001f, 30, 40)) == SegmentTruth::near);
  CHECK(truth(up(51, 30, 40)) == SegmentTruth::free);
  // Just inside that edge.
  CHECK(truth(up(49.99999f, 30, 40)) == SegmentTruth::near);
  // Outside the grid altogether.
  CHECK(truth(ls_ray{ls_v3f(-50, -50, -50), ls_v3f(-1, 0, 0), 0.0f, 10.0f}) == SegmentTruth::free);
  // Running inside the quad's plane, across it: a tie.
  CHECK(truth(ls_ray{ls_v3f(0, 20, 30), ls_v3f(1, 0, 0), 0.0f, 60.0f}) == SegmentTruth::touches);
}

TEST_CASE("any-hit judgement: answers unlike each other are counted per class and side", "[judge][rays]") {
  const TestScene s = quad_scene();
  const std::vector<ls_ray> rays = {up(40, 20, 40), up(40, 20, 40), up(40, 20, 10), up(30, 30, 40),
                                    up(50.00001f, 30, 40), up(51, 30, 40), up(40, 20, 40)};
  //                                   blocked        blocked        free           touches
  //                                   near           free           blocked (answers agree)
  const std::vector<uint8_t> a = {1, 0, 1, 1, 0, 0, 1};
  const std::vector<uint8_t> b = {0, 1, 0, 0, 1, 1, 1};
  const AnyHitJudgement j = judge_any_hits(s.scene, *s.grid, rays, a, b);
  CHECK(j.rays == 7);
  CHECK(j.differ == 6);
  CHECK(j.b_proven_wrong == 2);  // ray 0: b says free where the triangle blocks; ray 5: b says blocked, nothing there
  CHECK(j.a_proven_wrong == 2);  // ray 1: a says free; ray 2: a says blocked short of the quad
  CHECK(j.ties == 1);
  CHECK(j.near_ties == 1);
  CHECK(j.a_wrong_examples == std::vector<size_t>{1, 2});
  CHECK(j.b_wrong_examples == std::vector<size_t>{0, 5});
  CHECK_THROWS(judge_any_hits(s.scene, *s.grid, rays, a, {1, 0}));
}
