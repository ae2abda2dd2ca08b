#pragma OPENCL FP_CONTRACT OFF
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
// trace.cl: thesis §3.3.1 and §3.3.2, tracing the voxel grid and the line
// space, one work-item per pixel (or per ray). Everything a work-item computes
// is a common/ portable function that the host runs too, with the same float
// operations in the same order:
//   * the pixel (render_pixels): common/portable/pixel.h's steps, as common/frame.cpp
//     runs them on the host (primary ray, one shadow ray per light facing the
//     surface, 8-bit output);
//   * the walk of each ray: common/portable/trace_walk.h, as the reference tracers
//     (reference/trace_grid.cpp, trace_linespace.cpp) call it: the grid, the
//     line space in either layout, and the trace methods of
//     common/portable/trace_methods.h on the sorted lists (with the DDA of dda.h, the
//     shaft choice of linespace_layout.h and the watertight ray-triangle test
//     of ray_triangle.h, whose double fallback needs cl_khr_fp64).
//   * the primary rays: common/portable/pinhole.h's ls_pinhole_ray, from the camera
//     the host hands over (camera_rays.cpp runs the same function), or the
//     rays of a frame the host made otherwise (the tests' random rays).
//
// The structure walked (ls_structure: the grid, the line space, its layout,
// sort and trace method) comes as the kernel arguments of trace_arguments.h's
// table, which gpu/opencl_tracer.cpp sets from the same table. The other
// buffers: rays 8 floats each (o, d, tmin, tmax, as ls_ray); camera one
// ls_pinhole; bad_pixel one uint (the least pixel whose camera ray cannot be
// traced, UINT_MAX while there is none); albedo one ls_vec3f per triangle;
// lights ls_light each (grid-space position, colour); counters 4 per
// work-item (ls_counts).
#include "pinhole.h"
#include "pixel.h"
#include "trace_arguments.h"
#include "trace_walk.h"

// The structure's kernel parameters, in the table's order (each with a
// trailing comma: the kernel's own parameters follow).
#define LS_PARAMETER_SCALAR(name, field) int name,
#define LS_PARAMETER_BUFFER(type, name) __global const type* name,
#define LS_STRUCTURE_PARAMETERS LS_TRACE_STRUCTURE(LS_PARAMETER_SCALAR, LS_PARAMETER_BUFFER)

// Fills the kernel's ls_structure, named S, from those parameters.
#define LS_FILL_SCALAR(name, field) S.field = name;
#define LS_FILL_BUFFER(type, name) S.name = name;
#define LS_FILL_STRUCTURE_S LS_TRACE_STRUCTURE(LS_FILL_SCALAR, LS_FILL_BUFFER)

ls_ray ls_load_ray(__global const float* r) {
  ls_ray ray;
  ray.o = ls_v3f(r[0], r[1], r[2]);
  ray.d = ls_v3f(r[3], r[4], r[5]);
  ray.tmin = r[6];
  ray.tmax = r[7];
  return ray;
}

void ls_store_ray(__global float* r, ls_ray ray) {
  r[0] = ray.o.x, r[1] = ray.o.y, r[2] = ray.o.z;
  r[3] = ray.d.x, r[4] = ray.d.y, r[5] = ray.d.z;
  r[6] = ray.tmin, r[7] = ray.tmax;
}

// Pixel p's primary ray into *ray: rays[p] when the frame came as rays, else
// the camera's ray. Returns 0 for a camera ray that cannot be traced, and
// keeps the least such pixel in *bad_pixel (the host refuses the frame).
int ls_primary_ray(uint p, __global const float* rays, __constant ls_pinhole* camera, __global uint* bad_pixel,
                   ls_ray* ray) {
  if (rays) {
    *ray = ls_load_ray(rays + 8 * (size_t)p);
    return 1;
  }
  *ray = ls_pinhole_ray(camera, (int)(p % (uint)camera->width), (int)(p / (uint)camera->width));
  if (ls_camera_ray_ok(*ray)) return 1;
  atomic_min(bad_pixel, p);
  return 0;
}

// Counters at zero, before a work-item traces.
ls_counts ls_no_counts(void) {
  ls_counts c;
  c.rays = c.triangle_tests = c.shaft_lookups = c.shaft_fallbacks = 0;
  return c;
}

// Work-item i's counters, 4 per work-item.
void ls_store_counts(__global uint* counters, uint i, ls_counts c) {
  counters[4 * (size_t)i + 0] = c.rays;
  counters[4 * (size_t)i + 1] = c.triangle_tests;
  counters[4 * (size_t)i + 2] = c.shaft_lookups;
  counters[4 * (size_t)i + 3] = c.shaft_fallbacks;
}

// Adds work-item i's counters to *c.
void ls_add_counts(ls_counts* c, __global const uint* counters, uint i) {
  c->rays += counters[4 * (size_t)i + 0];
  c->triangle_tests += counters[4 * (size_t)i + 1];
  c->shaft_lookups += counters[4 * (size_t)i + 2];
  c->shaft_fallbacks += counters[4 * (size_t)i + 3];
}

