// `linespace play`: a camera path traced frame by frame. Frame k of play is
// the frame `render --camera` traces at frame k's camera, pixel for pixel
// (the structure built once, the rays of each camera made in the same grid
// space); the JSON holds one entry per frame and the summary; bad paths,
// options and image patterns get one line and exit status 1 with no frame
// written.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "common/outputs/output_files.h"
#include "gpu/opencl_context.h"
#include "test_inputs.h"

namespace {

namespace fs = std::filesystem;
using ls::test::run_linespace;

fs::path scratch() { return ls::test::cli_scratch() / "play"; }

void write_file(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

std::vector<uint8_t> image(const fs::path& p) {
  int w = 0, h = 0;
  return ls::read_image(p.string(), w, h);
}

// Play `scene` along `path` with `options`, then render frames `check` at
// their cameras (written from the play JSON as camera files) with the same
// options: each must equal play's image, and the frames must not all be alike.
void check_play_equals_render(const std::string& scene, const std::string& path, const std::string& options,
                              const std::vector<int>& check) {
  const fs::path dir = scratch();
  fs::remove_all(dir);
  fs::create_directories(dir / "frames");
  const auto played = run_linespace("play " + scene + " --path " + path + " " + options + " -o " +
                                    (dir / "frames" / "f%03d.png").string() + " --json " + (dir / "play.json").string());
  INFO("play: " << played.err);
  REQUIRE(played.status == 0);
  const nlohmann::json j = read_json(dir / "play.json");
  for (int k : check) {
    INFO("frame " << k);
    const fs::path camera = dir / ("camera" + std::to_string(k) + ".json");
    write_file(camera, nlohmann::json{{"camera", j["frames"][k]["camera"]}}.dump());
    const fs::path rendered = dir / ("render" + std::to_string(k) + ".png");
    const auto r = run_linespace("render " + scene + " " + options + " --camera " + camera.string() + " -o " +
                                 rendered.string());
    INFO("render: " << r.err);
    REQUIRE(r.status == 0);
    char name[16];
    std::snprintf(name, sizeof name, "f%03d.png", k);
    CHECK(image(dir / "frames" / name) == image(rendered));
  }
  // The path moves the camera: the first and the last checked frame differ.
  char first[16], last[16];
  std::snprintf(first, sizeof first, "f%03d.png", check.front());
  std::snprintf(last, sizeof last, "f%03d.png", check.back());
  CHECK(image(dir / "frames" / first) != image(dir / "frames" / last));
}

}  // namespace

TEST_CASE("play: frame k equals render at frame k's camera (orbit and keyframes)", "[play][cli]") {
  SECTION("orbit, reference line space") { check_play_equals_render("cornell", "orbit:6", "--size 64x64", {0, 1, 5}); }
  SECTION("orbit, sorted lists and an approximate method without shadows") {
    check_play_equals_render("cornell", "orbit:5", "--size 48x40 --sort intersection --trace first-nk --k 3 --no-shadows",
                             {0, 4});
  }
  SECTION("keyframes, interpolated frames included") {
    const fs::path keys = ls::test::cli_scratch() / "keys.json";
    write_file(keys, R"({"frames": 5, "keyframes": [
      {"eye": [278, 273, -800], "target": [278, 273, 0]},
      {"eye": [150, 400, -600], "target": [278, 200, 280], "fov_y": 50},
      {"eye": [400, 300, -500], "target": [278, 273, 280], "up": [0.1, 1, 0]}]})");
    check_play_equals_render("cornell", keys.string(), "--size 40x40", {0, 1, 2, 3, 4});
  }
  SECTION("orbit on OpenCL") {
    LS_SKIP_UNLESS(!ls::list_opencl_devices().empty(), "an OpenCL platform and device");
    check_play_equals_render("cornell", "orbit:4", "--size 48x48 --backend opencl", {0, 3});
  }
}

