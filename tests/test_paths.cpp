// test_paths.cpp: see test_paths.h (the paths come from CMakeLists.txt).
#include "test_paths.h"

const char* test_binary_path() { return LINESPACE_BINARY; }
const char* test_source_dir() { return LINESPACE_SOURCE_DIR; }
const char* test_shared_scenes_dir() { return LINESPACE_SHARED_SCENES; }
