// test_fuzz_regressions.cpp: every input the fuzz targets found, replayed
// through the normal build's parsers (tests/fuzz/, docs/fuzzing.md).
//
// The bodies of the fuzz targets (tests/fuzz/<target>.cpp) are in this test
// binary, registered by name (tests/fuzz/fuzz_input.h). Each file of
// tests/fuzz/regressions/<target>/ (what made a target crash, hang or leak
// before its fix) and of tests/fuzz/corpus/<target>/ (the seeds) goes through
// its target: it must be parsed or refused with an ls::Error, nothing else
// may escape. So the fixes stay fixed without clang or libFuzzer. While they
// run, the address space is limited to 8 GiB: a parser that would take more
// (one regression made OpenMesh allocate without end) fails with bad_alloc
// instead of exhausting the machine.
#include <catch2/catch.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz/fuzz_input.h"
#include "test_paths.h"

namespace fs = std::filesystem;

namespace {

// The soft address-space limit lowered for its lifetime, then restored.
class AddressSpaceLimit {
 public:
  explicit AddressSpaceLimit(rlim_t bytes) {
    getrlimit(RLIMIT_AS, &saved_);
    rlimit lowered = saved_;
    lowered.rlim_cur = std::min(bytes, saved_.rlim_max);
    setrlimit(RLIMIT_AS, &lowered);
  }
  ~AddressSpaceLimit() { setrlimit(RLIMIT_AS, &saved_); }
  AddressSpaceLimit(const AddressSpaceLimit&) = delete;
  AddressSpaceLimit& operator=(const AddressSpaceLimit&) = delete;

 private:
  rlimit saved_{};
};

std::vector<uint8_t> bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Replays every file under `root`/<target>/; returns how many.
size_t replay(const fs::path& root) {
  REQUIRE(fs::is_directory(root));
  size_t replayed = 0;
  for (const fs::directory_entry& folder : fs::directory_iterator(root)) {
    if (!folder.is_directory()) continue;
    const std::string target = folder.path().filename().string();
    INFO("folder " << folder.path());
    REQUIRE(ls::fuzz::targets().count(target) == 1);  // every folder is named after a target
    std::vector<fs::path> files;
    for (const fs::directory_entry& f : fs::directory_iterator(folder.path()))
      if (f.is_regular_file()) files.push_back(f.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
      INFO("fuzz target " << target << ", input " << file);
      const std::vector<uint8_t> data = bytes_of(file);
      const AddressSpaceLimit limit(rlim_t(8) << 30);
      CHECK_NOTHROW(ls::fuzz::targets().at(target)(data.data(), data.size()));
      ++replayed;
    }
  }
  return replayed;
}

}  // namespace

TEST_CASE("fuzz: every target of tests/fuzz/ is registered", "[fuzz]") {
  for (const char* target : {"ply", "obj", "mtl", "off", "stl", "scene", "camera", "path", "script", "ids"}) {
    INFO("target " << target);
    CHECK(ls::fuzz::targets().count(target) == 1);
  }
}

TEST_CASE("fuzz: each regression input is parsed or refused with an ls::Error", "[fuzz]") {
  CHECK(replay(fs::path(test_source_dir()) / "tests/fuzz/regressions") > 0);
}

TEST_CASE("fuzz: each seed input is parsed or refused with an ls::Error", "[fuzz]") {
  CHECK(replay(fs::path(test_source_dir()) / "tests/fuzz/corpus") > 0);
}