TEST_CASE("play: frame 0 of the orbit is the scene's camera, and the JSON and the summary hold every frame", "[play][cli]") {
  const fs::path dir = scratch();
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto played = run_linespace("play cornell --path orbit:3 --size 32x32 -o " + (dir / "%d.png").string() +
                                    " --json " + (dir / "p.json").string());
  REQUIRE(played.status == 0);
  CHECK(played.err.find("play cornell: 3 frames 32x32") != std::string::npos);
  CHECK(played.err.find("median") != std::string::npos);
  CHECK(played.err.find("worst") != std::string::npos);
  const auto rendered = run_linespace("render cornell --size 32x32 -o " + (dir / "scene.png").string());
  REQUIRE(rendered.status == 0);
  CHECK(image(dir / "0.png") == image(dir / "scene.png"));

  const nlohmann::json j = read_json(dir / "p.json");
  CHECK(j["scene"] == "cornell");
  CHECK(j["backend"] == "reference");
  CHECK(j["size"] == nlohmann::json::array({32, 32}));
  CHECK(j["path"] == "orbit:3");
  REQUIRE(j["frames"].size() == 3);
  double worst_ms = 0;
  for (int k = 0; k < 3; ++k) {
    const nlohmann::json& f = j["frames"][k];
    CHECK(f["index"] == k);
    CHECK(f["frame_ms"].get<double>() > 0);
    CHECK(f["rays_per_s"].get<double>() > 0);
    CHECK(f["triangle_tests_per_ray"].get<double>() > 0);
    worst_ms = std::max(worst_ms, f["frame_ms"].get<double>());
  }
  CHECK(j["worst_fps"].get<double>() == Approx(1000.0 / worst_ms));
  CHECK(j["median_fps"].get<double>() >= j["worst_fps"].get<double>());
}

TEST_CASE("play and render --camera reject bad input with one line and write no frame", "[play][cli]") {
  const fs::path dir = scratch();
  fs::remove_all(dir);
  fs::create_directories(dir / "frames");
  write_file(dir / "broken.json", "{\"frames\": 3, \"keyframes\": [");
  write_file(dir / "badkey.json", R"({"frames": 3, "keyframes": [{"eye": [0, 0, 1], "target": [0, 0, 0], "zoom": 2}]})");
  write_file(dir / "noframes.json", R"({"keyframes": [{"eye": [0, 0, 1], "target": [0, 0, 0]}]})");
  // Frame 1, half way, has its eye on the target.
  write_file(dir / "degenerate.json", R"({"frames": 3, "keyframes": [
    {"eye": [0, 0, 1], "target": [0, 0, 0]}, {"eye": [0, 0, -1], "target": [0, 0, 0]}]})");
  write_file(dir / "badcamera.json", R"({"camera": {"eye": [1, 2, 3], "target": [1, 2, 3]}})");
  const std::string frames = " -o " + (dir / "frames" / "%04d.png").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"play cornell" + frames, "--path"},
      {"play cornell --path orbit:0" + frames, "orbit:0"},
      {"play cornell --path orbit" + frames, "orbit"},
      {"play cornell --path " + (dir / "missing.json").string() + frames, "missing.json: not found"},
      {"play cornell --path " + dir.string() + frames, "is a directory"},
      {"play cornell --path " + (dir / "broken.json").string() + frames, "not valid JSON"},
      {"play cornell --path " + (dir / "badkey.json").string() + frames, "keyframes[0].zoom"},
      {"play cornell --path " + (dir / "noframes.json").string() + frames, "'frames'"},
      {"play cornell --path " + (dir / "degenerate.json").string() + frames, "frame 1"},
      {"play cornell --path orbit:3 --no-such-option" + frames, "--no-such-option"},
      {"play cornell --path orbit:3 --trace nearest" + frames, "nearest"},
      {"play cornell --path orbit:3 -o " + (dir / "frames" / "still.png").string(), "%d"},
      {"play cornell --path orbit:3 -o " + (dir / "frames" / "%d_%d.png").string(), "%d"},
      {"play cornell --path orbit:3 -o " + (dir / "nowhere" / "deeper" / "%d.png").string(), "does not exist"},
      {"play cornell --path orbit:3 -o " + (dir / "f%d" / "a.png").string(), "not in its folder"},
      {"render cornell --camera " + (dir / "badcamera.json").string() + " -o " + (dir / "frames" / "r.png").string(),
       "camera.target"},
      {"render cornell --camera " + (dir / "missing.json").string() + " -o " + (dir / "frames" / "r.png").string(),
       "camera file"},
  };
  for (const auto& [arguments, mentions] : cases) {
    const auto r = run_linespace(arguments);
    INFO("linespace " << arguments << " -> " << r.err);
    CHECK(r.status == 1);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.find(mentions) != std::string::npos);
    CHECK(fs::is_empty(dir / "frames"));
  }
}

