// layout_option.cpp: --layout (layout_option.h).
#include "layout_option.h"

#include "common/error.h"
#include "parsed_option.h"

namespace ls {

Layout parse_layout(const std::string& spelling) {
  if (spelling == "compact") return Layout::compact;
  if (spelling == "thesis") return Layout::thesis;
  throw Error("unknown layout '" + spelling + "' (choose compact or thesis)");
}

const char* layout_name(Layout layout) { return layout == Layout::compact ? "compact" : "thesis"; }

void add_layout_option(CLI::App* cmd, Layout& layout) {
  add_parsed_option(cmd, "--layout", layout, parse_layout, layout_name,
                    "Line space buffers: compact (distinct shaft lists, narrow local indices) or thesis (four "
                    "32-bit buffers, as the thesis)");
}

}  // namespace ls
