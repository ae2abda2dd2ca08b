// mesh_loader.cpp: read a triangle mesh file (OBJ, PLY, OFF, STL) into a Scene.
//
// OpenMesh parses the file formats. Around it this file makes sure that no
// triangle is lost or changed silently, because the position of a triangle in
// the mesh is its primitive id and every backend must see the same list:
//
//   1. A census of the file, written here independently of OpenMesh, counts
//      vertices, faces and the triangles a fan triangulation makes of them
//      (a polygon with k distinct corners gives k - 2), and rejects what
//      cannot be rendered faithfully or what OpenMesh would misread:
//      unreadable or non-finite coordinates in text formats, out-of-range
//      vertex indices, faces with fewer than three corners. What can be
//      rendered is counted as a warning instead (load_warning.h): a missing
//      material library or material, a face that repeats a corner (the repeat
//      is removed; a face left with fewer than three corners is dropped), a
//      statement the loader does not read.
//   2. OpenMesh reads the file through CheckingImporter, a thin layer over its
//      own importer. It removes repeated corners and triangulates each polygon
//      itself (OpenMesh's own fan loses a triangle when only an early one of
//      the fan is refused), and records each triangle on the file's vertices
//      (OpenMesh adds a non-manifold face on fresh copies of its vertices; the
//      copies are not used), the file face it comes from, and whether it got a
//      colour.
//   3. The counts of both are compared; any difference is an ls::Error that
//      says how many of how many were refused or lost.
//
// OpenMesh's own messages (omerr, omlog, omout) are switched off while it reads;
// every problem is reported through ls::Error or the scene's warnings instead.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

// OpenMesh's property vectors default-construct VectorT values, which leave
// their components uninitialised by design; GCC warns about it in every file
// that instantiates a mesh. The warning is about OpenMesh, not this file.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/importer/ImporterT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <fmt/format.h>

#include "error.h"
#include "scene.h"
#include "scene_loader.h"

namespace ls {

namespace {

namespace fs = std::filesystem;
using Mesh = OpenMesh::TriMesh_ArrayKernelT<>;

enum class MeshFormat { OBJ, PLY, OFF, STL };

const char* format_name(MeshFormat f) {
  switch (f) {
    case MeshFormat::OBJ: return "OBJ";
    case MeshFormat::PLY: return "PLY";
    case MeshFormat::OFF: return "OFF";
    case MeshFormat::STL: return "STL";
  }
  return "?";
}

// The file extension, lower case, decides the format (as it does for OpenMesh).
std::optional<MeshFormat> format_of(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".obj") return MeshFormat::OBJ;
  if (ext == ".ply") return MeshFormat::PLY;
  if (ext == ".off") return MeshFormat::OFF;
  if (ext == ".stl") return MeshFormat::STL;
  return std::nullopt;
}

// Every mesh error and warning is one line that starts with the file. Text
// quoted from a broken file may hold control characters; they are shown as '?'.
std::string mesh_message(const std::string& path, const std::string& problem) {
  std::string message = fmt::format("mesh '{}': {}", path, problem);
  for (char& c : message)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return message;
}

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw Error(mesh_message(path, problem));
}

// "1 face", "3 faces".
std::string count_of(size_t n, const char* one, const char* many) {
  return fmt::format("{} {}", n, n == 1 ? one : many);
}

// ---------------------------------------------------------------------------
// Small text tools for the census.

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// Split a line into whitespace-separated tokens.
std::vector<std::string_view> tokens_of(std::string_view line) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

// A coordinate as OpenMesh's float parsing would accept it: a number whose
// value is finite as a float. nullopt for anything else (text, nan, inf, 1e39,
// and numbers beyond the range of double). A float that OpenMesh still reads
// differently would show up in the vertex count comparison.
std::optional<float> parse_coordinate(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  double value = 0.0;
  auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size()) return std::nullopt;
  if (!std::isfinite(value) || std::fabs(value) > std::numeric_limits<float>::max()) return std::nullopt;
  return static_cast<float>(value);
}

std::optional<long long> parse_integer(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  long long value = 0;
  auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return value;
}

std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot be opened for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) fail(path, "could not be read to the end");
  return buffer.str();
}

// Calls `visit(line_number, line)` for each line, line numbers from 1, line
// ends (LF or CRLF) removed.
template <class Visit>
void for_each_line(std::string_view text, Visit visit) {
  size_t line_number = 0, start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    visit(++line_number, line);
    start = end + 1;
  }
}

// ---------------------------------------------------------------------------
// The census: what the file holds, counted independently of OpenMesh.

