// test_explain.cpp: `linespace explain` (issue 14). The walkthrough's numbers
// are checked against the buffers `dump` writes: every row of every buffer
// table in index.md (app/explain/markdown_table.h: | buffer | index | width |
// value | meaning |) must equal the dumped buffer's element; the counts of
// step 1 and the exact hit of step 7 must equal what the buffers and `render`
// say. Both backends must write the same index.md, and bad input must leave
// one line on stderr, exit 1 and no folder.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "common/portable/linespace_layout.h"
#include "common/outputs/output_files.h"
#include "gpu/opencl_context.h"
#include "test_inputs.h"

using namespace ls;
using namespace ls::test;
namespace fs = std::filesystem;

namespace {

// The small frame the tests explain (the figures' cost does not depend on it,
// the frame's and the automatic choice's do).
const std::string kSize = " --size 200x200";

fs::path scratch_folder(const std::string& name) {
  const fs::path dir = cli_scratch() / name;
  fs::remove_all(dir);
  return dir;
}

std::vector<uint8_t> read_file_bytes(const fs::path& p) {
  const std::string text = read_text_file(p);
  return std::vector<uint8_t>(text.begin(), text.end());
}

// The cells of a markdown table row, trimmed, without the backticks of names.
std::vector<std::string> row_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line.substr(1));
  std::string cell;
  while (std::getline(in, cell, '|')) {
    cell = std::regex_replace(cell, std::regex("^\\s+|\\s+$|`"), "");
    cells.push_back(cell);
  }
  return cells;
}

struct BufferRow {
  std::string buffer;
  uint64_t index;
  unsigned width;
  std::string value;
};

// Every row of every buffer table in the markdown.
std::vector<BufferRow> buffer_rows(const std::string& markdown) {
  std::vector<BufferRow> rows;
  std::stringstream in(markdown);
  std::string line;
  bool in_table = false;
  while (std::getline(in, line)) {
    if (line.rfind("|", 0) != 0) {
      in_table = false;
      continue;
    }
    const std::vector<std::string> cells = row_cells(line);
    if (cells.size() >= 5 && cells[0] == "buffer" && cells[1] == "index" && cells[2] == "width" && cells[3] == "value") {
      in_table = true;
      continue;
    }
    if (!in_table || cells[0].rfind("---", 0) == 0) continue;
    rows.push_back({cells[0], std::stoull(cells[1]), static_cast<unsigned>(std::stoul(cells[2])), cells[3]});
  }
  return rows;
}

// The value of `| key | value |` in the markdown's first table row starting with key.
std::string table_value(const std::string& markdown, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(markdown, m, std::regex("\\n\\| " + key + " \\| ([^|]*) \\|"))) return "";
  return std::regex_replace(m[1].str(), std::regex("\\s+$"), "");
}

// The dump folders the tables' buffer names refer to.
struct Dumps {
  fs::path thesis;                     // unsorted and grid buffers (with intersection's sorted lists)
  fs::path compact;                    // compact:offset_LS, lsCompact
  std::map<std::string, fs::path> by_sort;

  // Element `index` of `buffer` as its text in index.md, read from the dump.
  std::string element(const BufferRow& row) const {
    fs::path folder = thesis;
    std::string name = row.buffer;
    const size_t colon = name.find(':');
    if (colon != std::string::npos) {
      const std::string prefix = name.substr(0, colon);
      name = name.substr(colon + 1);
      folder = prefix == "compact" ? compact : by_sort.at(prefix);
    }
    if (name == "lsCompact") folder = compact;
    const std::vector<uint8_t> bytes = read_file_bytes(folder / (name + ".bin"));
    const unsigned width = name == "lsCompact" ? row.width : 4;
    const uint64_t at = name == "lsCompact" ? row.index : row.index * 4;
    REQUIRE(at + width <= bytes.size());
    uint32_t value = 0;
    for (unsigned k = 0; k < width; ++k) value |= static_cast<uint32_t>(bytes[at + k]) << (8 * k);
    if (name == "distances" || name == "distancesBack") {
      float f;
      std::memcpy(&f, &value, 4);
      char text[32];
      std::snprintf(text, sizeof text, "%.9g", f);
      return text;
    }
    return std::to_string(value);
  }
};

std::string explain_markdown(const fs::path& dir) { return read_text_file(dir / "index.md"); }

// index.md without the line naming the backend.
std::string without_backend_line(const std::string& markdown) {
  return std::regex_replace(markdown, std::regex("Built by: the [a-z]+ backend"), "");
}

}  // namespace

