// sort_option.h: --sort, the order of each shaft's candidates
// (common/sorted_line_space.h): none, or one of the thesis' three sorts, or
// the exact early-out's depth bound.
#ifndef LINESPACE_APP_SORT_OPTION_H
#define LINESPACE_APP_SORT_OPTION_H

#include <string>

#include <CLI/CLI.hpp>

#include "common/sorted_line_space.h"

namespace ls {

// "none", "intersection", "projection", "mean-projection", "depth-bound"
// (sort_method_name's spellings); ls::Error naming the accepted values otherwise.
SortMethod parse_sort_method(const std::string& spelling);

// Register --sort on `cmd`, into `sort` (default: its current value), with
// the command's own help text.
void add_sort_option(CLI::App* cmd, SortMethod& sort, const std::string& help);

}  // namespace ls

#endif