// How often one kind of recoverable problem occurs, and where first.
struct Tally {
  size_t count = 0;
  std::string first;  // e.g. "face 3 (line 7)"
  void add(const std::string& where) {
    if (count++ == 0) first = where;
  }
};

struct Census {
  std::optional<size_t> vertices;   // vertex records (unknown for STL: OpenMesh merges corners)
  size_t faces = 0;                 // face records: polygons or STL facets
  std::optional<size_t> triangles;  // sum over kept faces of (distinct corners - 2); unknown for binary OFF

  // Recoverable problems (warnings).
  Tally repeated_corner;   // faces with a corner twice that keep 3 or more distinct corners
  Tally degenerate_face;   // faces with fewer than 3 distinct corners: dropped
  Tally missing_library;   // OBJ mtllib files that are not there
  Tally undefined_material;  // OBJ usemtl names that no material library defines
  Tally unsupported;       // statements (OBJ) or header lines (PLY) that are not read
  std::vector<std::pair<std::string, size_t>> unsupported_keywords;  // keyword, count; in order of appearance

  // OBJ: per face OpenMesh passes on (3 or more distinct corners), whether its
  // usemtl names a material of the file's own libraries. OpenMesh's OBJ reader
  // is one object for the whole program and keeps the materials of the files
  // it read before: a face whose material is not defined here could get the
  // colour of another file's material of that name.
  std::vector<char> face_has_material;

  void add_unsupported(std::string_view keyword, const std::string& where) {
    unsupported.add(where);
    for (auto& [k, n] : unsupported_keywords)
      if (k == keyword) {
        ++n;
        return;
      }
    unsupported_keywords.emplace_back(std::string(keyword), 1);
  }
};

// Check the corners of one face and count it: at least three corners, each in
// [0, vertex_count). A corner used twice is removed (all but its first use, as
// OpenMesh's OBJ reader does); a face left with fewer than three distinct
// corners is dropped. `face_label` names the face, e.g. "face 3 (line 7)";
// `numbering_base` is 1 for OBJ (whose indices count from 1), else 0.
void count_face(const std::string& path, const std::vector<long long>& corners, long long vertex_count,
                const std::string& face_label, int numbering_base, Census& census) {
  if (corners.size() < 3)
    fail(path, fmt::format("{} has {} corner(s); a face needs at least 3", face_label, corners.size()));
  size_t distinct = 0;
  for (size_t i = 0; i < corners.size(); ++i) {
    if (corners[i] < 0 || corners[i] >= vertex_count)
      fail(path, fmt::format("{} refers to vertex {}, but the file has {} vertices", face_label,
                             corners[i] + numbering_base, vertex_count));
    distinct += std::find(corners.begin(), corners.begin() + i, corners[i]) == corners.begin() + i;
  }
  census.triangles = census.triangles.value_or(0);
  if (distinct < 3) {
    census.degenerate_face.add(face_label);
    return;
  }
  if (distinct < corners.size()) census.repeated_corner.add(face_label);
  *census.triangles += distinct - 2;
}

