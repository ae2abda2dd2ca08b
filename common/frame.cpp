// frame.cpp: the host render loop shared by the reference and Embree backends.
#include "common/frame.h"

#include <chrono>
#include <string>
#include <type_traits>

#include "common/elapsed.h"
#include "common/error.h"
#include "common/portable/pixel.h"

namespace ls {

static_assert(sizeof(ls_vec3f) == 3 * sizeof(float) && std::is_standard_layout_v<ls_vec3f>,
              "pixel.h reads a triangle's vertices as 9 consecutive floats");

Frame render_frame(const GridScene& scene, const std::vector<ls_ray>& rays, const Tracer& tracer) {
  return render_frame(scene, rays, tracer, scene.image_size());
}

Frame render_frame(const GridScene& scene, const std::vector<ls_ray>& rays, const Tracer& tracer, ImageSize size) {
  Frame frame;
  frame.width = size.width;
  frame.height = size.height;
  const size_t pixels = static_cast<size_t>(size.width) * size.height;
  if (rays.size() != pixels) throw Error("render: " + std::to_string(rays.size()) + " rays for " + std::to_string(pixels) + " pixels");
  // Every pixel writes all four (step 3).
  frame.rgb.resize(3 * pixels);
  frame.ids.resize(pixels);
  frame.depth.resize(pixels);
  frame.lit_lights.resize(pixels);
  const ls_shading& shading = scene.shading;
  const float* triangles = reinterpret_cast<const float*>(scene.triangle_vertices.data());
  const ls_u32 light_count = static_cast<ls_u32>(scene.lights.size());

  const auto start = std::chrono::steady_clock::now();
  for (size_t p = 0; p < pixels; ++p) {
    // The pixel's steps (common/portable/pixel.h; trace.cl's render_pixels runs the same).
    // 1. The primary ray's closest hit.
    const ls_ray& ray = rays[p];
    const Hit hit = tracer.closest_hit(ray, frame.counters);
    ls_pixel px;
    ls_pixel_begin(&px, ray, hit.t, hit.primitive, triangles, &shading);
    // 2. One shadow ray per light that faces the surface.
    ls_ray shadow;
    while (ls_pixel_next_shadow_ray(&px, scene.lights.data(), light_count, &shading, &shadow))
      ls_pixel_shadow_answer(&px, tracer.occluded(shadow, frame.counters));
    // 3. Colour, id, depth and lit mask.
    ls_pixel_write(&px, static_cast<ls_i64>(p), scene.albedo.data(), &shading, frame.rgb.data(), frame.ids.data(),
                   frame.depth.data(), frame.lit_lights.data());
  }
  frame.render_ms = ms_since(start);
  return frame;
}

ls_surface pixel_surface(const GridScene& scene, const ls_ray& primary, const Frame& frame, size_t p) {
  if (frame.ids[p] == LS_NO_HIT) throw Error("pixel_surface: pixel " + std::to_string(p) + " has no hit");
  const float* triangles = reinterpret_cast<const float*>(scene.triangle_vertices.data());
  ls_pixel px;
  ls_pixel_begin(&px, primary, frame.depth[p], frame.ids[p], triangles, &scene.shading);
  return px.surface;
}

bool pixel_shadow_ray(const GridScene& scene, const ls_ray& primary, const Frame& frame, size_t p, size_t light,
                      ls_ray* shadow) {
  if (frame.ids[p] == LS_NO_HIT) return false;
  return ls_light_factor(pixel_surface(scene, primary, frame, p), scene.lights[light], &scene.shading, shadow) != 0.0f;
}

}  // namespace ls
