// markdown_table.h: the tables of index.md. Every buffer value the
// walkthrough shows is a row of a buffer table, one format for all:
//
//   | buffer | index | width | value | meaning |
//
// buffer: the name `linespace dump` gives its file (a sort's buffers with the
// sort's name before a colon: `projection:distancesBack`; the compact
// layout's offset_LS as `compact:offset_LS`); index: the element (for
// lsCompact the byte); width: its bytes (lsCompact: a little-endian number of
// that many bytes); value: the element (float32 with 9 significant digits, so
// it reads back to the same bits). tests/test_explain.cpp checks every such
// row against the buffers `dump` writes.
#ifndef LINESPACE_APP_EXPLAIN_MARKDOWN_TABLE_H
#define LINESPACE_APP_EXPLAIN_MARKDOWN_TABLE_H

#include <cstdint>
#include <string>
#include <vector>

namespace ls {

class MarkdownTable {
 public:
  explicit MarkdownTable(std::vector<std::string> header) : header_(std::move(header)) {}
  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  size_t rows() const { return rows_.size(); }
  std::string str() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

class BufferTable {
 public:
  BufferTable() : table_({"buffer", "index", "width", "value", "meaning"}) {}
  void add(const std::string& buffer, uint64_t index, uint32_t value, const std::string& meaning, int width = 4);
  void add_float(const std::string& buffer, uint64_t index, float value, const std::string& meaning);
  std::string str() const { return table_.str(); }

 private:
  MarkdownTable table_;
};

// Numbers as index.md writes them.
std::string float_text(double value);  // 9 significant digits
std::string cell_text(int x, int y, int z);  // "(x, y, z)"

}  // namespace ls

#endif
