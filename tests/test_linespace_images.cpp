// Whole images: the exact line space tracer against the reference grid and
// against Embree (99.99%). Against the grid every pixel whose id or shadow
// state differs is judged exactly (hit_judgement.h): neither side may be
// proven wrong; near ties (a float hit within float resolution of a
// triangle's boundary that only the grid tests, docs/line_space.md) are
// allowed and counted.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "render_comparison.h"
#include "test_inputs.h"
#include "validation/mesh_shapes.h"

using namespace ls;

namespace {

// A closed sphere (subdivided octahedron) resting on a floor quad: a small mesh
// made in code, with rays crossing shared edges and vertices everywhere.
Scene sphere_on_floor(int subdivisions) {
  Scene s;
  s.name = "sphere_on_floor";
  std::vector<std::array<ls_vec3f, 3>> faces = unit_sphere_faces(subdivisions);
  faces.push_back({ls_v3f(-3, -1, -3), ls_v3f(-3, -1, 3), ls_v3f(3, -1, 3)});
  faces.push_back({ls_v3f(-3, -1, -3), ls_v3f(3, -1, 3), ls_v3f(3, -1, -3)});
  for (const auto& f : faces) {
    const uint32_t base = static_cast<uint32_t>(s.positions.size());
    for (const ls_vec3f& p : f) s.positions.push_back(p);
    s.triangles.push_back({base, base + 1, base + 2});
    s.albedo.push_back(ls_v3f(0.8f, 0.7f, 0.6f));
  }
  s.camera.eye = ls_v3f(2.5f, 1.5f, 4.0f);
  s.camera.target = ls_v3f(0, -0.3f, 0);
  s.camera.fov_y_degrees = 40.0f;
  s.lights.push_back(PointLight{ls_v3f(3, 4, 2), ls_v3f(1, 1, 1)});
  s.grid.longest_axis = 6;
  s.patches = 3;
  s.width = s.height = 200;
  return s;
}

Comparison render_and_compare(const Scene& scene, const RenderOptions& first, const RenderOptions& second) {
  const GridScene gs = snap_to_lattice(scene, scene.grid, scene.patches);
  const auto rays = primary_rays(scene.camera, gs);
  BuiltBackend a = build_backend(gs, first);
  BuiltBackend b = build_backend(gs, second);
  return compare_frames(gs, rays, a.render(gs, rays), b.render(gs, rays));
}

// Under the thesis' rule (a line space in every non-empty voxel) and the
// default one (only where it pays; the other voxels are traced with their list).
void check_against_grid(const Scene& scene) {
  for (const char* rule : {"all", "auto"}) {
    INFO("--line-space " << rule);
    RenderOptions line_space = render_options(Backend::reference);
    line_space.line_space = parse_line_space_rule(rule);
    const Comparison c = render_and_compare(scene, line_space, render_options(Backend::reference, StructureKind::grid));
    WARN(scene.name << ", --line-space " << rule << ": line space vs grid: " << c.id_differs << " ids (" << c.ties
                    << " ties, " << c.near_ties << " near ties), " << c.shadow_differs << " shadow states, "
                    << c.rgb_differs << " colours differ of " << c.pixels << " pixels;" << c.non_ties);
    CHECK(c.first_wrong == 0);
    CHECK(c.second_wrong == 0);
    CHECK(c.ties_without_cause == 0);
    CHECK(c.shadow_first_wrong == 0);
    CHECK(c.shadow_second_wrong == 0);
    // Same id and same shadow state give the same colour: the hit distance is the same float computation.
    CHECK(c.rgb_differs <= c.id_differs + c.shadow_differs);
    const Comparison e = render_and_compare(scene, line_space, render_options(Backend::embree, StructureKind::grid));
    WARN(scene.name << ", --line-space " << rule << ": line space vs Embree: " << e.id_differs << " ids (" << e.ties
                    << " ties, " << e.near_ties << " near ties, " << e.second_wrong << " proven Embree errors), "
                    << e.shadow_differs << " shadow states differ");
    CHECK(e.agreement() >= 0.9999);
    CHECK(e.first_wrong == 0);
    CHECK(e.ties_without_cause == 0);
    CHECK(e.shadow_first_wrong == 0);
  }
}

// Both layouts give the same frame, bit for bit, under every rule; and
// --line-space none (no voxel gets a line space) gives the grid's frame.
void check_layouts_and_rules(const Scene& scene) {
  const GridScene gs = snap_to_lattice(scene, scene.grid, scene.patches);
  const auto rays = primary_rays(scene.camera, gs);
  auto frame_of = [&](const RenderOptions& o) { return build_backend(gs, o).render(gs, rays); };
  auto same = [](const Frame& a, const Frame& b) {
    return a.ids == b.ids && a.rgb == b.rgb && a.lit_lights == b.lit_lights &&
           std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) == 0 &&
           a.counters.triangle_tests == b.counters.triangle_tests;
  };
  const Frame grid = frame_of(render_options(Backend::reference, StructureKind::grid));
  for (const char* rule : {"all", "auto", "none"}) {
    INFO("--line-space " << rule);
    RenderOptions o = render_options(Backend::reference);
    o.line_space = parse_line_space_rule(rule);
    o.layout = Layout::thesis;
    const Frame thesis = frame_of(o);
    o.layout = Layout::compact;
    const Frame compact = frame_of(o);
    CHECK(same(thesis, compact));
    if (std::string(rule) == "none") CHECK(same(thesis, grid));
  }
}

}  // namespace

TEST_CASE("line space image agrees with the grid image on a small closed mesh", "[linespace][image]") {
  check_against_grid(sphere_on_floor(3));
}

TEST_CASE("both layouts give the same image under every --line-space rule", "[linespace][image][compact]") {
  check_layouts_and_rules(sphere_on_floor(3));
  Scene cornell = load_scene("cornell");
  cornell.width = cornell.height = 200;
  check_layouts_and_rules(cornell);
  const std::string path = checkout_scene("teapot", "teapot.obj");
  LS_SKIP_UNLESS(!path.empty(), "scenes/teapot.json and teapot.obj under ../shared/scenes");
  Scene teapot = load_scene(path);
  teapot.width = teapot.height = 200;
  check_layouts_and_rules(teapot);
}

TEST_CASE("line space image agrees with the grid image on the Cornell box", "[linespace][image]") {
  Scene scene = load_scene("cornell");
  scene.width = scene.height = 425;
  check_against_grid(scene);
}

TEST_CASE("line space image agrees with the grid image on the teapot", "[linespace][image]") {
  const std::string path = checkout_scene("teapot", "teapot.obj");
  LS_SKIP_UNLESS(!path.empty(), "teapot.obj under ../shared/scenes");
  Scene scene = load_scene(path);
  resolve_auto_settings(scene, kAutoLineSpaceMinCandidates);  // the bare mesh's "auto" grid and patches
  scene.width = scene.height = 300;
  check_against_grid(scene);
}
