// The command line: on bad input one line on stderr naming the problem, exit
// status 1, and no output file left behind; on good input, outputs that hold
// exactly the frame the library traces for the same scene and size; on a mesh
// with problems the loader works around: one warning line per kind, exit
// status 0, and the warnings in the JSON output.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "app/structure/backend_factory.h"
#include "common/camera_rays.h"
#include "common/outputs/output_files.h"
#include "common/scene_input/scene_loader.h"
#include "cli_runner.h"
#include "test_inputs.h"
#include "test_paths.h"

namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

using Result = ls::test::CliResult;
using ls::test::run_linespace;
fs::path scratch() { return ls::test::cli_scratch(); }

void write_file(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

int line_count(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// The lines of `s` that start with `prefix`.
std::vector<std::string> lines_starting(const std::string& s, const std::string& prefix) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) out.push_back(line);
  return out;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

void check_fails(const std::string& arguments, const std::string& mentions) {
  const fs::path image = scratch() / "must_not_exist.png";
  fs::remove(image);
  const Result r = run_linespace(arguments + " -o " + image.string());
  INFO("linespace " << arguments << " -> " << r.err);
  CHECK(r.status == 1);
  CHECK(line_count(r.err) == 1);
  CHECK(r.err.find(mentions) != std::string::npos);
  CHECK_FALSE(fs::exists(image));
}

}  // namespace

TEST_CASE("render rejects bad input with one clear line", "[cli]") {
  const fs::path dir = scratch();
  check_fails("render " + (dir / "nope.obj").string(), "nope.obj");
  check_fails("render not_a_scene", "not_a_scene");
  write_file(dir / "empty.obj", "# nothing here\n");
  check_fails("render " + (dir / "empty.obj").string(), "empty.obj");
  write_file(dir / "nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  check_fails("render " + (dir / "nan.obj").string(), "nan.obj");
  write_file(dir / "bad.json", "{\"mesh\": \"x.obj\", \"colour\": 3}\n");
  check_fails("render " + (dir / "bad.json").string(), "colour");
  check_fails("render cornell --grid 0", "--grid");
  check_fails("render cornell --grid 4x4", "--grid");
  check_fails("render cornell --size 10", "--size");
  check_fails("render cornell --backend vulkan", "vulkan");
  check_fails("render cornell --structure kdtree", "kdtree");
  check_fails("render cornell --line-space some", "--line-space");
  check_fails("render cornell --line-space 0", "--line-space");
}

TEST_CASE("a bad option value is refused as the command line is read, before the scene is loaded", "[cli]") {
  // The scene does not exist: a refusal that names the option, not the
  // missing mesh, was made before anything was loaded, whatever the backend.
  const std::string missing = (scratch() / "missing.obj").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"render " + missing + " --sort bogus", "unknown sort method 'bogus'"},
      {"render " + missing + " --backend embree --layout bogus", "unknown layout 'bogus'"},
      {"render " + missing + " --trace bogus", "unknown trace method 'bogus'"},
      {"render " + missing + " --opencl-passes bogus", "--opencl-passes 'bogus'"},
      {"play " + missing + " --path orbit:2 --line-space some", "--line-space"},
      {"bench " + missing + " --backends reference,vulkan", "unknown backend 'vulkan'"},
      {"bench " + missing + " --traces closest,bogus", "unknown trace method 'bogus'"},
      {"bench " + missing + " --rays fog", "unknown ray kind 'fog'"},
      {"accuracy " + missing + " --backend embree", "choose reference or opencl"},
      {"dump " + missing + " --structure tree -o " + (scratch() / "dump_never").string(), "unknown structure 'tree'"},
      {"explain " + missing + " --sort bogus -o " + (scratch() / "explain_never").string(), "unknown sort method"},
  };
  for (const auto& [arguments, mentions] : cases) {
    const Result r = run_linespace(arguments);
    INFO("linespace " << arguments << " -> " << r.err);
    CHECK(r.status == 1);
    CHECK(line_count(r.err) == 1);
    CHECK(r.err.find(mentions) != std::string::npos);
    CHECK(r.err.find("missing.obj") == std::string::npos);
  }
}

