// accuracy_command.cpp: `linespace accuracy SCENE ...` and `linespace report [SCENES...] -o DIR`.
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include "app/measure/accuracy.h"
#include "commands.h"
#include "app/options/layout_option.h"
#include "app/options/line_space_rule.h"
#include "common/error.h"
#include "common/outputs/output_files.h"
#include "app/options/scene_options.h"

namespace ls {
namespace {

const char* kColumns[] = {"name", "structure", "sort", "trace", "k", "plane", "render_ms", "rays_per_s",
                          "triangle_tests_per_ray", "wrong_id_pct", "hole_pct", "false_hit_pct", "shadow_wrong_pct",
                          "ids_ties", "ids_near_ties", "ids_proven_wrong", "ids_truth_proven_wrong",
                          "proven_wrong_pct", "judge_ms", "depth_rel_err", "rmse", "psnr", "flip", "pareto"};

std::string to_csv(const nlohmann::json& result) {
  std::ostringstream out;
  for (size_t i = 0; i < std::size(kColumns); ++i) out << (i ? "," : "") << kColumns[i];
  out << "\n";
  for (const auto& row : result["rows"]) {
    for (size_t i = 0; i < std::size(kColumns); ++i) {
      const auto& v = row[kColumns[i]];
      out << (i ? "," : "") << (v.is_string() ? v.get<std::string>() : v.dump());
    }
    out << "\n";
  }
  return out.str();
}

struct AccuracyArgs {
  std::string scene = "cornell";
  SceneOverrides overrides;
  AccuracyOptions options;
  std::string json, csv, plot;
};

// Thesis tables (§4), for the report's "thesis" columns.
const std::map<std::string, std::pair<double, double>> kThesisTable1 = {
    {"cornell", {40, 4}}, {"teapot", {1549, 199}}, {"bunny", {10862, 682}}, {"dragon", {99551, 4268}}, {"sponza", {39157, 2443}}};

// May accuracy --images replace this folder? When it holds PNG images alone.
bool is_image_folder(const std::string& folder) { return holds_only(folder, {"*.png"}); }

// May report replace this folder? When it holds an earlier report: report.md
// beside its scenes' .json, .csv and plot files, and a folder of images each.
bool earlier_report(const std::string& folder) {
  return std::filesystem::exists(std::filesystem::path(folder) / "report.md") &&
         holds_only(folder, {"*.md", "*.json", "*.csv", "*.png"}, true);
}

const nlohmann::json* find_row(const nlohmann::json& result, const std::string& sort, const std::string& trace, bool plane) {
  for (const auto& r : result["rows"])
    if (r["structure"] == "linespace" && r["sort"] == sort && r["trace"] == trace && r["plane"] == plane) return &r;
  return nullptr;
}

std::string report_markdown(const std::vector<nlohmann::json>& results, const std::string& dir) {
  std::ostringstream md;
  md << "# linespace report\n\nEach scene: the Embree truth, the plain grid, the exact unsorted line space and each sort x "
        "trace method, rendered by the single-threaded reference on this machine; render time is the median of "
        "several frames (primary and shadow rays). fps = 1000 / render time. Error columns (which the thesis lacks) "
        "are against Embree: wrong = % pixels with a wrong primitive id.\n\n";
  // The settings every table was built with (the thesis' own: --layout thesis --line-space all).
  if (!results.empty()) {
    const nlohmann::json& first = results.front();
    md << fmt::format("Built with `--backend {} --layout {} --line-space {}`{}.\n\n", first["backend"].get<std::string>(),
                      first["layout"].get<std::string>(), first["line_space"].get<std::string>(),
                      first["layout"] == "thesis" && first["line_space"] == "all"
                          ? " (the thesis' buffers, a line space in every voxel)"
                          : "; the thesis' buffers and rule are `--layout thesis --line-space all`");
  }
  md << "## Table 1: line space initialisation (unsorted)\n\n| Scene | triangles | grid | init ms | memory MB | thesis init ms | thesis MB |\n|---|---:|---|---:|---:|---:|---:|\n";
  for (const auto& r : results) {
    const auto& b = r["builds"][0];
    const std::string scene = r["scene"];
    const auto thesis = kThesisTable1.count(scene) ? kThesisTable1.at(scene) : std::pair<double, double>{0, 0};
    md << fmt::format("| {} | {} | {}x{}x{} | {:.0f} | {:.1f} | {} | {} |\n", scene, r["triangles"].get<uint64_t>(),
                      r["grid"][0].get<int>(), r["grid"][1].get<int>(), r["grid"][2].get<int>(), b["build_ms"].get<double>(),
                      b["bytes"].get<double>() / 1e6, thesis.first ? fmt::format("{:.0f}", thesis.first) : "-",
                      thesis.second ? fmt::format("{:.0f}", thesis.second) : "-");
  }
  const char* sorts[] = {"intersection", "projection", "mean-projection"};
  int table = 2;
  for (const char* sort : sorts) {
    md << fmt::format("\n## Table {}: initialisation with {} sort\n\n| Scene | init ms | change | memory MB | change |\n|---|---:|---:|---:|---:|\n", table++, sort);
    for (const auto& r : results)
      for (const auto& b : r["builds"])
        if (b["sort"] == sort) {
          const auto& u = r["builds"][0];
          md << fmt::format("| {} | {:.0f} | {:+.0f}% | {:.1f} | {:+.0f}% |\n", r["scene"].get<std::string>(),
                            b["build_ms"].get<double>(), 100.0 * (b["build_ms"].get<double>() / u["build_ms"].get<double>() - 1),
                            b["bytes"].get<double>() / 1e6, 100.0 * (b["bytes"].get<double>() / u["bytes"].get<double>() - 1));
        }
  }
  md << "\n## Table 5: unsorted line space and grid\n\n| Scene | line space fps | wrong % | grid fps | wrong % | Embree fps | tests/ray LS | tests/ray grid |\n|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& r : results) {
    const nlohmann::json *ls = nullptr, *grid = nullptr, *embree = nullptr;
    for (const auto& row : r["rows"]) {
      if (row["structure"] == "linespace" && row["sort"] == "none") ls = &row;
      if (row["structure"] == "grid") grid = &row;
      if (row["structure"] == "embree") embree = &row;
    }
    md << fmt::format("| {} | {:.1f} | {:.4f} | {:.1f} | {:.4f} | {:.1f} | {:.2f} | {:.2f} |\n", r["scene"].get<std::string>(),
                      1000.0 / (*ls)["render_ms"].get<double>(), (*ls)["wrong_id_pct"].get<double>(),
                      1000.0 / (*grid)["render_ms"].get<double>(), (*grid)["wrong_id_pct"].get<double>(),
                      1000.0 / (*embree)["render_ms"].get<double>(), (*ls)["triangle_tests_per_ray"].get<double>(),
                      (*grid)["triangle_tests_per_ray"].get<double>());
  }
  const std::vector<std::tuple<std::string, bool, std::string>> methods = {
      {"first-candidate", false, "first candidate"}, {"first-candidate", true, "first candidate, plane"},
      {"first-nk", false, "first n/k"}, {"first-nk", true, "first n/k, plane"}, {"first-hit", false, "first hit"}};
  table = 6;
  for (const auto& [trace, plane, title] : methods) {
    md << fmt::format("\n## Table {}: {} (fps, change against the unsorted line space, wrong-id % / holes %, "
                      "proven wrong %, mean FLIP)\n\n| Scene |", table++, title);
    for (const char* sort : sorts) md << " " << sort << " |";
    md << "\n|---|---:|---:|---:|\n";
    for (const auto& r : results) {
      double unsorted_ms = 0;
      for (const auto& row : r["rows"])
        if (row["structure"] == "linespace" && row["sort"] == "none") unsorted_ms = row["render_ms"];
      md << "| " << r["scene"].get<std::string>() << " |";
      for (const char* sort : sorts) {
        const nlohmann::json* row = find_row(r, sort, trace, plane);
        const double ms = (*row)["render_ms"];
        const auto& flip = (*row)["flip"];
        md << fmt::format(" {:.1f} ({:+.0f}%) err {:.2f} / {:.2f}, proven {:.2f}, FLIP {} |", 1000.0 / ms,
                          100.0 * (unsorted_ms / ms - 1), (*row)["wrong_id_pct"].get<double>(),
                          (*row)["hole_pct"].get<double>(), (*row)["proven_wrong_pct"].get<double>(),
                          flip.is_null() ? std::string("-") : fmt::format("{:.4f}", flip.get<double>()));
      }
      md << "\n";
    }
  }
  // Not the thesis': the exact early-out against closest on the unsorted line space.
  md << fmt::format("\n## Table {}: exact early-out (not in the thesis; fps, change against the unsorted line "
                    "space, triangle tests per ray against the unsorted line space's, wrong-id %)\n\n"
                    "| Scene | exact early-out | tests/ray | unsorted tests/ray | wrong-id % |\n|---|---:|---:|---:|---:|\n",
                    table++);
  for (const auto& r : results) {
    const nlohmann::json *early = find_row(r, "depth-bound", "exact-early-out", false), *unsorted = nullptr;
    for (const auto& row : r["rows"])
      if (row["structure"] == "linespace" && row["sort"] == "none") unsorted = &row;
    if (!early || !unsorted) continue;
    const double ms = (*early)["render_ms"], unsorted_ms = (*unsorted)["render_ms"];
    md << fmt::format("| {} | {:.1f} ({:+.0f}%) | {:.2f} | {:.2f} | {:.4f} |\n", r["scene"].get<std::string>(), 1000.0 / ms,
                      100.0 * (unsorted_ms / ms - 1), (*early)["triangle_tests_per_ray"].get<double>(),
                      (*unsorted)["triangle_tests_per_ray"].get<double>(), (*early)["wrong_id_pct"].get<double>());
  }
  md << "\n## Error against run time\n\n";
  for (const auto& r : results) {
    const std::string scene = r["scene"];
    md << "### " << scene << "\n\n";
    if (std::filesystem::exists(dir + "/" + scene + "_accuracy.png")) md << "![" << scene << "](" << scene << "_accuracy.png)\n\n";
    md << "Pareto front (render time, wrong ids):";
    for (const auto& row : r["rows"])
      if (row["pareto"].get<bool>())
        md << fmt::format(" {} ({:.0f} ms, {:.3f}%);", row["name"].get<std::string>(), row["render_ms"].get<double>(),
                          row["wrong_id_pct"].get<double>());
    md << "\n\nDifference images (red: wrong id, blue: hole, yellow: false hit, magenta: wrong shadow) and FLIP "
          "error maps (`*_flip.png`, where FLIP is installed) are in `"
       << scene << "/`, e.g. ![first candidate](" << scene << "/intersection_first-candidate_diff.png)\n\n";
  }
  return md.str();
}

}  // namespace

