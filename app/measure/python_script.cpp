// python_script.cpp: see python_script.h.
#include "python_script.h"

#include <cstdlib>
#include <filesystem>

namespace ls {
namespace {

// A shell word: the text in single quotes, each ' written as '\''.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

int run_python_script(const std::string& path, const std::vector<std::string>& arguments) {
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::string command = python + " " + quoted(std::string(LINESPACE_SOURCE_DIR) + "/" + path);
  for (const std::string& a : arguments) command += " " + quoted(a);
  return std::system(command.c_str());
}

}  // namespace ls
