// play_command.cpp: `linespace play SCENE --path ...`: a camera path traced
// frame by frame without a window, the headless real-time benchmark.
//
// The structure is built once for the scene's lattice; each frame then only
// makes the primary rays of its camera (camera_path.h) in the same grid space
// (on the host, or on the device for OpenCL: common/portable/pinhole.h either way)
// and traces them with the built backend, exactly as `render --camera` traces
// one camera. Per frame it keeps the trace time (wall and the process' CPU
// time), rays per second and triangle tests per ray; the summary is the median
// and the worst frame rate. With -o FOLDER/NAME%04d.png the frames go into a
// folder of their own, written beside FOLDER and put in place once the last
// frame is written (common/outputs/output_files.h): a failed or killed run
// leaves no FOLDER, and an existing one is replaced only if it holds images of
// the pattern's format alone. A pattern without a folder writes into the
// current folder, each frame whole.
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/structure/backend_factory.h"
#include "app/options/backend_options.h"
#include "app/session/camera_path.h"
#include "app/session/preview.h"
#include "commands.h"
#include "app/options/scene_options.h"
#include "app/measure/scene_summary.h"
#include "common/scene_input/camera_file.h"
#include "common/error.h"
#include "common/outputs/output_files.h"

namespace ls {
namespace {

struct PlayArgs {
  std::string scene = "cornell";
  std::string path;
  RenderOptions options;
  SceneOverrides overrides;
  std::string images, json;
  std::string preview = "1";  // --preview F: every frame as view's moving frames
};

// An image name pattern with one printf-style integer conversion (%d, %4d,
// %04d) and "%%" for a literal percent sign.
class FramePattern {
 public:
  explicit FramePattern(const std::string& pattern) {
    bool found = false;
    for (size_t i = 0; i < pattern.size(); ++i) {
      if (pattern[i] != '%') {
        (found ? suffix_ : prefix_) += pattern[i];
        continue;
      }
      if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
        (found ? suffix_ : prefix_) += '%';
        ++i;
        continue;
      }
      // %[0][width]d
      size_t j = i + 1;
      if (j < pattern.size() && pattern[j] == '0') zero_ = true, ++j;
      size_t digits = j;
      while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j;
      if (j >= pattern.size() || pattern[j] != 'd' || j - digits > 2 || found)
        throw Error("-o expects an image name with one %d, %Nd or %0Nd for the frame index (e.g. frames/%04d.png), "
                    "got '" + pattern + "'");
      width_ = j > digits ? std::stoi(pattern.substr(digits, j - digits)) : 0;
      found = true;
      i = j;
    }
    if (!found)
      throw Error("-o expects an image name with %d, %Nd or %0Nd for the frame index (e.g. frames/%04d.png), got '" +
                  pattern + "'");
  }
  // Is `name` one this pattern makes (for some frame index)?
  bool matches(const std::string& name) const {
    if (name.size() <= prefix_.size() + suffix_.size() || name.compare(0, prefix_.size(), prefix_) != 0 ||
        name.compare(name.size() - suffix_.size(), suffix_.size(), suffix_) != 0)
      return false;
    const std::string number = name.substr(prefix_.size(), name.size() - prefix_.size() - suffix_.size());
    const size_t digits = number.find_first_not_of(' ');
    return digits != std::string::npos && number.find_first_not_of("0123456789", digits) == std::string::npos;
  }
  std::string operator()(int index) const {
    std::string number = std::to_string(index);
    if (static_cast<int>(number.size()) < width_) number.insert(0, width_ - number.size(), zero_ ? '0' : ' ');
    return prefix_ + number + suffix_;
  }

