// The generated hard cases of issue 6 (validation/stress_cases.h), reduced
// size: every exact method (grid, unsorted line space, closest on each sort,
// the exact early-out, which must also equal closest pixel for pixel)
// agrees with Embree except where the exact check proves Embree wrong or the
// ray passes through an edge or vertex (a tie, exact or within float
// resolution); every exact line space method against the grid of its backend
// has no side proven wrong (ties and near ties are counted); no holes in
// closed meshes; OpenCL buffers and frames identical to the reference; bad
// inputs refused. The approximate methods are run and
// their errors printed, not checked.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include <fmt/format.h>
#include <unistd.h>

#include "app/measure/stress.h"
#include "common/error.h"
#include "gpu/opencl_context.h"
#include "reference/trace_grid.h"
#include "reference/voxelize.h"
#include "validation/bad_inputs.h"
#include "validation/stress_checks.h"
#include "test_inputs.h"
#include "test_paths.h"

using namespace ls;

namespace {

// A count of a row; a row without it fails the check (a key that goes away must not read as 0).
uint64_t u(const nlohmann::json& row, const char* key) {
  if (row.contains(key)) return row[key].get<uint64_t>();
  FAIL_CHECK("row " << row.value("case", std::string("?")) << " / " << row.value("method", std::string("?"))
                    << " has no '" << key << "'");
  return 0;
}

size_t case_count(const nlohmann::json& result) {
  size_t n = 0;
  for (const auto& r : result["cases"]) n += r["method"] == "embree";
  return n;
}

// The exact rows of one backend: checked one by one, and printed.
void check_exact_rows(const nlohmann::json& result, const std::string& backend) {
  size_t rows = 0;
  std::string table;
  for (const auto& r : result["cases"]) {
    if (r["backend"] != backend || !r["exact"].get<bool>()) continue;
    ++rows;
    const std::string name = r["name"].get<std::string>() + " / " + r["method"].get<std::string>();
    INFO(backend << " " << name << ": " << r.value("examples", std::string()) << r.value("hole_examples", std::string()));
    REQUIRE_FALSE(r.contains("skipped"));
    CHECK(u(r, "method_proven_wrong") == 0);
    CHECK(u(r, "holes") == 0);
    CHECK(u(r, "shadow_rays_wrong") == 0);
    CHECK(u(r, "acne") == 0);
    CHECK(u(r, "leaks") == 0);
    // Every hit distance within one float ulp of the exact plane parameter.
    CHECK(r["worst_depth_rel_err"].get<double>() <= 0x1p-23);
    CHECK(u(r, "differ_from_embree") == u(r, "embree_proven_wrong") + u(r, "ties") + u(r, "near_ties"));
    // Ties and near ties are bounded by what the case can produce: each must
    // lie on a ray whose geometry allows one at all (within float resolution
    // of a triangle's boundary, or meeting two triangles at distances that
    // agree to it; near_tie_possible in hit_judgement.h, from the geometry
    // alone), so their count is at most the case's count of such rays. On the
    // small suite the tightest case (stacked_voxel) uses 743 of its 759.
    CHECK(u(r, "ties_without_cause") == 0);
    CHECK(u(r, "ties") + u(r, "near_ties") <= u(r, "near_tie_bound"));
    if (r["method"] != "grid") {
      // Against the grid of the same backend: nothing proven wrong on either side.
      INFO("against the grid:" << r.value("grid_examples", std::string()));
      REQUIRE(r.contains("differ_from_grid"));
      CHECK(u(r, "wrong_vs_grid") == 0);
      CHECK(u(r, "grid_wrong_vs_line_space") == 0);
      CHECK(u(r, "differ_from_grid") == u(r, "grid_ties") + u(r, "grid_near_ties"));
      CHECK(u(r, "grid_ties_without_cause") == 0);
      CHECK(u(r, "grid_ties") + u(r, "grid_near_ties") <= u(r, "near_tie_bound"));
    }
    if (r.contains("buffers_identical")) CHECK(r["buffers_identical"].get<bool>());
    if (r.contains("differ_from_reference")) CHECK(u(r, "differ_from_reference") == 0);
    // The compact layout's frame is the thesis layout's, pixel for pixel.
    if (r["method"] == "linespace") CHECK(u(r, "differ_between_layouts") == 0);
    // The exact early-out returns closest's frame, pixel for pixel.
    if (r["method"] == "exact-early-out") {
      REQUIRE(r.contains("differ_from_closest"));
      CHECK(u(r, "differ_from_closest") == 0);
    }
    CHECK(r["pass"].get<bool>());
    if (r["method"] == "linespace")
      table += fmt::format("\n  {:<26} {:>6} rays: {:>5} differ from Embree = {:>4} Embree proven wrong + {:>5} ties + {:>3} "
                           "near ties; {} differ from the grid ({} near ties); holes {}, leaks {}, acne {}, worst depth "
                           "error {:.1e}",
                           r["name"].get<std::string>(), u(r, "rays"), u(r, "differ_from_embree"), u(r, "embree_proven_wrong"),
                           u(r, "ties"), u(r, "near_ties"), u(r, "differ_from_grid"), u(r, "grid_near_ties"), u(r, "holes"),
                           u(r, "leaks"), u(r, "acne"), r["worst_depth_rel_err"].get<double>());
  }
  CHECK(case_count(result) >= 35);
  CHECK(rows == 6 * case_count(result));
  WARN(backend << " exact line space on the stress cases (grid and closest on every sort alike):" << table);
}

const nlohmann::json& reference_result() {
  static const nlohmann::json result = [] {
    StressOptions o;
    o.backend = "reference";
    o.size = StressSize::small;
    o.approximate = true;
    return run_stress(o, nullptr);
  }();
  return result;
}

const nlohmann::json* find_row(const nlohmann::json& result, const std::string& name, const std::string& backend,
                               const std::string& method) {
  for (const auto& r : result["cases"])
    if (r["name"] == name && r["backend"] == backend && r["method"] == method) return &r;
  return nullptr;
}

}  // namespace

