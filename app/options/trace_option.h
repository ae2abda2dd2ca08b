// trace_option.h: --trace, the line space's trace method (thesis §3.3;
// common/portable/trace_methods.h).
#ifndef LINESPACE_APP_TRACE_OPTION_H
#define LINESPACE_APP_TRACE_OPTION_H

#include <string>

namespace ls {

// LS_TRACE_* of "closest", "first-candidate", "first-nk", "first-hit" or
// "exact-early-out"; ls::Error naming the accepted values otherwise.
int parse_trace_method(const std::string& spelling);
// The method's spelling in outputs and messages.
const char* trace_method_name(int method);

}  // namespace ls

#endif
