// `linespace view` in a real window under Xvfb (Mesa's software OpenGL): a
// script moves the camera, switches methods and takes screenshots, which the
// viewer reads back from the window's framebuffer. Each screenshot must equal
// `render` of the same camera and settings pixel for pixel (the window shows
// the traced frame at 1:1, not a rescaled copy), and switching the method
// must change the frame as the method does (first-candidate leaves holes,
// switching back to closest gives the exact frame again). With the reference
// and the OpenCL backend. Bad input (no display, bad script, bad setting)
// gets one line and exit status 1.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "common/outputs/output_files.h"
#include "gpu/opencl_context.h"
#include "test_inputs.h"

namespace {

namespace fs = std::filesystem;
using ls::test::run_command;
using ls::test::run_linespace;

fs::path scratch() { return ls::test::cli_scratch() / "view"; }

bool have_xvfb() { return std::system("command -v xvfb-run > /dev/null 2>&1") == 0; }

// A virtual X server of 24-bit colour for the command after it. The
// authority file is named (in this process' scratch folder): without one
// xvfb-run makes a temporary folder, and its removal at exit sometimes fails
// (a race with the server), which replaces the command's exit status by 5.
std::string xvfb_run() {
  return "xvfb-run -a -f " + (ls::test::cli_scratch() / "Xauthority").string() + " -s '-screen 0 1280x1024x24' ";
}

// `linespace view ARGUMENTS` under Xvfb.
ls::test::CliResult run_view(const std::string& arguments) {
  return run_command(xvfb_run() + std::string(LINESPACE_BINARY) + " view " + arguments);
}

// How many lines of `text` start with `prefix`.
long lines_from(const std::string& text, const std::string& prefix) {
  long n = 0;
  for (size_t at = 0; at < text.size(); at = text.find('\n', at) + 1) {
    if (text.compare(at, prefix.size(), prefix) == 0) ++n;
    if (text.find('\n', at) == std::string::npos) break;
  }
  return n;
}

std::vector<uint8_t> image(const fs::path& p) {
  int w = 0, h = 0;
  return ls::read_image(p.string(), w, h);
}

// The screenshots of one scripted run against `render` with the same settings.
void check_screenshots_equal_render(const std::string& backend) {
  const fs::path dir = scratch() / backend;
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto at = [&](const std::string& name) { return (dir / name).string(); };
  // Cornell at 128 x 128 with a line space in every voxel, so that the trace
  // methods differ (with the automatic rule no voxel of cornell gets one).
  const std::string settings = "cornell --size 128x128 --line-space all --backend " + backend;
  std::ofstream(dir / "script.txt") << "# the scene's camera, then a moved one\n"
                                    << "screenshot " << at("scene.png") << "\n"
                                    << "orbit 30 10\nzoom 2\nfly 0 1 0\n"
                                    << "screenshot " << at("moved.png") << "\n"
                                    << "save-camera " << at("moved.json") << "\n"
                                    << "set sort intersection\nset trace first-candidate\n"
                                    << "screenshot " << at("first_candidate.png") << "\n"
                                    << "set overlay on\n"
                                    << "screenshot " << at("overlay.png") << "\n"
                                    << "set overlay off\nset trace closest\nset sort none\n"
                                    << "screenshot " << at("closest_again.png") << "\n"
                                    << "quit\n";
  const auto viewed = run_view(settings + " --script " + at("script.txt"));
  INFO("view: " << viewed.err);
  REQUIRE(viewed.status == 0);

  // render of the same cameras and settings.
  auto render = [&](const std::string& options, const std::string& out) {
    const auto r = run_linespace("render " + settings + " " + options + " -o " + at(out));
    INFO("render " << options << ": " << r.err);
    REQUIRE(r.status == 0);
    return image(dir / out);
  };
  const std::string moved = "--camera " + at("moved.json");
  CHECK(image(dir / "scene.png") == render("", "render_scene.png"));
  const std::vector<uint8_t> exact = render(moved, "render_moved.png");
  CHECK(image(dir / "moved.png") == exact);
  const std::vector<uint8_t> approximate =
      render(moved + " --sort intersection --trace first-candidate", "render_first_candidate.png");
  CHECK(image(dir / "first_candidate.png") == approximate);
  // The moves moved the camera; the method switch changed the frame and back.
  CHECK(image(dir / "scene.png") != image(dir / "moved.png"));
  CHECK(approximate != exact);
  CHECK(image(dir / "closest_again.png") == exact);
  // The overlay shows the difference image, not the frame.
  CHECK(image(dir / "overlay.png") != approximate);
}

}  // namespace