TEST_CASE("stress: every exact method survives every hard case, the approximate ones are counted", "[stress]") {
  const nlohmann::json& result = reference_result();
  check_exact_rows(result, "reference");

  // Embree's own record on the same rays: holes through closed meshes and proven errors.
  std::string embree;
  for (const auto& r : result["cases"]) {
    if (r["method"] != "embree") continue;
    const nlohmann::json* ours = find_row(result, r["name"], "reference", "linespace");
    REQUIRE(ours);
    if (u(r, "holes") || u(*ours, "embree_proven_wrong") || u(r, "acne") || u(r, "leaks"))
      embree += fmt::format("\n  {}: {} proven wrong, {} holes, {} leaks, {} acne;{}{}", r["name"].get<std::string>(),
                            u(*ours, "embree_proven_wrong"), u(r, "holes"), u(r, "leaks"), u(r, "acne"),
                            ours->value("embree_examples", std::string()), r.value("hole_examples", std::string()));
  }
  WARN("Embree (robust mode) on the stress cases:" << (embree.empty() ? " no errors" : embree));

  // The approximate methods: the sum over all cases, per method.
  std::map<std::string, std::array<uint64_t, 5>> sums;  // rays, wrong, holes, leaks, acne
  for (const auto& r : result["cases"]) {
    if (r["backend"] != "reference" || r["exact"].get<bool>()) continue;
    auto& s = sums[r["method"].get<std::string>()];
    s[0] += u(r, "rays");
    s[1] += u(r, "method_proven_wrong");
    s[2] += u(r, "holes");
    s[3] += u(r, "leaks");
    s[4] += u(r, "acne");
  }
  CHECK(sums.size() == 15);
  std::string approx;
  for (const auto& [method, s] : sums)
    approx += fmt::format("\n  {:<38} {} rays: {} proven wrong, {} holes, {} leaks, {} acne", method, s[0], s[1], s[2], s[3], s[4]);
  WARN("approximate methods on the stress cases (reported, not checked):" << approx);

  // The cases reach what they aim at.
  const nlohmann::json* stacked = find_row(result, "stacked_voxel", "reference", "linespace");
  REQUIRE(stacked);
  CHECK(u(*stacked, "largest_shaft_list") >= 1000);  // thousands of candidates in one shaft
  const nlohmann::json* max_n = find_row(result, "patches_max", "embree", "embree");
  REQUIRE(max_n);
  CHECK((*max_n)["patches"].get<int>() >= 12);
  CHECK(find_row(result, "patches_1", "embree", "embree")->at("patches").get<int>() == 1);
  CHECK(find_row(result, "grid_1x1x1", "embree", "embree")->at("grid") == nlohmann::json::array({1, 1, 1}));
  CHECK(find_row(result, "flat_scene", "embree", "embree")->at("grid")[2].get<int>() == 1);
  for (const auto& r : result["cases"]) {
    if (r["method"] != "linespace") continue;
    INFO(r["name"]);
    CHECK(u(r, "rays") >= 1000);
    CHECK(u(r, "shaft_lookups") > 0);
  }
  // The far rays past a voxel edge show the gap the line space's proof leaves
  // (docs/line_space.md): the grid reports a float hit on a
  // triangle the exact ray misses, which the line space does not test; judged
  // a near tie, not an error.
  CHECK(u(*find_row(result, "unwalked_neighbour", "reference", "linespace"), "grid_near_ties") >= 1);
  for (const char* n : {"shaft_outside_n1", "shaft_outside_n2", "shaft_outside_n5", "shaft_outside_n7", "shaft_outside_nmax"}) {
    INFO(n);
    CHECK(u(*find_row(result, n, "reference", "linespace"), "shaft_lookups") > 0);
  }
  CHECK(find_row(result, "shaft_outside_nmax", "embree", "embree")->at("patches").get<int>() >= 12);
  // Rays through vertices and shared edges of the closed meshes are ties, not errors.
  CHECK(u(*find_row(result, "closed_sphere", "reference", "linespace"), "ties") > 100);

  // Transformed copies: against the base scene (same camera, same triangle order).
  std::string transformed;
  for (const char* name : {"translate_1e4", "translate_1e6", "scale_1e-6", "scale_1e6"}) {
    const nlohmann::json* r = find_row(result, name, "reference", "linespace");
    const nlohmann::json* e = find_row(result, name, "embree", "embree");
    REQUIRE(r);
    REQUIRE(r->contains("differ_from_base"));
    transformed += fmt::format("\n  {}: {} of {} pixels differ from the base scene (Embree: {}), worst depth error {:.1e}", name,
                               u(*r, "differ_from_base"), u(*r, "rays"), u(*e, "differ_from_base"),
                               (*r)["worst_depth_rel_err_vs_base"].get<double>());
  }
  WARN("transformed scenes (world coordinates are float: at 1e6 they move by up to 1/32 of a unit):" << transformed);
  // Scaling keeps float's relative precision: no pixel may change. The scene is
  // snapped onto a lattice of 2^20 units over its own bounds, and the scaled
  // floats' relative rounding (2^-24) could move a vertex to another lattice
  // point only if it lay within that rounding of the snap's halfway point;
  // in these fixed, deterministic scenes none does (0 pixels at both scales,
  // 2026-12-21), so any change is a regression.
  CHECK(u(*find_row(result, "scale_1e-6", "reference", "linespace"), "differ_from_base") == 0);
  CHECK(u(*find_row(result, "scale_1e6", "reference", "linespace"), "differ_from_base") == 0);
}

