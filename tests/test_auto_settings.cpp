// The automatic settings (app/structure/auto_settings.h): "auto" parses on the command
// line and in scene files, bad values are refused with one line, the choice
// keeps the model's bounds and budgets, is printed and in render --json,
// depends on the mesh (a tight cluster and a spread-out soup get different
// grids), and explicit values override it.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "app/structure/auto_settings.h"
#include "app/options/line_space_rule.h"
#include "app/options/scene_options.h"
#include "common/error.h"
#include "common/grid_scene.h"
#include "common/scene_input/scene_loader.h"
#include "cli_runner.h"
#include "test_paths.h"

namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using ls::test::run_linespace;

// `count` small triangles (edge `size`) at random points of the box
// [0, extent]^3; with `with_frame`, one more triangle spanning the unit cube,
// so that the bounds are the unit cube whatever `extent` is.
ls::Scene soup(int count, float extent, float size, bool with_frame, unsigned seed = 7) {
  ls::Scene s;
  s.name = "soup";
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> at(0.0f, extent);
  auto add = [&](ls_vec3f a, ls_vec3f b, ls_vec3f c) {
    const uint32_t base = static_cast<uint32_t>(s.positions.size());
    s.positions.insert(s.positions.end(), {a, b, c});
    s.triangles.push_back({base, base + 1, base + 2});
    s.albedo.push_back(ls_v3f(0.8f, 0.8f, 0.8f));
  };
  for (int i = 0; i < count; ++i) {
    const ls_vec3f p = ls_v3f(at(rng), at(rng), at(rng));
    add(p, ls_v3f(p.x + size, p.y, p.z), ls_v3f(p.x, p.y + size, p.z + 0.5f * size));
  }
  if (with_frame) add(ls_v3f(0, 0, 0), ls_v3f(1, 1, 0), ls_v3f(1, 0, 1));
  s.grid = ls::GridRequest{};
  s.patches = ls::kAutoPatches;
  return s;
}

