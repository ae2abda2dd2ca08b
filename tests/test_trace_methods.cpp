// Tests of the trace methods on sorted lists and of the accuracy metrics.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <random>

#include "common/portable/trace_methods.h"
#include "test_scenes.h"
#include "validation/flip_metric.h"
#include "validation/frame_metrics.h"

using namespace ls;

TEST_CASE("candidate counts of the trace methods", "[trace]") {
  const ls_trace_method first{LS_TRACE_FIRST_CANDIDATE, 2, 1, 0}, nk{LS_TRACE_FIRST_NK, 3, 2, 0},
      all{LS_TRACE_CLOSEST, 2, 1, 0};
  CHECK(ls_candidates_to_test(first, 0) == 0);
  CHECK(ls_candidates_to_test(first, 7) == 1);
  CHECK(ls_candidates_to_test(nk, 1) == 1);   // at least min_candidates, at most n
  CHECK(ls_candidates_to_test(nk, 4) == 2);   // 4 / 3 = 1, raised to 2
  CHECK(ls_candidates_to_test(nk, 12) == 4);  // 12 / 3
  CHECK(ls_candidates_to_test(all, 12) == 12);
}

namespace {
TestScene sorted_test_scene() {
  TestScene s = make_test_scene(random_lattice_triangles(31, 40, 120), 2, 60, 2);
  s.build_line_space();
  return s;
}
}  // namespace

TEST_CASE("closest hit on every sort equals the unsorted line space, and first-hit hits only real triangles",
          "[trace][sort]") {
  const TestScene s = sorted_test_scene();
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> pos(-60.0f, 180.0f);
  std::vector<ls_ray> rays;
  for (int i = 0; i < 4000; ++i) {
    const ls_vec3f o = ls_v3f(pos(rng), pos(rng), pos(rng)), t = ls_v3f(pos(rng), pos(rng), pos(rng));
    rays.push_back(ls_ray{o, ls_sub(t, o), 0.0f, LS_FLOAT_INF});
  }
  for (SortMethod m : {SortMethod::intersection, SortMethod::projection, SortMethod::mean_projection}) {
    const SortedLineSpace sorted = sort_line_space(s.scene, *s.line_space, m);
    const LineSpaceTracer closest(s.scene, *s.grid, *s.line_space, &sorted, {LS_TRACE_CLOSEST, 2, 1, 0});
    const LineSpaceTracer first_hit(s.scene, *s.grid, *s.line_space, &sorted, {LS_TRACE_FIRST_HIT, 2, 1, 0});
    size_t differ = 0, hits = 0;
    for (const ls_ray& r : rays) {
      TraceCounters c;
      const Hit exact = s.trace_line_space(r);
      const Hit h = closest.closest_hit(r, c);
      differ += h.primitive != exact.primitive || h.t != exact.t;
      const Hit f = first_hit.closest_hit(r, c);
      if (f.found()) {
        // The primitive first-hit returns is really hit by the ray, at that t.
        ++hits;
        const ls_vec3f* p = &s.scene.triangle_vertices[3 * static_cast<size_t>(f.primitive)];
        float t;
        CHECK(ls_intersect_triangle(r, ls_make_shear(r.d), p[0], p[1], p[2], &t) == 1);
        CHECK(t == f.t);
      }
    }
    INFO("sort " << sort_method_name(m));
    CHECK(differ == 0);
    CHECK(hits > 100);
  }
}

namespace {
Frame tiny_frame(std::vector<uint32_t> ids, std::vector<float> depth, std::vector<uint32_t> lit,
                 std::vector<uint8_t> gray) {
  Frame f;
  f.width = 2;
  f.height = 2;
  f.ids = ids;
  f.depth = depth;
  f.lit_lights = lit;
  for (uint8_t g : gray) f.rgb.insert(f.rgb.end(), {g, g, g});
  return f;
}
}  // namespace

