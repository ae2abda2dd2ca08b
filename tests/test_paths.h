// test_paths.h: where the tests find the linespace binary, this checkout and
// the shared scenes (../shared/scenes).
//
// Only tests/test_paths.cpp is compiled with these paths, so every other test
// object is the same in any checkout and a compiler cache (ccache,
// CMakeLists.txt) shares it between clones.
#ifndef LINESPACE_TESTS_TEST_PATHS_H
#define LINESPACE_TESTS_TEST_PATHS_H

// The linespace binary CMake built.
const char* test_binary_path();
// The root of this checkout (its scenes/, tests/dump_hashes/, ...).
const char* test_source_dir();
// ../shared/scenes beside the checkout.
const char* test_shared_scenes_dir();

#endif
