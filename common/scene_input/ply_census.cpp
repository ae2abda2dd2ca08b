// ply_census.cpp: the census of a PLY file, ascii or binary (ply_census.h).
#include "common/scene_input/ply_census.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <fmt/format.h>

namespace ls::mesh_input {

namespace fs = std::filesystem;

// PLY: the header declares elements and their properties; the census walks the
// body (ascii or binary) element by element, as OpenMesh does, up to the end of
// the face element.
//
// What OpenMesh's PLY reader makes of a property: it reads some vertex
// properties into a float (coordinates, normals, texture coordinates) and the
// colours into an int; every other property it skips by its size.
enum class PlyRole { other, as_float, colour };
struct PlyProperty {
  std::string name;
  std::string type;       // as declared (the value type of a list)
  PlyRole role = PlyRole::other;
  bool is_list = false;
  int count_size = 0;     // bytes of the list count (lists only)
  bool count_is_float = false;
  int value_size = 0;     // bytes of the value (of each list entry)
  bool value_is_float = false;
  bool value_is_signed = false;
};
struct PlyElement {
  std::string name;
  size_t count = 0;
  std::vector<PlyProperty> properties;
};

// Size in bytes of a PLY scalar type, 0 when unknown.
int ply_type_size(std::string_view type, bool* is_float, bool* is_signed) {
  *is_float = type == "float" || type == "float32" || type == "double" || type == "float64";
  *is_signed = *is_float || type == "char" || type == "int8" || type == "short" || type == "int16" ||
               type == "int" || type == "int32";
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" ||
      type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

PlyRole ply_role(std::string_view element, std::string_view name) {
  if (element == "vertex") {
    for (const char* n : {"x", "y", "z", "nx", "ny", "nz", "u", "v", "s", "t"})
      if (name == n) return PlyRole::as_float;
    for (const char* n : {"red", "green", "blue", "alpha", "diffuse_red", "diffuse_green", "diffuse_blue"})
      if (name == n) return PlyRole::colour;
  }
  if (element == "face")
    for (const char* n : {"red", "green", "blue", "alpha"})
      if (name == n) return PlyRole::colour;
  return PlyRole::other;
}

// Why OpenMesh's reader (9.0) cannot read a scalar property of this type, or
// "" when it can. Its binary reader reads nothing at all for a value it cannot
// convert (a float property of an integer type, a colour of type double), so
// the rest of the file would be misread: wrong geometry, or a face count taken
// from a coordinate that makes it allocate until the memory is exhausted.
std::string ply_unreadable_type(const PlyProperty& p, bool ascii) {
  if (ascii) return "";  // the ascii reader parses each value as text (checked in the body)
  const bool is_double = p.value_is_float && p.value_size == 8;
  if (p.role == PlyRole::as_float && !p.value_is_float)
    return fmt::format("OpenMesh reads '{}' as a float and cannot convert type {} in a binary file", p.name, p.type);
  if (p.role == PlyRole::colour && is_double)
    return fmt::format("OpenMesh reads the colour '{}' as an integer or a float and cannot convert type {} in a "
                       "binary file", p.name, p.type);
  return "";
}

// Reads the values of a PLY body, ascii or binary, one at a time. The place
// being read (element name and index) is kept for the messages.
class PlyBodyReader {
 public:
  PlyBodyReader(const std::string& path, std::string_view body, bool ascii, bool big_endian)
      : path_(path), body_(body), ascii_(ascii), big_endian_(big_endian) {}

  void at(const std::string& element, size_t index) {
    element_ = &element;
    index_ = index;
  }
  std::string where() const { return fmt::format("{} {}", element_ ? *element_ : std::string("?"), index_); }

  // The next ascii token.
  std::string_view token() {
    while (pos_ < body_.size() && is_space(body_[pos_])) ++pos_;
    size_t start = pos_;
    while (pos_ < body_.size() && !is_space(body_[pos_])) ++pos_;
    if (pos_ == start) ends_early();
    return body_.substr(start, pos_ - start);
  }

  // The next value as a double; for ascii files also its text (in `text`),
  // and NaN when the text is not a finite number.
  double value(int size, bool is_float, bool is_signed, std::string_view* text) {
    if (ascii_) {
      *text = token();
      std::optional<float> f = parse_coordinate(*text);
      return f ? *f : std::numeric_limits<double>::quiet_NaN();
    }
    if (pos_ + size > body_.size()) ends_early();
    // Assemble the bytes most significant first, whatever the host's order.
    uint64_t bits = 0;
    for (int i = 0; i < size; ++i) {
      size_t byte = big_endian_ ? pos_ + i : pos_ + size - 1 - i;
      bits = (bits << 8) | static_cast<unsigned char>(body_[byte]);
    }
    pos_ += size;
    if (is_float && size == 4) {
      uint32_t bits32 = static_cast<uint32_t>(bits);
      float f;
      std::memcpy(&f, &bits32, 4);
      return f;
    }
    if (is_float) {
      double d;
      std::memcpy(&d, &bits, 8);
      return d;
    }
    // Sign-extend a negative integer of fewer than 8 bytes.
    if (is_signed && size < 8 && ((bits >> (8 * size - 1)) & 1u)) bits |= ~uint64_t(0) << (8 * size);
    return is_signed ? static_cast<double>(static_cast<int64_t>(bits)) : static_cast<double>(bits);
  }

  // An integer value (list counts, vertex indices).
  long long integer(int size, bool is_float, bool is_signed) {
    if (ascii_) {
      std::string_view text = token();
      std::optional<long long> v = parse_integer(text);
      if (!v) fail(path_, fmt::format("{} has an unreadable integer '{}'", where(), text.substr(0, 20)));
      return *v;
    }
    std::string_view unused;
    double v = value(size, is_float, is_signed, &unused);
    if (!(std::fabs(v) < 9e18)) fail(path_, fmt::format("{} has an unreadable integer", where()));
    return static_cast<long long>(v);
  }

  void skip(int size) {
    if (ascii_) {
      token();
      return;
    }
    if (pos_ + size > body_.size()) ends_early();
    pos_ += size;
  }

 private:
  [[noreturn]] void ends_early() const { fail(path_, fmt::format("the file ends early, in {}", where())); }

  const std::string& path_;
  std::string_view body_;
  bool ascii_, big_endian_;
  size_t pos_ = 0;
  const std::string* element_ = nullptr;
  size_t index_ = 0;
};

Census census_ply(const std::string& path, std::string_view text) {
  // Header: the lines up to the line "end_header". OpenMesh's header parser
  // loops forever on a number it cannot read, so every number is checked here.
  std::string format;
  std::vector<PlyElement> elements;
  size_t pos = 0, line_number = 0;
  size_t body_start = std::string_view::npos;
  // Where OpenMesh thinks the binary body starts: it remembers the stream
  // position after the token before "end_header" (after the whole line for a
  // comment) and skips 12 bytes ("\nend_header\n", 14 with CR LF) from there.
  size_t openmesh_mark = 0;
  Census census;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    size_t line_start = pos;
    pos = end + 1;
    ++line_number;
    if (line_number == 1) {
      if (trim(line) != "ply" && trim(line) != "PLY") fail(path, "not a PLY file (the first line is not 'ply')");
      openmesh_mark = line_start + line.size() - (line.size() - trim(line).size());
      continue;
    }
    std::vector<std::string_view> t = tokens_of(line);
    if (line_number == 2 && (t.empty() || t[0] != "format"))
      fail(path, "the second line of a PLY file must be its 'format' line");
    if (!t.empty() && t[0] == "end_header") {
      if (t.size() != 1) fail(path, fmt::format("header line {}: text after 'end_header'", line_number));
      body_start = std::min(pos, text.size());
      break;
    }
    if (t.empty()) continue;
    if (t[0] == "comment") {
      openmesh_mark = std::min(pos, text.size());
      continue;
    }
    // After any other line OpenMesh stands after the line's last token.
    openmesh_mark = static_cast<size_t>(t.back().data() + t.back().size() - text.data());
    if (t[0] == "obj_info") {
      // OpenMesh reads obj_info words as keywords; one of them could start an element.
      for (std::string_view w : t)
        if (w == "element" || w == "property" || w == "format")
          fail(path, fmt::format("header line {}: obj_info holds '{}', which OpenMesh would misread", line_number, w));
    } else if (t[0] == "format" && t.size() == 3) {
      // OpenMesh takes the format of line 2 and skips any later format line word by word.
      if (!format.empty()) fail(path, fmt::format("header line {}: a second 'format' line", line_number));
      format = std::string(t[1]);
      if (!parse_coordinate(t[2])) fail(path, fmt::format("header line {}: bad PLY version '{}'", line_number, t[2]));
    } else if (t[0] == "element" && t.size() == 3) {
      std::optional<long long> count = parse_integer(t[2]);
      if (!count || *count < 0 || *count > static_cast<long long>(UINT32_MAX))
        fail(path, fmt::format("header line {}: bad element count '{}'", line_number, t[2]));
      // OpenMesh takes its vertex and face counts from the last such element
      // (and reserves memory for them), the census reads the first.
      if ((t[1] == "vertex" || t[1] == "face") &&
          std::any_of(elements.begin(), elements.end(), [&](const PlyElement& e) { return e.name == t[1]; }))
        fail(path, fmt::format("header line {}: a second '{}' element", line_number, t[1]));
      elements.push_back(PlyElement{std::string(t[1]), static_cast<size_t>(*count), {}});
    } else if (t[0] == "property" && !elements.empty()) {
      PlyProperty p;
      bool ok = false;
      if (t.size() == 5 && t[1] == "list") {
        bool count_signed;
        p.is_list = true;
        p.count_size = ply_type_size(t[2], &p.count_is_float, &count_signed);
        p.value_size = ply_type_size(t[3], &p.value_is_float, &p.value_is_signed);
        p.type = std::string(t[3]);
        p.name = std::string(t[4]);
        ok = p.count_size > 0 && p.value_size > 0;
        // OpenMesh's reader refuses other list counts, and reads the corners into integers.
        if (ok && t[2] != "uchar" && t[2] != "uint8" && t[2] != "uint16" && t[2] != "int")
          fail(path, fmt::format("header line {}: list count type '{}' is not read by OpenMesh (uchar, uint8, "
                                 "uint16 or int)", line_number, t[2]));
        if (ok && p.value_is_float && (p.name == "vertex_indices" || p.name == "vertex_index"))
          fail(path, fmt::format("header line {}: list '{}' holds floats; OpenMesh reads the corners of a face "
                                 "as integers", line_number, p.name));
      } else if (t.size() == 3) {
        p.value_size = ply_type_size(t[1], &p.value_is_float, &p.value_is_signed);
        p.type = std::string(t[1]);
        p.name = std::string(t[2]);
        p.role = ply_role(elements.back().name, p.name);
        ok = p.value_size > 0;
      }
      if (!ok) fail(path, fmt::format("header line {}: cannot read property '{}'", line_number, trim(line)));
      if (std::string why = ply_unreadable_type(p, format == "ascii"); !why.empty())
        fail(path, fmt::format("header line {}: '{}': {} (the rest of the file would be misread)",
                               line_number, trim(line), why));
      elements.back().properties.push_back(p);
    } else if (std::any_of(t.begin(), t.end(), [](std::string_view w) {
                 return w == "element" || w == "property" || w == "format" || w == "end_header" ||
                        w == "comment" || w == "obj_info";
               })) {
      // A malformed line of the header: OpenMesh reads the header word by
      // word, so a keyword in it would start something else.
      fail(path, fmt::format("header line {}: unexpected '{}'", line_number, trim(line)));
    } else {
      // A line of no keyword OpenMesh knows: it skips its words.
      census.add_unsupported(t[0], fmt::format("'{}' on header line {}", trim(line), line_number));
    }
  }
  if (body_start == std::string_view::npos) fail(path, "the PLY header has no 'end_header' line");
  bool ascii = format == "ascii";
  if (!ascii && format != "binary_little_endian" && format != "binary_big_endian")
    fail(path, fmt::format("unknown PLY format '{}'", format));
  if (!ascii) {
    bool crlf = openmesh_mark + 1 < text.size() && text[openmesh_mark] == '\r' && text[openmesh_mark + 1] == '\n';
    if (openmesh_mark + (crlf ? 14 : 12) != body_start)
      fail(path, "the binary body does not start where OpenMesh expects it: 'end_header' must follow the "
                 "last header line directly (no comment, blank line or trailing space before it)");
  }

  PlyBodyReader reader(path, text.substr(body_start), ascii, format == "binary_big_endian");
  long long vertex_count = -1;
  auto is_corner_list = [](const PlyProperty& p) {
    return p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index");
  };
  for (const PlyElement& element : elements) {
    bool is_vertex = element.name == "vertex", is_face = element.name == "face";
    if (is_vertex) {
      vertex_count = static_cast<long long>(element.count);
      census.vertices = element.count;
      for (const char* axis : {"x", "y", "z"})
        if (std::none_of(element.properties.begin(), element.properties.end(),
                         [&](const PlyProperty& p) { return p.name == axis && !p.is_list; }))
          fail(path, fmt::format("the vertex element has no property '{}'", axis));
    }
    // OpenMesh reads a list as one value, except the corner list of the face
    // element, which it expects first (it drops face properties before it).
    for (size_t k = 0; k < element.properties.size(); ++k) {
      const PlyProperty& p = element.properties[k];
      if (p.is_list && !(is_face && is_corner_list(p)))
        fail(path, fmt::format("list property '{}' of element '{}' is not supported by OpenMesh's reader", p.name,
                               element.name));
      if (is_face && is_corner_list(p) && k != 0)
        fail(path, fmt::format("the face property '{}' must come first (OpenMesh's reader skips the ones before it)",
                               p.name));
    }
    if (is_face) {
      if (vertex_count < 0) fail(path, "the face element comes before the vertex element");
      if (std::none_of(element.properties.begin(), element.properties.end(), is_corner_list))
        fail(path, "the face element has no list property 'vertex_indices'");
    }
    if (element.properties.empty()) continue;
    for (size_t i = 0; i < element.count; ++i) {
      reader.at(element.name, i);
      for (const PlyProperty& p : element.properties) {
        if (p.is_list) {
          // The corner list of a face: count, then the vertex indices.
          long long n = reader.integer(p.count_size, p.count_is_float, false);
          if (n < 0) fail(path, fmt::format("{} has a negative list length", reader.where()));
          std::vector<long long> corners;
          for (long long k = 0; k < n; ++k)
            corners.push_back(reader.integer(p.value_size, p.value_is_float, p.value_is_signed));
          count_face(path, corners, vertex_count, reader.where(), 0, census);
          ++census.faces;
        } else if (is_vertex && ascii && (p.name == "x" || p.name == "y" || p.name == "z")) {
          // In ascii files OpenMesh cannot read "nan" or "inf": the rest of the
          // file would be misread, so such a coordinate is an error even on a
          // vertex that no face uses. (Binary ones are checked after loading.)
          std::string_view token;
          double v = reader.value(p.value_size, p.value_is_float, p.value_is_signed, &token);
          if (!std::isfinite(v))
            fail(path, fmt::format("{} has a non-finite or unreadable coordinate '{}'", reader.where(),
                                   token.substr(0, 20)));
        } else if (ascii && p.role != PlyRole::other) {
          // OpenMesh reads these values from the text into a float, or into
          // an int (a colour not declared float): a token that does not read
          // as one would shift every value after it.
          std::string_view token = reader.token();
          const bool as_int = p.role == PlyRole::colour && p.type != "float" && p.type != "float32";
          std::optional<long long> i = as_int ? parse_integer(token) : std::nullopt;
          if (as_int ? !i || *i < INT32_MIN || *i > INT32_MAX : !parse_coordinate(token))
            fail(path, fmt::format("{} has {} '{}' where OpenMesh reads {} '{}'", reader.where(),
                                   as_int ? "a value" : "a non-finite or unreadable value", token.substr(0, 20),
                                   as_int ? "an integer for" : "a float for", p.name));
        } else {
          reader.skip(p.value_size);
        }
      }
    }
    if (is_face) break;  // OpenMesh stops reading after the faces too.
  }
  if (!census.vertices) fail(path, "the file has no vertex element");
  return census;
}

}  // namespace ls::mesh_input
