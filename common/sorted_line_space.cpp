// sorted_line_space.cpp: the names of the sort methods and the bytes of the
// sorted lists (sorted_line_space.h).
#include "common/sorted_line_space.h"

#include "common/error.h"
#include "common/host_memory.h"
#include "common/portable/trace_methods.h"

namespace ls {

const char* sort_method_name(SortMethod method) {
  switch (method) {
    case SortMethod::none: return "none";
    case SortMethod::intersection: return "intersection";
    case SortMethod::projection: return "projection";
    case SortMethod::mean_projection: return "mean-projection";
    case SortMethod::depth_bound: return "depth-bound";
  }
  return "none";
}

void require_sort_memory(const LineSpaceBuffers& ls, SortMethod method) {
  const uint64_t held =
      (ls.lineSpaces.size() + ls.offset_LS.size() + ls.offset_LSCandList.size() + ls.lsCandList.size()) * uint64_t{4};
  const uint64_t lists = method == SortMethod::none ? 1 : has_back_lists(method) ? 4 : 2;  // lists and distances
  require_host_memory(held + lists * ls.lsCandList.size() * 4,
                      std::string("the ") + sort_method_name(method) + " sort's lists",
                      "use a coarser --grid, fewer --patches or another --sort");
}

bool has_back_lists(SortMethod method) {
  return method == SortMethod::projection || method == SortMethod::depth_bound;
}

void require_lists_of_method(int trace_method, const SortedLineSpace* sorted) {
  if (trace_method == LS_TRACE_EXACT_EARLY_OUT && sorted && sorted->method != SortMethod::depth_bound)
    throw Error(std::string("the exact early-out needs depth-bound sorted lists, not ") + sort_method_name(sorted->method));
}

std::map<std::string, uint64_t> SortedLineSpace::buffer_bytes() const {
  std::map<std::string, uint64_t> bytes;
  bytes["lsCandList"] = lsCandList.size() * sizeof(uint32_t);
  if (method != SortMethod::none) bytes["distances"] = distances.size() * sizeof(float);
  if (has_back_lists(method)) {
    bytes["lsCandListBack"] = lsCandListBack.size() * sizeof(uint32_t);
    bytes["distancesBack"] = distancesBack.size() * sizeof(float);
  }
  return bytes;
}

}  // namespace ls
