// line_space_rule.h: --line-space, which voxels get a line space
// (LineSpaceRule, app/structure/render_options.h).
//
// A line space pays only where testing a shaft's few candidates saves more
// than the shaft lookup costs; below some candidate count the voxel's whole
// list is cheaper to test (docs/line_space_rule.md). The spellings:
//   all   every non-empty voxel: the thesis' rule, kept for teaching and for
//         the thesis' tables;
//   none  no voxel: the line space traces exactly as the plain grid;
//   auto  the measured rule;
//   N     (a positive integer) voxels of at least N candidates.
#ifndef LINESPACE_APP_LINE_SPACE_RULE_H
#define LINESPACE_APP_LINE_SPACE_RULE_H

#include <string>

#include <CLI/CLI.hpp>

#include "app/structure/render_options.h"

namespace ls {

// The rule of a --line-space value; throws ls::Error naming a bad value.
LineSpaceRule parse_line_space_rule(const std::string& spelling);
// Its spelling in outputs: auto, all, none or the count.
std::string line_space_rule_name(const LineSpaceRule& rule);

// Register --line-space on `cmd`, into `rule` (default: its current value).
void add_line_space_option(CLI::App* cmd, LineSpaceRule& rule);

}  // namespace ls

#endif
