// mesh_census.cpp: the formats' names, the text tools and the face count of
// the census (mesh_census.h).
#include "common/scene_input/mesh_census.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "common/error.h"
#include "common/scene_input/obj_census.h"
#include "common/scene_input/off_census.h"
#include "common/scene_input/ply_census.h"
#include "common/scene_input/stl_census.h"

namespace ls::mesh_input {

namespace fs = std::filesystem;

const char* format_name(MeshFormat f) {
  switch (f) {
    case MeshFormat::OBJ: return "OBJ";
    case MeshFormat::PLY: return "PLY";
    case MeshFormat::OFF: return "OFF";
    case MeshFormat::STL: return "STL";
  }
  return "?";
}

std::optional<MeshFormat> format_of(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".obj") return MeshFormat::OBJ;
  if (ext == ".ply") return MeshFormat::PLY;
  if (ext == ".off") return MeshFormat::OFF;
  if (ext == ".stl") return MeshFormat::STL;
  return std::nullopt;
}

std::string mesh_message(const std::string& path, const std::string& problem) {
  std::string message = fmt::format("mesh '{}': {}", path, problem);
  for (char& c : message)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return message;
}

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw Error(mesh_message(path, problem));
}

std::string count_of(size_t n, const char* one, const char* many) {
  return fmt::format("{} {}", n, n == 1 ? one : many);
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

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

Census census_of(const std::string& path, MeshFormat format, std::string_view text) {
  switch (format) {
    case MeshFormat::OBJ: return census_obj(path, text);
    case MeshFormat::PLY: return census_ply(path, text);
    case MeshFormat::OFF: return census_off(path, text);
    case MeshFormat::STL: return census_stl(path, text);
  }
  fail(path, "unknown mesh format");
}

}  // namespace ls::mesh_input
