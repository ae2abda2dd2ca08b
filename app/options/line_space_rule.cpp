// line_space_rule.cpp: parse --line-space auto|all|none|N.
#include "line_space_rule.h"

#include <regex>

#include "common/error.h"
#include "parsed_option.h"

namespace ls {

LineSpaceRule parse_line_space_rule(const std::string& spelling) {
  using Kind = LineSpaceRule::Kind;
  if (spelling == "all") return {Kind::all, 0};
  if (spelling == "none") return {Kind::none, 0};
  if (spelling == "auto") return {Kind::automatic, 0};
  if (std::regex_match(spelling, std::regex("[1-9][0-9]{0,8}")))
    return {Kind::at_least, static_cast<uint32_t>(std::stoul(spelling))};
  throw Error("--line-space expects auto, all, none or a positive candidate count, got '" + spelling + "'");
}

std::string line_space_rule_name(const LineSpaceRule& rule) {
  switch (rule.kind) {
    case LineSpaceRule::Kind::all: return "all";
    case LineSpaceRule::Kind::none: return "none";
    case LineSpaceRule::Kind::at_least: return std::to_string(rule.count);
    case LineSpaceRule::Kind::automatic: break;
  }
  return "auto";
}

void add_line_space_option(CLI::App* cmd, LineSpaceRule& rule) {
  add_parsed_option(cmd, "--line-space", rule, parse_line_space_rule, line_space_rule_name,
                    "Which voxels get a line space: auto (measured rule), all (thesis), none (plain grid), or N "
                    "(voxels of at least N candidates)");
}

}  // namespace ls