TEST_CASE("render writes the image, ids and statistics of the frame it traced", "[cli]") {
  const fs::path dir = scratch();
  const Result r = run_linespace("render cornell --size 64x48 -o " + (dir / "c.png").string() + " --ids " +
                                 (dir / "c.ids").string() + " --lit " + (dir / "c.lit").string() + " --json " +
                                 (dir / "c.json").string());
  INFO(r.err);
  REQUIRE(r.status == 0);

  // The same frame traced through the library: reference backend, exact line space (render's defaults).
  ls::Scene scene = ls::load_scene("cornell");
  scene.width = 64;
  scene.height = 48;
  const ls::GridScene gs = ls::snap_to_lattice(scene, scene.grid, scene.patches);
  const ls::BuiltBackend built = ls::build_backend(gs, ls::RenderOptions{});
  const ls::Frame frame = built.render(gs, ls::primary_rays(scene.camera, gs));

  // Every output holds exactly that frame: ids, lit masks and pixels.
  CHECK(ls::read_ids((dir / "c.ids").string()) == frame.ids);
  CHECK(ls::read_ids((dir / "c.lit").string()) == frame.lit_lights);
  int width = 0, height = 0;
  CHECK(ls::read_image((dir / "c.png").string(), width, height) == frame.rgb);
  CHECK(width == 64);
  CHECK(height == 48);
  size_t hits = 0;
  for (uint32_t id : frame.ids) hits += id != LS_NO_HIT;
  CHECK(hits > frame.ids.size() / 2);  // the box fills most of the frame

  // The statistics are the frame's.
  const nlohmann::json json = read_json(dir / "c.json");
  CHECK(json["scene"] == "cornell");
  CHECK(json["backend"] == "reference");
  CHECK(json["structure"] == "linespace");
  CHECK(json["triangles"] == gs.triangle_count());
  CHECK(json["rays"] == frame.counters.rays);
  CHECK(json["triangle_tests"] == frame.counters.triangle_tests);
  CHECK(json["bytes_total"].get<uint64_t>() > 0);
  CHECK(json["build_ms"].get<double>() >= 0.0);

  // compare counts exactly the pixels that differ.
  std::vector<uint32_t> changed = frame.ids;
  for (size_t p : {size_t(0), size_t(1000), size_t(3071)}) changed[p] = changed[p] == 7 ? 8 : 7;
  ls::write_ids((dir / "changed.ids").string(), changed);
  CHECK(json["warnings"] == nlohmann::json::array());  // nothing to work around in the built-in scene
  CHECK(lines_starting(r.err, "warning:").empty());
  const Result same = run_linespace("compare " + (dir / "c.ids").string() + " " + (dir / "c.ids").string());
  CHECK(same.status == 0);
  CHECK_THAT(same.out, Contains("0 of 3072 pixels differ"));
  const Result three = run_linespace("compare " + (dir / "c.ids").string() + " " + (dir / "changed.ids").string());
  CHECK(three.status == 0);
  CHECK_THAT(three.out, Contains("3 of 3072 pixels differ"));
}

TEST_CASE("render goes on with one warning line per kind of recoverable problem", "[cli]") {
  const fs::path dir = scratch();

  // A mesh downloaded without its material library.
  write_file(dir / "house.obj",
             "mtllib missing.mtl\nv -1 0 -1\nv 1 0 -1\nv 1 2 -1\nv -1 2 -1\nv 0 3 -1\n"
             "usemtl walls\nf 1 2 3 4\nusemtl roof\nf 4 3 5\n");
  fs::remove(dir / "house.png");
  fs::remove(dir / "house.json");
  const Result r = run_linespace("render " + (dir / "house.obj").string() + " --size 32x32 -o " +
                                 (dir / "house.png").string() + " --json " + (dir / "house.json").string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(fs::exists(dir / "house.png"));
  const std::vector<std::string> warnings = lines_starting(r.err, "warning: ");
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == "warning: mesh '" + (dir / "house.obj").string() + "': 1 material library not found " +
                           "('missing.mtl' on line 1, looked for at " + (dir / "missing.mtl").string() +
                           "): the faces of its materials get the default albedo");
  const nlohmann::json j = read_json(dir / "house.json");
  CHECK(j["triangles"] == 3);
  REQUIRE(j["warnings"].size() == 1);
  CHECK(j["warnings"][0]["kind"] == "missing_material_library");
  CHECK(j["warnings"][0]["count"] == 1);
  CHECK(j["warnings"][0]["message"] == warnings[0].substr(9));

  // Every kind at once: each printed once, with its count, and listed in the JSON in the same order.
  write_file(dir / "mixed.obj",
             "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
             "usemtl nowhere\nf 1 2 3\nf 2 4 4 3\nf 1 1 2\nf 2 2 2\nl 1 2\nl 2 3\nl 3 4\n");
  const Result m = run_linespace("render " + (dir / "mixed.obj").string() + " --size 16x16 -o " +
                                 (dir / "mixed.png").string() + " --json " + (dir / "mixed.json").string());
  INFO(m.err);
  REQUIRE(m.status == 0);
  const std::vector<std::string> lines = lines_starting(m.err, "warning: ");
  REQUIRE(lines.size() == 4);
  const nlohmann::json k = read_json(dir / "mixed.json");
  CHECK(k["triangles"] == 2);
  REQUIRE(k["warnings"].size() == 4);
  const std::pair<const char*, int> expected[] = {
      {"undefined_material", 1}, {"unsupported_statement", 3}, {"repeated_corner", 1}, {"degenerate_face", 2}};
  for (size_t i = 0; i < 4; ++i) {
    CHECK(k["warnings"][i]["kind"] == expected[i].first);
    CHECK(k["warnings"][i]["count"] == expected[i].second);
    CHECK("warning: " + k["warnings"][i]["message"].get<std::string>() == lines[i]);
  }

  // What cannot be rendered faithfully is still refused, warnings or not, and leaves no output.
  write_file(dir / "broken.obj", "mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2 3\nf 1 2 4\n");
  fs::remove(dir / "broken.json");
  check_fails("render " + (dir / "broken.obj").string() + " --json " + (dir / "broken.json").string(),
              "refers to vertex 4, but the file has 3 vertices");
  CHECK_FALSE(fs::exists(dir / "broken.json"));
}

