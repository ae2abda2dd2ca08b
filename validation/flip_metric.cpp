// flip_metric.cpp: run the flip tool on two images and read its mean error.
#include "flip_metric.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>

#include <unistd.h>

#include "common/error.h"
#include "common/outputs/output_files.h"

namespace ls {
namespace {

namespace fs = std::filesystem;

// A folder of its own under the system's temporary folder, removed on leaving.
struct TemporaryFolder {
  fs::path path;
  TemporaryFolder() {
    std::string pattern = (fs::temp_directory_path() / "linespace_flip_XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw Error("cannot make a temporary folder for FLIP under " + fs::temp_directory_path().string());
    path = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

// `text` as one single-quoted shell word.
std::string quoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string flip_program() {
  const char* chosen = std::getenv("LINESPACE_FLIP");
  return chosen ? chosen : LINESPACE_FLIP_DEFAULT;
}

bool flip_available() {
  const std::string program = flip_program();
  return !program.empty() && fs::is_regular_file(program) && ::access(program.c_str(), X_OK) == 0;
}

double mean_flip(int width, int height, const std::vector<uint8_t>& reference, const std::vector<uint8_t>& test,
                 const std::string& error_map) {
  const TemporaryFolder tmp;
  const fs::path ref_png = tmp.path / "reference.png", test_png = tmp.path / "test.png", map_png = tmp.path / "map.png";
  write_image(ref_png.string(), width, height, reference);
  write_image(test_png.string(), width, height, test);

  // -v 1 prints the mean ("Mean: 0.012345"); -b names the error map, -nerm skips it.
  const std::string command = quoted(flip_program()) + " -r " + quoted(ref_png.string()) + " -t " +
                              quoted(test_png.string()) + " -d " + quoted(tmp.path.string()) + " -v 1 " +
                              (error_map.empty() ? "-nerm" : "-b map") + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) throw Error("cannot run FLIP (" + flip_program() + ")");
  std::string output;
  char buffer[4096];
  for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
  const int status = ::pclose(pipe);
  std::smatch mean;
  if (status != 0 || !std::regex_search(output, mean, std::regex("Mean: ([0-9.eE+-]+)"))) {
    const std::string first_line = output.substr(0, output.find('\n'));
    throw Error("FLIP (" + flip_program() + ") failed: " + (first_line.empty() ? "no output" : first_line));
  }

  // The error map, copied to its place whole or not at all.
  if (!error_map.empty()) {
    int w = 0, h = 0;
    const std::vector<uint8_t> map = read_image(map_png.string(), w, h);
    write_image(error_map, w, h, map);
  }
  return std::stod(mean[1]);
}

}  // namespace ls