 private:
  std::string prefix_, suffix_;
  int width_ = 0;
  bool zero_ = false;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void run_play(const PlayArgs& args) {
  // Refuse a bad path, image pattern or image folder before anything is loaded or built.
  if (args.path.empty()) throw Error("play needs --path orbit:F or --path FILE.json");
  const CameraPath path = parse_camera_path(args.path);
  const int preview = parse_preview_factor(args.preview, false);
  std::unique_ptr<FramePattern> pattern;
  std::unique_ptr<StagedFolder> frame_folder;
  if (!args.images.empty()) {
    const std::filesystem::path images(args.images);
    std::filesystem::path folder = images.parent_path();
    if (!folder.empty() && std::filesystem::absolute(folder).lexically_normal() ==
                               std::filesystem::current_path().lexically_normal() / "")
      folder.clear();  // ./NAME%04d.png: the current folder, as NAME%04d.png
    if (folder.string().find('%') != std::string::npos)
      throw Error("-o takes the frame index in the image's name, not in its folder: got '" + args.images + "'");
    pattern = std::make_unique<FramePattern>(args.images);
    if (!folder.empty()) {
      const std::filesystem::path parent = std::filesystem::absolute(folder).lexically_normal().parent_path();
      if (!std::filesystem::is_directory(parent))
        throw Error("cannot write frames '" + args.images + "': folder '" + parent.string() + "' does not exist");
      const FramePattern frame_name(images.filename().string());
      frame_folder = std::make_unique<StagedFolder>(
          folder.string(),
          [&frame_name](const std::string& f) {
            return holds_only(f, [&frame_name](const std::string& name) { return frame_name.matches(name); });
          },
          "holds files other than earlier frames " + images.filename().string(), "frames folder");
    }
  }
  // Where frame k's image goes: its name in the staged folder, or in the current one.
  auto frame_image = [&](int k) {
    const std::filesystem::path image = (*pattern)(k);
    return frame_folder ? (std::filesystem::path(frame_folder->path()) / image.filename()).string() : image.string();
  };

  // The scene on its lattice, every frame's camera, the structure built once.
  const Scene scene = load_scene_with(args.scene, args.overrides, args.options.line_space);
  const GridScene gs = snap_to_lattice(scene, scene.grid, scene.patches);
  const std::vector<Camera> cameras = path_cameras(path, scene);
  const BuiltBackend built = build_backend(gs, args.options);
  const ImageSize traced = preview_size(gs.image_size(), preview);  // the image's own size unless --preview

  // Each frame: the camera's rays in the same grid space and their trace, timed.
  nlohmann::json frames = nlohmann::json::array();
  std::vector<double> frame_ms;
  uint64_t rays = 0, tests = 0;
  for (size_t k = 0; k < cameras.size(); ++k) {
    const std::clock_t cpu_start = std::clock();
    const Frame frame = built.render(gs, cameras[k], traced);
    const double cpu_ms = 1000.0 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    // The image as view shows it: a preview enlarged to the image's size.
    if (pattern)
      write_image(frame_image(static_cast<int>(k)), gs.width, gs.height,
                  preview > 1 ? enlarged_rgb(frame, gs.image_size()) : frame.rgb);
    frame_ms.push_back(frame.render_ms);
    rays += frame.counters.rays;
    tests += frame.counters.triangle_tests;
    frames.push_back({{"index", k},
                      {"frame_ms", frame.render_ms},
                      {"frame_cpu_ms", cpu_ms},
                      {"rays", frame.counters.rays},
                      {"rays_per_s", frame.counters.rays / (frame.render_ms / 1000.0)},
                      {"triangle_tests_per_ray",
                       frame.counters.rays ? static_cast<double>(frame.counters.triangle_tests) / frame.counters.rays
                                           : 0.0},
                      {"camera", camera_json(cameras[k])}});
  }

  if (frame_folder) frame_folder->commit();

  // The summary: median and worst frame rate of the trace.
  const double median_ms = median(frame_ms);
  const double worst_ms = *std::max_element(frame_ms.begin(), frame_ms.end());
  const double tests_per_ray = rays ? static_cast<double>(tests) / rays : 0.0;
  if (!args.json.empty()) {
    nlohmann::json j = scene_summary(scene, gs);
    j.update(backend_json(args.options));
    j["shadows"] = scene.shadows;
    j["path"] = path.description;
    j["preview"] = preview;
    j["traced_size"] = {traced.width, traced.height};
    j["build_ms"] = built.total_build_ms();
    j["frames"] = frames;
    j["median_frame_ms"] = median_ms;
    j["median_fps"] = 1000.0 / median_ms;
    j["worst_fps"] = 1000.0 / worst_ms;
    j["triangle_tests_per_ray"] = tests_per_ray;
    write_text(args.json, j.dump(2) + "\n");
  }
  std::fprintf(stderr,
               "play %s: %zu frames %dx%d%s, %s %s, build %.1f ms, median %.1f fps (%.1f ms), worst %.1f fps (%.1f ms), "
               "%.2f tests/ray\n",
               scene.name.c_str(), cameras.size(), gs.width, gs.height,
               preview > 1 ? fmt::format(" (traced {}x{}, preview 1/{})", traced.width, traced.height, preview).c_str() : "",
               backend_name(args.options.backend),
               args.options.backend == Backend::embree ? "bvh" : structure_name(args.options.structure),
               built.total_build_ms(),
               1000.0 / median_ms, median_ms, 1000.0 / worst_ms, worst_ms, tests_per_ray);
}

}  // namespace

void add_play_command(CLI::App& app) {
  auto args = std::make_shared<PlayArgs>();
  CLI::App* cmd = app.add_subcommand("play", "Trace a camera path frame by frame without a window (frame rates as JSON)");
  cmd->add_option("scene", args->scene, "Built-in name (cornell), scene .json or mesh file")->capture_default_str();
  cmd->add_option("--path", args->path, "orbit:F (F frames around the scene) or a keyframe file (.json)")->required();
  add_backend_options(cmd, args->options);
  add_scene_options(cmd, args->overrides);
  cmd->add_option("-o,--output", args->images, "Frame images, e.g. frames/%04d.png (default: none)");
  cmd->add_option("--preview", args->preview,
                  "Trace every frame at 1/F of the width and height, as view does while the camera moves (1: full)")
      ->capture_default_str();
  cmd->add_option("--json", args->json, "Write per-frame times, rays/s and tests/ray as JSON");
  cmd->callback([args] { run_play(*args); });
}

}  // namespace ls
