// layout_option.h: --layout, the line space's buffer layout.
//   compact  (the default) distinct shaft lists once per voxel, local indices,
//            every number as narrow as its voxel allows (common/portable/compact_layout.h);
//   thesis   the thesis' four buffers with 32-bit entries (common/portable/linespace_layout.h),
//            kept for teaching and for the thesis' tables.
// Both give the same candidates to every ray, hence the same images.
#ifndef LINESPACE_APP_LAYOUT_OPTION_H
#define LINESPACE_APP_LAYOUT_OPTION_H

#include <string>

#include <CLI/CLI.hpp>

namespace ls {

// LS_LAYOUT_COMPACT or LS_LAYOUT_THESIS; throws ls::Error naming a bad value.
int parse_layout(const std::string& name);

// Register --layout on `cmd`, into `layout` (default: its current value).
void add_layout_option(CLI::App* cmd, std::string& layout);

}  // namespace ls

#endif
