// script.cpp: fuzz target for `view --script FILE` scripts: the bytes through
// ls::read_view_script (app/session/view_script.cpp), which checks the whole
// script before the window opens.
#include "app/session/view_script.h"
#include "fuzz_input.h"

LS_FUZZ_TARGET(script) {
  const std::string path = ls::fuzz::write_input("input.txt", data, size);
  ls::fuzz::parse_or_refuse([&] { ls::read_view_script(path); });
}