std::string write_obj(const ls::Scene& s, const fs::path& path) {
  std::ofstream out(path);
  for (const ls_vec3f& p : s.positions) out << "v " << p.x << " " << p.y << " " << p.z << "\n";
  for (const auto& t : s.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  return path.string();
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

int line_count(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST_CASE("auto settings: --grid auto and --patches auto parse, bad values are one clear line", "[auto][cli]") {
  CHECK(ls::parse_grid("auto").is_automatic());
  CHECK(ls::parse_grid("12").longest_axis == 12);
  CHECK(ls::parse_patches("auto") == ls::kAutoPatches);
  CHECK(ls::parse_patches("3") == 3);
  CHECK_THROWS_WITH(ls::parse_patches("0"), Contains("--patches expects N from 1 to 24 or auto, got '0'"));
  CHECK_THROWS_WITH(ls::parse_patches("25"), Contains("got '25'"));
  CHECK_THROWS_WITH(ls::parse_patches("many"), Contains("got 'many'"));
  CHECK_THROWS_WITH(ls::parse_grid("automatic"), Contains("--grid expects R, RXxRYxRZ or auto"));

  for (const std::string bad : {"--patches fine", "--patches 0", "--patches 30", "--grid auto2", "--grid 0",
                                "--grid 4x4x4 --patches auto"}) {
    const ls::test::CliResult r = run_linespace("render cornell --size 8x8 " + bad + " -o " +
                                                (ls::test::cli_scratch() / "never.png").string());
    INFO(bad << ": " << r.err);
    CHECK(r.status == 1);
    CHECK(line_count(r.err) == 1);
    CHECK_FALSE(fs::exists(ls::test::cli_scratch() / "never.png"));
  }
}

TEST_CASE("auto settings: scene files may say \"auto\" for grid and patches", "[auto][scene]") {
  const fs::path dir = ls::test::cli_scratch() / "auto_scene";
  fs::create_directories(dir);
  write_obj(soup(50, 1.0f, 0.05f, false), dir / "few.obj");
  std::ofstream(dir / "auto.json") << R"({"mesh": "few.obj", "grid": "auto", "patches": "auto"})";
  const ls::Scene s = ls::load_scene((dir / "auto.json").string());
  CHECK(s.grid.is_automatic());
  CHECK(s.patches == ls::kAutoPatches);

  std::ofstream(dir / "bad_patches.json") << R"({"mesh": "few.obj", "patches": "some"})";
  CHECK_THROWS_WITH(ls::load_scene((dir / "bad_patches.json").string()),
                    Contains("key 'patches' must be an integer between 1 and 24 or \"auto\""));
  std::ofstream(dir / "bad_grid.json") << R"({"mesh": "few.obj", "grid": "fine"})";
  CHECK_THROWS_WITH(ls::load_scene((dir / "bad_grid.json").string()),
                    Contains("key 'grid' must be an integer, an array of 3 integers or \"auto\""));

  // Unresolved "auto" is refused by the lattice, not guessed there.
  CHECK_THROWS_WITH(ls::snap_to_lattice(s, s.grid, s.patches), Contains("resolve_auto_settings"));
}

TEST_CASE("auto settings: the choice keeps the model's bounds and budgets", "[auto]") {
  const ls::Scene s = soup(3000, 1.0f, 0.02f, false);
  const ls::AutoSettingsChoice c = ls::choose_auto_settings(s, ls::kAutoLineSpaceMinCandidates);
  CHECK(c.grid_auto);
  CHECK(c.patches_auto);
  CHECK(c.longest_axis >= 4);
  CHECK(c.longest_axis <= 1024);
  CHECK(c.patches >= 1);
  CHECK(c.patches <= 6);
  // At most 4 voxels per triangle (or 4096), within the bytes and build budgets.
  const double voxels = static_cast<double>(c.resolution[0]) * c.resolution[1] * c.resolution[2];
  CHECK(voxels <= std::max(4096.0, 4.0 * s.triangles.size()));
  CHECK(c.expected_bytes <= ls::bytes_budget(s.triangles.size()));
  CHECK(c.expected_build_ms <= ls::build_ms_budget(s.triangles.size()));
  CHECK(c.expected_tests_per_ray > 0.0);
  CHECK(c.resolution == ls::cubic_grid_resolution({1.0, 1.0, 1.0}, c.longest_axis));
}

TEST_CASE("auto settings: a tight cluster and a spread-out soup get different grids", "[auto]") {
  // The same number of the same triangles, with the same (unit cube) bounds:
  // spread over the cube, or all in a corner of 5% of its edge.
  const ls::Scene spread = soup(4000, 1.0f, 0.01f, true);
  const ls::Scene cluster = soup(4000, 0.05f, 0.01f, true);
  const ls::AutoSettingsChoice a = ls::choose_auto_settings(spread, ls::kAutoLineSpaceMinCandidates);
  const ls::AutoSettingsChoice b = ls::choose_auto_settings(cluster, ls::kAutoLineSpaceMinCandidates);
  INFO("spread: grid " << a.longest_axis << ", N " << a.patches << "; cluster: grid " << b.longest_axis << ", N "
                       << b.patches);
  // The spread soup has a triangle or two per voxel: the plain grid serves it,
  // no voxel reaches the rule's 16 candidates. The cluster crowds thousands
  // into a few voxels: there a line space pays (as much of one as the bytes
  // budget allows), on a different grid.
  CHECK(a.line_space_voxels == 0.0);
  CHECK(b.line_space_voxels > 0.0);
  CHECK(b.longest_axis != a.longest_axis);
}

TEST_CASE("auto settings: the rule of --line-space enters the model", "[auto]") {
  const ls::Scene s = soup(3000, 1.0f, 0.02f, false);
  const ls::VoxelOccupancy occ = ls::estimate_occupancy(s, 8);
  // With every voxel given a line space there are at least as many as under
  // the rule of 16; with none, no shafts at all and the grid's tests.
  const ls::AutoSettingsChoice all = ls::predict_settings(s, occ, 8, 3, 1);
  const ls::AutoSettingsChoice rule = ls::predict_settings(s, occ, 8, 3, ls::kAutoLineSpaceMinCandidates);
  const ls::AutoSettingsChoice none = ls::predict_settings(s, occ, 8, 3, ls::LineSpaceRule{ls::LineSpaceRule::Kind::none, 0}.min_candidates());
  CHECK(all.line_space_voxels == occ.candidates.size());
  CHECK(all.line_space_voxels >= rule.line_space_voxels);
  CHECK(none.shafts == 0.0);
  CHECK(none.expected_tests_per_ray > all.expected_tests_per_ray);
  CHECK(all.shafts == 15.0 * 81.0 * all.line_space_voxels);
}

TEST_CASE("auto settings: printed, in render --json, and explicit values override", "[auto][cli]") {
  const fs::path dir = ls::test::cli_scratch() / "auto_cli";
  fs::create_directories(dir);
  const std::string mesh = write_obj(soup(2000, 1.0f, 0.03f, false), dir / "soup.obj");
  const std::string out = " --size 16x16 -o " + (dir / "s.png").string() + " --json " + (dir / "s.json").string();

  // A bare mesh: both automatic (the default), printed on one line and in the JSON.
  ls::test::CliResult r = run_linespace("render " + mesh + out);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Contains("auto settings: grid "));
  nlohmann::json j = read_json(dir / "s.json");
  REQUIRE(j["auto_settings"].is_object());
  CHECK(j["auto_settings"]["grid"] == "auto");
  CHECK(j["auto_settings"]["patches"] == "auto");
  CHECK(j["patches"] == j["auto_settings"]["chosen_patches"]);
  const int chosen = j["auto_settings"]["chosen_grid"];
  const int longest = std::max({j["grid"][0].get<int>(), j["grid"][1].get<int>(), j["grid"][2].get<int>()});
  CHECK(longest == chosen);
  CHECK_THAT(r.err, Contains("grid " + std::to_string(j["grid"][0].get<int>()) + "x" +
                             std::to_string(j["grid"][1].get<int>()) + "x" + std::to_string(j["grid"][2].get<int>()) +
                             ", patches " + std::to_string(j["patches"].get<int>())));

  // Both explicit: no choice, nothing printed.
  r = run_linespace("render " + mesh + " --grid 7 --patches 2" + out);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, !Contains("auto settings"));
  j = read_json(dir / "s.json");
  CHECK(j["auto_settings"].is_null());
  CHECK(j["grid"][0] == 7);
  CHECK(j["patches"] == 2);

  // One explicit: the other is chosen for it.
  r = run_linespace("render " + mesh + " --grid 7" + out);
  REQUIRE(r.status == 0);
  j = read_json(dir / "s.json");
  CHECK(j["grid"][0] == 7);
  CHECK(j["auto_settings"]["grid"] == "given");
  CHECK(j["auto_settings"]["patches"] == "auto");

  // A scene file's explicit settings stay; --grid auto replaces them.
  r = run_linespace("render " + std::string(test_source_dir()) + "/scenes/cornell.json" + out);
  REQUIRE(r.status == 0);
  CHECK(read_json(dir / "s.json")["auto_settings"].is_null());
  r = run_linespace("render " + std::string(test_source_dir()) + "/scenes/cornell.json --grid auto --patches auto" + out);
  REQUIRE(r.status == 0);
  CHECK(read_json(dir / "s.json")["auto_settings"]["grid"] == "auto");
}

TEST_CASE("auto settings: a mesh without extent is refused with the lattice's message", "[auto]") {
  ls::Scene point = soup(3, 0.0f, 0.0f, false);  // every vertex at the origin
  CHECK_THROWS_WITH(ls::choose_auto_settings(point, ls::kAutoLineSpaceMinCandidates),
                    Contains("has no extent: all vertices coincide"));
  ls::Scene empty = point;
  empty.triangles.clear();
  CHECK_THROWS_WITH(ls::choose_auto_settings(empty, ls::kAutoLineSpaceMinCandidates), Contains("has no triangles"));
}

TEST_CASE("auto settings: a long thin mesh gets cubic voxels about its thickness", "[auto]") {
  // 20,000 small triangles in a 1000 x 1 x 1 rod: a ray across it crosses a
  // voxel or two whatever R is, so R grows towards the rod's aspect ratio.
  ls::Scene rod = soup(20000, 1.0f, 0.02f, false);
  for (size_t v = 0; v < rod.positions.size(); v += 3) {  // move each triangle along x, unstretched
    const float shift = 999.0f * rod.positions[v].x;
    for (size_t i = v; i < v + 3; ++i) rod.positions[i].x += shift;
  }
  const ls::AutoSettingsChoice c = ls::choose_auto_settings(rod, ls::kAutoLineSpaceMinCandidates);
  INFO("grid " << c.resolution[0] << "x" << c.resolution[1] << "x" << c.resolution[2]);
  CHECK(c.resolution[0] >= 100);
  CHECK(c.resolution[1] <= 2);
  CHECK(c.resolution[2] <= 2);
}
