// off_census.cpp: the census of an OFF file (off_census.h).
#include "common/scene_input/off_census.h"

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

// OFF (ascii): "[ST][C][N]OFF", then "vertices faces edges", then one vertex
// per line and one face per line ("k i0 i1 ... [colour]"); '#' starts a comment.
// Binary OFF is refused: OpenMesh 9.0's reader takes its counts and corner
// lists as they come, past the end of the file, so a corrupt one makes it
// allocate without end or triangulate millions of corners.
Census census_off(const std::string& path, std::string_view text) {
  // Collect the non-empty lines without comments, with their numbers.
  std::vector<std::pair<size_t, std::vector<std::string_view>>> lines;
  bool binary = false;
  size_t comment_before_counts = 0;  // the line of a comment between the keyword line and the counts
  for_each_line(text, [&](size_t line_number, std::string_view line) {
    if (binary) return;
    size_t hash = line.find('#');
    if (hash != std::string_view::npos && lines.size() == 1 && comment_before_counts == 0 &&
        tokens_of(line.substr(0, hash)).empty())
      comment_before_counts = line_number;
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    std::vector<std::string_view> t = tokens_of(line);
    if (t.empty()) return;
    if (lines.empty() && t.size() >= 2 && t[1] == "BINARY") binary = true;
    lines.emplace_back(line_number, std::move(t));
  });
  if (lines.empty()) fail(path, "the file is empty");

  // Header keyword, then the counts on the next line.
  std::vector<std::string_view> header = lines[0].second;
  std::string_view keyword = header[0];
  size_t off_at = keyword.rfind("OFF");
  if (off_at == std::string_view::npos || off_at + 3 != keyword.size())
    fail(path, fmt::format("not an OFF file (it starts with '{}')", keyword.substr(0, 20)));
  std::string_view prefix = keyword.substr(0, off_at);
  if (prefix.find('4') != std::string_view::npos || prefix.find('n') != std::string_view::npos)
    fail(path, fmt::format("OFF variant '{}' is not supported (only 3D meshes)", keyword));
  if (binary)
    fail(path, "binary OFF is not read (OpenMesh's reader does not check its counts): convert it to ascii OFF or PLY");
  // OpenMesh reads the rest of a face line (its colour) only in a file whose
  // keyword says C ("[ST]C[N]OFF"); elsewhere the words after the corners
  // would start the next face.
  const std::string_view after_st = prefix.substr(0, 2) == "ST" ? prefix.substr(2) : prefix;
  const bool face_colours = !after_st.empty() && after_st.front() == 'C';
  const std::string_view after_c = face_colours ? after_st.substr(1) : after_st;
  const bool has_normals = !after_c.empty() && after_c.front() == 'N';
  // OpenMesh reads the counts from the words after the keyword's line: counts
  // on that line are not read, and the first vertex would be taken for them
  // (its first coordinate as a vertex count to reserve memory for).
  if (header.size() > 1)
    fail(path, fmt::format("the vertex and face counts must be on the line after '{}', not on it (OpenMesh "
                           "reads them there)", keyword));
  if (lines.size() < 2) fail(path, "the file ends after the OFF keyword");
  // OpenMesh does not skip a comment there: its reads of the counts fail, and
  // leave the face count uninitialised (a random count to reserve memory for).
  if (comment_before_counts != 0)
    fail(path, fmt::format("line {}: a comment before the vertex and face counts (OpenMesh reads the counts right "
                           "after the keyword line)", comment_before_counts));
  std::vector<std::string_view> counts = lines[1].second;
  const size_t next_line = 2;
  // OpenMesh reads exactly three counts with >>: a missing one would be taken
  // from the first vertex, an extra one would be read as its first coordinate.
  if (counts.size() != 3)
    fail(path, fmt::format("line {} must hold the three counts 'vertices faces edges' alone (it holds {})",
                           lines[1].first, count_of(counts.size(), "word", "words")));
  std::optional<long long> nv = counts.size() >= 2 ? parse_integer(counts[0]) : std::nullopt;
  std::optional<long long> nf = counts.size() >= 2 ? parse_integer(counts[1]) : std::nullopt;
  if (!nv || !nf || *nv < 0 || *nf < 0) fail(path, "cannot read the vertex and face counts of the OFF header");

  Census census;
  census.vertices = static_cast<size_t>(*nv);
  census.faces = static_cast<size_t>(*nf);
  // (Compared one count at a time: their sum could wrap around.)
  const size_t body_lines = lines.size() - next_line;
  if (static_cast<unsigned long long>(*nv) > body_lines ||
      static_cast<unsigned long long>(*nf) > body_lines - static_cast<size_t>(*nv))
    fail(path, fmt::format("the file ends early: the header promises {} vertices and {} faces", *nv, *nf));
  for (long long v = 0; v < *nv; ++v) {
    const auto& [line_number, t] = lines[next_line + v];
    if (t.size() < 3) fail(path, fmt::format("vertex {} (line {}) has fewer than 3 coordinates", v, line_number));
    // OpenMesh reads a normal's three numbers with >> too, then the rest of the line.
    if (has_normals && t.size() < 6)
      fail(path, fmt::format("vertex {} (line {}) of this {} file has fewer than 6 numbers (position and normal)", v,
                             line_number, keyword));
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
    if (!face_colours && t.size() > static_cast<size_t>(*k) + 1)
      fail(path, fmt::format("{} has {} after its {} corners, which OpenMesh would read as the next face (face "
                             "colours need a COFF file)", label, count_of(t.size() - *k - 1, "word", "words"), *k));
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

}  // namespace ls::mesh_input
