// pixel.h: the work of one pixel of the frame, written once for every backend.
//
// A pixel traces its primary ray (closest hit), shades the hit with one shadow
// ray per light that faces the surface (shading.h), or takes the background
// colour on a miss, and keeps its 8-bit colour, the primitive id of the hit
// (LS_NO_HIT for a miss), the hit distance (inf on a miss) and which lights
// reach the hit (bit i: light i).
//
// Everything a pixel decides is in the steps below; the caller only traces the
// rays they hand out. common/frame.cpp (render_frame, on the host, over any
// Tracer: the reference and Embree) and gpu/kernels/trace.cl (render_pixels,
// over common/portable/trace_walk.h) both run the pixel as
//
//   ls_pixel px;
//   ls_pixel_begin(&px, ray, <closest hit of ray>, triangles, shading);  // 1. the primary hit
//   ls_ray shadow;
//   while (ls_pixel_next_shadow_ray(&px, lights, light_count, shading, &shadow))
//     ls_pixel_shadow_answer(&px, <does anything block shadow?>);     // 2. the shadow rays
//   ls_pixel_write(&px, p, albedo, shading, rgb, ids, depth, lit);     // 3. the outputs
//
// so both evaluate the same float operations in the same order.
#ifndef LINESPACE_PIXEL_H
#define LINESPACE_PIXEL_H

#include "portable.h"
#include "shading.h"

// Where a pixel stands between the steps.
typedef struct {
  ls_u32 primitive;     // of the primary hit; LS_NO_HIT for a miss
  float t;              // its ray parameter; inf for a miss
  ls_surface surface;   // the shading frame at the hit (unset for a miss)
  ls_u32 next_light;    // the light step 2 looks at next
  ls_vec3f pending;     // colour * n.l of the light whose shadow ray is out
  ls_vec3f light_sum;   // sum of colour * n.l of the lights that reach the hit
  ls_u32 lit_lights;    // bit i: light i reaches the hit
} ls_pixel;

// Step 1: the primary ray `ray` and its closest hit (t, primitive; primitive
// LS_NO_HIT for a miss). `triangles`: 9 floats per triangle, grid space.
LS_FN void ls_pixel_begin(ls_pixel* px, ls_ray ray, float t, ls_u32 primitive, LS_GLOBAL const float* triangles,
                          LS_CONST ls_shading* s) {
  px->primitive = primitive;
  px->t = primitive == LS_NO_HIT ? LS_FLOAT_INF : t;
  px->next_light = 0;
  px->light_sum = ls_v3f(0, 0, 0);
  px->lit_lights = 0;
  if (primitive == LS_NO_HIT) return;
  LS_GLOBAL const float* v = triangles + 9 * (ls_i64)primitive;
  px->surface = ls_surface_at(ls_v3f(v[0], v[1], v[2]), ls_v3f(v[3], v[4], v[5]), ls_v3f(v[6], v[7], v[8]), ray.o,
                              ray.d, t, s);
}

// Light i reaches the hit with colour * n.l `contribution`.
LS_FN void ls_pixel_add_light(ls_pixel* px, ls_u32 i, ls_vec3f contribution) {
  px->lit_lights |= 1u << i;
  px->light_sum = ls_add(px->light_sum, contribution);
}

// Step 2: the next shadow ray to trace, in light order. Returns 1 with
// *shadow set: the caller traces it (any hit) and reports with
// ls_pixel_shadow_answer before asking again. Returns 0 when no ray is left.
// A light behind the surface gets no ray and adds nothing; without shadows
// (cast_shadows 0) every light facing the surface reaches it, with no ray.
LS_FN int ls_pixel_next_shadow_ray(ls_pixel* px, LS_GLOBAL const ls_light* lights, ls_u32 light_count,
                                   LS_CONST ls_shading* s, ls_ray* shadow) {
  if (px->primitive == LS_NO_HIT) return 0;
  while (px->next_light < light_count) {
    const ls_u32 i = px->next_light++;
    const ls_light light = lights[i];
    const float factor = ls_light_factor(px->surface, light, s, shadow);
    if (factor == 0.0f) continue;
    px->pending = ls_scale(light.color, factor);
    if (s->cast_shadows) return 1;
    ls_pixel_add_light(px, i, px->pending);
  }
  return 0;
}

// Step 2, the answer: does anything block the shadow ray step 2 handed out?
LS_FN void ls_pixel_shadow_answer(ls_pixel* px, int blocked) {
  if (!blocked) ls_pixel_add_light(px, px->next_light - 1, px->pending);
}

// Step 3: pixel p's outputs: 3 bytes of colour, the primitive id, the hit
// distance and the lit mask. `albedo`: one colour per triangle.
LS_FN void ls_pixel_write(const ls_pixel* px, ls_i64 p, LS_GLOBAL const ls_vec3f* albedo, LS_CONST ls_shading* s,
                          LS_GLOBAL ls_u8* rgb, LS_GLOBAL ls_u32* ids, LS_GLOBAL float* depth,
                          LS_GLOBAL ls_u32* lit_lights) {
  const ls_vec3f color =
      px->primitive == LS_NO_HIT ? s->background : ls_shade_color(albedo[px->primitive], px->light_sum, s);
  rgb[3 * p + 0] = (ls_u8)ls_to_8bit(color.x);
  rgb[3 * p + 1] = (ls_u8)ls_to_8bit(color.y);
  rgb[3 * p + 2] = (ls_u8)ls_to_8bit(color.z);
  ids[p] = px->primitive;
  depth[p] = px->t;
  lit_lights[p] = px->lit_lights;
}

#endif