// OBJ: `v` lines are vertices, `f` lines faces (indices from 1; negative ones
// count back from the last vertex so far). `mtllib` names a file next to the
// mesh, `usemtl` one of its materials; faces whose material is not there get
// the default albedo (OpenMesh gives them no colour). The statements that
// OpenMesh reads or that do not change the image (texture coordinates,
// normals: shading is flat; groups, objects, smoothing and merging groups)
// are taken silently; any other is ignored and counted (lines, points,
// free-form curves and surfaces, the obsolete `fo`, ...).
Census census_obj(const std::string& path, std::string_view text) {
  static const std::set<std::string_view> kRead = {"v", "vt", "vn", "vp", "f", "g", "o", "s", "mg", "mtllib", "usemtl"};
  Census census;
  long long vertex_count = 0;
  std::set<std::string> materials;
  bool in_material = false;  // the current usemtl names a material of this file's libraries
  // A face may refer to a vertex defined later (OpenMesh reads all vertices
  // first), so the largest index is checked once the whole file is read.
  long long largest_index = 0;
  std::string largest_index_face;

  for_each_line(text, [&](size_t line_number, std::string_view raw_line) {
    if (raw_line.find('\0') != std::string_view::npos)
      fail(path, fmt::format("line {} holds binary data; this is not a text OBJ file", line_number));
    std::string_view line = trim(raw_line);
    if (line.empty() || line.front() == '#') return;
    std::vector<std::string_view> tokens = tokens_of(line);
    std::string_view keyword = tokens[0];

    if (keyword == "v") {
      ++vertex_count;
      if (tokens.size() < 4)
        fail(path, fmt::format("vertex {} (line {}) has fewer than 3 coordinates", vertex_count, line_number));
      for (int k = 1; k <= 3; ++k)
        if (!parse_coordinate(tokens[k]))
          fail(path, fmt::format("vertex {} (line {}) has a non-finite or unreadable coordinate '{}'",
                                 vertex_count, line_number, tokens[k]));
    } else if (keyword == "f") {
      ++census.faces;
      std::string label = fmt::format("face {} (line {})", census.faces, line_number);
      std::vector<long long> corners;
      for (size_t t = 1; t < tokens.size(); ++t) {
        if (tokens[t].front() == '#') break;  // a comment after the corners
        // A corner is v, v/vt, v//vn or v/vt/vn; only v matters here.
        std::string_view index_text = tokens[t].substr(0, tokens[t].find('/'));
        std::optional<long long> index = parse_integer(index_text);
        if (!index || *index == 0)
          fail(path, fmt::format("{} has an unreadable vertex index '{}'", label, tokens[t]));
        long long resolved = *index > 0 ? *index : vertex_count + *index + 1;
        if (resolved < 1)
          fail(path, fmt::format("{} refers to vertex {}, before the first vertex", label, *index));
        if (resolved > largest_index) {
          largest_index = resolved;
          largest_index_face = label;
        }
        corners.push_back(resolved - 1);
      }
      // Range is checked at the end of the file; count and repeats now.
      const size_t dropped_before = census.degenerate_face.count;
      count_face(path, corners, std::numeric_limits<long long>::max(), label, 1, census);
      if (census.degenerate_face.count == dropped_before) census.face_has_material.push_back(in_material);
    } else if (keyword == "mtllib") {
      // OpenMesh takes the rest of the line as one file name, next to the mesh.
      std::string name(trim(line.substr(keyword.size())));
      fs::path library = fs::path(path).parent_path() / name;
      std::ifstream in(library);
      if (!in) {
        census.missing_library.add(fmt::format("'{}' on line {}, looked for at {}", name, line_number, library.string()));
        return;
      }
      std::string mtl_line;
      while (std::getline(in, mtl_line)) {
        std::vector<std::string_view> mtl_tokens = tokens_of(mtl_line);
        if (mtl_tokens.size() >= 2 && mtl_tokens[0] == "newmtl") materials.insert(std::string(mtl_tokens[1]));
      }
    } else if (keyword == "usemtl") {
      // A material no library read so far defines (OpenMesh's rule). After a
      // missing library the names are not checked: they may be defined there,
      // and that warning already covers their faces.
      in_material = tokens.size() >= 2 && materials.count(std::string(tokens[1]));
      if (census.missing_library.count == 0 && !in_material)
        census.undefined_material.add(
            fmt::format("'{}' on line {}", tokens.size() < 2 ? "" : std::string(tokens[1]), line_number));
    } else if (!kRead.count(keyword)) {
      census.add_unsupported(keyword, fmt::format("'{}' on line {}", keyword, line_number));
    }
  });

  if (largest_index > vertex_count)
    fail(path, fmt::format("{} refers to vertex {}, but the file has {} vertices", largest_index_face,
                           largest_index, vertex_count));
  census.vertices = static_cast<size_t>(vertex_count);
  return census;
}

