// stl_census.cpp: the census of an STL file, ascii or binary (stl_census.h).
#include "common/scene_input/stl_census.h"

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

}  // namespace ls::mesh_input