TEST_CASE("stress: OpenCL buffers and frames equal the reference on every hard case", "[stress][opencl]") {
  LS_SKIP_UNLESS(!list_opencl_devices().empty(), "an OpenCL platform and device");
  StressOptions o;
  o.backend = "all";
  o.size = StressSize::small;
  o.approximate = false;
  o.opencl_all_methods = false;  // grid and unsorted line space from the device's own buffers
  const nlohmann::json result = run_stress(o, nullptr);
  check_exact_rows(result, "reference");
  size_t rows = 0;
  for (const auto& r : result["cases"]) {
    if (r["backend"] != "opencl") continue;
    ++rows;
    INFO(r["name"] << " / " << r["method"] << ": " << r.value("examples", std::string()));
    CHECK(r["buffers_identical"].get<bool>());
    CHECK(u(r, "differ_from_reference") == 0);
    CHECK(u(r, "method_proven_wrong") == 0);
    CHECK(u(r, "holes") == 0);
    if (r["method"] == "linespace") {
      CHECK(u(r, "wrong_vs_grid") == 0);
      CHECK(u(r, "grid_wrong_vs_line_space") == 0);
      CHECK(u(r, "differ_between_layouts") == 0);
      CHECK(u(r, "auto_rule_proven_wrong") == 0);
    }
  }
  CHECK(rows == 2 * case_count(result));
}