// PLY: the header declares elements and their properties; the census walks the
// body (ascii or binary) element by element, as OpenMesh does, up to the end of
// the face element.
struct PlyProperty {
  std::string name;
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
      format = std::string(t[1]);
      if (!parse_coordinate(t[2])) fail(path, fmt::format("header line {}: bad PLY version '{}'", line_number, t[2]));
    } else if (t[0] == "element" && t.size() == 3) {
      std::optional<long long> count = parse_integer(t[2]);
      if (!count || *count < 0 || *count > static_cast<long long>(UINT32_MAX))
        fail(path, fmt::format("header line {}: bad element count '{}'", line_number, t[2]));
      elements.push_back(PlyElement{std::string(t[1]), static_cast<size_t>(*count), {}});
    } else if (t[0] == "property" && !elements.empty()) {
      PlyProperty p;
      bool ok = false;
      if (t.size() == 5 && t[1] == "list") {
        bool count_signed;
        p.is_list = true;
        p.count_size = ply_type_size(t[2], &p.count_is_float, &count_signed);
        p.value_size = ply_type_size(t[3], &p.value_is_float, &p.value_is_signed);
        p.name = std::string(t[4]);
        ok = p.count_size > 0 && p.value_size > 0;
      } else if (t.size() == 3) {
        p.value_size = ply_type_size(t[1], &p.value_is_float, &p.value_is_signed);
        p.name = std::string(t[2]);
        ok = p.value_size > 0;
      }
      if (!ok) fail(path, fmt::format("header line {}: cannot read property '{}'", line_number, trim(line)));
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

// OFF (ascii): "[ST][C][N]OFF", then "vertices faces edges", then one vertex
// per line and one face per line ("k i0 i1 ... [colour]"); '#' starts a comment.
// Binary OFF: only the header counts are checked.
Census census_off(const std::string& path, std::string_view text) {
  // Collect the non-empty lines without comments, with their numbers.
  std::vector<std::pair<size_t, std::vector<std::string_view>>> lines;
  bool binary = false;
  for_each_line(text, [&](size_t line_number, std::string_view line) {
    if (binary) return;
    size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    std::vector<std::string_view> t = tokens_of(line);
    if (t.empty()) return;
    if (lines.empty() && t.size() >= 2 && t[1] == "BINARY") binary = true;
    lines.emplace_back(line_number, std::move(t));
  });
  if (lines.empty()) fail(path, "the file is empty");

  // Header keyword, then the counts (on the same line or the next).
  std::vector<std::string_view> header = lines[0].second;
  std::string_view keyword = header[0];
  size_t off_at = keyword.rfind("OFF");
  if (off_at == std::string_view::npos || off_at + 3 != keyword.size())
    fail(path, fmt::format("not an OFF file (it starts with '{}')", keyword.substr(0, 20)));
  std::string_view prefix = keyword.substr(0, off_at);
  if (prefix.find('4') != std::string_view::npos || prefix.find('n') != std::string_view::npos)
    fail(path, fmt::format("OFF variant '{}' is not supported (only 3D meshes)", keyword));
  size_t next_line = 1;
  std::vector<std::string_view> counts(header.begin() + (binary ? 2 : 1), header.end());
  if (counts.empty()) {
    if (binary) fail(path, "binary OFF header without counts");
    if (lines.size() < 2) fail(path, "the file ends after the OFF keyword");
    counts = lines[1].second;
    next_line = 2;
  }
  std::optional<long long> nv = counts.size() >= 2 ? parse_integer(counts[0]) : std::nullopt;
  std::optional<long long> nf = counts.size() >= 2 ? parse_integer(counts[1]) : std::nullopt;
  if (!nv || !nf || *nv < 0 || *nf < 0) fail(path, "cannot read the vertex and face counts of the OFF header");

  Census census;
  census.vertices = static_cast<size_t>(*nv);
  census.faces = static_cast<size_t>(*nf);
  if (binary) return census;  // triangles unknown: faces are compared, OpenMesh triangulates
  if (lines.size() < next_line + static_cast<size_t>(*nv) + static_cast<size_t>(*nf))
    fail(path, fmt::format("the file ends early: the header promises {} vertices and {} faces", *nv, *nf));
  for (long long v = 0; v < *nv; ++v) {
    const auto& [line_number, t] = lines[next_line + v];
    if (t.size() < 3) fail(path, fmt::format("vertex {} (line {}) has fewer than 3 coordinates", v, line_number));
    for (int k = 0; k < 3; ++k)
      if (!parse_coordinate(t[k]))
        fail(path, fmt::format("vertex {} (line {}) has a non-finite or unreadable coordinate '{}'", v,
                               line_number, t[k]));
  }
  for (long long f = 0; f < *nf; ++f) {
    const auto& [line_number, t] = lines[next_line + *nv + f];
    std::string label = fmt::format("face {} (line {})", f, line_number);
    std::optional<long long> k = parse_integer(t[0]);
    if (!k || *k < 0 || static_cast<size_t>(*k) + 1 > t.size())
      fail(path, fmt::format("{} has an unreadable corner count or too few indices", label));
    std::vector<long long> corners;
    for (long long c = 0; c < *k; ++c) {
      std::optional<long long> index = parse_integer(t[1 + c]);
      if (!index) fail(path, fmt::format("{} has an unreadable vertex index '{}'", label, t[1 + c]));
      corners.push_back(*index);
    }
    count_face(path, corners, *nv, label, 0, census);
  }
  return census;
}

// STL: binary when the size is exactly 84 + 50 * facets (OpenMesh's own test),
// else ascii "solid ... facet ... vertex x y z ... endfacet". OpenMesh merges
// corners at equal positions, so a facet with two equal corners uses one
// vertex twice: OpenMesh skips it, and it is counted as a dropped face. A
// non-finite corner would upset the ordering it merges by.
Census census_stl(const std::string& path, std::string_view text) {
  Census census;
  census.triangles = 0;
  using Corners = std::array<std::array<float, 3>, 3>;
  auto check_facet = [&](const Corners& c, size_t facet) {
    for (const auto& corner : c)
      for (float x : corner)
        if (!std::isfinite(x)) fail(path, fmt::format("facet {} has a non-finite corner coordinate", facet));
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2])
      census.degenerate_face.add(fmt::format("facet {}", facet));
    else
      ++*census.triangles;
  };

  // Binary: 80-byte header, little-endian facet count, 50 bytes per facet
  // (normal, three corners, attribute word).
  if (text.size() >= 84) {
    uint32_t n = 0;
    for (int b = 3; b >= 0; --b) n = (n << 8) | static_cast<unsigned char>(text[80 + b]);
    if (84 + 50 * static_cast<uint64_t>(n) == text.size()) {
      census.faces = n;
      for (uint32_t f = 0; f < n; ++f) {
        Corners c;
        const char* corner_bytes = text.data() + 84 + 50 * static_cast<size_t>(f) + 12;
        for (int k = 0; k < 9; ++k) {
          uint32_t bits = 0;
          for (int b = 3; b >= 0; --b) bits = (bits << 8) | static_cast<unsigned char>(corner_bytes[4 * k + b]);
          std::memcpy(&c[k / 3][k % 3], &bits, 4);
        }
        check_facet(c, f);
      }
      return census;
    }
  }

  // Ascii.
  if (trim(text.substr(0, 80)).substr(0, 5) != "solid")
    fail(path, "not an STL file (neither binary STL nor ascii starting with 'solid')");
  std::vector<std::string_view> t = tokens_of(text);
  Corners corners{};
  int corner = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] == "facet") {
      corner = 0;
    } else if (t[i] == "vertex") {
      if (i + 3 >= t.size()) fail(path, fmt::format("the file ends inside facet {}", census.faces));
      for (int k = 0; k < 3; ++k) {
        std::optional<float> v = parse_coordinate(t[i + 1 + k]);
        if (!v)
          fail(path, fmt::format("facet {} has a non-finite or unreadable coordinate '{}'", census.faces,
                                 t[i + 1 + k]));
        if (corner < 3) corners[corner][k] = *v;
      }
      ++corner;
      i += 3;
    } else if (t[i] == "endfacet") {
      if (corner != 3) fail(path, fmt::format("facet {} has {} corners instead of 3", census.faces, corner));
      check_facet(corners, census.faces);
      ++census.faces;
    }
  }
  return census;
}

