// ids.cpp: fuzz target for id maps (`render --ids`, what `compare A.ids B.ids`
// reads): the bytes through ls::read_ids (common/outputs/output_files.cpp).
#include "common/outputs/output_files.h"
#include "fuzz_input.h"

LS_FUZZ_TARGET(ids) {
  const std::string path = ls::fuzz::write_input("input.ids", data, size);
  ls::fuzz::parse_or_refuse([&] { ls::read_ids(path); });
}