// One pixel of the frame: common/portable/pixel.h's steps, as common/frame.cpp's
// render_frame runs them.
__kernel void render_pixels(LS_STRUCTURE_PARAMETERS uint pixel_count, __global const float* rays,
                            __constant ls_pinhole* camera, __global uint* bad_pixel, __global const ls_vec3f* albedo,
                            __global const ls_light* lights, uint light_count, __constant ls_shading* shading, __global uchar* rgb, __global uint* ids,
                            __global float* depth, __global uint* lit_lights, __global uint* counters) {
  const uint p = (uint)get_global_id(0);
  if (p >= pixel_count) return;
  ls_structure S;
  LS_FILL_STRUCTURE_S
  ls_counts c = ls_no_counts();

  // 1. The primary ray's closest hit.
  ls_ray ray;
  if (!ls_primary_ray(p, rays, camera, bad_pixel, &ray)) return;
  const ls_hit hit = ls_trace_closest(&S, ray, &c);
  ls_pixel px;
  ls_pixel_begin(&px, ray, hit.t, hit.primitive, S.triangles, shading);
  // 2. One shadow ray per light that faces the surface.
  ls_ray shadow;
  while (ls_pixel_next_shadow_ray(&px, lights, light_count, shading, &shadow))
    ls_pixel_shadow_answer(&px, ls_trace_occluded(&S, shadow, &c));
  // 3. Colour, id, depth and lit mask.
  ls_pixel_write(&px, p, albedo, shading, rgb, ids, depth, lit_lights);
  ls_store_counts(counters, p, c);
}

// The same pixels as a wavefront (OpenClTracer's OpenClPasses::wavefront).
// render_pixels runs all of a pixel's steps in one work-item; the wavefront
// runs each step over the whole frame before the next, so that the work-items
// of a launch do the same kind of work (on a GPU, fewer idle lanes in a warp
// that mixes misses, hits and shadow rays), and traces the shadow rays as a
// list of their own:
//   1. primary_pass (a work-item per pixel): step 1, the closest hit and
//      ls_pixel_begin; the pixel's state is kept in `pixels`, and
//      shadow_start[p] = how many shadow rays step 2 will hand out;
//   2. the host's exclusive prefix sum of shadow_start (prefix_sum.cl): each
//      pixel's first slot in a compact list of the frame's shadow rays, in
//      pixel order and, within a pixel, light order, whatever the schedule;
//   3. shadow_rays_pass (a work-item per pixel): step 2's rays, into the list;
//   4. trace_rays below with occluded == 1 (a work-item per shadow ray);
//   5. shade_pass (a work-item per pixel): step 2 once more, each ray now
//      answered from the list in the same light order, then step 3.
// So every pixel runs pixel.h's steps on the same values in the same order
// as in render_pixels, and the frame is the same to the bit. A pixel's
// counters are its primary ray's (primary_pass) plus its shadow rays'
// (shade_pass adds them from the list).

__kernel void primary_pass(LS_STRUCTURE_PARAMETERS uint pixel_count, __global const float* rays,
                           __constant ls_pinhole* camera, __global uint* bad_pixel, __global const ls_light* lights,
                           uint light_count, __constant ls_shading* shading, __global ls_pixel* pixels,
                           __global uint* shadow_start, __global uint* counters) {
  const uint p = (uint)get_global_id(0);
  if (p >= pixel_count) return;
  ls_structure S;
  LS_FILL_STRUCTURE_S
  ls_counts c = ls_no_counts();
  ls_pixel px;
  ls_ray ray;
  if (ls_primary_ray(p, rays, camera, bad_pixel, &ray)) {
    const ls_hit hit = ls_trace_closest(&S, ray, &c);
    ls_pixel_begin(&px, ray, hit.t, hit.primitive, S.triangles, shading);
  } else {
    ls_pixel_begin(&px, ray, LS_FLOAT_INF, LS_NO_HIT, S.triangles, shading);  // the host refuses the frame
  }
  pixels[p] = px;
  // Step 2 on the local copy (pixels[p] keeps the state of step 1), every ray
  // answered "blocked": how many rays it hands out.
  uint count = 0;
  ls_ray shadow;
  while (ls_pixel_next_shadow_ray(&px, lights, light_count, shading, &shadow)) {
    ls_pixel_shadow_answer(&px, 1);
    ++count;
  }
  shadow_start[p] = count;
  ls_store_counts(counters, p, c);
}

__kernel void shadow_rays_pass(uint pixel_count, __global const ls_light* lights, uint light_count,
                               __constant ls_shading* shading, __global const ls_pixel* pixels,
                               __global const uint* shadow_start, __global float* shadow_rays) {
  const uint p = (uint)get_global_id(0);
  if (p >= pixel_count) return;
  ls_pixel px = pixels[p];
  uint slot = shadow_start[p];
  ls_ray shadow;
  while (ls_pixel_next_shadow_ray(&px, lights, light_count, shading, &shadow)) {
    ls_store_ray(shadow_rays + 8 * (size_t)slot++, shadow);
    ls_pixel_shadow_answer(&px, 1);
  }
}

