// obj_census.cpp: the census of an OBJ file and its MTL material libraries (obj_census.h).
#include "common/scene_input/obj_census.h"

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
      // OpenMesh takes the rest of the line as one file name, next to the mesh:
      // the mesh's folder and '/' before it, even when it starts with '/'.
      std::string name(trim(line.substr(keyword.size())));
      const fs::path folder = fs::path(path).parent_path();
      const fs::path library = (folder.empty() ? std::string(".") : folder.string()) + "/" + name;
      std::error_code ec;
      if (fs::exists(library, ec) && !fs::is_regular_file(library, ec))
        fail(path, fmt::format("material library '{}' on line {} is not a regular file ({})", name, line_number,
                               library.string()));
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

}  // namespace ls::mesh_input