TEST_CASE("explain on cornell: every number of index.md's buffer tables is the dumped buffer's", "[explain][cli]") {
  const fs::path dir = scratch_folder("explain_cornell");
  const CliResult r = run_linespace("explain cornell" + kSize + " -o " + dir.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string md = explain_markdown(dir);
  for (int step = 1; step <= 8; ++step) CHECK(md.find("## " + std::to_string(step) + ". ") != std::string::npos);
  // Every picture index.md names is there, a PNG under 300 KB.
  std::smatch m;
  std::string rest = md;
  int pictures = 0;
  while (std::regex_search(rest, m, std::regex("\\]\\(([a-z0-9_]+\\.png)\\)"))) {
    const fs::path png = dir / m[1].str();
    INFO(png);
    REQUIRE(fs::exists(png));
    CHECK(fs::file_size(png) < 300 * 1024);
    CHECK(read_text_file(png).substr(1, 3) == "PNG");
    ++pictures;
    rest = m.suffix();
  }
  CHECK(pictures == 9);

  // The buffers, as dump writes them, for the same scene and rule.
  Dumps dumps;
  const std::string common = " cornell --line-space all --backend reference -o ";
  for (const std::string sort : {"intersection", "projection", "mean-projection"}) {
    dumps.by_sort[sort] = scratch_folder("explain_dump_" + sort);
    REQUIRE(run_linespace("dump" + common + dumps.by_sort[sort].string() + " --layout thesis --sort " + sort).status == 0);
  }
  dumps.thesis = dumps.by_sort["intersection"];
  dumps.compact = scratch_folder("explain_dump_compact");
  REQUIRE(run_linespace("dump" + common + dumps.compact.string() + " --layout compact").status == 0);

  const std::vector<BufferRow> rows = buffer_rows(md);
  std::set<std::string> names;
  for (const BufferRow& row : rows) {
    INFO(row.buffer << "[" << row.index << "] in index.md is " << row.value);
    CHECK(dumps.element(row) == row.value);
    names.insert(row.buffer);
  }
  // Every buffer of both layouts and of each sort is shown somewhere.
  for (const std::string name :
       {"offset_VoxelCandList", "voxelCandList", "offset_LS", "lineSpaces", "offset_LSCandList", "lsCandList",
        "compact:offset_LS", "lsCompact", "intersection:lsCandList_sorted", "intersection:distances",
        "projection:lsCandList_sorted", "projection:distances", "projection:lsCandListBack", "projection:distancesBack",
        "mean-projection:lsCandList_sorted", "mean-projection:distances"}) {
    INFO(name);
    CHECK(names.count(name) == 1);
  }

  // Step 1's counts, from the dumped buffers.
  const std::vector<uint32_t> offsets = read_ids((dumps.thesis / "offset_VoxelCandList.bin").string());
  const std::vector<uint32_t> offset_LS = read_ids((dumps.thesis / "offset_LS.bin").string());
  uint32_t nonempty = 0, with_line_space = 0;
  for (size_t v = 0; v + 1 < offsets.size(); ++v) nonempty += offsets[v + 1] > offsets[v];
  for (uint32_t o : offset_LS) with_line_space += o < LS_VOXEL_LIST;
  CHECK(table_value(md, "non-empty voxels") == std::to_string(nonempty));
  CHECK(table_value(md, "voxels with a line space") == std::to_string(with_line_space));
  CHECK(table_value(md, "voxels") == std::to_string(offset_LS.size()));

  // Step 7's exact hit is the one `render` traces at that pixel.
  REQUIRE(std::regex_search(md, m, std::regex("\\| pixel \\| \\(([0-9]+), ([0-9]+)\\) \\|")));
  const int px = std::stoi(m[1]), py = std::stoi(m[2]);
  const fs::path ids = cli_scratch() / "explain_ids.bin";
  REQUIRE(run_linespace("render cornell --line-space all" + kSize + " -o " + (cli_scratch() / "explain.png").string() +
                        " --ids " + ids.string())
              .status == 0);
  const uint32_t id = read_ids(ids.string()).at(static_cast<size_t>(py) * 200 + px);
  REQUIRE(std::regex_search(md, m, std::regex("\\| line space, unsorted \\| closest \\(exact\\) \\| ([^|]*) \\|")));
  CHECK(m[1].str().rfind(id == LS_NO_HIT ? "none" : "triangle " + std::to_string(id) + " at", 0) == 0);
}

TEST_CASE("explain: both backends write the same walkthrough, on cornell and on a mesh file", "[explain][cli][opencl]") {
  LS_SKIP_UNLESS(!list_opencl_devices().empty(), "an OpenCL platform and device");
  // A bare mesh file: a tetrahedron and a floor, with its automatic settings.
  const fs::path mesh = cli_scratch() / "explain_mesh.obj";
  {
    std::ofstream out(mesh);
    out << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv -2 -0.5 -2\nv 2 -0.5 -2\nv 2 -0.5 2\nv -2 -0.5 2\n"
           "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\nf 5 6 7\nf 5 7 8\n";
  }
  for (const std::string& scene : {std::string("cornell"), mesh.string()}) {
    const fs::path ref = scratch_folder("explain_ref"), cl = scratch_folder("explain_cl");
    // The numbers only: the pictures are drawn from the same data (the test above checks them).
    const CliResult a = run_linespace("explain " + scene + kSize + " --no-pictures -o " + ref.string());
    const CliResult b = run_linespace("explain " + scene + kSize + " --no-pictures --backend opencl -o " + cl.string());
    INFO(scene << ": " << a.err << b.err);
    REQUIRE(a.status == 0);
    REQUIRE(b.status == 0);
    const std::string md = explain_markdown(ref);
    CHECK(md.find("Built by: the reference backend") != std::string::npos);
    CHECK(explain_markdown(cl).find("Built by: the opencl backend") != std::string::npos);
    CHECK(without_backend_line(md) == without_backend_line(explain_markdown(cl)));
    CHECK(buffer_rows(md).size() > 20);
    CHECK_FALSE(fs::exists(ref / "step1_scene.png"));
  }
}

TEST_CASE("explain refuses bad input with one line and leaves no folder", "[explain][cli]") {
  const fs::path dir = scratch_folder("explain_bad");
  auto refused = [&](const std::string& options, const std::string& mentions) {
    const CliResult r = run_linespace("explain cornell" + kSize + " " + options + " -o " + dir.string());
    INFO("explain " << options << " -> " << r.err);
    CHECK(r.status == 1);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.find(mentions) != std::string::npos);
    CHECK_FALSE(fs::exists(dir));
    for (const auto& entry : fs::directory_iterator(cli_scratch()))
      CHECK(entry.path().filename().string().find("explain_bad.partial") == std::string::npos);
  };
  // An empty voxel of cornell's 8^3 grid and one of 1 to 4 candidates, from the grid's buffers.
  const fs::path grid = scratch_folder("explain_bad_grid");
  REQUIRE(run_linespace("dump cornell --structure grid -o " + grid.string()).status == 0);
  const std::vector<uint32_t> offsets = read_ids((grid / "offset_VoxelCandList.bin").string());
  int empty = -1, few = -1;
  for (size_t v = 0; v + 1 < offsets.size(); ++v) {
    const uint32_t n = offsets[v + 1] - offsets[v];
    if (n == 0 && empty < 0) empty = static_cast<int>(v);
    if (n > 0 && n < 5 && few < 0) few = static_cast<int>(v);
  }
  REQUIRE(empty >= 0);
  REQUIRE(few >= 0);
  auto cell = [](int v) { return std::to_string(v % 8) + "," + std::to_string(v / 8 % 8) + "," + std::to_string(v / 64); };

  refused("--voxel 8,0,0", "outside the grid");
  refused("--voxel 0,-1,0", "outside the grid");
  refused("--voxel 1,2", "--voxel takes 3 integers");
  refused("--voxel " + cell(empty), "is empty");
  refused("--voxel " + cell(few) + " --line-space 5", "no line space");
  refused("--shaft 9375", "--shaft 9375 is out of range");
  refused("--shaft -1", "out of range");
  refused("--patches 0,150", "out of range");
  refused("--patches 0,1", "make");
  refused("--shaft 1 --patches 0,30", "not both");
  refused("--pixel 200,0", "outside the 200x200 image");
  refused("--pixel 0,-1", "outside");
  refused("--sort none", "--sort");
  refused("--backend vulkan", "vulkan");
  // A folder that holds something else is not replaced.
  fs::create_directories(dir);
  std::ofstream(dir / "notes.txt") << "mine\n";
  const CliResult r = run_linespace("explain cornell" + kSize + " -o " + dir.string());
  CHECK(r.status == 1);
  CHECK(r.err.find("not an earlier explain walkthrough") != std::string::npos);
  CHECK(fs::exists(dir / "notes.txt"));
}
