// The command line on bad input: one line on stderr naming the problem, exit
// status 1, and no output file left behind.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

struct Result {
  int status;
  std::string err;
};

// A folder of this test process alone (ctest runs test cases in parallel).
fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / ("linespace_cli_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

// Run the built linespace binary with `arguments`, capturing stderr.
Result run_linespace(const std::string& arguments) {
  const fs::path err_file = scratch() / "stderr.txt";
  const std::string command = std::string(LINESPACE_BINARY) + " " + arguments + " 2> " + err_file.string() + " > /dev/null";
  const int raw = std::system(command.c_str());
  std::ifstream in(err_file);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, ss.str()};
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

TEST_CASE("render writes the image, ids and statistics", "[cli]") {
  const fs::path dir = scratch();
  const Result r = run_linespace("render cornell --size 64x48 -o " + (dir / "c.png").string() + " --ids " +
                                 (dir / "c.ids").string() + " --json " + (dir / "c.json").string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(fs::file_size(dir / "c.ids") == 64u * 48u * 4u);
  CHECK(fs::exists(dir / "c.png"));
  std::ifstream json(dir / "c.json");
  std::stringstream ss;
  ss << json.rdbuf();
  for (const char* key : {"\"scene\"", "\"backend\"", "\"structure\"", "\"triangles\"", "\"grid\"", "\"build_ms\"",
                          "\"render_ms\"", "\"rays\"", "\"triangle_tests\"", "\"bytes\""})
    CHECK(ss.str().find(key) != std::string::npos);
  const Result same = run_linespace("compare " + (dir / "c.ids").string() + " " + (dir / "c.ids").string());
  CHECK(same.status == 0);
}
