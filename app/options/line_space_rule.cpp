// line_space_rule.cpp: parse --line-space auto|all|none|N.
#include "line_space_rule.h"

#include <limits>
#include <regex>

#include "common/error.h"

namespace ls {

uint32_t line_space_min_candidates(const std::string& rule) {
  if (rule == "all") return 1;
  if (rule == "none") return std::numeric_limits<uint32_t>::max();
  if (rule == "auto") return kAutoLineSpaceMinCandidates;
  if (std::regex_match(rule, std::regex("[1-9][0-9]{0,8}"))) return static_cast<uint32_t>(std::stoul(rule));
  throw Error("--line-space expects auto, all, none or a positive candidate count, got '" + rule + "'");
}

void add_line_space_option(CLI::App* cmd, std::string& rule) {
  cmd->add_option("--line-space", rule,
                  "Which voxels get a line space: auto (measured rule), all (thesis), none (plain grid), or N "
                  "(voxels of at least N candidates)")
      ->capture_default_str();
}

}  // namespace ls
