// accuracy_command.cpp: `linespace accuracy SCENE ...`: every method against the Embree truth.
#include <cstdio>
#include <memory>

#include "app/measure/accuracy.h"
#include "commands.h"
#include "app/options/backend_options.h"
#include "app/options/layout_option.h"
#include "app/options/line_space_rule.h"
#include "app/options/parsed_option.h"
#include "app/options/ray_kind_option.h"
#include "common/error.h"
#include "common/outputs/output_files.h"
#include "app/options/scene_options.h"

namespace ls {
namespace {

struct AccuracyArgs {
  std::string scene = "cornell";
  SceneOverrides overrides;
  AccuracyOptions options;
  std::string json, csv, plot;
};

// May accuracy --images replace this folder? When it holds PNG images alone.
bool is_image_folder(const std::string& folder) { return holds_only(folder, {"*.png"}); }

}  // namespace

void add_accuracy_command(CLI::App& app) {
  auto args = std::make_shared<AccuracyArgs>();
  CLI::App* cmd = app.add_subcommand("accuracy", "Every method against the Embree truth: error against run time");
  cmd->add_option("scene", args->scene, "Built-in name (cornell), scene .json or mesh file")->capture_default_str();
  add_scene_options(cmd, args->overrides);
  add_building_backend_option(cmd, args->options.backend, "reference | opencl (Embree is always the truth)");
  cmd->add_option("--device", args->options.device, "OpenCL device NAME or INDEX");
  cmd->add_option("--frames", args->options.frames, "Frames per method (median time)")->capture_default_str();
  cmd->add_option("--k", args->options.k, "first-nk: n/k")->capture_default_str();
  cmd->add_option("--min-candidates", args->options.min_candidates, "first-nk: at least this many")->capture_default_str();
  cmd->add_option("--json", args->json, "Write the rows and builds as JSON");
  cmd->add_option("--csv", args->csv, "Write the rows as CSV");
  cmd->add_option("--images", args->options.images, "Folder for each method's image and difference image");
  add_list_option(cmd, "--rays", args->options.rays, parse_ray_kind, ray_kind_name,
                  "Secondary ray kinds every row traces too, comma-separated: ao, bounce (common/secondary_rays.h)");
  add_line_space_option(cmd, args->options.line_space);
  add_layout_option(cmd, args->options.layout);
  cmd->add_option("--plot", args->plot, "Write the error-against-time plot (PNG)");
  cmd->callback([args] {
    if (args->options.frames < 1 || args->options.k < 1 || args->options.min_candidates < 1)
      throw Error("--frames, --k and --min-candidates must be at least 1");
    const Scene scene = load_scene_with(args->scene, args->overrides, args->options.line_space);
    // The images go into a folder put in place once every row has written its
    // own; an existing folder is replaced only if it holds PNG files alone.
    std::unique_ptr<StagedFolder> images;
    AccuracyOptions options = args->options;
    if (!options.images.empty()) {
      images = std::make_unique<StagedFolder>(options.images, is_image_folder, "holds files other than PNG images",
                                              "--images DIR");
      options.images = images->path();
    }
    const nlohmann::json result = run_accuracy(scene, options);
    if (images) images->commit();
    if (!args->json.empty()) write_text(args->json, result.dump(2) + "\n");
    if (!args->csv.empty()) write_text(args->csv, accuracy_csv(result));
    if (!args->plot.empty()) plot_accuracy(result, args->plot);
    std::printf("%s", accuracy_csv(result).c_str());
  });
}

}  // namespace ls
