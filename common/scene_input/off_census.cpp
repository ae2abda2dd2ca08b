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

namespace {

// Binary OFF: "[ST][C][N]OFF BINARY" on the first line, then what OpenMesh
// reads: three little-endian uint32 (vertices, faces, edges), the vertices and
// the faces. Only the counts are checked: they must fit the bytes that follow
// (at least 12 per vertex and 16 per face), since OpenMesh reserves memory for
// them before it reads. The triangles stay unknown: OpenMesh triangulates.
Census census_binary_off(const std::string& path, std::string_view text, size_t keyword_line) {
  if (keyword_line != 1) fail(path, "a binary OFF file must start with its keyword line");
  const size_t body = text.find('\n');
  if (body == std::string_view::npos || text.size() - (body + 1) < 12)
    fail(path, "binary OFF ends before its vertex, face and edge counts");
  auto u32 = [&](size_t at) {
    uint32_t v = 0;
    for (int b = 3; b >= 0; --b) v = (v << 8) | static_cast<unsigned char>(text[at + b]);
    return v;
  };
  const uint64_t nv = u32(body + 1), nf = u32(body + 5);
  const uint64_t room = text.size() - (body + 1) - 12;
  if (12 * nv + 16 * nf > room)
    fail(path, fmt::format("binary OFF promises {} vertices and {} faces, more than its {} bytes after the counts "
                           "can hold", nv, nf, room));
  Census census;
  census.vertices = static_cast<size_t>(nv);
  census.faces = static_cast<size_t>(nf);
  return census;
}

}  // namespace

// OFF (ascii): "[ST][C][N]OFF", then "vertices faces edges", then one vertex
// per line and one face per line ("k i0 i1 ... [colour]"); '#' starts a comment.
// Binary OFF: census_binary_off.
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

  // Header keyword, then the counts on the next line.
  std::vector<std::string_view> header = lines[0].second;
  std::string_view keyword = header[0];
  size_t off_at = keyword.rfind("OFF");
  if (off_at == std::string_view::npos || off_at + 3 != keyword.size())
    fail(path, fmt::format("not an OFF file (it starts with '{}')", keyword.substr(0, 20)));
  std::string_view prefix = keyword.substr(0, off_at);
  if (prefix.find('4') != std::string_view::npos || prefix.find('n') != std::string_view::npos)
    fail(path, fmt::format("OFF variant '{}' is not supported (only 3D meshes)", keyword));
  if (binary) return census_binary_off(path, text, lines[0].first);
  // OpenMesh reads the counts from the words after the keyword's line: counts
  // on that line are not read, and the first vertex would be taken for them
  // (its first coordinate as a vertex count to reserve memory for).
  if (header.size() > 1)
    fail(path, fmt::format("the vertex and face counts must be on the line after '{}', not on it (OpenMesh "
                           "reads them there)", keyword));
  if (lines.size() < 2) fail(path, "the file ends after the OFF keyword");
  std::vector<std::string_view> counts = lines[1].second;
  const size_t next_line = 2;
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

}  // namespace ls::mesh_input
