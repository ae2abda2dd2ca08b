// layout_option.cpp: --layout (layout_option.h).
#include "layout_option.h"

#include "common/portable/compact_layout.h"
#include "common/error.h"

namespace ls {

int parse_layout(const std::string& name) {
  if (name == "compact") return LS_LAYOUT_COMPACT;
  if (name == "thesis") return LS_LAYOUT_THESIS;
  throw Error("unknown layout '" + name + "' (choose compact or thesis)");
}

void add_layout_option(CLI::App* cmd, std::string& layout) {
  cmd->add_option("--layout", layout,
                  "Line space buffers: compact (distinct shaft lists, narrow local indices) or thesis (four "
                  "32-bit buffers, as the thesis)")
      ->capture_default_str();
}

}  // namespace ls