namespace {
// `command OPTION --json PATH` is refused for each (OPTION, word the message names):
// one line on stderr, exit status 1, and no JSON written.
void check_refused(const std::string& command, const fs::path& json_path,
                   const std::vector<std::pair<std::string, std::string>>& cases) {
  for (const auto& [option, named] : cases) {
    INFO(option);
    fs::remove(json_path);
    const Result bad = run_linespace(command + " " + option + " --json " + json_path.string());
    CHECK(bad.status == 1);
    CHECK(line_count(bad.err) == 1);
    CHECK_THAT(bad.err, Contains(named));
    CHECK_FALSE(fs::exists(json_path));
  }
}

// bench skips an OpenCL row where there is no device and says why in the row:
// the test case is then skipped, or fails where every input is required.
bool skipped_row(const nlohmann::json& run) {
  if (!run.contains("skipped")) return false;
  if (ls::test::inputs_required()) {
    FAIL_CHECK("bench skipped a row where every input is required: " << run["skipped"].get<std::string>());
    return true;
  }
  ls::test::mark_skipped();
  WARN("bench skipped a row (test skipped): " << run["skipped"].get<std::string>());
  return true;
}
}  // namespace

TEST_CASE("bench measures every backend and structure and says what the line space kept", "[cli]") {
  const fs::path dir = scratch();
  const fs::path json_path = dir / "bench.json";
  fs::remove(json_path);
  const Result r = run_linespace("bench cornell --size 48x48 --frames 1 --line-space 4 --json " + json_path.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  const nlohmann::json j = read_json(json_path);
  CHECK(j["scene"] == "cornell");
  CHECK(j["size"] == nlohmann::json::array({48, 48}));
  std::map<std::string, nlohmann::json> runs;
  for (const nlohmann::json& run : j["runs"]) runs[run["backend"].get<std::string>() + "/" + run["structure"].get<std::string>()] = run;
  REQUIRE(runs.count("embree/bvh"));
  REQUIRE(runs.count("reference/grid"));
  REQUIRE(runs.count("reference/linespace"));
  for (const auto& [name, run] : runs) {
    INFO(name);
    if (skipped_row(run)) continue;  // an OpenCL run without a device (it says why)
    CHECK(run["frame_ms"].get<double>() > 0.0);
    CHECK(run["frame_cpu_ms"].get<double>() >= 0.0);
    CHECK(run["rays"].get<uint64_t>() >= 48u * 48u);  // primary rays, then the shadow rays
    CHECK(run["bytes_total"].get<uint64_t>() > 0);
    CHECK(run["frame_time_vs_embree"].get<double>() > 0.0);
    CHECK(run["ray_kind"] == "primary+shadow");
    CHECK(run["sort"] == "none");
    CHECK(run["trace"] == "closest");
    // The kernel's share of an OpenCL frame; no split on the host.
    if (run["backend"] == "opencl") {
      CHECK(run["kernel_ms"].get<double>() > 0.0);
      CHECK(run["kernel_ms"].get<double>() <= run["frame_ms"].get<double>());
      CHECK(run["transfer_ms"].get<double>() >= 0.0);
    } else {
      CHECK(run["kernel_ms"].is_null());
    }
  }
  // The line space kept exactly the voxels of at least 4 candidates; both backends agree.
  const nlohmann::json& ls = runs.at("reference/linespace");
  CHECK(ls["line_space"] == "4");
  CHECK(ls["layout"] == "compact");  // the default
  CHECK(ls["bytes"].contains("lsCompact"));
  CHECK(ls["line_space_min_candidates"] == 4);
  CHECK(ls["line_space_voxels"].get<uint64_t>() > 0);
  CHECK(ls["voxel_list_voxels"].get<uint64_t>() > 0);
  CHECK(ls["line_space_voxels"].get<uint64_t>() + ls["voxel_list_voxels"].get<uint64_t>() ==
        ls["nonempty_voxels"].get<uint64_t>());
  CHECK(ls["triangle_tests_per_ray"].get<double>() < runs.at("reference/grid")["triangle_tests_per_ray"].get<double>());
  REQUIRE(runs.count("opencl/linespace"));  // a row, skipped (above) or measured
  if (!runs.at("opencl/linespace").contains("skipped")) {
    const nlohmann::json& ocl = runs.at("opencl/linespace");
    for (const char* key : {"line_space_voxels", "voxel_list_voxels", "shafts", "shaft_candidates", "rays",
                            "triangle_tests_per_ray"})
      CHECK(ocl[key] == ls[key]);
  }
  // The thesis layout: the same rays and tests, the thesis' buffers.
  const Result thesis =
      run_linespace("bench cornell --size 48x48 --frames 1 --line-space 4 --backends reference --layout thesis --json " +
                    json_path.string());
  REQUIRE(thesis.status == 0);
  const nlohmann::json thesis_json = read_json(json_path);
  for (const nlohmann::json& run : thesis_json["runs"]) {
    if (run["structure"] != "linespace") continue;
    CHECK(run["layout"] == "thesis");
    CHECK(run["bytes"].contains("lineSpaces"));
    CHECK(run["triangle_tests_per_ray"] == ls["triangle_tests_per_ray"]);
    CHECK(run["bytes_total"].get<uint64_t>() > ls["bytes_total"].get<uint64_t>());
  }
  // A bad rule, layout or ray kind is refused with one line, and no JSON is written.
  check_refused("bench cornell", json_path,
                {{"--layout small", "layout"}, {"--line-space some", "--line-space"}, {"--rays glossy", "ray kind"}});
}

TEST_CASE("bench traces ao and bounce rays on every configuration, the same rays for all", "[cli]") {
  const fs::path dir = scratch();
  const fs::path json_path = dir / "bench_rays.json";
  fs::remove(json_path);
  const Result r = run_linespace("bench cornell --size 40x40 --frames 1 --line-space 4 --rays ao,bounce --json " +
                                 json_path.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  // bench does not judge (it is in the GPU bundle, without validation/): accuracy
  // traces the same rays with the same structures and judges every answer
  // unlike Embree's exactly. Each bench row must differ from Embree on as many
  // rays as accuracy's row of its structure, none of which is proven wrong.
  const fs::path judged_path = dir / "bench_rays_judged.json";
  fs::remove(judged_path);
  const Result judged = run_linespace("accuracy cornell --size 40x40 --frames 1 --line-space 4 --rays ao,bounce --json " +
                                      judged_path.string());
  INFO(judged.err);
  REQUIRE(judged.status == 0);
  std::map<std::string, nlohmann::json> judged_rows;  // "grid", "linespace": accuracy's exact rows (closest, unsorted)
  const nlohmann::json accuracy = read_json(judged_path);
  for (const nlohmann::json& row : accuracy["rows"])
    if (row["trace"] == "closest" && row["sort"] == "none" && !row["plane"].get<bool>())
      judged_rows[row["structure"].get<std::string>()] = row;
  REQUIRE(judged_rows.count("grid"));
  REQUIRE(judged_rows.count("linespace"));
  std::map<std::string, uint64_t> rays_of_kind;
  size_t rows = 0;
  const nlohmann::json j = read_json(json_path);
  for (const nlohmann::json& run : j["runs"]) {
    if (skipped_row(run)) continue;
    ++rows;
    const std::string kind = run["ray_kind"];
    INFO(run["backend"] << "/" << run["structure"] << " " << kind);
    REQUIRE((kind == "ao" || kind == "bounce"));  // no frame rows: only the kinds asked for
    CHECK(run["rays"].get<uint64_t>() > 0);
    CHECK(run["rays_per_s"].get<double>() > 0.0);
    // Every configuration traces the same rays (one set per kind).
    if (rays_of_kind.count(kind)) CHECK(run["rays"].get<uint64_t>() == rays_of_kind.at(kind));
    rays_of_kind[kind] = run["rays"].get<uint64_t>();
    if (run["backend"] == "embree") {
      CHECK(run["differ_from_embree"] == 0);
      continue;
    }
    const nlohmann::json& s = judged_rows.at(run["structure"].get<std::string>())["secondary"][kind];
    CHECK(run["rays"] == s["rays"]);
    CHECK(run["differ_from_embree"] == s["judged"]);
    CHECK(s["proven_wrong"] == 0);
  }
  CHECK(rows >= 6);  // Embree, reference grid and line space, each with both kinds
  CHECK(rays_of_kind.at("ao") == 4 * rays_of_kind.at("bounce"));  // 4 ao samples per hit, 1 bounce
}

TEST_CASE("accuracy refuses a bad ray kind or backend with one line, before any work", "[cli]") {
  const fs::path dir = scratch();
  const fs::path json_path = dir / "accuracy_bad.json";
  check_refused("accuracy cornell --size 16x16 --frames 1", json_path,
                {{"--rays glossy", "ray kind"}, {"--rays ao,fog", "ray kind"}, {"--backend vulkan", "backend"}});
}

TEST_CASE("accuracy and report run with the compact layout by default and the thesis tables with its own", "[cli]") {
  const fs::path dir = scratch();
  // accuracy: the compact layout unless told otherwise.
  const fs::path json_path = dir / "accuracy_default.json";
  fs::remove(json_path);
  const Result a = run_linespace("accuracy cornell --size 16x16 --frames 1 --json " + json_path.string());
  INFO(a.err);
  REQUIRE(a.status == 0);
  CHECK(read_json(json_path)["layout"] == "compact");

  // report with the thesis' buffers and rule: every table, and the settings named in report.md.
  const fs::path out = dir / "report_thesis";
  fs::remove_all(out);
  const Result r =
      run_linespace("report cornell -o " + out.string() + " --frames 1 --size 24x24 --layout thesis --line-space all");
  INFO(r.err);
  REQUIRE(r.status == 0);
  std::ifstream in(out / "report.md");
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK_THAT(md, Contains("- cornell: built-in, 36 triangles, grid 8x8x8, N = 5, `--layout thesis --line-space all`, "
                          "reference, 1 frame(s)"));
  for (const char* table : {"## Table 1", "## Table 2", "## Table 5"}) CHECK_THAT(md, Contains(table));
  const nlohmann::json j = read_json(out / "cornell.json");
  CHECK(j["layout"] == "thesis");
  CHECK(j["line_space"] == "all");
  CHECK(j["mesh"] == "built-in");
  CHECK(fs::exists(out / "cornell.csv"));
  // --from writes the same report.md again from the runs' JSON, running nothing.
  const fs::path again = dir / "report_again";
  fs::remove_all(again);
  const Result from = run_linespace("report --from " + out.string() + " -o " + again.string());
  INFO(from.err);
  REQUIRE(from.status == 0);
  std::ifstream in_again(again / "report.md");
  CHECK(std::string((std::istreambuf_iterator<char>(in_again)), std::istreambuf_iterator<char>()) == md);
  CHECK(fs::exists(again / "cornell_defaults" / "grid.png"));
  // Beside it, the same scene at the defaults, in every table.
  const nlohmann::json d = read_json(out / "cornell_defaults.json");
  CHECK(d["run"] == "defaults");
  CHECK(d["layout"] == "compact");
  CHECK(d["line_space"] == "auto");
  CHECK(d["rows"].size() == j["rows"].size());
  CHECK(fs::exists(out / "cornell_defaults"));
  for (const char* table : {"## Table 1", "## Table 4", "## Table 10"}) {
    const size_t at = md.find(table);
    REQUIRE(at != std::string::npos);
    const size_t end = md.find("\n## ", at + 1);
    CHECK_THAT(md.substr(at, end - at), Contains("| cornell (defaults) |"));
  }

  // A bad layout is one line, before the folder is made.
  const fs::path never = dir / "report_never";
  fs::remove_all(never);
  const Result bad = run_linespace("report cornell -o " + never.string() + " --layout narrow");
  CHECK(bad.status == 1);
  CHECK(line_count(bad.err) == 1);
  CHECK_THAT(bad.err, Contains("layout"));
  CHECK_FALSE(fs::exists(never));
}

TEST_CASE("report goes on past a sort that does not fit and says what it would need", "[cli][memory]") {
  // At 45M the thesis layout of cornell holds its line space with the
  // intersection sort's lists and distances (38.8 MiB in all) but not with
  // the projection sort's two of each (56.8 MiB): the report is written, the
  // projection sort's cells name its need, and the other sorts' rows are there.
  const fs::path out = scratch() / "report_refused";
  fs::remove_all(out);
  const Result r = run_linespace("report cornell -o " + out.string() +
                                 " --frames 1 --size 16x16 --layout thesis --line-space all --no-defaults --max-memory 45M");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Contains("the projection sort does not fit"));
  CHECK_FALSE(fs::exists(out / "cornell_defaults.json"));
  const nlohmann::json j = read_json(out / "cornell.json");
  bool refused = false;
  for (const auto& b : j["builds"])
    if (b["sort"] == "projection") {
      refused = b.contains("refused");
      CHECK(b["predicted_bytes"].get<double>() > b["limit_bytes"].get<double>());
      CHECK(b["limit_bytes"].get<double>() == 45.0 * (1 << 20));
    }
  CHECK(refused);
  int projection_rows = 0, intersection_rows = 0;
  for (const auto& row : j["rows"]) {
    projection_rows += row["sort"] == "projection";
    intersection_rows += row["sort"] == "intersection";
  }
  CHECK(projection_rows == 0);
  CHECK(intersection_rows == 6);
  std::ifstream in(out / "report.md");
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK_THAT(md, Contains("does not fit: needs"));
}

TEST_CASE("bench times the line space with each method of --traces on the lists each needs", "[cli]") {
  const fs::path dir = scratch();
  const fs::path json_path = dir / "bench_traces.json";
  fs::remove(json_path);
  const Result r = run_linespace(
      "bench cornell --size 32x32 --frames 1 --backends reference --line-space all "
      "--traces closest,exact-early-out,first-candidate,first-candidate+plane --sort projection --json " +
      json_path.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  const nlohmann::json j = read_json(json_path);
  std::map<std::string, nlohmann::json> line_space_rows;  // by trace method
  for (const auto& run : j["runs"]) {
    CHECK(run.contains("trace"));
    CHECK(run.contains("sort"));
    CHECK(run.contains("ray_kind"));
    if (run["structure"] == "linespace")
      line_space_rows[run["trace"].get<std::string>() + (run["plane"].get<bool>() ? "+plane" : "")] = run;
    else CHECK(run["trace"] == "closest");
  }
  REQUIRE(line_space_rows.size() == 4);
  // The plane variant reads the lists of the row before it: one build for both.
  CHECK(line_space_rows["first-candidate+plane"]["sort"] == "projection");
  CHECK(line_space_rows["first-candidate+plane"]["build_ms"] == line_space_rows["first-candidate"]["build_ms"]);
  CHECK(line_space_rows["first-candidate"]["build_ms"] != line_space_rows["exact-early-out"]["build_ms"]);
  CHECK(line_space_rows["closest"]["sort"] == "projection");
  CHECK(line_space_rows["first-candidate"]["sort"] == "projection");
  CHECK(line_space_rows["exact-early-out"]["sort"] == "depth-bound");  // whatever --sort says
  const double closest = line_space_rows["closest"]["triangle_tests_per_ray"];
  CHECK(line_space_rows["exact-early-out"]["triangle_tests_per_ray"].get<double>() <= closest);
  CHECK(line_space_rows["first-candidate"]["triangle_tests_per_ray"].get<double>() < closest);
  CHECK_THAT(r.err, Contains("linespace (exact-early-out, depth-bound sort)"));

  check_refused("bench cornell --size 16x16 --frames 1 --backends reference", json_path,
                {{"--traces closest,fastest", "trace method"}, {"--traces closest+plane", "--plane"},
                 {"--sort random", "sort"}});
}

TEST_CASE("the compact layout takes at most a quarter of the thesis layout's bytes on the teapot", "[cli][compact]") {
  // The target of issue 11, on a shared scene at its own settings (grid 32 x N 5,
  // a line space in every non-empty voxel): every buffer of the frame's structure.
  const std::string teapot = std::string(test_source_dir()) + "/scenes/teapot.json";
  LS_SKIP_UNLESS(!ls::test::shared_scene_file("teapot.obj").empty(), "teapot.obj under ../shared/scenes");
  std::map<std::string, uint64_t> bytes;
  for (const char* layout : {"thesis", "compact"}) {
    const fs::path json = scratch() / (std::string("bytes_") + layout + ".json");
    const Result r = run_linespace("render " + teapot + " --size 8x8 --line-space all --layout " + layout +
                                   " -o " + (scratch() / "bytes.png").string() + " --json " + json.string());
    INFO(r.err);
    REQUIRE(r.status == 0);
    bytes[layout] = read_json(json)["bytes_total"].get<uint64_t>();
  }
  INFO("compact " << bytes["compact"] << " B, thesis " << bytes["thesis"] << " B");
  CHECK(bytes["compact"] > 0);
  CHECK(bytes["compact"] * 4 <= bytes["thesis"]);
}

TEST_CASE("dump makes its folder whole or not at all, and replaces only an earlier dump", "[cli]") {
  const fs::path dir = scratch() / "dump_whole";
  fs::remove_all(dir);
  // Killed while it writes its buffers (cornell's thesis layout at N = 5 on a
  // 24 grid: about 150 MB): as soon as the first buffer file is there, in DIR
  // or beside it, the process is killed. No DIR is left, at most its
  // .partial-PID folder.
  REQUIRE(ls::test::killed_while_writing("dump cornell --grid 24 --patches 5 --layout thesis --line-space all -o " +
                                             dir.string(),
                                         dir, "*.bin"));  // it was still writing
  CHECK_FALSE(fs::exists(dir));
  // Complete: the folder is there; a second dump replaces it.
  REQUIRE(run_linespace("dump cornell --layout thesis -o " + dir.string()).status == 0);
  CHECK(fs::exists(dir / "lineSpaces.bin"));
  REQUIRE(run_linespace("dump cornell --layout compact -o " + dir.string()).status == 0);
  CHECK(fs::exists(dir / "lsCompact.bin"));
  CHECK_FALSE(fs::exists(dir / "lineSpaces.bin"));
  // A folder with anything else in it is refused with one line, and left as it was.
  std::ofstream(dir / "notes.txt") << "mine\n";
  const Result refused = run_linespace("dump cornell -o " + dir.string());
  CHECK(refused.status == 1);
  CHECK(line_count(refused.err) == 1);
  CHECK_THAT(refused.err, Contains("is not an earlier dump"));
  CHECK(fs::exists(dir / "notes.txt"));
  CHECK(fs::exists(dir / "lsCompact.bin"));
  // A bad scene makes no folder at all.
  fs::remove_all(dir);
  CHECK(run_linespace("dump no_such_scene.json -o " + dir.string()).status == 1);
  CHECK_FALSE(fs::exists(dir));
  for (const auto& entry : fs::directory_iterator(scratch()))
    CHECK(entry.path().filename().string().rfind("dump_whole.partial-", 0) == std::string::npos);
}

TEST_CASE("report and accuracy --images make their folders whole or not at all", "[cli]") {
  const fs::path dir = scratch() / "report_whole";
  fs::remove_all(dir);
  const std::string report = "report cornell --frames 1 --size 48x48 -o " + dir.string();
  // Killed as soon as the first row's image is written, in the scene's folder
  // inside DIR or inside its .partial-PID folder: no DIR is left.
  REQUIRE(ls::test::killed_while_writing(report, dir, "cornell/*.png"));
  CHECK_FALSE(fs::exists(dir));
  // Complete: report.md with the scene's files; a second report replaces it.
  REQUIRE(run_linespace(report).status == 0);
  CHECK(fs::exists(dir / "report.md"));
  CHECK(fs::exists(dir / "cornell" / "grid.png"));
  REQUIRE(run_linespace(report).status == 0);
  // Refused part-way (the second scene fails to load after the folder is
  // staged and the first scene loaded): one line, and the earlier report is
  // left as it was.
  std::ofstream(dir / "cornell" / "mark.png") << "earlier";
  const Result bad = run_linespace(report + " --no-defaults no_such_scene.json");
  CHECK(bad.status == 1);
  CHECK(line_count(bad.err) == 1);
  CHECK_THAT(bad.err, Contains("no_such_scene"));
  CHECK(fs::exists(dir / "cornell" / "mark.png"));
  // A folder that holds anything else is never replaced.
  std::ofstream(dir / "notes.txt") << "mine\n";
  const Result refused = run_linespace(report);
  CHECK(refused.status == 1);
  CHECK(line_count(refused.err) == 1);
  CHECK_THAT(refused.err, Contains("is not an earlier report"));
  CHECK(fs::exists(dir / "notes.txt"));

  // accuracy --images: a failed run leaves no folder; a complete one holds every row's images.
  const fs::path images = scratch() / "accuracy_images";
  fs::remove_all(images);
  const std::string accuracy = "accuracy cornell --size 16x16 --frames 1 --images " + images.string();
  CHECK(run_linespace(accuracy + " --backend bogus").status == 1);
  CHECK_FALSE(fs::exists(images));
  REQUIRE(run_linespace(accuracy).status == 0);
  CHECK(fs::exists(images / "grid_diff.png"));
  std::ofstream(images / "notes.txt") << "mine\n";
  const Result kept = run_linespace(accuracy);
  CHECK(kept.status == 1);
  CHECK_THAT(kept.err, Contains("--images DIR"));
  CHECK(fs::exists(images / "notes.txt"));
  for (const auto& entry : fs::directory_iterator(scratch())) {
    const std::string name = entry.path().filename().string();
    CHECK(name.find(".partial-") == std::string::npos);
  }
}

TEST_CASE("a build that would exceed the memory limit is refused with one line, before it allocates", "[cli][memory]") {
  const fs::path dir = scratch();
  const fs::path json_path = dir / "memory.json";
  const std::string image = " -o " + (dir / "memory.png").string();
  // Cornell with a line space in every voxel, thesis layout (24 grid cells on
  // the longest axis, N = 5): the line space's entries alone are about 12 MiB,
  // its candidate lists about 9 MiB more, the projection sort's lists and
  // distances four times those. Each limit below stops a different step.
  const std::string render = "render cornell --line-space all --layout thesis" + image;
  check_refused(render, json_path,
                {{"--max-memory 2M", "the line space of"},                    // its entries
                 {"--max-memory 16M", "the line space's candidate lists"},    // its lists, as they grow
                 {"--max-memory 30M --sort projection --trace first-candidate", "the projection sort's lists"},
                 {"--max-memory 100M --grid 400", "the voxel grid's"},        // 64M voxels
                 {"--max-memory 2M --backend opencl", "the line space of"},
                 {"--max-memory 100M --grid 400 --backend opencl", "the voxel grid's"},  // its read-back to the host
                 {"--max-memory 0", "--max-memory expects"},
                 {"--max-memory 12X", "--max-memory expects"},
                 // The OpenCL device's limits, lowered: each names the step, the need and where the limit
                 // comes from. At 16M the largest buffer binds, first the voxel grid's at --grid 200,
                 // then the line space's entries (12.1 MiB in one buffer); at 20M the trace structure.
                 {"--max-device-memory 16M --grid 200 --backend opencl", "the voxel grid build needs a buffer of"},
                 {"--max-device-memory 4M --backend opencl",
                  "CL_DEVICE_MAX_MEM_ALLOC_SIZE lowered to 4194304 bytes by --max-device-memory"},
                 {"--max-device-memory 20M --backend opencl", "tracing this structure needs"},
                 {"--max-device-memory 0", "--max-device-memory expects"}});
  CHECK_FALSE(fs::exists(dir / "memory.png"));
  // Each refusal names the need, the limit and how to lower the need.
  const Result r = run_linespace(render + " --max-memory 2M");
  CHECK_THAT(r.err, Contains("needs 11."));
  CHECK_THAT(r.err, Contains("more than the memory limit of 2.00 MiB (--max-memory)"));
  CHECK_THAT(r.err, Contains("use a coarser --grid or fewer --patches"));
  // Under a limit it fits, the same build renders; on a device lowered to 30M too.
  REQUIRE(run_linespace(render + " --max-memory 64M --json " + json_path.string()).status == 0);
  CHECK(fs::exists(dir / "memory.png"));
  fs::remove(dir / "memory.png");
  REQUIRE(run_linespace(render + " --backend opencl --max-device-memory 30M --size 32x32").status == 0);
  CHECK(fs::exists(dir / "memory.png"));
}
