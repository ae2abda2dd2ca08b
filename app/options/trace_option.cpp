// trace_option.cpp: --trace (trace_option.h).
#include "trace_option.h"

#include "common/error.h"
#include "common/portable/trace_methods.h"

namespace ls {

const char* trace_method_name(int method) {
  switch (method) {
    case LS_TRACE_CLOSEST: return "closest";
    case LS_TRACE_FIRST_CANDIDATE: return "first-candidate";
    case LS_TRACE_FIRST_NK: return "first-nk";
    case LS_TRACE_FIRST_HIT: return "first-hit";
    case LS_TRACE_EXACT_EARLY_OUT: return "exact-early-out";
    default: return "unknown";
  }
}

int parse_trace_method(const std::string& spelling) {
  for (int m : {LS_TRACE_CLOSEST, LS_TRACE_FIRST_CANDIDATE, LS_TRACE_FIRST_NK, LS_TRACE_FIRST_HIT,
                LS_TRACE_EXACT_EARLY_OUT})
    if (spelling == trace_method_name(m)) return m;
  throw Error("unknown trace method '" + spelling +
              "' (choose closest, first-candidate, first-nk, first-hit or exact-early-out)");
}

}  // namespace ls
