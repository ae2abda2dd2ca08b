// The Catch2 entry point of the test binaries: Catch2's own session, whose exit
// code becomes LS_SKIP_RETURN_CODE when a test case lacked an input and passed
// nothing else (tests/test_inputs.h).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "test_inputs.h"
#include "test_paths.h"

namespace ls::test {

namespace {
bool skipped = false;

bool env_is(const char* name, const char* value) {
  const char* v = std::getenv(name);
  return v != nullptr && std::string(v) == value;
}
}  // namespace

bool inputs_required() { return env_is("CI", "true") || env_is("LINESPACE_REQUIRE_ALL", "1"); }
void mark_skipped() { skipped = true; }
bool any_skipped() { return skipped; }

std::string shared_scene_file(const std::string& file) {
  const std::filesystem::path path = std::filesystem::path(test_shared_scenes_dir()) / file;
  return std::filesystem::exists(path) ? path.string() : std::string();
}

}  // namespace ls::test

int main(int argc, char* argv[]) {
  const int result = Catch::Session().run(argc, argv);
  if (result == 0 && ls::test::any_skipped()) {
    std::fprintf(stderr, "some test cases were skipped: an input they need is missing (see the warnings above)\n");
    return LS_SKIP_RETURN_CODE;
  }
  return result;
}
