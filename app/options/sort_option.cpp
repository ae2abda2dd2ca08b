// sort_option.cpp: --sort (sort_option.h).
#include "sort_option.h"

#include "common/error.h"

namespace ls {

SortMethod parse_sort_method(const std::string& name) {
  for (SortMethod m : {SortMethod::none, SortMethod::intersection, SortMethod::projection, SortMethod::mean_projection,
                       SortMethod::depth_bound})
    if (name == sort_method_name(m)) return m;
  throw Error("unknown sort method '" + name +
              "' (expected none, intersection, projection, mean-projection or depth-bound)");
}

}  // namespace ls
