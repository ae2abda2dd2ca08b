// The camera moves of the viewer and the camera paths of play: where each
// move puts the eye and target (app/session/camera_moves.h), and the cameras of the
// orbit and of interpolated keyframes (app/session/camera_path.h).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "app/session/camera_moves.h"
#include "app/session/camera_path.h"
#include "common/scene_input/scene_loader.h"

namespace {

using ls::Camera;

double distance(ls_vec3f a, ls_vec3f b) {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

Camera camera_at(ls_vec3f eye, ls_vec3f target) {
  Camera c;
  c.eye = eye;
  c.target = target;
  c.up = ls_v3f(0, 1, 0);
  return c;
}

}  // namespace

TEST_CASE("camera moves: rotate, orbit, fly and zoom put the eye where they say", "[camera]") {
  const Camera c = camera_at(ls_v3f(0, 0, 10), ls_v3f(0, 0, 0));
  SECTION("rotate_camera turns eye and target about the axis through the centre (right-handed)") {
    const Camera r = ls::rotate_camera(c, {1, 0, 0}, {0, 1, 0}, M_PI / 2);
    // (0, 0, 10) - (1, 0, 0) = (-1, 0, 10), turned 90 deg about +y: (10, 0, 1), plus the centre.
    CHECK(distance(r.eye, ls_v3f(11, 0, 1)) < 1e-5);
    CHECK(distance(r.target, ls_v3f(1, 0, 1)) < 1e-5);
    CHECK(distance(r.up, ls_v3f(0, 1, 0)) < 1e-6);
    const Camera back = ls::rotate_camera(r, {1, 0, 0}, {0, 1, 0}, -M_PI / 2);
    CHECK(distance(back.eye, c.eye) < 1e-5);
  }
  SECTION("orbit_camera keeps the distance to the target and turns by the yaw") {
    const Camera o = ls::orbit_camera(c, M_PI / 2, 0);
    CHECK(distance(o.eye, ls_v3f(10, 0, 0)) < 1e-5);
    CHECK(distance(o.target, c.target) == 0);
    const Camera p = ls::orbit_camera(c, 0, 0.3);
    CHECK(distance(p.eye, c.target) == Approx(10).epsilon(1e-6));
    CHECK(p.eye.y != Approx(0).margin(1e-3));  // pitched up or down
    // Pitching onto the pole is refused: the camera stays usable.
    const Camera pole = ls::orbit_camera(c, 0, M_PI / 2);
    CHECK(distance(pole.eye, c.eye) < 1e-6);
  }
  SECTION("fly_camera moves eye and target together along the view's axes") {
    const Camera f = ls::fly_camera(c, 2, 0, 0);  // forward is -z here
    CHECK(distance(f.eye, ls_v3f(0, 0, 8)) < 1e-6);
    CHECK(distance(f.target, ls_v3f(0, 0, -2)) < 1e-6);
    const Camera s = ls::fly_camera(c, 0, 1, 3);  // right is +x, up +y
    CHECK(distance(s.eye, ls_v3f(1, 3, 10)) < 1e-6);
    CHECK(distance(s.target, ls_v3f(1, 3, 0)) < 1e-6);
  }
  SECTION("zoom_camera scales the distance to the target") {
    CHECK(distance(ls::zoom_camera(c, 0.5).eye, ls_v3f(0, 0, 5)) < 1e-6);
    // The eye never lands on the target.
    CHECK(distance(ls::zoom_camera(c, 0.0).eye, c.eye) == 0);
  }
}

TEST_CASE("camera paths: the orbit starts at the scene's camera, keyframes are interpolated linearly", "[camera]") {
  const ls::Scene scene = ls::make_cornell_box();
  SECTION("orbit:4 turns by 90 degrees a frame about the vertical axis through the bounds' centre") {
    const std::vector<Camera> cams = ls::path_cameras(ls::parse_camera_path("orbit:4"), scene);
    REQUIRE(cams.size() == 4);
    CHECK(distance(cams[0].eye, scene.camera.eye) == 0);
    CHECK(distance(cams[0].target, scene.camera.target) == 0);
    const ls::Bounds b = ls::scene_bounds(scene);
    const ls_vec3f centre = ls_v3f(static_cast<float>(0.5 * (b.lo[0] + b.hi[0])), static_cast<float>(scene.camera.eye.y),
                                   static_cast<float>(0.5 * (b.lo[2] + b.hi[2])));
    for (const Camera& c : cams) {
      CHECK(c.eye.y == Approx(scene.camera.eye.y));                                        // same height
      CHECK(distance(c.eye, centre) == Approx(distance(scene.camera.eye, centre)).epsilon(1e-5));  // same radius
    }
    // Frame 2 is half a turn: the eye opposite the centre.
    const ls_vec3f opposite = ls_v3f(2 * centre.x - scene.camera.eye.x, centre.y, 2 * centre.z - scene.camera.eye.z);
    CHECK(distance(cams[2].eye, opposite) < 1e-2);
  }
  SECTION("keyframes: the first and last frames are the end keyframes, the frames between are linear") {
    const std::filesystem::path file = std::filesystem::temp_directory_path() / "linespace_test_keys.json";
    std::ofstream(file) << R"({"frames": 5, "keyframes": [
      {"eye": [0, 0, 10], "target": [0, 0, 0], "fov_y": 30},
      {"eye": [4, 0, 10], "target": [0, 2, 0], "fov_y": 50},
      {"eye": [4, 8, 10], "target": [0, 2, 0], "fov_y": 50}]})";
    const std::vector<Camera> cams = ls::path_cameras(ls::parse_camera_path(file.string()), scene);
    REQUIRE(cams.size() == 5);
    CHECK(distance(cams[0].eye, ls_v3f(0, 0, 10)) == 0);
    CHECK(distance(cams[1].eye, ls_v3f(2, 0, 10)) < 1e-6);  // s = 0.5
    CHECK(distance(cams[1].target, ls_v3f(0, 1, 0)) < 1e-6);
    CHECK(cams[1].fov_y_degrees == Approx(40));
    CHECK(distance(cams[2].eye, ls_v3f(4, 0, 10)) == 0);     // s = 1: the middle keyframe
    CHECK(distance(cams[3].eye, ls_v3f(4, 4, 10)) < 1e-6);   // s = 1.5
    CHECK(distance(cams[4].eye, ls_v3f(4, 8, 10)) < 1e-6);   // the last keyframe
    std::filesystem::remove(file);
  }
}