TEST_CASE("view: scripted screenshots equal render of the same camera and settings", "[view][cli]") {
  LS_SKIP_UNLESS(have_xvfb(), "xvfb-run (Debian package xvfb)");
  SECTION("reference") { check_screenshots_equal_render("reference"); }
  SECTION("opencl") {
    LS_SKIP_UNLESS(!ls::list_opencl_devices().empty(), "an OpenCL platform and device");
    check_screenshots_equal_render("opencl");
  }
}

TEST_CASE("view: no display, a bad script or a bad setting get one line and exit 1", "[view][cli]") {
  const fs::path dir = scratch();
  fs::create_directories(dir);
  std::ofstream(dir / "ok.txt") << "screenshot " << (dir / "never.png").string() << "\nquit\n";
  std::ofstream(dir / "unknown.txt") << "orbit 10 0\njump 3\n";
  std::ofstream(dir / "numbers.txt") << "orbit ten 0\n";
  std::ofstream(dir / "setting.txt") << "set colour red\n";
  std::ofstream(dir / "switch.txt") << "set shadows maybe\n";
  std::ofstream(dir / "value.txt") << "screenshot " << (dir / "never.png").string() << "\nset trace nearest\n";
  std::ofstream(dir / "combination.txt") << "set structure grid\nset sort projection\n";
  const std::string bin = LINESPACE_BINARY;
  std::vector<std::pair<std::string, std::string>> cases = {
      {"env -u DISPLAY -u WAYLAND_DISPLAY " + bin + " view cornell --size 32x32 --script " + (dir / "ok.txt").string(),
       "DISPLAY is not set"},
      {bin + " view cornell --script " + (dir / "missing.txt").string(), "missing.txt: not found"},
      {bin + " view cornell --script " + (dir / "unknown.txt").string(), "line 2: unknown step 'jump'"},
      {bin + " view cornell --script " + (dir / "numbers.txt").string(), "'ten' is not a number"},
      {bin + " view cornell --script " + (dir / "setting.txt").string(), "no such setting"},
      {bin + " view cornell --script " + (dir / "switch.txt").string(), "on or off"},
      {bin + " view cornell --no-such-option", "--no-such-option"},
      {bin + " view cornell --trace nearest", "nearest"},
      // A bad setting or combination is found before the window opens, however late in the script.
      {bin + " view cornell --script " + (dir / "value.txt").string(), "line 2: unknown trace method 'nearest'"},
      {bin + " view cornell --script " + (dir / "combination.txt").string(), "line 2: --sort and --trace need"},
  };
  const auto check_refused = [&dir](const std::string& command, const std::string& mentions) {
    const auto r = run_command(command);
    INFO(command << " -> " << r.err);
    CHECK(r.status == 1);
    // One line of ours: the view's build lines come before a run-time error.
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') - lines_from(r.err, "view: ") == 1);
    CHECK(lines_from(r.err, "linespace: ") == 1);
    CHECK(r.err.find(mentions) != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "never.png"));
  };
  for (const auto& [command, mentions] : cases) check_refused(command, mentions);
  // A screenshot that cannot be written ends the run in its window (which needs Xvfb).
  LS_SKIP_UNLESS(have_xvfb(), "xvfb-run (Debian package xvfb)");
  std::ofstream(dir / "nowhere.txt") << "screenshot " << (dir / "no_folder" / "x.png").string() << "\n";
  check_refused(xvfb_run() + bin + " view cornell --size 32x32 --script " + (dir / "nowhere.txt").string(),
                "does not exist");
}
