// dump against the buffers of an earlier main: a faster exact build must not
// change one bit (issue 23). tests/dump_hashes/SCENE-LAYOUT.sha256 holds the
// SHA-256 of every file `dump scenes/SCENE.json --layout LAYOUT --line-space
// all` wrote at commit 6bbab1d (before the opposite faces' shafts were
// decided a row at a time), as `sha256sum` prints them; for the one shared
// mesh without a scene file, CornellBox-Original.obj, the dump of the mesh
// itself at --grid 8 --patches 5. Both backends must write exactly those files.
//
// The Cornell box and the teapot run with the suite; the bunny, the dragon
// and Sponza take minutes each and run on request:
//   build/linespace_tests "[dump-history-large]"
// and the full dragon (871k triangles; its thesis-layout dump is 2.1 GB,
// about 10 minutes) on its own request:
//   build/linespace_tests "[dump-history-full-dragon]"
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "cli_runner.h"
#include "test_inputs.h"
#include "test_paths.h"

namespace {

namespace fs = std::filesystem;
using ls::test::read_text_file;
using ls::test::run_command;
using ls::test::run_linespace;

// Dump `scene` (a scene file or mesh, with `options`) with `backend` at
// `layout` and compare the files' SHA-256 with the recorded ones of `name`
// (names and hashes, sorted by name).
void check_dump(const std::string& name, const std::string& scene, const std::string& options,
                const std::string& layout, const std::string& backend) {
  const fs::path out = ls::test::cli_scratch() / ("history-" + name + "-" + layout + "-" + backend);
  fs::remove_all(out);
  const ls::test::CliResult dump = run_linespace("dump " + scene + options + " --backend " + backend + " --layout " +
                                                 layout + " --line-space all -o " + out.string());
  INFO(name << ", " << layout << ", " << backend << ": " << dump.err);
  REQUIRE(dump.status == 0);
  const ls::test::CliResult hashes = run_command("cd " + out.string() + " && sha256sum * | sort -k2");
  REQUIRE(hashes.status == 0);
  const std::string expected =
      read_text_file(fs::path(test_source_dir()) / "tests" / "dump_hashes" / (name + "-" + layout + ".sha256"));
  REQUIRE(!expected.empty());
  CHECK(hashes.out == expected);
  fs::remove_all(out);
}

bool opencl_available() { return run_linespace("devices").status == 0; }

// Both layouts and both backends of scenes/SCENE.json (which loads `mesh`
// from ../shared/scenes, or no file when empty).
void check_scene(const std::string& scene, const std::string& mesh) {
  LS_SKIP_UNLESS(mesh.empty() || !ls::test::shared_scene_file(mesh).empty(), mesh + " under ../shared/scenes");
  LS_SKIP_UNLESS(opencl_available(), "an OpenCL platform and device");
  const std::string scene_file = std::string(test_source_dir()) + "/scenes/" + scene + ".json";
  for (const char* layout : {"thesis", "compact"})
    for (const char* backend : {"reference", "opencl"}) check_dump(scene, scene_file, "", layout, backend);
}

}  // namespace

TEST_CASE("dump: the Cornell box's buffers are those of before issue 23", "[dump-history][cli]") {
  check_scene("cornell", "");
}

TEST_CASE("dump: CornellBox-Original.obj's buffers are those of before issue 23", "[dump-history][cli]") {
  const std::string mesh = ls::test::shared_scene_file("CornellBox-Original.obj");
  LS_SKIP_UNLESS(!mesh.empty(), "CornellBox-Original.obj under ../shared/scenes");
  LS_SKIP_UNLESS(opencl_available(), "an OpenCL platform and device");
  for (const char* layout : {"thesis", "compact"})
    for (const char* backend : {"reference", "opencl"})
      check_dump("CornellBox-Original", mesh, " --grid 8 --patches 5", layout, backend);
}

TEST_CASE("dump: the teapot's buffers are those of before issue 23", "[dump-history][cli]") {
  check_scene("teapot", "teapot.obj");
}

TEST_CASE("dump: the bunny's buffers are those of before issue 23", "[.][dump-history-large]") {
  check_scene("bunny", "bun_zipper.ply");
}

TEST_CASE("dump: the dragon's buffers are those of before issue 23", "[.][dump-history-large]") {
  check_scene("dragon", "dragon_vrip_res2.ply");
}

TEST_CASE("dump: Sponza's buffers are those of before issue 23", "[.][dump-history-large]") {
  check_scene("sponza", "sponza_dabrovic.obj");
}

TEST_CASE("dump: the full dragon's buffers are those of before issue 23", "[.][dump-history-full-dragon]") {
  check_scene("dragon_full", "dragon_full_draco11.ply");
}