TEST_CASE("play writes its frames folder whole or not at all, and replaces only earlier frames", "[play][cli]") {
  const fs::path dir = scratch() / "frames_whole";
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  const std::string play = "play cornell --path orbit:200 --size 48x48 -o " + (dir / "f%03d.png").string();
  // Killed as soon as its first frame is written, in FOLDER or beside it: no FOLDER is left.
  REQUIRE(ls::test::killed_while_writing(play, dir, "f*.png"));
  CHECK_FALSE(fs::exists(dir));
  // Complete: every frame; a second, shorter run replaces the whole folder.
  REQUIRE(run_linespace("play cornell --path orbit:3 --size 16x16 -o " + (dir / "f%03d.png").string()).status == 0);
  CHECK(fs::exists(dir / "f002.png"));
  REQUIRE(run_linespace("play cornell --path orbit:2 --size 16x16 -o " + (dir / "f%03d.png").string()).status == 0);
  CHECK(fs::exists(dir / "f001.png"));
  CHECK_FALSE(fs::exists(dir / "f002.png"));
  // A folder holding anything but this pattern's frames is refused and left as it was.
  std::ofstream(dir / "holiday.png") << "mine";
  const auto refused = run_linespace("play cornell --path orbit:2 --size 16x16 -o " + (dir / "f%03d.png").string());
  INFO(refused.err);
  CHECK(refused.status == 1);
  CHECK(std::count(refused.err.begin(), refused.err.end(), '\n') == 1);
  CHECK(refused.err.find("earlier frames f%03d.png") != std::string::npos);
  CHECK(fs::exists(dir / "holiday.png"));
  CHECK(fs::exists(dir / "f001.png"));
}

TEST_CASE("play --preview F traces every frame at 1/F of each side, shown enlarged as view shows it while moving", "[play][cli]") {
  const fs::path dir = scratch() / "preview";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // 100 x 80 at F = 3: 33 x 26 pixels traced; frame 0 of the orbit is the scene's camera.
  const auto played = run_linespace("play cornell --path orbit:2 --size 100x80 --preview 3 -o " +
                                    (dir / "f%d.png").string() + " --json " + (dir / "p.json").string());
  INFO(played.err);
  REQUIRE(played.status == 0);
  CHECK(played.err.find("traced 33x26, preview 1/3") != std::string::npos);
  const nlohmann::json j = read_json(dir / "p.json");
  CHECK(j["preview"] == 3);
  CHECK(j["traced_size"] == nlohmann::json::array({33, 26}));
  CHECK(j["frames"][0]["rays"].get<uint64_t>() >= 33u * 26u);  // primary rays, shadow rays on top
  CHECK(j["frames"][0]["rays"].get<uint64_t>() < 100u * 80u);
  // Frame 0 is render's frame at the traced size, each pixel enlarged to a block.
  REQUIRE(run_linespace("render cornell --size 33x26 -o " + (dir / "small.png").string()).status == 0);
  int w = 0, h = 0, sw = 0, sh = 0;
  const std::vector<uint8_t> shown = ls::read_image((dir / "f0.png").string(), w, h);
  const std::vector<uint8_t> small = ls::read_image((dir / "small.png").string(), sw, sh);
  REQUIRE(w == 100);
  REQUIRE(h == 80);
  REQUIRE(sw == 33);
  REQUIRE(sh == 26);
  size_t differ = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        differ += shown[3 * (y * w + x) + c] != small[3 * ((y * sh / h) * sw + x * sw / w) + c];
  CHECK(differ == 0);
  // A factor outside 1..8 is refused with one line, before anything is built.
  for (const char* bad : {"0", "9", "auto", "2x"}) {
    const auto r = run_linespace(std::string("play cornell --path orbit:2 --preview ") + bad);
    INFO(bad << ": " << r.err);
    CHECK(r.status == 1);
    CHECK(r.err.find("--preview expects a factor from 1") != std::string::npos);
  }
}
