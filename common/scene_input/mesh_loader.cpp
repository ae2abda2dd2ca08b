// mesh_loader.cpp: read a triangle mesh file (OBJ, PLY, OFF, STL) into a Scene.
//
// OpenMesh parses the file formats. Around it this file makes sure that no
// triangle is lost or changed silently, because the position of a triangle in
// the mesh is its primitive id and every backend must see the same list:
//
//   1. A census of the file (mesh_census.h, one file per format), written
//      independently of OpenMesh, counts vertices, faces and the triangles a
//      fan triangulation makes of them (a polygon with k distinct corners
//      gives k - 2), and rejects what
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
// (Clang has no such warning: the fuzz build of tests/fuzz/.)
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/importer/ImporterT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <fmt/format.h>

#include "common/error.h"
#include "common/scene.h"
#include "common/scene_input/mesh_census.h"
#include "common/scene_input/mesh_loader.h"

namespace ls {

namespace {

using namespace mesh_input;
namespace fs = std::filesystem;
using Mesh = OpenMesh::TriMesh_ArrayKernelT<>;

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
  Census census = census_of(path, *format, read_whole_file(path));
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