// ---------------------------------------------------------------------------
// The importer: OpenMesh's own, with a record of what happened.

class CheckingImporter : public OpenMesh::IO::ImporterT<Mesh> {
 public:
  using Base = OpenMesh::IO::ImporterT<Mesh>;
  using Base::set_color;  // the vertex and edge colour overloads stay as they are

  explicit CheckingImporter(Mesh& mesh) : Base(mesh), mesh_(mesh) {}

  // Vertices of the file, marked as the reader adds them. (OpenMesh adds more
  // vertices of its own: copies for non-manifold faces. For OBJ, PLY and OFF
  // all file vertices come first, so a mesh vertex index is the file's index.)
  OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3f& p) override { return mark(Base::add_vertex(p)); }
  OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3d& p) override { return mark(Base::add_vertex(p)); }
  OpenMesh::VertexHandle add_vertex() override { return mark(Base::add_vertex()); }

  // One polygon of the file: remove repeated corners (all but the first use
  // of a vertex, as OpenMesh's OBJ reader does before it gets here; the PLY
  // and OFF readers pass them on), drop the polygon if fewer than three
  // corners are left, else add its fan (v0, vi, vi+1) triangle by triangle,
  // the same triangles in the same order as OpenMesh's own fan. Returns the
  // last triangle, as OpenMesh does, so a reader that sets a colour on the
  // returned face reaches the whole polygon (see set_color below).
  OpenMesh::FaceHandle add_face(const VHandles& file_polygon) override {
    size_t face_index = polygons++;
    polygon_first_triangle_ = polygon_end_triangle_ = mesh_.n_faces();
    OpenMesh::FaceHandle last;
    VHandles& polygon = polygon_;
    polygon.clear();
    for (OpenMesh::VertexHandle v : file_polygon)
      if (std::find(polygon.begin(), polygon.end(), v) == polygon.end()) polygon.push_back(v);
    if (polygon.size() < 3) {
      if (file_polygon.size() >= 3 && dropped_polygons++ == 0) first_dropped_face = face_index;
      return last;
    }
    if (polygon.size() < file_polygon.size() && repaired_polygons++ == 0) first_repaired_face = face_index;
    expected_triangles += polygon.size() - 2;
    for (size_t i = 1; i + 1 < polygon.size(); ++i) {
      std::array<OpenMesh::VertexHandle, 3> corners{polygon[0], polygon[i], polygon[i + 1]};
      // Indices must name a vertex of the file; OpenMesh would also accept a
      // copy it made itself for an earlier non-manifold face.
      bool valid = std::all_of(corners.begin(), corners.end(), [&](OpenMesh::VertexHandle v) {
        return v.idx() >= 0 && static_cast<size_t>(v.idx()) < is_file_vertex.size() && is_file_vertex[v.idx()];
      });
      if (!valid) {
        note_refusal(face_index, "refers to a vertex that does not exist");
        continue;
      }
      // A non-manifold triangle is added by OpenMesh on three new copies of its
      // corners; the triangle recorded here keeps the vertices of the file.
      OpenMesh::FaceHandle f = Base::add_face(VHandles(corners.begin(), corners.end()));
      if (!f.is_valid()) {
        note_refusal(face_index, "was refused by OpenMesh");
        continue;
      }
      triangles.push_back({static_cast<uint32_t>(corners[0].idx()), static_cast<uint32_t>(corners[1].idx()),
                           static_cast<uint32_t>(corners[2].idx())});
      triangle_face.push_back(static_cast<uint32_t>(face_index));
      last = f;
    }
    polygon_end_triangle_ = mesh_.n_faces();
    return last;
  }

  // Face colours (OBJ material Kd, PLY and OFF face colours), as floats.
  void set_color(OpenMesh::FaceHandle f, const OpenMesh::Vec3uc& c) override {
    record_color(f, ls_v3f(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f));
  }
  void set_color(OpenMesh::FaceHandle f, const OpenMesh::Vec4uc& c) override {
    record_color(f, ls_v3f(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f));
  }
  void set_color(OpenMesh::FaceHandle f, const OpenMesh::Vec3f& c) override { record_color(f, ls_v3f(c[0], c[1], c[2])); }
  void set_color(OpenMesh::FaceHandle f, const OpenMesh::Vec4f& c) override { record_color(f, ls_v3f(c[0], c[1], c[2])); }

  // What the reader did.
  size_t file_vertices = 0;
  size_t polygons = 0;           // add_face calls (OBJ and STL readers skip faces without 3 distinct corners)
  size_t dropped_polygons = 0;   // polygons with fewer than 3 distinct corners (PLY and OFF readers)
  size_t repaired_polygons = 0;  // polygons that repeat a corner but keep 3 distinct ones (PLY and OFF)
  size_t first_dropped_face = 0, first_repaired_face = 0;
  size_t expected_triangles = 0;
  size_t refused_triangles = 0;
  size_t first_refusal_face = 0;     // the file face (from 0) of the first refused triangle
  std::string first_refusal_reason;
  std::vector<char> is_file_vertex;                // per mesh vertex: added by the reader
  std::vector<std::array<uint32_t, 3>> triangles;  // on file vertices, in mesh face order
  std::vector<uint32_t> triangle_face;             // the polygon (from 0) each triangle comes from
  std::vector<ls_vec3f> color;                     // per triangle, valid where has_color
  std::vector<char> has_color;

 private:
  OpenMesh::VertexHandle mark(OpenMesh::VertexHandle v) {
    ++file_vertices;
    if (static_cast<size_t>(v.idx()) >= is_file_vertex.size()) is_file_vertex.resize(v.idx() + 1, 0);
    is_file_vertex[v.idx()] = 1;
    return v;
  }

  void note_refusal(size_t face_index, const char* why) {
    if (refused_triangles++ == 0) {
      first_refusal_face = face_index;
      first_refusal_reason = why;
    }
  }

  void record_color(OpenMesh::FaceHandle f, ls_vec3f c) {
    if (!f.is_valid()) return;  // PLY and OFF readers colour refused faces too
    size_t first = f.idx(), end = f.idx() + 1;
    if (first >= polygon_first_triangle_ && first < polygon_end_triangle_) {
      first = polygon_first_triangle_;
      end = polygon_end_triangle_;
    }
    if (color.size() < end) {
      color.resize(end);
      has_color.resize(end, 0);
    }
    for (size_t t = first; t < end; ++t) {
      color[t] = c;
      has_color[t] = 1;
    }
  }

  Mesh& mesh_;
  VHandles polygon_;  // the corners of the current polygon, each once (kept to reuse its memory)
  size_t polygon_first_triangle_ = 0, polygon_end_triangle_ = 0;
};