__kernel void shade_pass(uint pixel_count, __global const ls_vec3f* albedo, __global const ls_light* lights,
                         uint light_count, __constant ls_shading* shading, __global const ls_pixel* pixels,
                         __global const uint* shadow_start, __global const uint* blocked,
                         __global const uint* shadow_counters, __global uchar* rgb, __global uint* ids,
                         __global float* depth, __global uint* lit_lights, __global uint* counters) {
  const uint p = (uint)get_global_id(0);
  if (p >= pixel_count) return;
  ls_counts c = ls_no_counts();
  ls_add_counts(&c, counters, p);
  ls_pixel px = pixels[p];
  uint slot = shadow_start[p];
  ls_ray shadow;
  while (ls_pixel_next_shadow_ray(&px, lights, light_count, shading, &shadow)) {
    ls_pixel_shadow_answer(&px, blocked[slot] != 0);
    ls_add_counts(&c, shadow_counters, slot++);
  }
  ls_pixel_write(&px, p, albedo, shading, rgb, ids, depth, lit_lights);
  ls_store_counts(counters, p, c);
}

// The frame's counters summed on the device: the host needs only the sums, so
// 32 bytes per work-group come back instead of 16 per pixel. Work-item i of
// the launch adds items i, i + (its size), ...; a work-group (of a power of
// two work-items) adds up its work-items' sums in `sums` and writes them to
// partial[4 * group ..]; the host adds the groups'. Integer sums: the same in
// any order.
__kernel void sum_counters(uint count, __global const uint* counters, __global ulong* partial, __local ulong* sums) {
  const uint lid = (uint)get_local_id(0), size = (uint)get_local_size(0);
  ulong s[4] = {0, 0, 0, 0};
  for (size_t i = get_global_id(0); i < count; i += get_global_size(0))
    for (int k = 0; k < 4; ++k) s[k] += counters[4 * i + k];
  for (int k = 0; k < 4; ++k) sums[4 * lid + k] = s[k];
  barrier(CLK_LOCAL_MEM_FENCE);
  for (uint apart = size / 2; apart > 0; apart /= 2) {
    if (lid < apart)
      for (int k = 0; k < 4; ++k) sums[4 * lid + k] += sums[4 * (lid + apart) + k];
    barrier(CLK_LOCAL_MEM_FENCE);
  }
  if (lid == 0)
    for (int k = 0; k < 4; ++k) partial[4 * get_group_id(0) + k] = sums[k];
}

// Single rays (the Tracer interface, and the wavefront's shadow rays):
// occluded == 0 the closest hit (t and primitive), occluded == 1 whether
// anything blocks the ray (primitive 1 or 0).
__kernel void trace_rays(LS_STRUCTURE_PARAMETERS uint ray_count, __global const float* rays, int occluded,
                         __global float* t_out, __global uint* primitive_out, __global uint* counters) {
  const uint r = (uint)get_global_id(0);
  if (r >= ray_count) return;
  ls_structure S;
  LS_FILL_STRUCTURE_S
  ls_counts c = ls_no_counts();
  const ls_ray ray = ls_load_ray(rays + 8 * (size_t)r);
  if (occluded) {
    primitive_out[r] = (uint)ls_trace_occluded(&S, ray, &c);
    t_out[r] = 0.0f;
  } else {
    const ls_hit hit = ls_trace_closest(&S, ray, &c);
    primitive_out[r] = hit.primitive;
    t_out[r] = hit.t;
  }
  ls_store_counts(counters, r, c);
}

// The camera rays alone, for the tests that compare them with the host's
// (row-major, 8 floats each; a ray that cannot be traced is reported in
// *bad_pixel as render_pixels does).
__kernel void camera_rays(uint pixel_count, __constant ls_pinhole* camera, __global uint* bad_pixel,
                          __global float* rays) {
  const uint p = (uint)get_global_id(0);
  if (p >= pixel_count) return;
  ls_ray ray;
  ls_primary_ray(p, 0, camera, bad_pixel, &ray);
  ls_store_ray(rays + 8 * (size_t)p, ray);
}

// Layout check: the host uploads ls_shading, ls_light, ls_vec3f and
// ls_pinhole as bytes and ls_ray as 8 floats, and sizes the wavefront's
// buffer of ls_pixel.
__kernel void layout_sizes(__global uint* out) {
  out[0] = (uint)sizeof(ls_shading);
  out[1] = (uint)sizeof(ls_ray);
  out[2] = (uint)sizeof(ls_light);
  out[3] = (uint)sizeof(ls_vec3f);
  out[4] = (uint)sizeof(ls_pinhole);
  out[5] = (uint)sizeof(ls_pixel);
}
