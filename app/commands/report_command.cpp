// report_command.cpp: `linespace report [SCENES...] -o DIR`: the thesis'
// evaluation (§4, Tables 1-10) redone over scenes, with the error columns the
// thesis lacks.
//
// Each scene runs `accuracy` (app/measure/accuracy.h) with the settings given
// (the thesis' own are --layout thesis --line-space all) and, unless
// --no-defaults, once more at the defaults (--grid auto --patches auto
// --layout compact --line-space auto), whose rows stand beside the first
// run's in every table. DIR/report.md holds the tables; each run also writes
// its JSON, CSV, error-against-time plot and a folder of images.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <tuple>

#include <fmt/format.h>

#include "app/measure/accuracy.h"
#include "app/options/backend_options.h"
#include "app/options/layout_option.h"
#include "app/options/line_space_rule.h"
#include "app/options/scene_options.h"
#include "commands.h"
#include "common/elapsed.h"
#include "common/error.h"
#include "common/outputs/output_files.h"

namespace ls {
namespace {

// The thesis' own numbers (§4, Tables 1, 5 and 6-10; ../shared/seed/DIGEST.md).
struct ThesisScene {
  double init_ms, memory_mb, unsorted_fps;
  // Tables 6-10: first candidate, + plane, first n/2, + plane, first hit; by
  // intersection, projection and mean-projection sort.
  double fps[5][3];
};
const std::map<std::string, ThesisScene> kThesis = {
    {"cornell", {40, 4, 1000, {{1500, 1500, 1500}, {1500, 1500, 1500}, {1100, 1040, 1140}, {1100, 1100, 1100}, {1050, 1055, 1090}}}},
    {"teapot", {1549, 199, 272, {{329, 326, 336}, {368, 368, 369}, {270, 265, 280}, {349, 348, 348}, {273, 278, 277}}}},
    {"bunny", {10862, 682, 81, {{139, 138, 143}, {148, 149, 149}, {79, 75, 84}, {132, 132, 132}, {83, 85, 85}}}},
    {"dragon", {99551, 4268, 21, {{66, 65, 68}, {69, 69, 69}, {25, 23, 27}, {56, 54, 56}, {25, 25, 25}}}},
    {"sponza", {39157, 2443, 45, {{127, 130, 129}, {219, 221, 220}, {55, 54, 57}, {128, 128, 128}, {46, 50, 49}}}}};

// The thesis scene a scene stands for: its own name (cornell, teapot, bunny,
// dragon: the reduced mesh, sponza), and dragon_full (the 871k mesh) for the
// thesis' 1.13M-triangle dragon. Any other scene has no thesis columns.
const ThesisScene* thesis_of(const std::string& scene) {
  const std::string key = scene == "dragon_full" ? "dragon" : scene;  // scenes/dragon_full.json
  return kThesis.count(key) ? &kThesis.at(key) : nullptr;
}

const char* const kSorts[] = {"intersection", "projection", "mean-projection"};

// The name of a run in the tables: the scene, marked when it ran at the defaults.
std::string run_name(const nlohmann::json& r) {
  return r["scene"].get<std::string>() + (r["run"] == "defaults" ? " (defaults)" : "");
}

const nlohmann::json* build_of(const nlohmann::json& r, const std::string& sort) {
  for (const auto& b : r["builds"])
    if (b["sort"] == sort) return &b;
  return nullptr;
}

const nlohmann::json* row_of(const nlohmann::json& r, const std::string& structure, const std::string& sort,
                             const std::string& trace = "closest", bool plane = false) {
  for (const auto& row : r["rows"])
    if (row["structure"] == structure && row["sort"] == sort && row["trace"] == trace && row["plane"] == plane)
      return &row;
  return nullptr;
}

std::string bytes_text(double bytes) {
  return bytes >= 1e9 ? fmt::format("{:.2f} GB", bytes / 1e9) : fmt::format("{:.1f} MB", bytes / 1e6);
}

// A sort the memory limit refused: what it would have needed.
std::string refused_cell(const nlohmann::json& build) {
  return fmt::format("does not fit: needs {} (limit {})", bytes_text(build["predicted_bytes"].get<double>()),
                     bytes_text(build["limit_bytes"].get<double>()));
}

// fps (change against the unsorted line space) · wrong / holes / shadow % ·
// proven wrong % · mean FLIP: one row's time beside its error.
std::string method_cell(const nlohmann::json& row, double unsorted_ms) {
  const double ms = row["render_ms"];
  const auto& flip = row["flip"];
  return fmt::format("{:.2f} ({:+.0f}%) · {:.2f} / {:.2f} / {:.2f} · {:.2f} · {}", 1000.0 / ms,
                     100.0 * (unsorted_ms / ms - 1), row["wrong_id_pct"].get<double>(), row["hole_pct"].get<double>(),
                     row["shadow_wrong_pct"].get<double>(), row["proven_wrong_pct"].get<double>(),
                     flip.is_null() ? std::string("-") : fmt::format("{:.4f}", flip.get<double>()));
}

void settings_lines(std::ostringstream& md, const std::vector<nlohmann::json>& results) {
  md << "Runs (mesh, grid, patches N, layout, line-space rule, backend, frames per row, time the run took):\n\n";
  for (const auto& r : results)
    md << fmt::format("- {}: {}, {} triangles, grid {}x{}x{}, N = {}, `--layout {} --line-space {}`, {}, {} frame(s), "
                      "{:.0f} s\n",
                      run_name(r), r["mesh"].get<std::string>(), r["triangles"].get<uint64_t>(), r["grid"][0].get<int>(),
                      r["grid"][1].get<int>(), r["grid"][2].get<int>(), r["patches"].get<int>(),
                      r["layout"].get<std::string>(), r["line_space"].get<std::string>(),
                      r["backend"].get<std::string>(), r["frames"].get<int>(), r["elapsed_s"].get<double>());
  md << "\n";
}

void initialisation_tables(std::ostringstream& md, const std::vector<nlohmann::json>& results) {
  md << "## Table 1: line space initialisation (unsorted)\n\n"
        "| Scene | init ms | memory MB | thesis init ms | thesis MB |\n|---|---:|---:|---:|---:|\n";
  for (const auto& r : results) {
    const auto& b = *build_of(r, "none");
    const ThesisScene* thesis = r["run"] == "defaults" ? nullptr : thesis_of(r["scene"]);
    md << fmt::format("| {} | {:.0f} | {:.1f} | {} | {} |\n", run_name(r), b["build_ms"].get<double>(),
                      b["bytes"].get<double>() / 1e6, thesis ? fmt::format("{:.0f}", thesis->init_ms) : "-",
                      thesis ? fmt::format("{:.0f}", thesis->memory_mb) : "-");
  }
  int table = 2;
  for (const char* sort : kSorts) {
    md << fmt::format("\n## Table {}: initialisation with {} sort\n\n| Scene | init ms | change | memory MB | change |\n"
                      "|---|---:|---:|---:|---:|\n",
                      table++, sort);
    for (const auto& r : results) {
      const nlohmann::json *b = build_of(r, sort), *u = build_of(r, "none");
      if (!b) continue;
      if (b->contains("refused")) {
        md << fmt::format("| {} | {} | | | |\n", run_name(r), refused_cell(*b));
        continue;
      }
      md << fmt::format("| {} | {:.0f} | {:+.0f}% | {:.1f} | {:+.0f}% |\n", run_name(r), (*b)["build_ms"].get<double>(),
                        100.0 * ((*b)["build_ms"].get<double>() / (*u)["build_ms"].get<double>() - 1),
                        (*b)["bytes"].get<double>() / 1e6,
                        100.0 * ((*b)["bytes"].get<double>() / (*u)["bytes"].get<double>() - 1));
    }
  }
}

void frame_tables(std::ostringstream& md, const std::vector<nlohmann::json>& results) {
  md << "\n## Table 5: unsorted line space and grid\n\n"
        "| Scene | line space fps | thesis fps | wrong % | grid fps | wrong % | Embree fps | tests/ray LS | tests/ray "
        "grid |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& r : results) {
    const nlohmann::json &ls = *row_of(r, "linespace", "none"), &grid = *row_of(r, "grid", "none"),
                         &embree = *row_of(r, "embree", "none");
    const ThesisScene* thesis = r["run"] == "defaults" ? nullptr : thesis_of(r["scene"]);
    md << fmt::format("| {} | {:.2f} | {} | {:.4f} | {:.2f} | {:.4f} | {:.2f} | {:.2f} | {:.2f} |\n", run_name(r),
                      1000.0 / ls["render_ms"].get<double>(), thesis ? fmt::format("{:.0f}", thesis->unsorted_fps) : "-",
                      ls["wrong_id_pct"].get<double>(), 1000.0 / grid["render_ms"].get<double>(),
                      grid["wrong_id_pct"].get<double>(), 1000.0 / embree["render_ms"].get<double>(),
                      ls["triangle_tests_per_ray"].get<double>(), grid["triangle_tests_per_ray"].get<double>());
  }
  const std::vector<std::tuple<std::string, bool, std::string>> methods = {
      {"first-candidate", false, "first candidate"}, {"first-candidate", true, "first candidate, plane"},
      {"first-nk", false, "first n/k"}, {"first-nk", true, "first n/k, plane"}, {"first-hit", false, "first hit"}};
  int table = 6;
  for (size_t m = 0; m < methods.size(); ++m) {
    const auto& [trace, plane, title] = methods[m];
    md << fmt::format("\n## Table {}: {}\n\nEach cell: fps (change against the unsorted line space) · wrong ids % / "
                      "holes % / shadow errors % · proven wrong % · mean FLIP.\n\n| Scene |",
                      table++, title);
    for (const char* sort : kSorts) md << " " << sort << " |";
    md << " thesis fps |\n|---|---:|---:|---:|---:|\n";
    for (const auto& r : results) {
      const double unsorted_ms = (*row_of(r, "linespace", "none"))["render_ms"];
      md << "| " << run_name(r) << " |";
      for (const char* sort : kSorts) {
        const nlohmann::json* row = row_of(r, "linespace", sort, trace, plane);
        const nlohmann::json* build = build_of(r, sort);
        md << " " << (row ? method_cell(*row, unsorted_ms) : build ? refused_cell(*build) : "-") << " |";
      }
      const ThesisScene* thesis = r["run"] == "defaults" ? nullptr : thesis_of(r["scene"]);
      md << " "
         << (thesis ? fmt::format("{:.0f} / {:.0f} / {:.0f}", thesis->fps[m][0], thesis->fps[m][1], thesis->fps[m][2])
                    : "-")
         << " |\n";
    }
  }
  // Not the thesis': the exact early-out against closest on the unsorted line space.
  md << fmt::format("\n## Table {}: exact early-out (not in the thesis; fps, change against the unsorted line "
                    "space, triangle tests per ray against the unsorted line space's, wrong-id %)\n\n"
                    "| Scene | exact early-out | tests/ray | unsorted tests/ray | wrong-id % |\n|---|---:|---:|---:|---:|\n",
                    table++);
  for (const auto& r : results) {
    const nlohmann::json *early = row_of(r, "linespace", "depth-bound", "exact-early-out"),
                         *unsorted = row_of(r, "linespace", "none"), *build = build_of(r, "depth-bound");
    if (!early) {
      if (build && build->contains("refused")) md << fmt::format("| {} | {} | | | |\n", run_name(r), refused_cell(*build));
      continue;
    }
    const double ms = (*early)["render_ms"], unsorted_ms = (*unsorted)["render_ms"];
    md << fmt::format("| {} | {:.2f} ({:+.0f}%) | {:.2f} | {:.2f} | {:.4f} |\n", run_name(r), 1000.0 / ms,
                      100.0 * (unsorted_ms / ms - 1), (*early)["triangle_tests_per_ray"].get<double>(),
                      (*unsorted)["triangle_tests_per_ray"].get<double>(), (*early)["wrong_id_pct"].get<double>());
  }
}

// Each run's plot, Pareto front and difference images.
void error_against_time(std::ostringstream& md, const std::vector<nlohmann::json>& results, const std::string& dir) {
  md << "\n## Error against run time\n\n";
  for (const auto& r : results) {
    const std::string stem = r["stem"];
    md << "### " << run_name(r) << "\n\n";
    if (std::filesystem::exists(dir + "/" + stem + "_accuracy.png"))
      md << "![" << run_name(r) << "](" << stem << "_accuracy.png)\n\n";
    md << "Pareto front (render time, wrong ids):";
    for (const auto& row : r["rows"])
      if (row["pareto"].get<bool>())
        md << fmt::format(" {} ({:.0f} ms, {:.3f}%);", row["name"].get<std::string>(), row["render_ms"].get<double>(),
                          row["wrong_id_pct"].get<double>());
    md << "\n\nDifference images (red: wrong id, blue: hole, yellow: false hit, magenta: wrong shadow) and FLIP "
          "error maps (`*_flip.png`, where FLIP is installed) are in `"
       << stem << "/`, e.g. ![first candidate](" << stem << "/intersection_first-candidate_diff.png)\n\n";
  }
}

std::string report_markdown(const std::vector<nlohmann::json>& results, const std::string& dir) {
  std::ostringstream md;
  md << "# linespace report\n\nEach scene: the Embree truth, the plain grid, the exact unsorted line space and each "
        "sort x trace method, rendered on this machine (the reference: one thread); render time is the median of "
        "the frames of a row (primary and shadow rays). fps = 1000 / render time. Error columns (which the thesis "
        "lacks) are against Embree: wrong = % pixels with a wrong primitive id, holes = % pixels missed, shadow = % "
        "pixels with a light's shadow state wrong, proven = % pixels whose id the exact judgement proves wrong. The "
        "thesis' columns are its Titan X numbers (§4). A scene marked (defaults) ran at `--grid auto --patches auto "
        "--layout compact --line-space auto`, what `render` builds for a bare mesh; the thesis' buffers and rule are "
        "`--layout thesis --line-space all`.\n\n";
  settings_lines(md, results);
  initialisation_tables(md, results);
  frame_tables(md, results);
  error_against_time(md, results, dir);
  return md.str();
}

// May report replace this folder? When it holds an earlier report: report.md
// beside its scenes' .json, .csv and plot files, and a folder of images each.
bool earlier_report(const std::string& folder) {
  return std::filesystem::exists(std::filesystem::path(folder) / "report.md") &&
         holds_only(folder, {"*.md", "*.json", "*.csv", "*.png"}, true);
}

struct ReportArgs {
  std::vector<std::string> scenes;
  std::string dir;
  SceneOverrides overrides;
  int frames = 3;
  Backend backend = Backend::reference;
  LineSpaceRule line_space = LineSpaceRule::all_voxels();  // the thesis' tables: a line space in every voxel
  Layout layout = Layout::compact;                         // the thesis' buffers: --layout thesis
  bool no_defaults = false;
  std::string from;  // --from DIR: write report.md again from an earlier report's JSON files
};

// The results of an earlier report in `dir`, in the order it ran them (by
// "run_index", or for a report written before that key by the order its
// files were written).
std::vector<nlohmann::json> earlier_results(const std::string& dir) {
  std::vector<std::tuple<double, std::filesystem::file_time_type, nlohmann::json>> found;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    std::ifstream in(entry.path());
    nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded()) throw Error("--from: " + entry.path().string() + " is not valid JSON");
    if (!j.contains("rows") || !j.contains("stem")) continue;
    const double index = j.value("run_index", -1.0);
    found.emplace_back(index, entry.last_write_time(), std::move(j));
  }
  if (found.empty()) throw Error("--from " + dir + ": no report run (SCENE.json with rows) in it");
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return std::get<0>(a) != std::get<0>(b) ? std::get<0>(a) < std::get<0>(b) : std::get<1>(a) < std::get<1>(b);
  });
  std::vector<nlohmann::json> results;
  for (auto& f : found) results.push_back(std::move(std::get<2>(f)));
  return results;
}

