// view_script.cpp: see view_script.h.
#include "view_script.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "common/error.h"

namespace ls {
namespace {

// The names `set` takes, and which of them are on/off switches.
const std::vector<std::string> kSettings{"backend", "structure", "line-space", "layout", "sort", "trace",
                                         "k", "min-candidates", "plane", "shadows", "overlay"};
bool is_switch(const std::string& name) { return name == "plane" || name == "shadows" || name == "overlay"; }

}  // namespace

std::vector<ScriptStep> read_view_script(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(fmt::format("script {}: not found", path));
  if (std::filesystem::is_directory(path, ec)) throw Error(fmt::format("script {}: is a directory", path));
  std::ifstream in(path);
  if (!in) throw Error(fmt::format("script {}: cannot be opened for reading", path));

  std::vector<ScriptStep> steps;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    auto fail = [&](const std::string& problem) {
      throw Error(fmt::format("script {}, line {}: {}", path, line, problem));
    };
    // Words of the line, the comment cut off.
    std::istringstream words(text.substr(0, text.find('#')));
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    if (w.empty()) continue;

    // Numbers: finite, all of them.
    auto numbers = [&](size_t count, const char* usage) {
      if (w.size() != count + 1) fail(fmt::format("'{}' expects {}", w[0], usage));
      std::vector<double> v;
      for (size_t i = 1; i <= count; ++i) {
        size_t used = 0;
        double d = 0;
        try {
          d = std::stod(w[i], &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != w[i].size() || !std::isfinite(d)) fail(fmt::format("'{}' is not a number", w[i]));
        v.push_back(d);
      }
      return v;
    };
    ScriptStep step;
    const std::string& verb = w[0];
    if (verb == "orbit") {
      const auto v = numbers(2, "YAW PITCH in degrees");
      step = ScriptStep::move(ScriptStep::orbit, v[0], v[1]);
    } else if (verb == "fly") {
      const auto v = numbers(3, "FORWARD RIGHT UP in fly steps");
      step = ScriptStep::move(ScriptStep::fly, v[0], v[1], v[2]);
    } else if (verb == "zoom") {
      const auto v = numbers(1, "CLICKS");
      step = ScriptStep::move(ScriptStep::zoom, v[0]);
    } else if (verb == "window") {
      const auto v = numbers(2, "WIDTH HEIGHT in pixels");
      for (double d : v)
        if (d != std::floor(d) || d < 1 || d > 16384)
          fail(fmt::format("'window' expects whole pixels from 1 to 16384, got '{}'", d));
      step = ScriptStep::move(ScriptStep::window_size, v[0], v[1]);
    } else if (verb == "reset" || verb == "quit") {
      if (w.size() != 1) fail(fmt::format("'{}' takes nothing after it", verb));
      step.kind = verb == "reset" ? ScriptStep::reset : ScriptStep::quit;
    } else if (verb == "set") {
      if (w.size() != 3) fail("'set' expects NAME VALUE");
      if (std::find(kSettings.begin(), kSettings.end(), w[1]) == kSettings.end()) {
        std::string list;
        for (const std::string& s : kSettings) list += (list.empty() ? "" : ", ") + s;
        fail(fmt::format("'set {}': no such setting (settings: {})", w[1], list));
      }
      if (is_switch(w[1]) && w[2] != "on" && w[2] != "off") fail(fmt::format("'set {}' expects on or off", w[1]));
      step = ScriptStep::setting(w[1], w[2]);
    } else if (verb == "screenshot" || verb == "screenshot-window" || verb == "save-camera") {
      if (w.size() != 2) fail(fmt::format("'{}' expects one file name", verb));
      step.kind = verb == "screenshot"          ? ScriptStep::screenshot
                  : verb == "screenshot-window" ? ScriptStep::screenshot_window
                                                : ScriptStep::save_camera;
      step.value = w[1];
    } else {
      fail(fmt::format("unknown step '{}' (steps: orbit, fly, zoom, reset, set, window, screenshot, screenshot-window, save-camera, quit)", verb));
    }
    step.line = line;
    steps.push_back(step);
  }
  return steps;
}

}  // namespace ls
