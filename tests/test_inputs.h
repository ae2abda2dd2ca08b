// test_inputs.h: what a test does when an input it needs is not there.
//
// Some tests need inputs that a checkout may lack: the meshes under
// ../shared/scenes, an OpenCL device, NVIDIA FLIP in build/venv. Such a test is
// not passed without them. Catch2 2 has no skip, so a test case that lacks an
// input calls LS_SKIP_UNLESS: the test binary then exits with
// LS_SKIP_RETURN_CODE (tests/test_main.cpp), which ctest reports as "Skipped"
// (CMakeLists.txt registers every test case with SKIP_RETURN_CODE). Under CI
// (CI=true) or with LINESPACE_REQUIRE_ALL=1 a missing input fails the test
// instead: there every input is required.
#ifndef LINESPACE_TESTS_TEST_INPUTS_H
#define LINESPACE_TESTS_TEST_INPUTS_H

#include <catch2/catch.hpp>

#include <string>

#define LS_SKIP_RETURN_CODE 77

namespace ls::test {

// Whether a missing input must fail the test (CI=true or LINESPACE_REQUIRE_ALL=1).
bool inputs_required();
// Record that the running test case was skipped; the binary's exit code says so.
void mark_skipped();
// Whether any test case of this run was skipped.
bool any_skipped();
// The path of a file under ../shared/scenes, "" when it is not there.
std::string shared_scene_file(const std::string& file);

}  // namespace ls::test

// Skip (or, where every input is required, fail) the current test case unless
// `available` holds; `what` names the missing input.
#define LS_SKIP_UNLESS(available, what)                                                             \
  do {                                                                                              \
    if (!(available)) {                                                                             \
      if (ls::test::inputs_required())                                                              \
        FAIL(what << " is missing, and CI=true or LINESPACE_REQUIRE_ALL=1 require every input");    \
      ls::test::mark_skipped();                                                                     \
      WARN(what << " is missing: test skipped");                                                    \
      return;                                                                                       \
    }                                                                                               \
  } while (0)

#endif