TEST_CASE("accuracy metrics on a tiny frame with a known answer", "[trace][accuracy]") {
  const float inf = LS_FLOAT_INF;
  // Truth: pixel 0 hits 5, pixel 1 hits 6, pixel 2 misses, pixel 3 hits 7 (lit by light 0).
  const Frame truth = tiny_frame({5, 6, LS_NO_HIT, 7}, {1.0f, 2.0f, inf, 4.0f}, {0, 0, 0, 1}, {100, 100, 0, 200});
  // Method: pixel 0 right, pixel 1 a hole, pixel 2 a false hit, pixel 3 right id but
  // shadowed and 10% too far.
  const Frame method = tiny_frame({5, LS_NO_HIT, 9, 7}, {1.0f, inf, 3.0f, 4.4f}, {0, 0, 0, 0}, {100, 0, 50, 200});
  const FrameError e = frame_error(method, truth);
  CHECK(e.pixels == 4);
  CHECK(e.wrong_id == 2);
  CHECK(e.holes == 1);
  CHECK(e.false_hits == 1);
  CHECK(e.shadow_wrong == 1);
  CHECK(e.pct(e.wrong_id) == Approx(50.0));
  // Depth error over the 2 pixels both hit: (0 + 0.1) / 2.
  CHECK(e.depth_rel_err == Approx(0.05));
  // RMSE over all channels: sqrt((100^2 + 50^2) * 3 / 12) / 255.
  CHECK(e.rmse == Approx(std::sqrt((100.0 * 100 + 50.0 * 50) / 4.0) / 255.0).epsilon(1e-4));
  const FrameError same = frame_error(truth, truth);
  CHECK(same.wrong_id == 0);
  CHECK(same.rmse == 0.0);
}

#include "app/measure/accuracy.h"
#include "common/scene_input/scene_loader.h"
#include "gpu/opencl_context.h"
#include "test_inputs.h"

TEST_CASE("accuracy rows of the OpenCL backend equal the reference's", "[accuracy][opencl]") {
  LS_SKIP_UNLESS(!list_opencl_devices().empty(), "an OpenCL platform and device");
  Scene scene = load_scene("cornell");
  scene.width = scene.height = 48;
  AccuracyOptions options;
  options.line_space = LineSpaceRule::all_voxels();  // the thesis' rule: the approximate methods work in every voxel
  options.frames = 1;
  const nlohmann::json reference = run_accuracy(scene, options);
  options.backend = Backend::opencl;
  const nlohmann::json opencl = run_accuracy(scene, options);
  REQUIRE(reference["rows"].size() == 22);
  REQUIRE(opencl["rows"].size() == reference["rows"].size());
  for (size_t i = 0; i < reference["rows"].size(); ++i) {
    const auto &r = reference["rows"][i], &o = opencl["rows"][i];
    INFO(r["name"]);
    for (const char* key : {"wrong_id_pct", "hole_pct", "false_hit_pct", "shadow_wrong_pct", "depth_rel_err", "rmse",
                            "triangle_tests_per_ray", "ids_ties", "ids_near_ties", "ids_proven_wrong", "flip"})
      CHECK(r[key] == o[key]);
  }
  for (size_t i = 0; i < reference["builds"].size(); ++i)
    CHECK(reference["builds"][i]["bytes"] == opencl["builds"][i]["bytes"]);
}

namespace {
// The accuracy rows of the Cornell box at 48 x 48, one frame each.
nlohmann::json small_cornell_accuracy() {
  Scene scene = load_scene("cornell");
  scene.width = scene.height = 48;
  AccuracyOptions options;
  options.line_space = LineSpaceRule::all_voxels();  // the thesis' rule: the approximate methods work in every voxel
  options.frames = 1;
  return run_accuracy(scene, options);
}
bool is_exact_row(const nlohmann::json& r) {
  return r["structure"] != "linespace" || r["trace"] == "closest" || r["trace"] == "exact-early-out";
}
}  // namespace

TEST_CASE("accuracy rows: exact judgement of wrong ids", "[accuracy]") {
  const nlohmann::json result = small_cornell_accuracy();
  REQUIRE(result["rows"].size() == 22);
  bool approximate_proven_seen = false;
  for (const auto& r : result["rows"]) {
    INFO(r["name"]);
    const double pixels = 48.0 * 48.0;
    const double wrong = std::round(r["wrong_id_pct"].get<double>() * pixels / 100.0);
    // Every wrong id is judged: a tie, a near tie, or proven wrong (on one side or both).
    const double judged = r["ids_ties"].get<double>() + r["ids_near_ties"].get<double>() +
                          r["ids_proven_wrong"].get<double>() + r["ids_truth_proven_wrong"].get<double>();
    CHECK(r["ids_proven_wrong"].get<double>() <= wrong);
    CHECK(judged >= wrong);
    if (is_exact_row(r))
      CHECK(r["ids_proven_wrong"] == 0);
    else
      approximate_proven_seen |= r["ids_proven_wrong"].get<double>() > 0;
  }
  CHECK(approximate_proven_seen);
  // The exact early-out's frame is closest's: the same wrong ids against Embree (ties).
  const nlohmann::json* early = nullptr;
  const nlohmann::json* unsorted = nullptr;
  for (const auto& r : result["rows"]) {
    if (r["trace"] == "exact-early-out") early = &r;
    if (r["structure"] == "linespace" && r["sort"] == "none") unsorted = &r;
  }
  REQUIRE(early);
  REQUIRE(unsorted);
  CHECK((*early)["wrong_id_pct"] == (*unsorted)["wrong_id_pct"]);
  CHECK((*early)["triangle_tests_per_ray"].get<double>() <= (*unsorted)["triangle_tests_per_ray"].get<double>());
}

