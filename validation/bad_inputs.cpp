// bad_inputs.cpp: the refused inputs of the stress suite (bad_inputs.h). Each
// scene case edits one valid one-triangle scene and runs it through snapping
// and camera rays; each ray case validates a valid ray followed by a bad one;
// the file case writes an OBJ with a NaN vertex and loads it.
#include "bad_inputs.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <fmt/format.h>
#include <unistd.h>

#include "common/camera_rays.h"
#include "common/error.h"
#include "common/grid_scene.h"
#include "common/scene.h"
#include "common/scene_input/scene_loader.h"

namespace ls {

void validate_rays(const std::vector<ls_ray>& rays) {
  for (size_t i = 0; i < rays.size(); ++i) {
    const ls_ray& r = rays[i];
    const float c[6] = {r.o.x, r.o.y, r.o.z, r.d.x, r.d.y, r.d.z};
    for (int k = 0; k < 6; ++k)
      if (!std::isfinite(c[k]))
        throw Error(fmt::format("ray {} has a non-finite {} ({}, {}, {})", i, k < 3 ? "origin" : "direction",
                                k < 3 ? r.o.x : r.d.x, k < 3 ? r.o.y : r.d.y, k < 3 ? r.o.z : r.d.z));
    if (r.d.x == 0.0f && r.d.y == 0.0f && r.d.z == 0.0f) throw Error(fmt::format("ray {} has a zero direction", i));
    if (std::isnan(r.tmin) || std::isnan(r.tmax) || !(r.tmin <= r.tmax) || !std::isfinite(r.tmin))
      throw Error(fmt::format("ray {} has bad bounds [{}, {}]", i, r.tmin, r.tmax));
  }
}

namespace {

Scene one_triangle() {
  Scene s;
  s.name = "bad";
  s.positions = {ls_v3f(0, 0, 0), ls_v3f(1, 0, 0), ls_v3f(0, 1, 0)};
  s.triangles = {{0, 1, 2}};
  s.albedo = {ls_v3f(0.5f, 0.5f, 0.5f)};
  s.camera.eye = ls_v3f(0.3f, 0.3f, 2.0f);
  s.camera.target = ls_v3f(0.3f, 0.3f, 0.0f);
  s.lights = {PointLight{ls_v3f(0, 0, 3), ls_v3f(1, 1, 1)}};
  s.grid.longest_axis = 2;
  s.patches = 2;
  s.width = s.height = 4;
  return s;
}

// Snap the scene and make its camera rays: the path of every scene made in code.
void snap_and_trace(const Scene& s) {
  const GridScene gs = snap_to_lattice(s, s.grid, s.patches);
  validate_rays(primary_rays(s.camera, gs));
}

}  // namespace

std::vector<BadInput> bad_inputs() {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  std::vector<BadInput> list;
  auto scene_case = [&](const std::string& name, const std::string& expected, std::function<void(Scene&)> edit) {
    list.push_back({name, expected, [edit] {
                      Scene s = one_triangle();
                      edit(s);
                      snap_and_trace(s);
                    }});
  };
  scene_case("nan_vertex", "non-finite coordinate", [=](Scene& s) { s.positions[1].y = nan; });
  scene_case("inf_vertex", "non-finite coordinate", [=](Scene& s) { s.positions[2].x = inf; });
  scene_case("minus_inf_vertex", "non-finite coordinate", [=](Scene& s) { s.positions[0].z = -inf; });
  scene_case("index_out_of_range", "only 3 vertices", [](Scene& s) { s.triangles[0][2] = 7; });
  scene_case("albedo_missing", "albedo", [](Scene& s) { s.albedo.clear(); });
  scene_case("nan_light", "light 0 has a non-finite position", [=](Scene& s) { s.lights[0].position.x = nan; });
  scene_case("nan_camera_eye", "camera eye has a non-finite", [=](Scene& s) { s.camera.eye.y = nan; });
  scene_case("inf_camera_target", "camera target has a non-finite", [=](Scene& s) { s.camera.target.z = inf; });
  scene_case("nan_camera_up", "camera up has a non-finite", [=](Scene& s) { s.camera.up.x = nan; });
  scene_case("nan_fov", "fov_y", [=](Scene& s) { s.camera.fov_y_degrees = nan; });
  scene_case("camera_too_far", "not finite in grid space", [](Scene& s) { s.camera.eye = ls_v3f(3e38f, 0.3f, 2.0f); });
  scene_case("extent_too_small_for_float", "too small or too large", [](Scene& s) {
    s.positions = {ls_v3f(0, 0, 0), ls_v3f(1e-38f, 0, 0), ls_v3f(0, 1e-38f, 0)};
  });
  scene_case("no_extent", "no extent", [](Scene& s) { s.positions[1] = s.positions[2] = s.positions[0]; });
  scene_case("no_triangles", "no triangles", [](Scene& s) {
    s.triangles.clear();
    s.albedo.clear();
  });
  scene_case("patches_0", fmt::format("patches must be in 1..{}", kMaxPatches), [](Scene& s) { s.patches = 0; });
  scene_case(fmt::format("patches_{}", kMaxPatches + 1), fmt::format("patches must be in 1..{}", kMaxPatches),
             [](Scene& s) { s.patches = kMaxPatches + 1; });
  scene_case("grid_too_fine", "too fine", [](Scene& s) {
    s.grid.per_axis = {300000, 1, 1};
    s.patches = 4;
  });
  scene_case("too_many_voxels", "more than 2^31 - 1 voxels", [](Scene& s) {
    s.grid.per_axis = {100000, 100000, 1};
    s.patches = 1;
  });
  auto ray_case = [&](const std::string& name, const std::string& expected, ls_ray r) {
    list.push_back({name, expected, [r] { validate_rays({ls_ray{ls_v3f(0, 0, 0), ls_v3f(0, 0, 1), 0, 1}, r}); }});
  };
  ray_case("nan_ray_direction", "ray 1 has a non-finite direction", ls_ray{ls_v3f(0, 0, 0), ls_v3f(nan, 0, 1), 0, LS_FLOAT_INF});
  ray_case("inf_ray_direction", "ray 1 has a non-finite direction", ls_ray{ls_v3f(0, 0, 0), ls_v3f(0, -inf, 1), 0, LS_FLOAT_INF});
  ray_case("nan_ray_origin", "ray 1 has a non-finite origin", ls_ray{ls_v3f(0, nan, 0), ls_v3f(0, 0, 1), 0, LS_FLOAT_INF});
  ray_case("zero_ray_direction", "zero direction", ls_ray{ls_v3f(0, 0, 0), ls_v3f(0.0f, -0.0f, 0.0f), 0, LS_FLOAT_INF});
  ray_case("nan_ray_bounds", "bad bounds", ls_ray{ls_v3f(0, 0, 0), ls_v3f(0, 0, 1), 0, nan});
  // A mesh file with a NaN vertex: refused by the loader.
  list.push_back({"nan_vertex_in_obj_file", "non-finite", [] {
                    const std::filesystem::path path =
                        std::filesystem::temp_directory_path() / fmt::format("linespace_stress_nan_{}.obj", ::getpid());
                    {
                      std::ofstream out(path);
                      out << "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n";
                    }
                    struct Remove {
                      std::filesystem::path p;
                      ~Remove() { std::filesystem::remove(p); }
                    } remove{path};
                    const Scene s = load_scene(path.string());
                    snap_and_trace(s);
                  }});
  return list;
}

}  // namespace ls
