// test_scene_loading.cpp: scene files, mesh files and the built-in Cornell box.
//
// Bad inputs are written to a fresh temporary folder; each must give an
// ls::Error whose one-line message names the problem, or, when the mesh can
// still be rendered faithfully, load with a warning that counts the problem
// (load_warning.h). The shared test meshes (../shared/scenes) are loaded with
// their exact triangle counts, one test case each, skipped when a mesh is not
// there (tests/test_inputs.h).
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/scene.h"
#include "common/scene_input/scene_loader.h"
#include "test_inputs.h"
#include "test_paths.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

// A fresh folder under the system temp folder, removed with its contents.
struct TempDir {
  fs::path path;
  TempDir() {
    static std::atomic<int> counter{0};
    auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    path = fs::temp_directory_path() /
           ("linespace_scene_test_" + std::to_string(stamp) + "_" + std::to_string(counter++));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  // Writes `content` to `name` in the folder and returns the file's path.
  std::string write(const std::string& name, const std::string& content) const {
    std::ofstream out(path / name, std::ios::binary);
    out << content;
    return (path / name).string();
  }
};

// Sets an environment variable for the lifetime of the object.
struct ScopedEnv {
  std::string name;
  bool had = false;
  std::string old;
  ScopedEnv(const std::string& n, const std::string& value) : name(n) {
    if (const char* v = std::getenv(n.c_str())) {
      had = true;
      old = v;
    }
    setenv(n.c_str(), value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (had)
      setenv(name.c_str(), old.c_str(), 1);
    else
      unsetenv(name.c_str());
  }
};

// The message of the ls::Error that loading `scene` throws ("" and a failed
// check when it loads, or throws something else).
std::string error_of(const std::string& scene) {
  try {
    ls::load_scene(scene);
  } catch (const ls::Error& e) {
    std::string message = e.what();
    CHECK(message.find('\n') == std::string::npos);  // one line
    return message;
  } catch (const std::exception& e) {
    FAIL("not an ls::Error: " << e.what());
  }
  FAIL("no error for " << scene);
  return "";
}

// A scene file in `dir` around a mesh `mesh` plus further keys (JSON text).
std::string scene_file(const TempDir& dir, const std::string& name, const std::string& extra_keys,
                       const std::string& mesh = "tri.obj") {
  return dir.write(name, "{\"mesh\": \"" + mesh + "\"" + (extra_keys.empty() ? "" : ", " + extra_keys) + "}");
}

const char* kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

bool finite(ls_vec3f v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

ls_vec3f normal_of(const ls::Scene& s, size_t t) {
  const auto& tri = s.triangles[t];
  return ls_cross(ls_sub(s.positions[tri[1]], s.positions[tri[0]]), ls_sub(s.positions[tri[2]], s.positions[tri[0]]));
}
ls_vec3f centroid_of(const ls::Scene& s, size_t t) {
  const auto& tri = s.triangles[t];
  return ls_scale(ls_add(ls_add(s.positions[tri[0]], s.positions[tri[1]]), s.positions[tri[2]]), 1.0f / 3.0f);
}

// Indices in range, every position and albedo finite (counted, one check each).
void check_well_formed(const ls::Scene& s) {
  REQUIRE(s.albedo.size() == s.triangles.size());
  size_t bad_indices = 0, bad_positions = 0, bad_albedo = 0;
  for (const auto& tri : s.triangles)
    for (uint32_t v : tri) bad_indices += v >= s.positions.size();
  for (const ls_vec3f& p : s.positions) bad_positions += !finite(p);
  for (const ls_vec3f& a : s.albedo) bad_albedo += !finite(a);
  CHECK(bad_indices == 0);
  CHECK(bad_positions == 0);
  CHECK(bad_albedo == 0);
}

// The warning of `kind` in `s`; a failed check and an empty warning when there is none.
ls::LoadWarning warning_of(const ls::Scene& s, const std::string& kind) {
  for (const ls::LoadWarning& w : s.warnings)
    if (w.kind == kind) {
      CHECK(w.message.find('\n') == std::string::npos);  // one line
      return w;
    }
  FAIL_CHECK("no warning of kind " << kind);
  return {};
}

// The kinds of the warnings of `s`, in order.
std::vector<std::string> warning_kinds(const ls::Scene& s) {
  std::vector<std::string> kinds;
  for (const ls::LoadWarning& w : s.warnings) kinds.push_back(w.kind);
  return kinds;
}

using Kinds = std::vector<std::string>;


// A binary little-endian PLY with float positions and int indices.
std::string binary_ply(const std::vector<std::array<float, 3>>& vertices, const std::vector<std::array<int, 3>>& faces) {
  std::string out = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(vertices.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                    std::to_string(faces.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : vertices) out.append(reinterpret_cast<const char*>(v.data()), 12);
  for (const auto& f : faces) {
    out.push_back(3);
    out.append(reinterpret_cast<const char*>(f.data()), 12);
  }
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------
// The built-in Cornell box.

TEST_CASE("scene: built-in Cornell box", "[scene]") {
  ls::Scene s = ls::make_cornell_box();
  CHECK(s.name == "cornell");
  REQUIRE(s.triangles.size() == 36);
  check_well_formed(s);
  CHECK(s.grid.longest_axis == 8);
  CHECK(s.patches == 5);
  CHECK(s.width == 850);
  CHECK(s.height == 850);
  REQUIRE(s.lights.size() == 1);
  CHECK(s.camera.fov_y_degrees == Approx(39.3).epsilon(0.01));

  ls::Bounds b = ls::scene_bounds(s);
  CHECK(b.lo[0] == 0.0);
  CHECK(b.hi[0] == Approx(556.0));
  CHECK(b.hi[1] == Approx(548.8));
  CHECK(b.hi[2] == Approx(559.2));

  // Walls and light (triangles 0-11) face into the room; box faces (12-23 the
  // short box, 24-35 the tall one) face away from their box.
  const ls_vec3f room = ls_v3f(278.0f, 274.4f, 279.6f);
  for (size_t t = 0; t < 12; ++t) CHECK(ls_dot(normal_of(s, t), ls_sub(room, centroid_of(s, t))) > 0.0f);
  for (size_t box = 0; box < 2; ++box) {
    ls_vec3f centre = ls_v3f(0, 0, 0);
    for (size_t t = 12 + 12 * box; t < 24 + 12 * box; ++t) centre = ls_add(centre, ls_scale(centroid_of(s, t), 1.0f / 12));
    for (size_t t = 12 + 12 * box; t < 24 + 12 * box; ++t)
      CHECK(ls_dot(normal_of(s, t), ls_sub(centroid_of(s, t), centre)) > 0.0f);
  }

  // The name and the scene file give the same scene.
  CHECK(ls::load_scene("cornell").triangles.size() == 36);
  ls::Scene from_file = ls::load_scene(std::string(test_source_dir()) + "/scenes/cornell.json");
  CHECK(from_file.name == "cornell");
  CHECK(from_file.triangles == s.triangles);
  CHECK(from_file.grid.longest_axis == 8);
}

// ---------------------------------------------------------------------------
// Meshes that load.

namespace {

// One test case per shared mesh, so a missing mesh is one skipped test.
void check_shared_mesh(const std::string& file, size_t triangles) {
  const std::string path = ls::test::shared_scene_file(file);
  LS_SKIP_UNLESS(!path.empty(), file << " under ../shared/scenes");
  ls::Scene s = ls::load_scene(path);
  CHECK(s.triangles.size() == triangles);
  CHECK(warning_kinds(s) == Kinds{});  // nothing to work around in these files
  check_well_formed(s);
  CHECK(s.grid.is_automatic());
}

}  // namespace

TEST_CASE("scene: CornellBox-Original.obj loads with its materials", "[scene]") {
  check_shared_mesh("CornellBox-Original.obj", 36);
  const std::string path = ls::test::shared_scene_file("CornellBox-Original.obj");
  if (path.empty()) return;  // skipped above
  // The McGuire Cornell box: material colours come through (8 bits each).
  ls::Scene s = ls::load_scene(path);
  bool found_red = false;
  for (const ls_vec3f& a : s.albedo)
    if (std::fabs(a.x - 0.63f) < 1.0f / 255 && std::fabs(a.y - 0.065f) < 1.0f / 255) found_red = true;
  CHECK(found_red);
}
TEST_CASE("scene: teapot.obj loads with 6,320 triangles", "[scene]") { check_shared_mesh("teapot.obj", 6320); }
TEST_CASE("scene: bun_zipper.ply loads with 69,451 triangles", "[scene]") { check_shared_mesh("bun_zipper.ply", 69451); }
TEST_CASE("scene: dragon_vrip_res2.ply loads with 202,520 triangles", "[scene]") {
  check_shared_mesh("dragon_vrip_res2.ply", 202520);
}
TEST_CASE("scene: dragon_full_draco11.ply loads with 871,306 triangles", "[scene]") {
  check_shared_mesh("dragon_full_draco11.ply", 871306);
}
TEST_CASE("scene: sponza_dabrovic.obj loads with 66,447 triangles", "[scene]") {
  check_shared_mesh("sponza_dabrovic.obj", 66447);
}

namespace {

// One test case per scene file of scenes/, skipped when its mesh is missing.
void check_scene_file(const std::string& file, const std::string& mesh, size_t triangles, int grid) {
  LS_SKIP_UNLESS(!ls::test::shared_scene_file(mesh).empty(), mesh << " under ../shared/scenes");
  ls::Scene s = ls::load_scene(std::string(test_source_dir()) + "/scenes/" + file);
  CHECK(s.triangles.size() == triangles);
  CHECK(s.mesh == mesh);
  CHECK(s.grid.longest_axis == grid);
  CHECK(s.patches == 5);
  CHECK(s.width == 850);
  CHECK(s.height == 850);
  CHECK(!s.lights.empty());
  // The camera looks at a point inside the bounds.
  ls::Bounds b = ls::scene_bounds(s);
  const float t[3] = {s.camera.target.x, s.camera.target.y, s.camera.target.z};
  for (int k = 0; k < 3; ++k) CHECK((t[k] >= b.lo[k] && t[k] <= b.hi[k]));
}

}  // namespace

TEST_CASE("scene: scenes/teapot.json loads", "[scene]") { check_scene_file("teapot.json", "teapot.obj", 6320, 24); }
TEST_CASE("scene: scenes/bunny.json loads", "[scene]") { check_scene_file("bunny.json", "bun_zipper.ply", 69451, 32); }
TEST_CASE("scene: scenes/dragon.json loads", "[scene]") {
  check_scene_file("dragon.json", "dragon_vrip_res2.ply", 202520, 48);
}
TEST_CASE("scene: scenes/dragon_full.json loads", "[scene]") {
  check_scene_file("dragon_full.json", "dragon_full_draco11.ply", 871306, 48);
}
TEST_CASE("scene: scenes/sponza.json loads", "[scene]") {
  check_scene_file("sponza.json", "sponza_dabrovic.obj", 66447, 48);
}

TEST_CASE("scene: OBJ materials give per-triangle albedo", "[scene]") {
  TempDir dir;
  dir.write("two.mtl", "newmtl red\nKd 0.63 0.065 0.05\nnewmtl green\r\nKd 0.14 0.45 0.09\r\n");
  std::string obj = dir.write("coloured.obj",
                              "mtllib two.mtl\n"
                              "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\n"
                              "f 1 2 3\n"          // no material yet: default albedo
                              "usemtl red\nf 1 3 4\n"
                              "usemtl green\nf 1 2 5 4\n");  // a quad: two green triangles
  ls::Scene s = ls::load_scene(obj);
  REQUIRE(s.triangles.size() == 4);
  CHECK(s.name == "coloured");
  const float q = 1.0f / 255;  // OpenMesh keeps 8 bits per channel
  CHECK(s.albedo[0].x == Approx(0.8f));
  CHECK(s.albedo[0].y == Approx(0.8f));
  CHECK(s.albedo[1].x == Approx(0.63f).margin(q));
  CHECK(s.albedo[1].y == Approx(0.065f).margin(q));
  CHECK(s.albedo[1].z == Approx(0.05f).margin(q));
  for (size_t t : {2, 3}) {
    CHECK(s.albedo[t].x == Approx(0.14f).margin(q));
    CHECK(s.albedo[t].y == Approx(0.45f).margin(q));
    CHECK(s.albedo[t].z == Approx(0.09f).margin(q));
  }
  // The fan of the quad (1 2 5 4) is (1 2 5), (1 5 4), in file order.
  using Tri = std::array<uint32_t, 3>;
  CHECK(s.triangles[0] == Tri{0, 1, 2});
  CHECK(s.triangles[1] == Tri{0, 2, 3});
  CHECK(s.triangles[2] == Tri{0, 1, 4});
  CHECK(s.triangles[3] == Tri{0, 4, 3});

  // A scene file's albedo colours the triangles without a material.
  std::string scene = scene_file(dir, "coloured.json", "\"albedo\": [0.2, 0.3, 0.4]", "coloured.obj");
  ls::Scene t = ls::load_scene(scene);
  CHECK(t.albedo[0].x == Approx(0.2f));
  CHECK(t.albedo[0].z == Approx(0.4f));
  CHECK(t.albedo[1].x == Approx(0.63f).margin(q));
}

TEST_CASE("scene: non-manifold meshes keep all their faces", "[scene]") {
  TempDir dir;
  // Three triangles on one edge (a complex edge), and a quad whose first fan
  // triangle is non-manifold too but whose second is not.
  const std::string obj = dir.write("fin.obj",
                                    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 1 1 1\nv 2 2 2\n"
                                    "f 1 2 3\nf 2 1 4\nf 1 2 5\nf 1 2 6 7\n");
  // OpenMesh complains on stderr while it reads such a mesh; none of it may get through.
  std::ostringstream captured;
  std::streambuf* old = std::cerr.rdbuf(captured.rdbuf());
  ls::Scene s;
  try {
    s = ls::load_scene(obj);
  } catch (...) {
    std::cerr.rdbuf(old);
    throw;
  }
  std::cerr.rdbuf(old);
  CHECK(captured.str().empty());

  REQUIRE(s.triangles.size() == 5);
  check_well_formed(s);
  CHECK(s.positions.size() == 7);  // the file's vertices, not OpenMesh's copies
  using Tri = std::array<uint32_t, 3>;
  CHECK(s.triangles[0] == Tri{0, 1, 2});
  CHECK(s.triangles[1] == Tri{1, 0, 3});
  CHECK(s.triangles[2] == Tri{0, 1, 4});
  CHECK(s.triangles[3] == Tri{0, 1, 5});
  CHECK(s.triangles[4] == Tri{0, 5, 6});

  // The same fin as PLY and OFF.
  const std::string ply = dir.write("fin.ply",
                                    "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
                                    "property float z\nelement face 3\nproperty list uchar int vertex_indices\n"
                                    "end_header\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  CHECK(ls::load_scene(ply).triangles.size() == 3);
  const std::string off = dir.write("fin.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  CHECK(ls::load_scene(off).triangles.size() == 3);
}

TEST_CASE("scene: STL, OFF and binary PLY meshes load", "[scene]") {
  TempDir dir;
  const std::string stl = dir.write("two.STL",
                                    "solid two\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                    "vertex 0 1 0\nendloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 1 0 0\n"
                                    "vertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid two\n");
  ls::Scene a = ls::load_scene(stl);
  CHECK(a.triangles.size() == 2);
  CHECK(a.positions.size() == 4);  // OpenMesh merges equal corners

  // Binary STL: 80-byte header, facet count, 50 bytes per facet.
  std::string binary(80, ' ');
  uint32_t n = 1;
  binary.append(reinterpret_cast<const char*>(&n), 4);
  const float facet[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
  binary.append(reinterpret_cast<const char*>(facet), 48);
  binary.append(2, '\0');
  CHECK(ls::load_scene(dir.write("one.stl", binary)).triangles.size() == 1);

  const std::string off = dir.write("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  CHECK(ls::load_scene(off).triangles.size() == 2);

  ls::Scene p = ls::load_scene(dir.write("two.ply", binary_ply({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                                                               {{0, 1, 2}, {0, 1, 3}})));
  CHECK(p.triangles.size() == 2);
  check_well_formed(p);

  // A non-finite vertex that no face uses is not part of the geometry.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  ls::Scene q = ls::load_scene(dir.write("unused.ply", binary_ply({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {nan, 0, 0}}, {{0, 1, 2}})));
  CHECK(q.positions.size() == 3);
}

// ---------------------------------------------------------------------------
// Problems that do not stop a mesh from being rendered: warnings.

// Loads, from another folder, an OBJ whose library defines red, blue and wood.
// OpenMesh's OBJ reader keeps the materials of the files it read; the tests
// below check that they do not colour the faces of the next file.
void load_other_materials() {
  TempDir other;
  other.write("other.mtl", "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\nnewmtl wood\nKd 0.5 0.25 0\n");
  ls::Scene s = ls::load_scene(other.write("other.obj", "mtllib other.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                                        "usemtl red\nf 1 2 3\nusemtl blue\nf 1 2 3\nusemtl wood\nf 1 2 3\n"));
  REQUIRE(s.albedo.size() == 3);
  CHECK(s.albedo[1].z == 1.0f);
}

TEST_CASE("scene: a missing material library is a warning, and its faces get the default albedo", "[scene]") {
  TempDir dir;
  load_other_materials();
  const std::string obj = dir.write("nomtl.obj", "mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                                 "usemtl red\nf 1 2 3\nf 2 4 3\n");
  ls::Scene s = ls::load_scene(obj);
  REQUIRE(s.triangles.size() == 2);
  for (const ls_vec3f& a : s.albedo) CHECK((a.x == 0.8f && a.y == 0.8f && a.z == 0.8f));
  // One warning: the usemtl after the missing library is not counted again.
  CHECK(warning_kinds(s) == Kinds{"missing_material_library"});
  ls::LoadWarning w = warning_of(s, "missing_material_library");
  CHECK(w.count == 1);
  CHECK(w.message == "mesh '" + obj + "': 1 material library not found ('missing.mtl' on line 1, looked for at " +
                         (dir.path / "missing.mtl").string() + "): the faces of its materials get the default albedo");

  // Two missing libraries, and a scene file's albedo for their faces.
  dir.write("two.obj", "mtllib a.mtl\nmtllib b.mtl\nusemtl x\n" + std::string(kTriangleObj));
  ls::Scene t = ls::load_scene(scene_file(dir, "two.json", "\"albedo\": [0.25, 0.5, 1]", "two.obj"));
  REQUIRE(t.albedo.size() == 1);
  CHECK(t.albedo[0].y == 0.5f);
  CHECK(warning_kinds(t) == Kinds{"missing_material_library"});
  CHECK(warning_of(t, "missing_material_library").count == 2);
  CHECK_THAT(warning_of(t, "missing_material_library").message,
             Contains("2 material libraries not found (first: 'a.mtl' on line 1"));
}

TEST_CASE("scene: an undefined material is a warning, and its faces get the default albedo", "[scene]") {
  TempDir dir;
  load_other_materials();
  dir.write("one.mtl", "newmtl red\nKd 1 0 0\n");
  const std::string obj = dir.write("undefined.obj", "mtllib one.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                                     "usemtl red\nf 1 2 3\n"
                                                     "usemtl blue\nf 2 4 3\n"
                                                     "usemtl green\nf 1 2 4\n"
                                                     "usemtl red\nf 1 4 3\n");
  ls::Scene s = ls::load_scene(obj);
  REQUIRE(s.triangles.size() == 4);
  CHECK(s.albedo[0].x == 1.0f);
  CHECK(s.albedo[0].y == 0.0f);
  CHECK(s.albedo[1].x == 0.8f);  // blue: default
  CHECK(s.albedo[2].x == 0.8f);  // green: default
  CHECK(s.albedo[3].x == 1.0f);  // red again
  CHECK(s.albedo[3].y == 0.0f);
  CHECK(warning_kinds(s) == Kinds{"undefined_material"});
  ls::LoadWarning w = warning_of(s, "undefined_material");
  CHECK(w.count == 2);
  CHECK(w.message == "mesh '" + obj + "': 2 usemtl statements name a material that no material library defines "
                                      "(first: 'blue' on line 8): their faces get the default albedo");

  // Without any material library, a material name is not defined either.
  ls::Scene t = ls::load_scene(dir.write("nolib.obj", "usemtl wood\n" + std::string(kTriangleObj)));
  REQUIRE(t.triangles.size() == 1);
  CHECK(t.albedo[0].x == 0.8f);
  CHECK(warning_of(t, "undefined_material").count == 1);
}

TEST_CASE("scene: faces that repeat a corner lose the repeat, or are dropped without three corners", "[scene]") {
  TempDir dir;
  using Tri = std::array<uint32_t, 3>;
  // Face 2 is a triangle written as a quad, face 3 a line, face 4 a pentagon
  // that comes back to its first corner; faces 1 and 5 are plain triangles.
  const std::string obj = dir.write("repeat.obj",
                                    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 2 2 0\n"
                                    "f 1 2 3\nf 1 2 2 4\nf 1 1 2\nf 3 4 5 3 3\nf 2 4 3\n");
  ls::Scene s = ls::load_scene(obj);
  // Triangle ids: the dropped face gets none, the ones after it move up.
  REQUIRE(s.triangles.size() == 4);
  CHECK(s.triangles[0] == Tri{0, 1, 2});
  CHECK(s.triangles[1] == Tri{0, 1, 3});
  CHECK(s.triangles[2] == Tri{2, 3, 4});
  CHECK(s.triangles[3] == Tri{1, 3, 2});
  check_well_formed(s);
  CHECK(warning_kinds(s) == Kinds{"repeated_corner", "degenerate_face"});
  CHECK(warning_of(s, "repeated_corner").count == 2);
  CHECK(warning_of(s, "repeated_corner").message ==
        "mesh '" + obj + "': 2 faces use a vertex more than once (first: face 2 (line 7)): the repeated corners were removed");
  CHECK(warning_of(s, "degenerate_face").count == 1);
  CHECK(warning_of(s, "degenerate_face").message ==
        "mesh '" + obj + "': 1 face has fewer than 3 distinct corners (face 3 (line 8)): dropped, no triangle index");

  // The same in PLY (binary) and OFF, whose readers pass repeats on to the importer.
  ls::Scene p = ls::load_scene(dir.write("repeat.ply", binary_ply({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}},
                                                                  {{0, 1, 2}, {0, 0, 1}, {1, 3, 3}, {1, 3, 2}})));
  REQUIRE(p.triangles.size() == 2);
  CHECK(p.triangles[1] == Tri{1, 3, 2});
  CHECK(warning_kinds(p) == Kinds{"degenerate_face"});
  CHECK(warning_of(p, "degenerate_face").count == 2);
  CHECK_THAT(warning_of(p, "degenerate_face").message, Contains("(first: face 1)"));
  ls::Scene o = ls::load_scene(dir.write("repeat.off", "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n"
                                                       "4 0 1 1 2\n3 2 2 2\n4 1 3 2 1\n"));
  REQUIRE(o.triangles.size() == 2);
  CHECK(o.triangles[0] == Tri{0, 1, 2});
  CHECK(o.triangles[1] == Tri{1, 3, 2});
  CHECK(warning_kinds(o) == Kinds{"repeated_corner", "degenerate_face"});
  CHECK(warning_of(o, "repeated_corner").count == 2);
  CHECK(warning_of(o, "degenerate_face").count == 1);

  // STL: a facet with two corners at one position (OpenMesh merges them), ascii and binary.
  const std::string facet_ok = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";
  const std::string facet_bad = "facet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\nvertex 1 0 0\nendloop\nendfacet\n";
  ls::Scene a = ls::load_scene(dir.write("repeat.stl", "solid r\n" + facet_bad + facet_ok + facet_bad + "endsolid r\n"));
  CHECK(a.triangles.size() == 1);
  CHECK(warning_of(a, "degenerate_face").message ==
        "mesh '" + (dir.path / "repeat.stl").string() +
            "': 2 facets have two corners at the same position (first: facet 0): dropped, no triangle index");
  std::string binary(80, ' ');
  uint32_t n = 2;
  binary.append(reinterpret_cast<const char*>(&n), 4);
  const float facets[2][12] = {{0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 1, 0}};
  for (const auto& f : facets) {
    binary.append(reinterpret_cast<const char*>(f), 48);
    binary.append(2, '\0');
  }
  ls::Scene b = ls::load_scene(dir.write("repeat_binary.stl", binary));
  CHECK(b.triangles.size() == 1);
  CHECK(warning_of(b, "degenerate_face").count == 1);
  CHECK_THAT(warning_of(b, "degenerate_face").message, Contains("(facet 1)"));
}

TEST_CASE("scene: statements the loader does not read are ignored and counted", "[scene]") {
  TempDir dir;
  // Texture coordinates, normals, groups, objects, smoothing groups: read or of no effect, no warning.
  ls::Scene quiet = ls::load_scene(dir.write("quiet.obj", "o thing\ng part\ns 1\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                                          "vt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\n"));
  CHECK(quiet.triangles.size() == 1);
  CHECK(warning_kinds(quiet) == Kinds{});

  // Lines, points, the obsolete `fo` and a free-form curve are not triangles of the mesh.
  const std::string obj = dir.write("lines.obj", std::string(kTriangleObj) + "l 1 2\nl 2 3\np 1\nfo 1 2 3\ncurv 0 1 1 2\n");
  ls::Scene s = ls::load_scene(obj);
  CHECK(s.triangles.size() == 1);
  CHECK(warning_kinds(s) == Kinds{"unsupported_statement"});
  CHECK(warning_of(s, "unsupported_statement").count == 5);
  CHECK(warning_of(s, "unsupported_statement").message ==
        "mesh '" + obj + "': 5 statements of a kind the loader does not read (l 2x, p 1x, fo 1x, curv 1x; "
                         "first: 'l' on line 5): ignored");

  // A PLY header line of no keyword, ascii and binary.
  const std::string header_end = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
                                 "property list uchar int vertex_indices\nend_header\n";
  ls::Scene p = ls::load_scene(dir.write("unknown.ply", "ply\nformat ascii 1.0\nauthor someone\n" + header_end +
                                                            "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  CHECK(p.triangles.size() == 1);
  CHECK(warning_of(p, "unsupported_statement").count == 1);
  CHECK_THAT(warning_of(p, "unsupported_statement").message, Contains("'author someone' on header line 3"));
  std::string binary = binary_ply({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {{0, 1, 2}, {1, 3, 2}});
  binary.insert(binary.find("element vertex"), "author someone\n");
  ls::Scene q = ls::load_scene(dir.write("unknown_binary.ply", binary));
  CHECK(q.triangles.size() == 2);
  CHECK(q.triangles[1] == std::array<uint32_t, 3>{1, 3, 2});
  CHECK(warning_of(q, "unsupported_statement").count == 1);
}

TEST_CASE("scene: a bare mesh is framed by the camera", "[scene]") {
  TempDir dir;
  ls::Scene s = ls::load_scene(dir.write("box.obj", "v -1 -2 -3\nv 1 2 3\nv 1 -2 3\nf 1 2 3\n"));
  CHECK(s.name == "box");
  CHECK(s.camera.target.x == Approx(0.0f).margin(1e-6));
  CHECK(s.camera.target.y == Approx(0.0f).margin(1e-6));
  CHECK(s.camera.fov_y_degrees == Approx(40.0f));
  // The bounding sphere (radius sqrt(14)) just fits the 40 degree view.
  const double distance = std::sqrt(double(s.camera.eye.x) * s.camera.eye.x + double(s.camera.eye.y) * s.camera.eye.y +
                                    double(s.camera.eye.z) * s.camera.eye.z);
  CHECK(distance == Approx(std::sqrt(14.0) / std::sin(20.0 * M_PI / 180.0)).epsilon(1e-5));
  CHECK(s.camera.eye.z > 0.0f);
  CHECK(s.camera.eye.y > 0.0f);
  REQUIRE(s.lights.size() == 1);
  CHECK(s.lights[0].position.z == s.camera.eye.z);
  CHECK(s.background.x == Approx(0.1f));
  CHECK(s.grid.is_automatic());
  CHECK(s.patches == ls::kAutoPatches);
  CHECK(s.width == 850);
  CHECK(s.height == 850);
}

TEST_CASE("scene: scene file keys", "[scene]") {
  TempDir dir;
  dir.write("tri.obj", kTriangleObj);
  ls::Scene s = ls::load_scene(scene_file(dir, "full.json",
                                          "\"camera\": {\"eye\": [0, 0, 5], \"target\": [0, 0, 0], \"fov_y\": 30},"
                                          "\"grid\": [4, 5, 6], \"patches\": 7, \"size\": [320, 200],"
                                          "\"background\": [0.5, 0.25, 0]"));
  CHECK(s.name == "full");
  CHECK(s.camera.eye.z == 5.0f);
  CHECK(s.camera.up.y == 1.0f);
  CHECK(s.camera.fov_y_degrees == 30.0f);
  CHECK(s.grid.is_per_axis());
  CHECK(s.grid.per_axis == std::array<int, 3>{4, 5, 6});
  CHECK(s.patches == 7);
  CHECK(s.width == 320);
  CHECK(s.height == 200);
  CHECK(s.background.y == 0.25f);
  REQUIRE(s.lights.size() == 1);  // none given: one white light at the camera
  CHECK(s.lights[0].position.z == 5.0f);

  ls::Scene t = ls::load_scene(scene_file(dir, "lights.json",
                                          "\"grid\": 12, \"lights\": [{\"position\": [1, 2, 3]}, "
                                          "{\"position\": [4, 5, 6], \"color\": [0.5, 0.5, 0.5]}]"));
  CHECK(t.grid.longest_axis == 12);
  REQUIRE(t.lights.size() == 2);
  CHECK(t.lights[0].color.x == 1.0f);
  CHECK(t.lights[1].position.y == 5.0f);
  CHECK(t.lights[1].color.z == 0.5f);
}

TEST_CASE("scene: meshes are searched next to the scene, then LINESPACE_SCENE_PATH", "[scene]") {
  TempDir meshes, scenes;
  meshes.write("elsewhere.obj", kTriangleObj);
  const std::string scene = scene_file(scenes, "s.json", "", "elsewhere.obj");
  {
    ScopedEnv env("LINESPACE_SCENE_PATH", "/nonexistent/folder:" + meshes.path.string());
    CHECK(ls::load_scene(scene).triangles.size() == 1);
  }
  // Without the search path it is not found, and the message says where it looked.
  ScopedEnv env("LINESPACE_SCENE_PATH", "/nonexistent/folder");
  std::string message = error_of(scene);
  CHECK_THAT(message, Contains("mesh 'elsewhere.obj' not found"));
  CHECK_THAT(message, Contains((scenes.path / "elsewhere.obj").string()));
  CHECK_THAT(message, Contains("/nonexistent/folder/elsewhere.obj"));
  CHECK_THAT(message, Contains((fs::path(test_shared_scenes_dir()) / "elsewhere.obj").lexically_normal().string()));

  // The scene's own folder comes first.
  scenes.write("elsewhere.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
  CHECK(ls::load_scene(scene).triangles.size() == 2);
}

// ---------------------------------------------------------------------------
// Errors: every one is an ls::Error whose message names the problem.

TEST_CASE("scene: errors in the SCENE argument", "[scene]") {
  CHECK(error_of("nonsense") ==
        "unknown scene 'nonsense': not a built-in name (cornell), a .json scene file or a mesh file");
  CHECK_THAT(error_of("/nonexistent/x.json"), Contains("scene file /nonexistent/x.json: not found"));
  CHECK_THAT(error_of("/nonexistent/x.obj"), Contains("mesh '/nonexistent/x.obj': file not found"));
}

TEST_CASE("scene: errors in mesh files", "[scene]") {
  TempDir dir;
  auto mesh_error = [&](const std::string& name, const std::string& content) {
    return error_of(dir.write(name, content));
  };

  SECTION("a directory instead of a file") {
    fs::create_directories(dir.path / "folder.obj");
    CHECK_THAT(error_of((dir.path / "folder.obj").string()), Contains("is a directory"));
  }
  SECTION("binary garbage") {
    std::string garbage("\x7f\x01\x00\xff\xfe garbage", 14);
    CHECK_THAT(mesh_error("garbage.obj", garbage), Contains("binary data"));
    CHECK_THAT(mesh_error("garbage.ply", garbage), Contains("not a PLY file"));
    CHECK_THAT(mesh_error("garbage.off", garbage), Contains("not an OFF file"));
    CHECK_THAT(mesh_error("garbage.stl", garbage), Contains("not an STL file"));
  }
  SECTION("malformed meshes") {
    CHECK_THAT(mesh_error("short_face.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n"), Contains("face 1 (line 3) has 2 corner(s)"));
    CHECK_THAT(mesh_error("bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 x 3\n"), Contains("unreadable vertex index 'x'"));
    CHECK_THAT(mesh_error("short_vertex.obj", "v 0 0\nf 1 1 1\n"), Contains("vertex 1 (line 1) has fewer than 3 coordinates"));
    std::string truncated = binary_ply({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}});
    truncated.resize(truncated.size() - 5);
    CHECK_THAT(mesh_error("truncated.ply", truncated), Contains("ends early"));
    CHECK_THAT(mesh_error("short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n"), Contains("ends early"));
    CHECK_THAT(mesh_error("header.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n"),
               Contains("no property 'y'"));
  }
  SECTION("empty meshes") {
    CHECK_THAT(mesh_error("empty.obj", ""), Contains("contains no triangles"));
    CHECK_THAT(mesh_error("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), Contains("contains no triangles"));
    CHECK_THAT(mesh_error("empty.ply", binary_ply({{0, 0, 0}}, {})), Contains("contains no triangles"));
  }
  SECTION("non-finite coordinates") {
    CHECK_THAT(mesh_error("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"),
               Contains("vertex 2 (line 2) has a non-finite or unreadable coordinate 'nan'"));
    CHECK_THAT(mesh_error("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 1e39 0\nf 1 2 3\n"), Contains("vertex 3 (line 3)"));
    CHECK_THAT(mesh_error("nan_ascii.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                           "end_header\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n"),
               Contains("vertex 1 has a non-finite or unreadable coordinate 'inf'"));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    CHECK_THAT(mesh_error("nan_binary.ply", binary_ply({{0, 0, 0}, {1, 0, 0}, {0, nan, 0}}, {{0, 1, 2}})),
               Contains("vertex 2 of face 0 has a non-finite coordinate"));
  }
  SECTION("vertex indices out of range") {
    CHECK_THAT(mesh_error("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n"),
               Contains("face 2 (line 5) refers to vertex 9, but the file has 3 vertices"));
    CHECK_THAT(mesh_error("negative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n"), Contains("before the first vertex"));
    CHECK_THAT(mesh_error("range.ply", binary_ply({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 1, 3}})),
               Contains("face 1 refers to vertex 3, but the file has 3 vertices"));
    CHECK_THAT(mesh_error("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n"), Contains("refers to vertex 5"));
  }
  SECTION("only faces without three distinct corners") {
    CHECK_THAT(mesh_error("repeat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 1 2\nf 3 2 3\n"),
               Contains("contains no triangles (all 2 faces have fewer than 3 distinct corners)"));
    CHECK_THAT(mesh_error("repeat.ply", binary_ply({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 2}})),
               Contains("contains no triangles (its one face has fewer than 3 distinct corners)"));
    CHECK_THAT(mesh_error("degenerate.stl", "solid d\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0 0 0\n"
                                            "vertex 0 1 0\nendloop\nendfacet\nendsolid d\n"),
               Contains("contains no triangles"));
  }
  SECTION("a refused file is refused whatever else it has to warn about") {
    CHECK_THAT(mesh_error("nan_nomtl.obj", "mtllib missing.mtl\nl 1 2\nv 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 2 3\n"),
               Contains("vertex 2 (line 4) has a non-finite or unreadable coordinate 'nan'"));
    CHECK_THAT(mesh_error("range_repeat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 1 2\nf 1 2 7\n"),
               Contains("face 2 (line 5) refers to vertex 7, but the file has 3 vertices"));
  }
  SECTION("malformed PLY header lines are still refused") {
    // A keyword inside an unknown line would start something else in OpenMesh's word-by-word header parser.
    CHECK_THAT(mesh_error("keyword.ply", "ply\nformat ascii 1.0\nfoo element bar\nelement vertex 3\nproperty float x\n"
                                         "property float y\nproperty float z\nelement face 1\n"
                                         "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
               Contains("header line 3: unexpected 'foo element bar'"));
    CHECK_THAT(mesh_error("element.ply", "ply\nformat ascii 1.0\nelement vertex\nend_header\n"),
               Contains("header line 3: unexpected 'element vertex'"));
  }
  SECTION("what OpenMesh reads differently is refused, or caught by the counts") {
    // OpenMesh's OFF reader does not take a comment line before the counts (its
    // face count is then left uninitialised: tests/fuzz/regressions/off/).
    CHECK_THAT(mesh_error("comment.off", "OFF\n# a comment\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
               Contains("line 2: a comment before the vertex and face counts"));
    // OpenMesh's OBJ reader takes numbers in a trailing comment as corners.
    CHECK_THAT(mesh_error("comment.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3 # 4\n"),
               Contains("OpenMesh made 2 triangles of a file that has 1"));
    // OpenMesh's PLY header parser would loop forever on this version number.
    CHECK_THAT(mesh_error("version.ply", "ply\nformat ascii 1.0e\nelement vertex 0\nend_header\n"),
               Contains("bad PLY version '1.0e'"));
    // After a comment right before end_header, OpenMesh starts the binary body one byte late.
    std::string commented = binary_ply({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}});
    commented.insert(commented.find("end_header"), "comment last\n");
    CHECK_THAT(mesh_error("commented.ply", commented), Contains("does not start where OpenMesh expects it"));
    // OpenMesh reads a list property other than the corners as one value.
    CHECK_THAT(mesh_error("texcoord.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                          "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                          "property list uchar float texcoord\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
                                          "3 0 1 2 6 0 0 1 0 0 1\n"),
               Contains("list property 'texcoord' of element 'face' is not supported"));
  }
  SECTION("unknown extension inside a scene file") {
    dir.write("mesh.xyz", kTriangleObj);
    CHECK_THAT(error_of(scene_file(dir, "xyz.json", "", "mesh.xyz")), Contains("unknown mesh format"));
  }
}

TEST_CASE("scene: errors in scene files", "[scene]") {
  TempDir dir;
  dir.write("tri.obj", kTriangleObj);
  auto key_error = [&](const std::string& keys) { return error_of(scene_file(dir, "bad.json", keys)); };
  const std::string file = (dir.path / "bad.json").string();

  SECTION("not JSON, not an object, no geometry") {
    CHECK_THAT(error_of(dir.write("broken.json", "{\"mesh\": ")), Contains("not valid JSON"));
    CHECK_THAT(error_of(dir.write("array.json", "[1, 2]")), Contains("must hold one JSON object"));
    CHECK_THAT(error_of(dir.write("nothing.json", "{}")), Contains("needs the key 'mesh'"));
    CHECK_THAT(error_of(dir.write("both.json", "{\"mesh\": \"tri.obj\", \"builtin\": \"cornell\"}")),
               Contains("key 'builtin' cannot be given together with 'mesh'"));
    CHECK_THAT(error_of(dir.write("builtin.json", "{\"builtin\": \"kitchen\"}")), Contains("key 'builtin' names no built-in"));
    CHECK_THAT(error_of(dir.write("number.json", "{\"mesh\": 3}")), Contains("key 'mesh' must be a string"));
  }
  SECTION("unknown keys") {
    CHECK(key_error("\"colour\": [1, 1, 1]") ==
          "scene file " + file + ": key 'colour' is not a known key (known here: mesh, builtin, camera, lights, "
          "background, grid, patches, size, albedo)");
    CHECK_THAT(key_error("\"camera\": {\"eye\": [0, 0, 5], \"target\": [0, 0, 0], \"fov\": 40}"),
               Contains("key 'camera.fov' is not a known key"));
    CHECK_THAT(key_error("\"lights\": [{\"position\": [0, 0, 5], \"power\": 3}]"), Contains("key 'lights[0].power'"));
  }
  SECTION("wrong types") {
    CHECK(key_error("\"camera\": {\"eye\": [0, 0, 5], \"target\": [0, 0, 0], \"fov_y\": \"wide\"}") ==
          "scene file " + file + ": key 'camera.fov_y' must be a number");
    CHECK_THAT(key_error("\"camera\": {\"eye\": [0, 0], \"target\": [0, 0, 0]}"),
               Contains("key 'camera.eye' must be an array of 3 numbers"));
    CHECK_THAT(key_error("\"camera\": [0, 0, 5]"), Contains("key 'camera' must be an object"));
    CHECK_THAT(key_error("\"lights\": {\"position\": [0, 0, 5]}"), Contains("key 'lights' must be an array"));
    CHECK_THAT(key_error("\"lights\": [{\"color\": [1, 1, 1]}]"), Contains("key 'lights[0].position' is missing"));
    CHECK_THAT(key_error("\"background\": \"black\""), Contains("key 'background' must be an array of 3 numbers"));
    CHECK_THAT(key_error("\"albedo\": [0.5, 2, 0.5]"), Contains("key 'albedo' must hold numbers between 0 and 1"));
    CHECK_THAT(key_error("\"size\": 850"), Contains("key 'size' must be an array of 2 integers"));
    CHECK_THAT(key_error("\"size\": [0, 850]"), Contains("key 'size[0]' must be between 1 and 16384"));
  }
  SECTION("bad cameras") {
    CHECK_THAT(key_error("\"camera\": {\"eye\": [1, 2, 3], \"target\": [1, 2, 3]}"),
               Contains("key 'camera.target' must differ from 'camera.eye'"));
    CHECK_THAT(key_error("\"camera\": {\"eye\": [0, 5, 0], \"target\": [0, 0, 0]}"),
               Contains("key 'camera.up' must not be parallel to the view direction"));
    CHECK_THAT(key_error("\"camera\": {\"eye\": [0, 0, 5], \"target\": [0, 0, 0], \"fov_y\": 180}"),
               Contains("key 'camera.fov_y' must be between 0 and 180"));
  }
  SECTION("bad grid values") {
    CHECK_THAT(key_error("\"grid\": 0"), Contains("key 'grid' must be between 1 and 1024 (it is 0)"));
    CHECK_THAT(key_error("\"grid\": -8"), Contains("key 'grid' must be between 1 and 1024"));
    CHECK_THAT(key_error("\"grid\": 5000"), Contains("key 'grid' must be between 1 and 1024"));
    CHECK_THAT(key_error("\"grid\": 8.5"), Contains("key 'grid' must be an integer"));
    CHECK_THAT(key_error("\"grid\": \"fine\""), Contains("key 'grid' must be an integer, an array of 3 integers or \"auto\""));
    CHECK_THAT(key_error("\"grid\": [8, 8]"), Contains("key 'grid' must be an integer, an array of 3 integers or \"auto\""));
    CHECK_THAT(key_error("\"grid\": [8, 0, 8]"), Contains("key 'grid[1]' must be between 1 and 1024"));
  }
  SECTION("bad patches") {
    CHECK_THAT(key_error("\"patches\": 0"), Contains("key 'patches' must be between 1 and 24 (it is 0)"));
    CHECK_THAT(key_error("\"patches\": 25"), Contains("key 'patches' must be between 1 and 24"));
    CHECK_THAT(key_error("\"patches\": 2.5"), Contains("key 'patches' must be an integer"));
    CHECK_THAT(key_error("\"patches\": \"5\""), Contains("key 'patches' must be an integer"));
  }
  SECTION("albedo with a built-in scene") {
    CHECK_THAT(error_of(dir.write("cornell_albedo.json", "{\"builtin\": \"cornell\", \"albedo\": [1, 1, 1]}")),
               Contains("key 'albedo' has no effect with 'builtin'"));
  }
  SECTION("a missing mesh is reported with the scene's folder") {
    CHECK_THAT(error_of(scene_file(dir, "missing.json", "", "nowhere.obj")),
               Contains((dir.path / "nowhere.obj").string()));
  }
}
