// line_space_rule.h: which voxels get a line space (--line-space).
//
// A line space pays only where testing a shaft's few candidates saves more
// than the shaft lookup costs; below some candidate count the voxel's whole
// list is cheaper to test. The build gives a line space to the voxels with at
// least `min_candidates` candidates (ls_voxel_gets_line_space,
// common/portable/linespace_layout.h); the others keep their voxel list.
//   all   every non-empty voxel (min_candidates 1): the thesis' rule, kept for
//         teaching and for the thesis' tables;
//   none  no voxel: the line space traces exactly as the plain grid;
//   auto  the measured rule (docs/line_space_rule.md);
//   N     (a positive integer) voxels of at least N candidates.
#ifndef LINESPACE_APP_LINE_SPACE_RULE_H
#define LINESPACE_APP_LINE_SPACE_RULE_H

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

namespace ls {

// The voxels of fewer candidates than this keep their voxel list under
// --line-space auto (measured: docs/line_space_rule.md).
constexpr uint32_t kAutoLineSpaceMinCandidates = 16;

// min_candidates of a --line-space value; throws ls::Error naming a bad value.
uint32_t line_space_min_candidates(const std::string& rule);

// Register --line-space on `cmd`, into `rule` (default: its current value).
void add_line_space_option(CLI::App* cmd, std::string& rule);

}  // namespace ls

#endif