// Switches OpenMesh's message streams off for its lifetime, then back to how they were.
class QuietOpenMesh {
 public:
  QuietOpenMesh() : err_(omerr().is_enabled()), log_(omlog().is_enabled()), out_(omout().is_enabled()) {
    omerr().disable();
    omlog().disable();
    omout().disable();
  }
  ~QuietOpenMesh() {
    if (err_) omerr().enable();
    if (log_) omlog().enable();
    if (out_) omout().enable();
  }
  QuietOpenMesh(const QuietOpenMesh&) = delete;
  QuietOpenMesh& operator=(const QuietOpenMesh&) = delete;

 private:
  bool err_, log_, out_;
};

// The warnings of a loaded mesh, one per kind of problem the census counted.
std::vector<LoadWarning> warnings_of(const std::string& path, MeshFormat format, const Census& census) {
  std::vector<LoadWarning> warnings;
  auto add = [&](const char* kind, const Tally& tally, const std::string& text) {
    if (tally.count > 0) warnings.push_back({kind, tally.count, mesh_message(path, text)});
  };
  // "(face 3 (line 7))" for one, "(first: face 3 (line 7))" for more.
  auto where = [](const Tally& tally) { return fmt::format("({}{})", tally.count == 1 ? "" : "first: ", tally.first); };
  const Tally& library = census.missing_library;
  add("missing_material_library", library,
      fmt::format("{} not found {}: the faces of {} materials get the default albedo",
                  count_of(library.count, "material library", "material libraries"), where(library),
                  library.count == 1 ? "its" : "their"));
  const Tally& material = census.undefined_material;
  add("undefined_material", material,
      fmt::format("{} {} a material that no material library defines {}: {} faces get the default albedo",
                  count_of(material.count, "usemtl statement", "usemtl statements"), material.count == 1 ? "names" : "name",
                  where(material), material.count == 1 ? "its" : "their"));
  const Tally& unsupported = census.unsupported;
  std::string keywords;
  for (const auto& [keyword, n] : census.unsupported_keywords)
    keywords += fmt::format("{}{} {}x", keywords.empty() ? "" : ", ", keyword, n);
  add("unsupported_statement", unsupported,
      fmt::format("{} of a kind the loader does not read ({}; {}{}): ignored",
                  format == MeshFormat::PLY ? count_of(unsupported.count, "header line", "header lines")
                                            : count_of(unsupported.count, "statement", "statements"),
                  keywords, unsupported.count == 1 ? "" : "first: ", unsupported.first));
  const Tally& repeated = census.repeated_corner;
  add("repeated_corner", repeated,
      fmt::format("{} {} a vertex more than once {}: the repeated corners were removed",
                  count_of(repeated.count, "face", "faces"), repeated.count == 1 ? "uses" : "use", where(repeated)));
  const Tally& degenerate = census.degenerate_face;
  add("degenerate_face", degenerate,
      format == MeshFormat::STL
          ? fmt::format("{} two corners at the same position {}: dropped, no triangle index",
                        count_of(degenerate.count, "facet has", "facets have"), where(degenerate))
          : fmt::format("{} fewer than 3 distinct corners {}: dropped, no triangle index",
                        count_of(degenerate.count, "face has", "faces have"), where(degenerate)));
  return warnings;
}

}  // namespace

