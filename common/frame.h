// frame.h: one rendered frame and the loop that renders it with a host tracer.
//
// For each pixel: trace the primary ray (closest hit), shade the hit with one
// shadow ray per light (shading.h), or take the background colour on a miss.
// Kept per pixel: the 8-bit colour, the primitive id of the primary hit
// (LS_NO_HIT for a miss), the hit distance, and which lights are visible.
#ifndef LINESPACE_FRAME_H
#define LINESPACE_FRAME_H

#include <cstdint>
#include <string>
#include <vector>

#include "common/grid_scene.h"
#include "common/portable/shading.h"
#include "common/tracer.h"

namespace ls {

struct Frame {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;           // 3 bytes per pixel, row-major from the top-left
  std::vector<uint32_t> ids;          // primitive id of the primary hit per pixel
  std::vector<float> depth;           // ray parameter of the primary hit (inf on a miss)
  std::vector<uint32_t> lit_lights;   // bit i set: light i reaches the hit point
  TraceCounters counters;             // primary and shadow rays together
  double render_ms = 0.0;
  // Device backends: the part of render_ms spent inside the kernels (the rest
  // moves rays and results); negative where nothing was timed apart (host).
  double kernel_ms = -1.0;
};

Frame render_frame(const GridScene& scene, const std::vector<ls_ray>& primary_rays, const Tracer& tracer);
// The same for an image of another size than the scene's (a preview): one ray per pixel of `size`.
Frame render_frame(const GridScene& scene, const std::vector<ls_ray>& primary_rays, const Tracer& tracer, ImageSize size);

// The shading surface at pixel p's hit in `frame` (it must have one), whose
// primary ray was `primary`: pixel.h's step 1 on the frame's id and depth.
ls_surface pixel_surface(const GridScene& scene, const ls_ray& primary, const Frame& frame, size_t p);

// The shadow ray toward light `light` of pixel p of `frame`, whose primary ray
// was `primary`: rebuilt from the pixel's hit by pixel.h's own steps (the
// surface of step 1, the light's ray of step 2), so that a check judges the
// very ray the renderer traced (when it casts shadows). False where the pixel
// has no hit or the light is behind its surface (no ray).
bool pixel_shadow_ray(const GridScene& scene, const ls_ray& primary, const Frame& frame, size_t p, size_t light,
                      ls_ray* shadow);

}  // namespace ls

#endif
