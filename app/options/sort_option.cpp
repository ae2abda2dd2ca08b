// sort_option.cpp: --sort (sort_option.h).
#include "sort_option.h"

#include "common/error.h"
#include "parsed_option.h"

namespace ls {

SortMethod parse_sort_method(const std::string& spelling) {
  for (SortMethod m : {SortMethod::none, SortMethod::intersection, SortMethod::projection, SortMethod::mean_projection,
                       SortMethod::depth_bound})
    if (spelling == sort_method_name(m)) return m;
  throw Error("unknown sort method '" + spelling +
              "' (expected none, intersection, projection, mean-projection or depth-bound)");
}

void add_sort_option(CLI::App* cmd, SortMethod& sort, const std::string& help) {
  add_parsed_option(cmd, "--sort", sort, parse_sort_method, sort_method_name, help);
}

}  // namespace ls
