// markdown_table.cpp: see markdown_table.h.
#include "markdown_table.h"

#include <fmt/format.h>

namespace ls {

std::string MarkdownTable::str() const {
  auto line = [](const std::vector<std::string>& cells) {
    std::string s = "|";
    for (const std::string& c : cells) s += " " + c + " |";
    return s + "\n";
  };
  std::string out = line(header_);
  out += "|";
  for (size_t i = 0; i < header_.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& row : rows_) out += line(row);
  return out;
}

void BufferTable::add(const std::string& buffer, uint64_t index, uint32_t value, const std::string& meaning,
                      int width) {
  table_.add({"`" + buffer + "`", std::to_string(index), std::to_string(width), std::to_string(value), meaning});
}

void BufferTable::add_float(const std::string& buffer, uint64_t index, float value, const std::string& meaning) {
  table_.add({"`" + buffer + "`", std::to_string(index), "4", float_text(value), meaning});
}

std::string float_text(double value) { return fmt::format("{:.9g}", value); }

std::string cell_text(int x, int y, int z) { return fmt::format("({}, {}, {})", x, y, z); }

}  // namespace ls
