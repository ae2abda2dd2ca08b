// fuzz_input.h: what every fuzz target of tests/fuzz/ shares (docs/fuzzing.md).
//
// Each target is one input the program reads, written as
//   LS_FUZZ_TARGET(name) { ... data, size ... }
// In the fuzz build (tests/fuzz/CMakeLists.txt, LINESPACE_FUZZ_ENTRY defined)
// that body is libFuzzer's LLVMFuzzerTestOneInput; in the normal build the
// same body is registered by name, and tests/test_fuzz_regressions.cpp replays
// tests/fuzz/regressions/<name>/ and tests/fuzz/corpus/<name>/ through it.
//
// The parsers read paths, as the commands do, so the bytes go to a file of
// this process (write_input). An ls::Error is a clean refusal; anything else
// (another exception, a sanitizer report, a crash) is a finding.
#ifndef LINESPACE_FUZZ_INPUT_H
#define LINESPACE_FUZZ_INPUT_H

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "common/error.h"

namespace ls::fuzz {

// A folder of this process under $TMPDIR (/dev/shm when unset: no disk
// writes), removed at exit.
class ProcessDir {
 public:
  ProcessDir() {
    const char* tmp = std::getenv("TMPDIR");
    path_ = std::filesystem::path(tmp && *tmp ? tmp : "/dev/shm") / ("linespace-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(path_);
  }
  ~ProcessDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline const std::filesystem::path& process_dir() {
  static const ProcessDir dir;
  return dir.path();
}

// Write `size` bytes as process_dir()/name; returns its path.
inline std::string write_input(const std::string& name, const uint8_t* data, size_t size) {
  const std::string path = (process_dir() / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) std::abort();  // not a finding: the temp folder is full or gone
  return path;
}
inline std::string write_input(const std::string& name, const std::string& text) {
  return write_input(name, reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

// Run `parse`: it parses the input or refuses it with an ls::Error, whose
// message goes to stderr when LINESPACE_FUZZ_PRINT is set (to read what a
// regression input gives).
template <class Parse>
void parse_or_refuse(Parse parse) {
  static const bool print = std::getenv("LINESPACE_FUZZ_PRINT") != nullptr;
  try {
    parse();
    if (print) std::fprintf(stderr, "parsed\n");
  } catch (const ls::Error& e) {
    if (print) std::fprintf(stderr, "refused: %s\n", e.what());
  }
}

using Target = void (*)(const uint8_t* data, size_t size);

// The targets of the normal build, by name (tests/test_fuzz_regressions.cpp).
inline std::map<std::string, Target>& targets() {
  static std::map<std::string, Target> all;
  return all;
}
struct Registration {
  Registration(const char* name, Target target) { targets()[name] = target; }
};

}  // namespace ls::fuzz

#ifdef LINESPACE_FUZZ_ENTRY
#define LS_FUZZ_TARGET(name)                                                   \
  static void ls_fuzz_##name(const uint8_t* data, size_t size);                \
  extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {    \
    ls_fuzz_##name(data, size);                                                \
    return 0;                                                                  \
  }                                                                            \
  static void ls_fuzz_##name(const uint8_t* data, size_t size)
#else
#define LS_FUZZ_TARGET(name)                                                   \
  static void ls_fuzz_##name(const uint8_t* data, size_t size);                \
  static const ls::fuzz::Registration ls_fuzz_registration_##name(#name, ls_fuzz_##name); \
  static void ls_fuzz_##name(const uint8_t* data, size_t size)
#endif

#endif
