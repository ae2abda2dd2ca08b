// `linespace view` in a real window under Xvfb (Mesa's software OpenGL): a
// script moves the camera, switches methods and takes screenshots, which the
// viewer reads back from the window's framebuffer. Each screenshot must equal
// `render` of the same camera and settings pixel for pixel (the window shows
// every texel as a block of its own colour, read back at the texels' centres),
// the frame fills the window's free area with its aspect ratio kept, at any
// window size, and switching the method
// must change the frame as the method does (first-candidate leaves holes,
// switching back to closest gives the exact frame again). With the reference
// and the OpenCL backend. Bad input (no display, bad script, bad setting)
// gets one line and exit status 1.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "common/outputs/output_files.h"
#include "gpu/opencl_context.h"
#include "test_inputs.h"
#include "test_paths.h"

namespace {

namespace fs = std::filesystem;
using ls::test::run_command;
using ls::test::run_linespace;

fs::path scratch() { return ls::test::cli_scratch() / "view"; }

bool have_xvfb() { return std::system("command -v Xvfb > /dev/null 2>&1") == 0; }

// A private virtual X server of 24-bit colour for the command after it
// (tests/with_xvfb.sh: the server picks a free display, so parallel tests do
// not race for one; xvfb-run's clean-up sometimes replaced a command's exit
// status by 5).
std::string with_xvfb() { return std::string("sh ") + test_source_dir() + "/tests/with_xvfb.sh "; }

// `linespace view ARGUMENTS` under Xvfb.
ls::test::CliResult run_view(const std::string& arguments) {
  return run_command(with_xvfb() + std::string(test_binary_path()) + " view " + arguments);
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
  // Every move is traced as a preview at a quarter of each side; the frame of
  // each screenshot, the camera at rest, is the full frame again.
  const auto viewed = run_view(settings + " --preview 4 --script " + at("script.txt"));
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
  LS_SKIP_UNLESS(have_xvfb(), "Xvfb (Debian package xvfb)");
  SECTION("reference") { check_screenshots_equal_render("reference"); }
  SECTION("opencl") {
    LS_SKIP_UNLESS(!ls::list_opencl_devices().empty(), "an OpenCL platform and device");
    check_screenshots_equal_render("opencl");
  }
}

TEST_CASE("view: the frame fills the window's free area with its aspect ratio, at two window sizes", "[view][cli]") {
  LS_SKIP_UNLESS(have_xvfb(), "Xvfb (Debian package xvfb)");
  const fs::path dir = scratch() / "fill";
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto at = [&](const std::string& name) { return (dir / name).string(); };
  // A frame wider than high; one window where the free area's width binds the
  // frame, one where its height does.
  const int frame_w = 128, frame_h = 96, panel = 330;  // the panel's column (viewer/viewer_window.cpp)
  const std::vector<std::pair<int, int>> windows = {{800, 600}, {1100, 400}};
  std::ofstream script(dir / "script.txt");
  for (size_t i = 0; i < windows.size(); ++i)
    script << "window " << windows[i].first << " " << windows[i].second << "\n"
           << "screenshot-window " << at("window" + std::to_string(i) + ".png") << "\n"
           << "screenshot " << at("frame" + std::to_string(i) + ".png") << "\n";
  script.close();
  const std::string settings = "cornell --size " + std::to_string(frame_w) + "x" + std::to_string(frame_h);
  const auto viewed = run_view(settings + " --script " + at("script.txt"));
  INFO("view: " << viewed.err);
  REQUIRE(viewed.status == 0);
  REQUIRE(run_linespace("render " + settings + " -o " + at("render.png")).status == 0);
  const std::vector<uint8_t> rendered = image(dir / "render.png");
  // The window's background (glClearColor 0.12) is no colour of the frame, so
  // the frame is where the free area is not background.
  const uint8_t background = 31;
  auto is_background = [&](const std::vector<uint8_t>& rgb, size_t pixel) {
    return rgb[3 * pixel] == background && rgb[3 * pixel + 1] == background && rgb[3 * pixel + 2] == background;
  };
  size_t background_in_frame = 0;
  for (size_t p = 0; p < rendered.size() / 3; ++p) background_in_frame += is_background(rendered, p);
  REQUIRE(background_in_frame == 0);

  for (size_t i = 0; i < windows.size(); ++i) {
    const auto [window_w, window_h] = windows[i];
    INFO("window " << window_w << " x " << window_h);
    int w = 0, h = 0;
    const std::vector<uint8_t> shot = ls::read_image(at("window" + std::to_string(i) + ".png"), w, h);
    REQUIRE(w == window_w);
    REQUIRE(h == window_h);
    // The frame's box: the pixels of the free area that are not background.
    const int free_w = window_w - panel;
    int x0 = free_w, y0 = h, x1 = -1, y1 = -1;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < free_w; ++x)
        if (!is_background(shot, static_cast<size_t>(y) * w + x))
          x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    const int box_w = x1 - x0 + 1, box_h = y1 - y0 + 1;
    INFO("frame drawn at " << x0 << "," << y0 << " size " << box_w << " x " << box_h);
    // It fills the free area along one side and stays inside it along the other...
    const bool width_binds = free_w * frame_h <= h * frame_w;
    CHECK((width_binds ? box_w : box_h) == (width_binds ? free_w : h));
    CHECK(box_w <= free_w);
    CHECK(box_h <= h);
    // ... keeps the frame's aspect ratio to the pixel, is centred, and is whole:
    // no background pixel inside it.
    CHECK(std::abs(box_w * frame_h - box_h * frame_w) <= std::max(frame_w, frame_h));
    CHECK(std::abs(x0 - (free_w - 1 - x1)) <= 1);
    CHECK(std::abs(y0 - (h - 1 - y1)) <= 1);
    int holes = 0;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) holes += is_background(shot, static_cast<size_t>(y) * w + x);
    CHECK(holes == 0);
    // Its pixel at each texel's centre is that texel of render's frame, and
    // the screenshot of the frame is render's frame.
    std::vector<uint8_t> sampled(rendered.size());
    for (int y = 0; y < frame_h; ++y)
      for (int x = 0; x < frame_w; ++x) {
        const size_t from = static_cast<size_t>(y0 + (2 * y + 1) * box_h / (2 * frame_h)) * w +
                            (x0 + (2 * x + 1) * box_w / (2 * frame_w));
        std::copy_n(&shot[3 * from], 3, &sampled[3 * (static_cast<size_t>(y) * frame_w + x)]);
      }
    CHECK(sampled == rendered);
    CHECK(image(dir / ("frame" + std::to_string(i) + ".png")) == rendered);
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
  std::ofstream(dir / "window.txt") << "window 800 0.5\n";
  const std::string bin = test_binary_path();
  std::vector<std::pair<std::string, std::string>> cases = {
      {"env -u DISPLAY -u WAYLAND_DISPLAY " + bin + " view cornell --size 32x32 --script " + (dir / "ok.txt").string(),
       "DISPLAY is not set"},
      {bin + " view cornell --script " + (dir / "missing.txt").string(), "missing.txt: not found"},
      {bin + " view cornell --script " + (dir / "unknown.txt").string(), "line 2: unknown step 'jump'"},
      {bin + " view cornell --script " + (dir / "numbers.txt").string(), "'ten' is not a number"},
      {bin + " view cornell --script " + (dir / "setting.txt").string(), "no such setting"},
      {bin + " view cornell --script " + (dir / "switch.txt").string(), "on or off"},
      {bin + " view cornell --script " + (dir / "window.txt").string(), "'window' expects whole pixels"},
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
  LS_SKIP_UNLESS(have_xvfb(), "Xvfb (Debian package xvfb)");
  std::ofstream(dir / "nowhere.txt") << "screenshot " << (dir / "no_folder" / "x.png").string() << "\n";
  check_refused(with_xvfb() + bin + " view cornell --size 32x32 --script " + (dir / "nowhere.txt").string(),
                "does not exist");
  // So does a window too small for the panel and a frame.
  std::ofstream(dir / "small.txt") << "window 200 300\n";
  check_refused(with_xvfb() + bin + " view cornell --size 32x32 --script " + (dir / "small.txt").string(),
                "the window must be at least");
}
