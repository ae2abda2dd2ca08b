// cli_runner.h: run the built linespace binary from a test, as a user would.
//
// The tests that check the command line (its outputs, its messages, its exit
// status) call the binary CMake built (test_binary_path()) through the shell,
// in a scratch folder of their own process (ctest runs test cases in
// parallel).
#ifndef LINESPACE_TESTS_CLI_RUNNER_H
#define LINESPACE_TESTS_CLI_RUNNER_H

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "test_paths.h"

namespace ls::test {

struct CliResult {
  int status;       // exit status, -1 when it did not exit normally
  std::string err;  // what it wrote on stderr
  std::string out;  // ... and on stdout
};

inline std::string read_text_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A folder of this test process alone.
inline std::filesystem::path cli_scratch() {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("linespace_cli_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// Run a shell command line, capturing its exit status, stderr and stdout.
inline CliResult run_command(const std::string& command_line) {
  const std::filesystem::path err_file = cli_scratch() / "stderr.txt", out_file = cli_scratch() / "stdout.txt";
  const std::string command = command_line + " 2> " + err_file.string() + " > " + out_file.string();
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_text_file(err_file), read_text_file(out_file)};
}

// Run `linespace ARGUMENTS`.
inline CliResult run_linespace(const std::string& arguments) {
  return run_command(std::string(test_binary_path()) + " " + arguments);
}

// Run `linespace ARGUMENTS`, which writes the output folder `folder`, and
// kill it with SIGKILL as soon as a file named `pattern` (a shell glob, e.g.
// "*.bin" or "*/*.png") appears in `folder` or in a folder beside it that
// starts with its name (its .partial-PID folder). True when the process was
// killed while still running; the folders beside `folder` are removed after.
inline bool killed_while_writing(const std::string& arguments, const std::filesystem::path& folder,
                                 const std::string& pattern) {
  const std::string d = folder.string();
  const CliResult killed = run_command(
      "(" + std::string(test_binary_path()) + " " + arguments + " & pid=$!; while kill -0 $pid; do if ls " + d + "/" +
      pattern + " > /dev/null 2>&1 || ls " + d + ".*/" + pattern + " > /dev/null 2>&1; " +
      "then kill -9 $pid && echo killed; break; fi; sleep 0.005; done; wait $pid) 2> /dev/null");
  std::error_code ignored;
  for (const auto& entry : std::filesystem::directory_iterator(folder.parent_path(), ignored))
    if (entry.path().filename().string().rfind(folder.filename().string() + ".partial-", 0) == 0)
      std::filesystem::remove_all(entry.path(), ignored);
  return killed.out.find("killed") != std::string::npos;
}

}  // namespace ls::test

#endif
