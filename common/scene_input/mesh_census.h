// mesh_census.h: the census of a mesh file, what it holds counted
// independently of OpenMesh (step 1 of mesh_loader.cpp), and the small text
// tools the census of each format uses (obj_census.h, ply_census.h,
// off_census.h, stl_census.h). Every problem throws ls::Error through fail(),
// one line that starts with the file.
#ifndef LINESPACE_MESH_CENSUS_H
#define LINESPACE_MESH_CENSUS_H

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ls::mesh_input {

enum class MeshFormat { OBJ, PLY, OFF, STL };

// "OBJ", "PLY", "OFF", "STL".
const char* format_name(MeshFormat f);

// The file extension, lower case, decides the format (as it does for OpenMesh).
std::optional<MeshFormat> format_of(const std::string& path);

// Every mesh error and warning is one line that starts with the file. Text
// quoted from a broken file may hold control characters; they are shown as '?'.
std::string mesh_message(const std::string& path, const std::string& problem);

[[noreturn]] void fail(const std::string& path, const std::string& problem);

// "1 face", "3 faces".
std::string count_of(size_t n, const char* one, const char* many);

bool is_space(char c);

std::string_view trim(std::string_view s);

// Split a line into whitespace-separated tokens.
std::vector<std::string_view> tokens_of(std::string_view line);

// A coordinate as OpenMesh's float parsing would accept it: a number whose
// value is finite as a float. nullopt for anything else (text, nan, inf, 1e39,
// and numbers beyond the range of double). A float that OpenMesh still reads
// differently would show up in the vertex count comparison.
std::optional<float> parse_coordinate(std::string_view token);

std::optional<long long> parse_integer(std::string_view token);

std::string read_whole_file(const std::string& path);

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
                const std::string& face_label, int numbering_base, Census& census);

// The census of `text`, the whole file at `path`, in its format.
Census census_of(const std::string& path, MeshFormat format, std::string_view text);

}  // namespace ls::mesh_input

#endif