bool is_mesh_path(const std::string& path) { return format_of(path).has_value(); }

void load_mesh(const std::string& path, Scene& scene) { load_mesh(path, scene, kDefaultAlbedo); }

void load_mesh(const std::string& path, Scene& scene, ls_vec3f default_albedo) {
  // The file itself: present, a regular file, a known format.
  std::error_code ec;
  fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) fail(path, "file not found");
  if (fs::is_directory(status)) fail(path, "is a directory, not a mesh file");
  if (!fs::is_regular_file(status)) fail(path, "is not a regular file");
  std::optional<MeshFormat> format = format_of(path);
  if (!format) fail(path, "unknown mesh format (expected .obj, .ply, .off or .stl)");

  // Faces (and vertices) are named as each format numbers its vertices: from 1
  // in OBJ, from 0 in PLY and OFF; STL facets from 0.
  const int base = *format == MeshFormat::OBJ ? 1 : 0;
  auto face_name = [&](size_t face) {
    return fmt::format("{} {}", *format == MeshFormat::STL ? "facet" : "face", face + base);
  };

  // 1. The census.
  Census census;
  {
    std::string text = read_whole_file(path);
    switch (*format) {
      case MeshFormat::OBJ: census = census_obj(path, text); break;
      case MeshFormat::PLY: census = census_ply(path, text); break;
      case MeshFormat::OFF: census = census_off(path, text); break;
      case MeshFormat::STL: census = census_stl(path, text); break;
    }
  }
  if (census.faces == 0) fail(path, fmt::format("contains no triangles (this {} file has no faces)", format_name(*format)));

  // 2. OpenMesh reads the file through the checking importer.
  Mesh mesh;
  mesh.request_face_colors();
  CheckingImporter importer(mesh);
  OpenMesh::IO::Options options;
  options += OpenMesh::IO::Options::FaceColor;
  bool read_ok;
  {
    QuietOpenMesh quiet;
    read_ok = OpenMesh::IO::IOManager().read(path, importer, options);
  }
  if (!read_ok) fail(path, fmt::format("OpenMesh could not read it as a {} file (malformed?)", format_name(*format)));

  // Where the census did not look at the faces (binary OFF), the dropped and
  // repaired faces are those the importer saw.
  if (!census.triangles) {
    if (importer.dropped_polygons > 0)
      census.degenerate_face = {importer.dropped_polygons, face_name(importer.first_dropped_face)};
    if (importer.repaired_polygons > 0)
      census.repeated_corner = {importer.repaired_polygons, face_name(importer.first_repaired_face)};
  }

  // 3. Compare with the census: nothing may be missing. The faces compared are
  // the kept ones: some readers skip a face without three distinct corners,
  // others pass it on and the importer drops it.
  if (census.vertices && importer.file_vertices != *census.vertices)
    fail(path, fmt::format("OpenMesh read {} of the {} vertices in the file", importer.file_vertices, *census.vertices));
  const size_t kept_faces = census.faces - census.degenerate_face.count;
  if (importer.polygons - importer.dropped_polygons != kept_faces)
    fail(path, fmt::format("OpenMesh read {} of the {} faces in the file{}", importer.polygons - importer.dropped_polygons,
                           kept_faces,
                           census.degenerate_face.count ? " that have 3 distinct corners" : ""));
  size_t expected = census.triangles.value_or(importer.expected_triangles);
  if (importer.refused_triangles > 0)
    fail(path, fmt::format("{} of {} triangles were refused by OpenMesh (first: {} {})", importer.refused_triangles,
                           expected, face_name(importer.first_refusal_face), importer.first_refusal_reason));
  if (importer.triangles.size() < expected)
    fail(path, fmt::format("{} of {} triangles were lost by OpenMesh", expected - importer.triangles.size(), expected));
  if (importer.triangles.size() > expected)
    fail(path, fmt::format("OpenMesh made {} triangles of a file that has {}", importer.triangles.size(), expected));
  if (importer.triangles.empty())
    fail(path, census.degenerate_face.count == census.faces
                   ? fmt::format("contains no triangles ({} fewer than 3 distinct corners)",
                                 census.faces == 1 ? std::string("its one face has")
                                                   : fmt::format("all {} faces have", census.faces))
                   : "contains no triangles");

  // Every vertex a triangle uses must be finite.
  auto position = [&](uint32_t v) {
    const Mesh::Point& p = mesh.point(OpenMesh::VertexHandle(static_cast<int>(v)));
    return ls_v3f(p[0], p[1], p[2]);
  };
  for (size_t t = 0; t < importer.triangles.size(); ++t)
    for (uint32_t v : importer.triangles[t]) {
      ls_vec3f p = position(v);
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) continue;
      std::string where = *format == MeshFormat::STL ? std::string("a corner")
                                                     : fmt::format("vertex {}", v + base);
      fail(path, fmt::format("{} of {} has a non-finite coordinate ({}, {}, {})", where,
                             face_name(importer.triangle_face[t]), p.x, p.y, p.z));
    }

  // Fill the scene: only the vertices some triangle uses, in file order, so
  // that the bounds of the positions are the bounds of the geometry.
  std::vector<uint32_t> new_index(mesh.n_vertices(), UINT32_MAX);
  for (const auto& tri : importer.triangles)
    for (uint32_t v : tri) new_index[v] = 0;
  scene.positions.clear();
  for (uint32_t v = 0; v < new_index.size(); ++v)
    if (new_index[v] == 0) {
      new_index[v] = static_cast<uint32_t>(scene.positions.size());
      scene.positions.push_back(position(v));
    }
  scene.triangles.resize(importer.triangles.size());
  scene.albedo.resize(importer.triangles.size());
  for (size_t t = 0; t < importer.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) scene.triangles[t][k] = new_index[importer.triangles[t][k]];
    bool coloured = t < importer.has_color.size() && importer.has_color[t];
    if (*format == MeshFormat::OBJ) {
      const uint32_t face = importer.triangle_face[t];
      coloured = coloured && face < census.face_has_material.size() && census.face_has_material[face];
    }
    scene.albedo[t] = coloured ? importer.color[t] : default_albedo;
  }
  scene.warnings = warnings_of(path, *format, census);
}

}  // namespace ls