// One accuracy run of the report: a scene with its settings.
struct ReportRun {
  Scene scene;
  AccuracyOptions options;
  bool defaults;
};

}  // namespace

void add_report_command(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand("report", "Run accuracy over scenes and write DIR/report.md (thesis tables redone)");
  cmd->add_option("scenes", args->scenes, "Scenes (default: cornell)");
  cmd->add_option("-o,--output", args->dir, "Output folder")->required();
  add_scene_options(cmd, args->overrides);
  cmd->add_option("--frames", args->frames, "Frames per method (median time)")->capture_default_str();
  add_building_backend_option(cmd, args->backend, "reference | opencl");
  add_line_space_option(cmd, args->line_space);
  add_layout_option(cmd, args->layout);
  cmd->add_flag("--no-defaults", args->no_defaults,
                "Leave out each scene's second run at the defaults (--grid auto --patches auto --layout compact "
                "--line-space auto)");
  cmd->add_option("--from", args->from,
                  "Write DIR/report.md again from the runs of an earlier report in this folder (no scene is run)");
  cmd->callback([args] {
    if (!args->from.empty()) {
      if (!args->scenes.empty()) throw Error("--from takes no scenes: it reads the runs of an earlier report");
      if (!earlier_report(args->from)) throw Error("--from " + args->from + " is not an earlier report");
      const std::vector<nlohmann::json> results = earlier_results(args->from);
      StagedFolder staged(args->dir, earlier_report,
                          "is not an earlier report (report.md with its .json, .csv, .png files)");
      std::filesystem::copy(args->from, staged.path(), std::filesystem::copy_options::recursive |
                                                            std::filesystem::copy_options::overwrite_existing);
      write_text(staged.path() + "/report.md", report_markdown(results, staged.path()));
      staged.commit();
      std::printf("wrote %s/report.md\n", args->dir.c_str());
      return;
    }
    if (args->scenes.empty()) args->scenes.push_back("cornell");
    // Bad options and scenes are refused before the report folder is made.
    if (args->frames < 1) throw Error("--frames must be at least 1");
    const bool at_defaults = args->line_space == LineSpaceRule{} && args->layout == Layout::compact &&
                             (args->overrides.grid.empty() || args->overrides.grid == "auto") &&
                             (args->overrides.patches.empty() || args->overrides.patches == "auto");
    // The report is written into a folder beside DIR and put in place when
    // complete; an existing DIR is replaced only if it holds an earlier
    // report. Refused before any scene is loaded; a scene that fails to load
    // leaves nothing behind.
    StagedFolder staged(args->dir, earlier_report, "is not an earlier report (report.md with its .json, .csv, .png files)");
    const std::string out = staged.path();
    SceneOverrides defaults_overrides = args->overrides;
    defaults_overrides.grid = "auto";
    defaults_overrides.patches = "auto";
    std::vector<ReportRun> runs;
    for (const std::string& s : args->scenes) {
      AccuracyOptions options;
      options.frames = args->frames;
      options.backend = args->backend;
      options.line_space = args->line_space;
      options.layout = args->layout;
      runs.push_back({load_scene_with(s, args->overrides, args->line_space), options, false});
      if (args->no_defaults || at_defaults) continue;
      options.line_space = LineSpaceRule{};
      options.layout = Layout::compact;
      runs.push_back({load_scene_with(s, defaults_overrides, options.line_space), options, true});
    }
    const auto report_start = std::chrono::steady_clock::now();
    std::vector<nlohmann::json> results;
    for (size_t i = 0; i < runs.size(); ++i) {
      ReportRun& run = runs[i];
      const std::string stem = run.scene.name + (run.defaults ? "_defaults" : "");
      // Progress: which run, with what, and how long the report has taken so far.
      std::fprintf(stderr, "report: run %zu of %zu: %s%s (--layout %s --line-space %s), %.0f s so far\n", i + 1,
                   runs.size(), run.scene.name.c_str(), run.defaults ? " at the defaults" : "",
                   layout_name(run.options.layout), line_space_rule_name(run.options.line_space).c_str(),
                   ms_since(report_start) / 1000.0);
      const auto run_start = std::chrono::steady_clock::now();
      run.options.images = out + "/" + stem;
      nlohmann::json result = run_accuracy(run.scene, run.options);
      result["run"] = run.defaults ? "defaults" : "given";
      result["stem"] = stem;
      result["run_index"] = i;
      result["elapsed_s"] = ms_since(run_start) / 1000.0;
      write_text(out + "/" + stem + ".json", result.dump(2) + "\n");
      write_text(out + "/" + stem + ".csv", accuracy_csv(result));
      plot_accuracy(result, out + "/" + stem + "_accuracy.png");
      results.push_back(std::move(result));
      run.scene = Scene{};  // its mesh is no longer needed
    }
    write_text(out + "/report.md", report_markdown(results, out));
    staged.commit();
    std::fprintf(stderr, "report: %zu runs in %.0f s\n", runs.size(), ms_since(report_start) / 1000.0);
    std::printf("wrote %s/report.md\n", args->dir.c_str());
  });
}

}  // namespace ls
