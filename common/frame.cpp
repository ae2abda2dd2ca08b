// frame.cpp: the host render loop shared by the reference and Embree backends.
#include "frame.h"

#include <chrono>

#include "shading.h"

namespace ls {

Frame render_frame(const GridScene& scene, const std::vector<ls_ray>& rays, const Tracer& tracer) {
  Frame frame;
  frame.width = scene.width;
  frame.height = scene.height;
  const size_t pixels = static_cast<size_t>(scene.width) * scene.height;
  frame.rgb.assign(3 * pixels, 0);
  frame.ids.assign(pixels, LS_NO_HIT);
  frame.depth.assign(pixels, LS_FLOAT_INF);
  frame.lit_lights.assign(pixels, 0);
  const ls_shading& shading = scene.shading;

  const auto start = std::chrono::steady_clock::now();
  for (size_t p = 0; p < pixels; ++p) {
    // Trace the primary ray.
    const ls_ray& ray = rays[p];
    const Hit hit = tracer.closest_hit(ray, frame.counters);
    ls_vec3f color = shading.background;
    if (hit.found()) {
      // Shade: one shadow ray per light that faces the surface.
      const ls_vec3f* v = &scene.triangle_vertices[3 * static_cast<size_t>(hit.primitive)];
      const ls_surface surface = ls_surface_at(v[0], v[1], v[2], ray.o, ray.d, hit.t, &shading);
      ls_vec3f light_sum = ls_v3f(0, 0, 0);
      for (size_t i = 0; i < scene.lights.size(); ++i) {
        ls_ray shadow;
        const float factor = ls_light_factor(surface, scene.lights[i], &shading, &shadow);
        if (factor == 0.0f) continue;
        if (shading.cast_shadows && tracer.occluded(shadow, frame.counters)) continue;
        frame.lit_lights[p] |= 1u << i;
        light_sum = ls_add(light_sum, ls_scale(scene.lights[i].color, factor));
      }
      color = ls_shade_color(scene.albedo[hit.primitive], light_sum, &shading);
      frame.ids[p] = hit.primitive;
      frame.depth[p] = hit.t;
    }
    frame.rgb[3 * p + 0] = static_cast<uint8_t>(ls_to_8bit(color.x));
    frame.rgb[3 * p + 1] = static_cast<uint8_t>(ls_to_8bit(color.y));
    frame.rgb[3 * p + 2] = static_cast<uint8_t>(ls_to_8bit(color.z));
  }
  frame.render_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return frame;
}

}  // namespace ls