void add_accuracy_command(CLI::App& app) {
  auto args = std::make_shared<AccuracyArgs>();
  CLI::App* cmd = app.add_subcommand("accuracy", "Every method against the Embree truth: error against run time");
  cmd->add_option("scene", args->scene, "Built-in name (cornell), scene .json or mesh file")->capture_default_str();
  add_scene_options(cmd, args->overrides);
  cmd->add_option("--backend", args->options.backend, "reference | opencl (Embree is always the truth)")
      ->capture_default_str();
  cmd->add_option("--device", args->options.device, "OpenCL device NAME or INDEX");
  cmd->add_option("--frames", args->options.frames, "Frames per method (median time)")->capture_default_str();
  cmd->add_option("--k", args->options.k, "first-nk: n/k")->capture_default_str();
  cmd->add_option("--min-candidates", args->options.min_candidates, "first-nk: at least this many")->capture_default_str();
  cmd->add_option("--json", args->json, "Write the rows and builds as JSON");
  cmd->add_option("--csv", args->csv, "Write the rows as CSV");
  cmd->add_option("--images", args->options.images, "Folder for each method's image and difference image");
  cmd->add_option("--rays", args->options.rays,
                  "Secondary ray kinds every row traces too, comma-separated: ao, bounce (common/secondary_rays.h)")
      ->delimiter(',');
  add_line_space_option(cmd, args->options.line_space);
  add_layout_option(cmd, args->options.layout);
  cmd->add_option("--plot", args->plot, "Write the error-against-time plot (PNG)");
  cmd->callback([args] {
    line_space_min_candidates(args->options.line_space);  // a bad --line-space or --layout is refused before any work
    parse_layout(args->options.layout);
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
    if (!args->csv.empty()) write_text(args->csv, to_csv(result));
    if (!args->plot.empty()) plot_accuracy(result, args->plot);
    std::printf("%s", to_csv(result).c_str());
  });
}

