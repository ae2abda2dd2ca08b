// cornell_box.cpp: the built-in Cornell box, made in code.
//
// Geometry from the measured data of the Cornell Program of Computer Graphics
// (www.graphics.cornell.edu/online/box/data.html), in its own units and frame:
// y up, the floor at y = 0, the back wall at z = 559.2, the open front at
// z = 0, the red wall at x = 556 (on the left as seen by the camera, which looks
// along +z with up +y, so that +x points to the left of the image) and the
// green wall at x = 0.
//
// Every surface is a quad split into two triangles (a, b, c) and (a, c, d).
// Quads are listed so that their normal, (b - a) x (c - a), points into the
// room for the walls and the light, and out of the box for the box faces:
//   5 walls (floor, ceiling, back, left, right; the front is open)  10 triangles
//   the light quad, just below the ceiling                           2 triangles
//   short box and tall box, 6 faces each (bottom on the floor)      24 triangles
// 36 triangles in all, primitive ids in the order above.
#include <array>
#include <cmath>

#include "common/scene.h"
#include "common/scene_input/scene_loader.h"

namespace ls {

namespace {

using Quad = std::array<ls_vec3f, 4>;

void add_quad(Scene& scene, const Quad& q, ls_vec3f albedo) {
  uint32_t first = static_cast<uint32_t>(scene.positions.size());
  for (const ls_vec3f& p : q) scene.positions.push_back(p);
  scene.triangles.push_back({first, first + 1, first + 2});
  scene.triangles.push_back({first, first + 2, first + 3});
  scene.albedo.push_back(albedo);
  scene.albedo.push_back(albedo);
}

// The five faces of a measured box (top and four sides), plus the bottom,
// which the measured data leaves out because it stands on the floor.
// `top` lists the top corners counter-clockwise seen from above; `height` is
// the height of the top.
void add_box(Scene& scene, const std::array<ls_vec3f, 4>& top, ls_vec3f albedo) {
  auto at_floor = [](ls_vec3f p) { return ls_v3f(p.x, 0.0f, p.z); };
  add_quad(scene, {top[0], top[1], top[2], top[3]}, albedo);  // top
  // Sides: for each top edge (t1 -> t0 going round), the wall below it.
  for (int i = 0; i < 4; ++i) {
    ls_vec3f t0 = top[i], t1 = top[(i + 1) % 4];
    add_quad(scene, {at_floor(t1), t1, t0, at_floor(t0)}, albedo);
  }
  add_quad(scene, {at_floor(top[3]), at_floor(top[2]), at_floor(top[1]), at_floor(top[0])}, albedo);  // bottom
}

}  // namespace

Scene make_cornell_box() {
  Scene scene;
  scene.name = "cornell";
  scene.mesh = "built-in";

  const ls_vec3f white = ls_v3f(0.73f, 0.73f, 0.73f);
  const ls_vec3f red = ls_v3f(0.63f, 0.065f, 0.05f);
  const ls_vec3f green = ls_v3f(0.14f, 0.45f, 0.09f);
  const ls_vec3f light_white = ls_v3f(1.0f, 1.0f, 1.0f);

  // Walls (measured corners).
  add_quad(scene, {ls_v3f(552.8f, 0.0f, 0.0f), ls_v3f(0.0f, 0.0f, 0.0f), ls_v3f(0.0f, 0.0f, 559.2f),
                   ls_v3f(549.6f, 0.0f, 559.2f)},
           white);  // floor
  add_quad(scene, {ls_v3f(556.0f, 548.8f, 0.0f), ls_v3f(556.0f, 548.8f, 559.2f), ls_v3f(0.0f, 548.8f, 559.2f),
                   ls_v3f(0.0f, 548.8f, 0.0f)},
           white);  // ceiling
  add_quad(scene, {ls_v3f(549.6f, 0.0f, 559.2f), ls_v3f(0.0f, 0.0f, 559.2f), ls_v3f(0.0f, 548.8f, 559.2f),
                   ls_v3f(556.0f, 548.8f, 559.2f)},
           white);  // back wall
  add_quad(scene, {ls_v3f(552.8f, 0.0f, 0.0f), ls_v3f(549.6f, 0.0f, 559.2f), ls_v3f(556.0f, 548.8f, 559.2f),
                   ls_v3f(556.0f, 548.8f, 0.0f)},
           red);  // left wall
  add_quad(scene, {ls_v3f(0.0f, 0.0f, 559.2f), ls_v3f(0.0f, 0.0f, 0.0f), ls_v3f(0.0f, 548.8f, 0.0f),
                   ls_v3f(0.0f, 548.8f, 559.2f)},
           green);  // right wall

  // The light quad: the measured opening in the ceiling, moved 0.1 below the
  // ceiling so that the two surfaces are not coplanar.
  const float light_y = 548.7f;
  add_quad(scene, {ls_v3f(343.0f, light_y, 227.0f), ls_v3f(343.0f, light_y, 332.0f), ls_v3f(213.0f, light_y, 332.0f),
                   ls_v3f(213.0f, light_y, 227.0f)},
           light_white);

  // The two boxes, by their measured top faces.
  add_box(scene, {ls_v3f(130.0f, 165.0f, 65.0f), ls_v3f(82.0f, 165.0f, 225.0f), ls_v3f(240.0f, 165.0f, 272.0f),
                  ls_v3f(290.0f, 165.0f, 114.0f)},
          white);  // short box
  add_box(scene, {ls_v3f(423.0f, 330.0f, 247.0f), ls_v3f(265.0f, 330.0f, 296.0f), ls_v3f(314.0f, 330.0f, 456.0f),
                  ls_v3f(472.0f, 330.0f, 406.0f)},
          white);  // tall box

  // The measured camera: 35 mm focal length, 25 mm film, at z = -800 looking
  // into the open front: fov = 2 atan(12.5 / 35), about 39.3 degrees.
  scene.camera.eye = ls_v3f(278.0f, 273.0f, -800.0f);
  scene.camera.target = ls_v3f(278.0f, 273.0f, 0.0f);
  scene.camera.up = ls_v3f(0.0f, 1.0f, 0.0f);
  scene.camera.fov_y_degrees = static_cast<float>(2.0 * std::atan(12.5 / 35.0) * 180.0 / M_PI);

  // One white point light just below the centre of the light quad.
  scene.lights = {PointLight{ls_v3f(278.0f, 540.0f, 279.5f), ls_v3f(1.0f, 1.0f, 1.0f)}};
  scene.background = ls_v3f(0.0f, 0.0f, 0.0f);
  scene.grid.longest_axis = 8;
  scene.patches = 5;
  scene.width = scene.height = 850;
  return scene;
}

}  // namespace ls
