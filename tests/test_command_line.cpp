// The command line: on bad input one line on stderr naming the problem, exit
// status 1, and no output file left behind; on good input, outputs that hold
// exactly the frame the library traces for the same scene and size.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "app/backend_factory.h"
#include "common/camera_rays.h"
#include "common/output_files.h"
#include "common/scene_loader.h"

namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

struct Result {
  int status;
  std::string err, out;
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A folder of this test process alone (ctest runs test cases in parallel).
fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / ("linespace_cli_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

// Run the built linespace binary with `arguments`, capturing stderr and stdout.
Result run_linespace(const std::string& arguments) {
  const fs::path err_file = scratch() / "stderr.txt", out_file = scratch() / "stdout.txt";
  const std::string command =
      std::string(LINESPACE_BINARY) + " " + arguments + " 2> " + err_file.string() + " > " + out_file.string();
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_file(err_file), read_file(out_file)};
}

void write_file(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

int line_count(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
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
  std::ifstream json_file(dir / "c.json");
  const nlohmann::json json = nlohmann::json::parse(json_file);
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
  const Result same = run_linespace("compare " + (dir / "c.ids").string() + " " + (dir / "c.ids").string());
  CHECK(same.status == 0);
  CHECK_THAT(same.out, Contains("0 of 3072 pixels differ"));
  const Result three = run_linespace("compare " + (dir / "c.ids").string() + " " + (dir / "changed.ids").string());
  CHECK(three.status == 0);
  CHECK_THAT(three.out, Contains("3 of 3072 pixels differ"));
}
