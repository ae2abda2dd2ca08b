// parsed_option.h: register a command-line option whose spelling is parsed
// into a typed value as the command line is read.
//
// Every option of app/options/ that chooses among named values goes through
// here: the value given is parsed once, by `parse` (which throws ls::Error
// naming the accepted spellings), and the help shows the default's spelling,
// `name(value)`.
#ifndef LINESPACE_APP_PARSED_OPTION_H
#define LINESPACE_APP_PARSED_OPTION_H

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace ls {

template <class T, class Parse, class Name>
CLI::Option* add_parsed_option(CLI::App* cmd, const std::string& flag, T& value, Parse parse, Name name,
                               const std::string& help) {
  return cmd->add_option_function<std::string>(flag, [&value, parse](const std::string& text) { value = parse(text); },
                                               help)
      ->default_str(name(value));
}

// The same for a comma-separated list: each entry parsed; the help shows a
// non-empty default list as [a,b].
template <class T, class Parse, class Name>
CLI::Option* add_list_option(CLI::App* cmd, const std::string& flag, std::vector<T>& values, Parse parse, Name name,
                             const std::string& help) {
  std::string shown;
  for (size_t i = 0; i < values.size(); ++i) shown += (i ? "," : "") + std::string(name(values[i]));
  CLI::Option* option = cmd->add_option_function<std::vector<std::string>>(
                               flag,
                               [&values, parse](const std::vector<std::string>& entries) {
                                 values.clear();
                                 for (const std::string& entry : entries) values.push_back(parse(entry));
                               },
                               help)
                            ->delimiter(',');
  if (!values.empty()) option->default_str("[" + shown + "]");
  return option;
}

}  // namespace ls

#endif
