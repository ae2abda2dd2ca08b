// `linespace compare A.ids B.ids --judge SCENE`: each class of differing pixel
// (tie, A proven wrong, B proven wrong, both) planted into a rendered id map,
// where the test proves by its own arithmetic which answer is wrong, and the
// command must count and locate exactly those pixels.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "app/measure/scene_rays.h"
#include "common/outputs/output_files.h"
#include "cli_runner.h"
#include "validation/exact_ray_check.h"

namespace {

namespace fs = std::filesystem;

// The binary's exit status, its stderr in `err` (cli_runner.h).
int run_linespace(const std::string& arguments, std::string& err) {
  const ls::test::CliResult r = ls::test::run_linespace(arguments);
  err = r.err;
  return r.status;
}

using V = std::array<double, 3>;
V vec(ls_vec3f p) { return {p.x, p.y, p.z}; }
V sub(V a, V b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V cross(V a, V b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double dot(V a, V b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(V a) { return std::sqrt(dot(a, a)); }

// Proof that the ray's line misses triangle v: a plane containing the line
// (spanned by the ray direction and a triangle edge) has all three corners
// strictly on one side, by a margin far above double rounding.
bool line_misses(const ls_ray& r, const ls_vec3f* v) {
  const V o = vec(r.o), d = vec(r.d);
  for (int e = 0; e < 3; ++e) {
    const V n = cross(d, sub(vec(v[(e + 1) % 3]), vec(v[e])));
    if (norm(n) == 0) continue;
    double lo = 1e300, hi = -1e300;
    for (int i = 0; i < 3; ++i) {
      const double s = dot(n, sub(vec(v[i]), o)) / norm(n);
      lo = std::min(lo, s), hi = std::max(hi, s);
    }
    if (lo > 1e-3 || hi < -1e-3) return true;  // lattice units: corners are integers up to 2^20
  }
  return false;
}

// Proof that the ray meets triangle v well inside: the point where it meets
// the plane, ahead of the origin, has every barycentric coordinate above 1%.
bool ray_meets_interior(const ls_ray& r, const ls_vec3f* v) {
  const V o = vec(r.o), d = vec(r.d), a = vec(v[0]), b = vec(v[1]), c = vec(v[2]);
  const V n = cross(sub(b, a), sub(c, a));
  if (dot(n, d) == 0) return false;
  const double t = dot(n, sub(a, o)) / dot(n, d);
  if (t <= 0) return false;
  const V q = {o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]};
  const double area = dot(n, n);
  const V corners[3] = {a, b, c};
  for (int i = 0; i < 3; ++i)
    if (dot(n, cross(sub(corners[(i + 1) % 3], q), sub(corners[(i + 2) % 3], q))) / area < 0.01) return false;
  return true;
}

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(std::ifstream(p)); }

}  // namespace

TEST_CASE("compare --judge counts and locates planted ties and proven-wrong pixels", "[cli][judge]") {
  // A square of two triangles split along a diagonal, seen head-on, with
  // background around it. Odd sizes put pixel centres on the image's centre
  // lines, so some rays meet the diagonal exactly.
  const fs::path dir = ls::test::cli_scratch() / "judge";
  fs::create_directories(dir);
  std::ofstream(dir / "square.obj") << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 4\nf 2 3 4\n";
  std::ofstream(dir / "square.json")
      << R"({"mesh": "square.obj", "camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "fov_y": 40}, "size": [33, 25]})";
  const std::string scene = (dir / "square.json").string();
  std::string err;
  REQUIRE(run_linespace("render " + scene + " -o " + (dir / "sq.png").string() + " --ids " + (dir / "sq.ids").string(), err) == 0);
  const std::vector<uint32_t> ids = ls::read_ids((dir / "sq.ids").string());
  const ls::SceneRays s = ls::load_scene_rays(scene, {}, ls::LineSpaceRule{});
  REQUIRE(ids.size() == 33u * 25u);
  REQUIRE(s.rays.size() == ids.size());
  const ls_vec3f* tri[2] = {&s.grid_scene.triangle_vertices[0], &s.grid_scene.triangle_vertices[3]};

  // Find one pixel of each kind, proving each claim here.
  size_t tie = SIZE_MAX, a_wrong = SIZE_MAX, b_wrong = SIZE_MAX, both = SIZE_MAX;
  uint32_t tie_other = 0, a_claim = 0;
  for (size_t p = 0; p < ids.size(); ++p) {
    const ls_ray& r = s.rays[p];
    if (ids[p] == LS_NO_HIT) {
      if (both == SIZE_MAX && line_misses(r, tri[0]) && line_misses(r, tri[1])) both = p;
      continue;
    }
    const uint32_t other = 1 - ids[p];
    if (tie == SIZE_MAX && ls::exact_ray_triangle(r, tri[ids[p]][0], tri[ids[p]][1], tri[ids[p]][2]) == ls::ExactVerdict::boundary &&
        ls::exact_ray_triangle(r, tri[other][0], tri[other][1], tri[other][2]) == ls::ExactVerdict::boundary)
      tie = p, tie_other = other;
    else if (a_wrong == SIZE_MAX && line_misses(r, tri[other]) && ray_meets_interior(r, tri[ids[p]]))
      a_wrong = p, a_claim = other;
    else if (a_wrong != SIZE_MAX && b_wrong == SIZE_MAX && ray_meets_interior(r, tri[ids[p]]))
      b_wrong = p;
  }
  REQUIRE(tie != SIZE_MAX);
  REQUIRE(a_wrong != SIZE_MAX);
  REQUIRE(b_wrong != SIZE_MAX);
  REQUIRE(both != SIZE_MAX);

  // A claims a triangle its ray misses at a_wrong; B a miss where the ray meets
  // a triangle's interior at b_wrong; at `both` each claims a triangle the ray
  // misses; at `tie` B takes the other triangle of the shared diagonal.
  std::vector<uint32_t> a = ids, b = ids;
  a[a_wrong] = a_claim;
  b[b_wrong] = LS_NO_HIT;
  a[both] = 0, b[both] = 1;
  b[tie] = tie_other;
  ls::write_ids((dir / "a.ids").string(), a);
  ls::write_ids((dir / "b.ids").string(), b);
  const std::string pair = (dir / "a.ids").string() + " " + (dir / "b.ids").string();
  const fs::path json = dir / "judge.json";
  REQUIRE(run_linespace("compare " + pair + " --judge " + scene + " --json " + json.string(), err) == 0);
  const nlohmann::json j = read_json(json);
  auto at = [](size_t p) { return nlohmann::json::array({p % 33, p / 33}); };
  CHECK(j["pixels"] == 33 * 25);
  CHECK(j["differ"] == 4);
  CHECK(j["ties"] == 1);
  CHECK(j["near_ties"] == 0);
  CHECK(j["a_proven_wrong"] == 2);
  CHECK(j["b_proven_wrong"] == 2);
  CHECK(j["both_proven_wrong"] == 1);
  CHECK(j["examples"]["ties"] == nlohmann::json::array({at(tie)}));
  CHECK(j["examples"]["near_ties"] == nlohmann::json::array());
  CHECK(j["examples"]["a_proven_wrong"] == nlohmann::json::array({at(std::min(a_wrong, both)), at(std::max(a_wrong, both))}));
  CHECK(j["examples"]["b_proven_wrong"] == nlohmann::json::array({at(std::min(b_wrong, both)), at(std::max(b_wrong, both))}));
  CHECK(j["scene"] == "square");
  CHECK(j["size"] == nlohmann::json::array({33, 25}));

  // The same maps at a size they were not rendered at, options without
  // --judge, and an unreadable map: one line, status 1, no JSON.
  fs::remove(json);
  for (const std::string& bad : {"compare " + pair + " --judge " + scene + " --size 31x25",
                                 "compare " + pair + " --size 33x25",
                                 "compare " + (dir / "a.ids").string() + " " + (dir / "none.ids").string() + " --judge " + scene}) {
    INFO(bad);
    CHECK(run_linespace(bad + " --json " + json.string(), err) == 1);
    // One error line (after the "auto settings:" line of the loaded mesh, if any).
    const size_t auto_line = err.rfind("auto settings:", 0) == 0 ? err.find('\n') + 1 : 0;
    CHECK(std::count(err.begin() + auto_line, err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(json));
  }
  // Every option that only --judge reads is refused without it, by name.
  for (const char* option : {"--size 33x25", "--grid 4", "--patches 2", "--camera c.json", "--no-shadows",
                                    "--line-space all"}) {
    INFO(option);
    CHECK(run_linespace("compare " + pair + " " + std::string(option), err) == 1);
    CHECK(std::count(err.begin(), err.end(), '\n') == 1);
    CHECK_THAT(err, Catch::Matchers::Contains("need --judge SCENE"));
  }
  // With --judge, --line-space names the rule the maps were rendered with.
  CHECK(run_linespace("compare " + pair + " --judge " + scene + " --line-space all", err) == 0);
  CHECK(run_linespace("compare " + pair + " --judge " + scene + " --line-space sometimes", err) == 1);
  fs::remove_all(dir);
}
