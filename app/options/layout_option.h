// layout_option.h: --layout, the line space's buffer layout (Layout,
// app/structure/render_options.h).
//   compact  (the default) distinct shaft lists once per voxel, local indices,
//            every number as narrow as its voxel allows (common/portable/compact_layout.h);
//   thesis   the thesis' four buffers with 32-bit entries (common/portable/linespace_layout.h),
//            kept for teaching and for the thesis' tables.
// Both give the same candidates to every ray, hence the same images.
#ifndef LINESPACE_APP_LAYOUT_OPTION_H
#define LINESPACE_APP_LAYOUT_OPTION_H

#include <string>

#include <CLI/CLI.hpp>

#include "app/structure/render_options.h"

namespace ls {

// The layout of a --layout value; throws ls::Error naming a bad value.
Layout parse_layout(const std::string& spelling);
// "compact" or "thesis".
const char* layout_name(Layout layout);

// Register --layout on `cmd`, into `layout` (default: its current value).
void add_layout_option(CLI::App* cmd, Layout& layout);

}  // namespace ls

#endif
