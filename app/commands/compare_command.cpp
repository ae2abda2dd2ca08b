// compare_command.cpp: `linespace compare A.ids B.ids [--judge SCENE ...]`: how
// many pixels differ, and with --judge which side each differing pixel proves
// wrong (validation/frame_judgement.h).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "app/options/line_space_rule.h"
#include "app/options/parsed_option.h"
#include "app/options/scene_options.h"
#include "app/measure/scene_rays.h"
#include "app/measure/scene_summary.h"
#include "common/error.h"
#include "common/outputs/output_files.h"
#include "validation/frame_judgement.h"

namespace ls {
namespace {

struct CompareArgs {
  std::string a, b;
  std::string judge;  // scene whose primary rays the id maps answer ("" = only count)
  SceneOverrides overrides;
  std::optional<LineSpaceRule> line_space;  // the rule the maps were rendered with (none given: auto, render's default)
  std::string json;
};

// The pixel indices of one class as [[x, y], ...].
nlohmann::json pixel_list(const std::vector<size_t>& pixels, int width) {
  nlohmann::json list = nlohmann::json::array();
  for (size_t p : pixels) list.push_back({p % width, p / width});
  return list;
}

void print_class(const char* name, size_t count, const std::vector<size_t>& examples, int width) {
  std::printf("  %-15s %zu", name, count);
  for (size_t i = 0; i < examples.size(); ++i)
    std::printf("%s(%zu, %zu)", i ? " " : "   e.g. ", examples[i] % width, examples[i] / width);
  std::printf("\n");
}

void run_compare(const CompareArgs& args) {
  // Options that only mean something with --judge are refused without it.
  const SceneOverrides& o = args.overrides;
  if (args.judge.empty() && (!o.size.empty() || !o.grid.empty() || !o.patches.empty() || !o.camera.empty() ||
                             o.no_shadows || args.line_space || !args.json.empty()))
    throw Error("compare: --size, --grid, --patches, --camera, --no-shadows, --line-space and --json need --judge SCENE");

  const auto a = read_ids(args.a);
  const auto b = read_ids(args.b);
  if (a.size() != b.size())
    throw Error("id maps differ in size: " + std::to_string(a.size()) + " and " + std::to_string(b.size()) + " pixels");
  size_t differ = 0;
  for (size_t i = 0; i < a.size(); ++i) differ += a[i] != b[i];
  if (args.judge.empty()) {
    std::printf("%zu of %zu pixels differ (%.4f%%)\n", differ, a.size(), a.empty() ? 0.0 : 100.0 * differ / a.size());
    return;
  }

  // Rebuild the rays `render SCENE` traced and check the maps answer them, with
  // the automatic settings `render` chose under the same --line-space rule.
  const SceneRays s = load_scene_rays(args.judge, o, args.line_space.value_or(LineSpaceRule{}));
  const int width = s.scene.width, height = s.scene.height;
  if (a.size() != s.rays.size())
    throw Error("compare: the id maps have " + std::to_string(a.size()) + " pixels, but " + s.scene.name + " at " +
                std::to_string(width) + "x" + std::to_string(height) + " has " + std::to_string(s.rays.size()) +
                " (pass the size they were rendered at with --size)");
  const size_t triangles = s.grid_scene.triangle_count();
  for (const auto& [path, ids] : {std::make_pair(&args.a, &a), std::make_pair(&args.b, &b)})
    for (size_t p = 0; p < ids->size(); ++p)
      if ((*ids)[p] != LS_NO_HIT && (*ids)[p] >= triangles)
        throw Error("compare: " + *path + ": pixel (" + std::to_string(p % width) + ", " + std::to_string(p / width) +
                    ") has id " + std::to_string((*ids)[p]) + ", but " + s.scene.name + " has " +
                    std::to_string(triangles) + " triangles");
  const FrameJudgement j = judge_frames(s.grid_scene, s.rays, a, b);

  std::printf("%zu of %zu pixels differ (%.4f%%), judged exactly against %s at %dx%d:\n", j.differ, j.pixels,
              j.pixels ? 100.0 * j.differ / j.pixels : 0.0, s.scene.name.c_str(), width, height);
  print_class("ties", j.ties, j.tie_examples, width);
  print_class("near ties", j.near_ties, j.near_tie_examples, width);
  print_class("A proven wrong", j.a_proven_wrong, j.a_wrong_examples, width);
  print_class("B proven wrong", j.b_proven_wrong, j.b_wrong_examples, width);
  if (j.both_proven_wrong)
    std::printf("  (%zu pixels prove both wrong and count in both)\n", j.both_proven_wrong);

  if (!args.json.empty()) {
    nlohmann::json out = scene_summary(s.scene, s.grid_scene);
    out["a"] = args.a;
    out["b"] = args.b;
    out["pixels"] = j.pixels;
    out["differ"] = j.differ;
    out["ties"] = j.ties;
    out["near_ties"] = j.near_ties;
    out["a_proven_wrong"] = j.a_proven_wrong;
    out["b_proven_wrong"] = j.b_proven_wrong;
    out["both_proven_wrong"] = j.both_proven_wrong;
    out["examples"] = {{"ties", pixel_list(j.tie_examples, width)},
                       {"near_ties", pixel_list(j.near_tie_examples, width)},
                       {"a_proven_wrong", pixel_list(j.a_wrong_examples, width)},
                       {"b_proven_wrong", pixel_list(j.b_wrong_examples, width)}};
    write_text(args.json, out.dump(2) + "\n");
  }
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand("compare", "Count pixels whose primitive ids differ between two id maps; "
                                                "with --judge, prove which side is wrong at each");
  cmd->add_option("a", args->a, "First id map")->required();
  cmd->add_option("b", args->b, "Second id map")->required();
  cmd->add_option("--judge", args->judge,
                  "Scene the maps were rendered from (as for render): judge each differing pixel exactly");
  add_scene_options(cmd, args->overrides);
  add_parsed_option(
      cmd, "--line-space", args->line_space, parse_line_space_rule, [](const auto&) { return std::string(); },
      "With --judge: the --line-space rule the maps were rendered with (default auto; it decides the automatic grid "
      "and N)");
  cmd->add_option("--json", args->json, "With --judge: write the counts and example pixels as JSON");
  cmd->callback([args] { run_compare(*args); });
}

}  // namespace ls
