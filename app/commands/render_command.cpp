// render_command.cpp: `linespace render SCENE ...`: build, trace one frame, write results.
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/structure/backend_factory.h"
#include "app/options/backend_options.h"
#include "commands.h"
#include "app/options/scene_options.h"
#include "app/measure/scene_rays.h"
#include "app/measure/scene_summary.h"
#include "common/error.h"
#include "common/frame.h"
#include "common/outputs/output_files.h"
#include "common/scene_input/scene_loader.h"

namespace ls {
namespace {

struct RenderArgs {
  std::string scene = "cornell";
  RenderOptions options;
  SceneOverrides overrides;
  std::string image, ids, lit, json;
};

void run_render(const RenderArgs& args) {
  // Load the scene with the command-line overrides, snap it onto the lattice
  // and make the rays (a camera that makes none is refused before the build);
  // build the structure and trace the camera's rays (on the device for
  // OpenCL, where common/portable/pinhole.h makes the same rays).
  const SceneRays frame_setup = load_scene_rays(args.scene, args.overrides, args.options.line_space);
  const Scene& scene = frame_setup.scene;
  const GridScene& grid_scene = frame_setup.grid_scene;
  BuiltBackend built = build_backend(grid_scene, args.options);
  const Frame frame = built.render(grid_scene, scene.camera);

  // Write the outputs, each whole or not at all.
  const std::string image = args.image.empty() ? scene.name + ".png" : args.image;
  write_image(image, frame.width, frame.height, frame.rgb);
  if (!args.ids.empty()) write_ids(args.ids, frame.ids);
  if (!args.lit.empty()) write_ids(args.lit, frame.lit_lights);
  if (!args.json.empty()) {
    nlohmann::json j = scene_summary(scene, grid_scene);
    j.update(backend_json(args.options));
    j["shadows"] = scene.shadows;
    j["build_ms"] = built.total_build_ms();
    for (const auto& [step, ms] : built.build_ms) j["build_ms_by_step"][step] = ms;
    j["render_ms"] = frame.render_ms;
    j["rays"] = frame.counters.rays;
    j["triangle_tests"] = frame.counters.triangle_tests;
    j["shaft_lookups"] = frame.counters.shaft_lookups;
    j["shaft_fallbacks"] = frame.counters.shaft_fallbacks;
    j["triangle_tests_per_ray"] =
        frame.counters.rays ? static_cast<double>(frame.counters.triangle_tests) / frame.counters.rays : 0.0;
    j["bytes"] = nlohmann::json::object();
    uint64_t total = 0;
    for (const auto& [name, bytes] : built.tracer->buffer_bytes()) {
      j["bytes"][name] = bytes;
      total += bytes;
    }
    j["bytes_total"] = total;
    for (const auto& [name, value] : built.counts) j[name] = value;
    write_text(args.json, j.dump(2) + "\n");
  }
  std::fprintf(stderr, "%s: %zu triangles, grid %dx%dx%d, build %.1f ms, render %.1f ms, %.2f tests/ray -> %s\n",
               scene.name.c_str(), grid_scene.triangle_count(), grid_scene.grid.res[0], grid_scene.grid.res[1],
               grid_scene.grid.res[2], built.total_build_ms(), frame.render_ms,
               frame.counters.rays ? static_cast<double>(frame.counters.triangle_tests) / frame.counters.rays : 0.0,
               image.c_str());
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Trace one frame of SCENE and write its image");
  cmd->add_option("scene", args->scene, "Built-in name (cornell), scene .json or mesh file")->capture_default_str();
  add_backend_options(cmd, args->options);
  add_scene_options(cmd, args->overrides);
  cmd->add_option("-o,--output", args->image, "Output image (default SCENE_NAME.png)");
  cmd->add_option("--ids", args->ids, "Write primary-hit primitive ids (uint32 LE per pixel)");
  cmd->add_option("--lit", args->lit, "Write which lights reach each primary hit (uint32 LE bit mask per pixel)");
  cmd->add_option("--json", args->json, "Write build and render statistics as JSON");
  cmd->callback([args] { run_render(*args); });
}

}  // namespace ls