TEST_CASE("accuracy rows: FLIP is 0 for exact methods and positive where ids are wrong", "[accuracy]") {
  // FLIP is in build/venv, made by build.sh (tests/test_inputs.h: skipped without it, failed under CI).
  LS_SKIP_UNLESS(flip_available(), "NVIDIA FLIP at " << flip_program() << " (bash build.sh installs it)");
  const nlohmann::json result = small_cornell_accuracy();
  REQUIRE(result["rows"].size() == 22);
  bool approximate_flip_seen = false;
  for (const auto& r : result["rows"]) {
    INFO(r["name"]);
    if (is_exact_row(r))
      CHECK(r["flip"] == 0.0);
    else if (r["wrong_id_pct"].get<double>() > 0)
      approximate_flip_seen |= r["flip"].get<double>() > 0;
  }
  CHECK(approximate_flip_seen);
}

TEST_CASE("accuracy runs without FLIP and leaves its column empty", "[accuracy]") {
  const char* before = std::getenv("LINESPACE_FLIP");
  const std::string saved = before ? before : "";
  ::setenv("LINESPACE_FLIP", "/nonexistent/flip", 1);
  Scene scene = load_scene("cornell");
  scene.width = scene.height = 16;
  AccuracyOptions options;
  options.frames = 1;
  const nlohmann::json result = run_accuracy(scene, options);
  if (before) ::setenv("LINESPACE_FLIP", saved.c_str(), 1);
  else ::unsetenv("LINESPACE_FLIP");
  REQUIRE(result["rows"].size() == 22);
  for (const auto& r : result["rows"]) CHECK(r["flip"].is_null());
}

TEST_CASE("accuracy --rays: every row answers the ao and bounce rays, the approximate ones with errors",
          "[accuracy][rays]") {
  Scene scene = load_scene("cornell");
  scene.width = scene.height = 32;
  AccuracyOptions options;
  options.frames = 1;
  options.line_space = LineSpaceRule::all_voxels();
  options.rays = {RayKind::ao, RayKind::bounce};
  const nlohmann::json result = run_accuracy(scene, options);
  REQUIRE(result["rows"].size() == 22);
  bool approximate_errors = false;
  for (const auto& r : result["rows"]) {
    INFO(r["name"]);
    for (const char* kind : {"ao", "bounce"}) {
      REQUIRE(r["secondary"].contains(kind));
      const auto& s = r["secondary"][kind];
      CHECK(s["ray_kind"] == kind);
      CHECK(s["rays"].get<uint64_t>() > 0);
      // Every answer unlike Embree's is judged exactly (closest hits as the
      // frame's pixels, blocked-or-not against every triangle near the
      // segment); an exact method is never proven wrong, and what differs is
      // a tie or a near tie, one by one.
      REQUIRE(s.contains("proven_wrong"));
      CHECK(s["judged"] == s["differ_from_embree"]);
      // An ao answer is blocked or free, so at most one side of a ray is wrong: the classes add up.
      if (kind == std::string("ao"))
        CHECK(s["judged"].get<uint64_t>() == s["ties"].get<uint64_t>() + s["near_ties"].get<uint64_t>() +
                                                 s["proven_wrong"].get<uint64_t>() +
                                                 s["truth_proven_wrong"].get<uint64_t>());
      if (is_exact_row(r)) {
        CHECK(s["proven_wrong"] == 0);
      } else {
        approximate_errors |= s["proven_wrong"].get<uint64_t>() > 0;
      }
    }
  }
  CHECK(approximate_errors);
}