TEST_CASE("stress: the checks find holes, wrong hits, leaks and acne where they are", "[stress]") {
  auto render = [](const StressCase& c) {
    const VoxelGridBuffers grid = voxelize(c.grid_scene);
    const GridTracer tracer(c.grid_scene, grid);
    return render_frame(c.grid_scene, c.rays, tracer);
  };
  {
    // A ray through the middle of the closed sphere made to miss: a hole, and
    // proven wrong; the same frame as the truth proves Embree wrong instead.
    const StressCase c = make_stress_cases(StressSize::small, "closed_sphere").at(0);
    const Frame good = render(c);
    CHECK(check_frame(c, good, good).holes == 0);
    const size_t p = 20 * 40 + 20;  // the centre of the 40 x 40 camera image
    REQUIRE(good.ids[p] != LS_NO_HIT);
    Frame bad = good;
    bad.ids[p] = LS_NO_HIT;
    bad.depth[p] = LS_FLOAT_INF;
    const FrameCheck k = check_frame(c, bad, good);
    CHECK(k.holes == 1);
    CHECK(k.method_proven_wrong == 1);
    const FrameCheck e = check_frame(c, good, bad);
    CHECK(e.embree_proven_wrong == 1);
    CHECK(e.method_proven_wrong == 0);
    // A hit on a triangle the ray does not meet.
    Frame other = good;
    other.ids[p] = good.ids[p] == 2 ? 3 : 2;
    CHECK(check_frame(c, other, good).method_proven_wrong == 1);
  }
  {
    // A floor pixel lit by the light inside the closed sphere: a leak.
    const StressCase c = make_stress_cases(StressSize::small, "light_inside_closed_mesh").at(0);
    const Frame good = render(c);
    REQUIRE(check_frame(c, good, good).leaks == 0);
    size_t p = 0;  // the first pixel that sees the floor (tiles 2 .. 33, after the two anchors)
    while (p < c.camera_rays && !(good.ids[p] >= 2 && good.ids[p] < 2 + 32)) ++p;
    REQUIRE(p < c.camera_rays);
    REQUIRE(good.lit_lights[p] == 0);
    Frame bad = good;
    bad.lit_lights[p] = 1;
    CHECK(check_frame(c, bad, good).leaks == 1);
  }
  {
    // A lit pixel of the base scene made dark: acne.
    const StressCase c = make_stress_cases(StressSize::small, "transform_base").at(0);
    const Frame good = render(c);
    REQUIRE(check_frame(c, good, good).acne == 0);
    size_t p = 0;
    while (p < c.camera_rays && good.lit_lights[p] != 3u) ++p;
    REQUIRE(p < c.camera_rays);
    Frame bad = good;
    bad.lit_lights[p] = 2;
    const FrameCheck k = check_frame(c, bad, good);
    CHECK(k.acne == 1);
    CHECK(k.acne_by_light.at(0) == 1);
  }
}

TEST_CASE("stress: bad inputs are refused with a clear error before tracing", "[stress]") {
  const std::vector<BadInput> inputs = bad_inputs();
  CHECK(inputs.size() >= 20);
  for (const BadInput& bad : inputs) {
    INFO(bad.name);
    CHECK_THROWS_AS(bad.run(), Error);
    CHECK_THROWS_WITH(bad.run(), Catch::Contains(bad.expected));
  }
  // Every generated case's rays pass the same validation.
  CHECK_NOTHROW(make_stress_cases(StressSize::small, "grid_1x1x1"));
}

TEST_CASE("stress command prints the table and writes JSON", "[stress][cli]") {
  namespace fs = std::filesystem;
  const fs::path json = fs::temp_directory_path() / ("linespace_stress_" + std::to_string(::getpid()) + ".json");
  const std::string command = std::string(test_binary_path()) + " stress --only grid_1x1x1 --exact-only --json " +
                              json.string() + " > /dev/null 2>&1";
  REQUIRE(std::system(command.c_str()) == 0);
  std::ifstream in(json);
  const nlohmann::json result = nlohmann::json::parse(in);
  fs::remove(json);
  CHECK(result["failures"].get<uint64_t>() == 0);
  CHECK(result["cases"].size() >= 6);
  for (const char* key : {"name", "backend", "method", "rays", "differ_from_embree", "embree_proven_wrong", "holes", "leaks",
                          "acne", "worst_depth_rel_err"})
    CHECK(result["cases"][0].contains(key));
  const std::string bad = std::string(test_binary_path()) + " stress --size huge > /dev/null 2>&1";
  CHECK(std::system(bad.c_str()) != 0);
}