void add_report_command(CLI::App& app) {
  auto scenes = std::make_shared<std::vector<std::string>>();
  auto dir = std::make_shared<std::string>();
  auto overrides = std::make_shared<SceneOverrides>();
  auto frames = std::make_shared<int>(3);
  auto backend = std::make_shared<std::string>("reference");
  auto line_space = std::make_shared<std::string>("all");  // the thesis' tables: a line space in every voxel
  auto layout = std::make_shared<std::string>("compact");  // the thesis' buffers: --layout thesis
  CLI::App* cmd = app.add_subcommand("report", "Run accuracy over scenes and write DIR/report.md (thesis tables redone)");
  cmd->add_option("scenes", *scenes, "Scenes (default: cornell)");
  cmd->add_option("-o,--output", *dir, "Output folder")->required();
  add_scene_options(cmd, *overrides);
  cmd->add_option("--frames", *frames, "Frames per method (median time)")->capture_default_str();
  cmd->add_option("--backend", *backend, "reference | opencl")->capture_default_str();
  add_line_space_option(cmd, *line_space);
  add_layout_option(cmd, *layout);
  cmd->callback([scenes, dir, overrides, frames, backend, line_space, layout] {
    if (scenes->empty()) scenes->push_back("cornell");
    // Bad options and scenes are refused before the report folder is made.
    line_space_min_candidates(*line_space);
    parse_layout(*layout);
    std::vector<Scene> loaded;
    for (const std::string& s : *scenes) loaded.push_back(load_scene_with(s, *overrides, *line_space));
    // The report is written into a folder beside DIR and put in place when
    // complete; an existing DIR is replaced only if it holds an earlier report.
    StagedFolder staged(*dir, earlier_report, "is not an earlier report (report.md with its .json, .csv, .png files)");
    const std::string out = staged.path();
    std::vector<nlohmann::json> results;
    for (const Scene& scene : loaded) {
      AccuracyOptions options;
      options.frames = *frames;
      options.backend = *backend;
      options.line_space = *line_space;
      options.layout = *layout;
      options.images = out + "/" + scene.name;
      results.push_back(run_accuracy(scene, options));
      write_text(out + "/" + scene.name + ".json", results.back().dump(2) + "\n");
      write_text(out + "/" + scene.name + ".csv", to_csv(results.back()));
      plot_accuracy(results.back(), out + "/" + scene.name + "_accuracy.png");
    }
    write_text(out + "/report.md", report_markdown(results, out));
    staged.commit();
    std::printf("wrote %s/report.md\n", dir->c_str());
  });
}

}  // namespace ls
