#pragma OPENCL FP_CONTRACT OFF
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
// trace.cl: thesis §3.3.1 and §3.3.2, tracing the voxel grid and the line
// space, one work-item per pixel (or per ray); mirrors common/frame.cpp
// (primary ray, shading, one shadow ray per light facing the surface, 8-bit
// output). The walk of each ray is common/trace_walk.h, the same functions
// the reference tracers (reference/trace_grid.cpp, trace_linespace.cpp)
// call: the grid, the line space in either layout, and the trace methods of
// common/trace_methods.h on the sorted lists.
// Everything a pixel computes is a common/ portable function, called in the
// same order with the same float operations as on the host: the walk
// (trace_walk.h, with the DDA of dda.h, the shaft choice of
// linespace_layout.h and the watertight ray-triangle test of ray_triangle.h,
// whose double fallback needs cl_khr_fp64) and shading (shading.h). The
// primary rays are made on the host (common/camera_rays.cpp) and uploaded.
//
// Buffers: rays 8 floats each (o, d, tmin, tmax, as ls_ray); triangles 9
// floats each (grid space); albedo 3 floats per triangle; lights 6 floats each
// (grid-space position, colour). `structure` is 0 for the grid, 1 for the line
// space (whose buffers the grid ignores). For the line space, lsCandList is
// the unsorted list when `sorted` is 0, else the sorted list (SortedLineSpace,
// reference/sort_candidates.h), and lsCandListBack the projection sort's back
// list when `has_back` is 1. method, k, min_candidates, plane: ls_trace_method.
// `layout` LS_LAYOUT_COMPACT (common/compact_layout.h): offset_LS and lsCompact
// hold the compact records of the lists the method reads (sorted when `sorted`
// is 1), offset_LSBack and lsCompactBack the projection sort's back lists
// (has_back); lineSpaces, offset_LSCandList, lsCandList and lsCandListBack are
// then unused.
#include "shading.h"
#include "trace_walk.h"

ls_ray ls_load_ray(__global const float* r) {
  ls_ray ray;
  ray.o = ls_v3f(r[0], r[1], r[2]);
  ray.d = ls_v3f(r[3], r[4], r[5]);
  ray.tmin = r[6];
  ray.tmax = r[7];
  return ray;
}

#define LS_STRUCTURE_ARGS                                                                                    \
  int rx, int ry, int rz, int voxel_units, int patches, int structure,                                       \
      __global const uint *offset_VoxelCandList, __global const uint *voxelCandList,                         \
      __global const uint *offset_LS, __global const uint *lineSpaces, __global const uint *offset_LSCandList, \
      __global const uint *lsCandList, int shafts, __global const float *triangles, int sorted,                \
      __global const uint *lsCandListBack, int has_back, int method, int method_k, int min_candidates, int plane, \
      int layout, __global const uchar *lsCompact, __global const uint *offset_LSBack,                         \
      __global const uchar *lsCompactBack

ls_structure ls_make_structure(int rx, int ry, int rz, int voxel_units, int patches, int structure,
                               __global const uint* offset_VoxelCandList, __global const uint* voxelCandList,
                               __global const uint* offset_LS, __global const uint* lineSpaces,
                               __global const uint* offset_LSCandList, __global const uint* lsCandList, int shafts,
                               __global const float* triangles, int sorted, __global const uint* lsCandListBack,
                               int has_back, int method, int method_k, int min_candidates, int plane, int layout,
                               __global const uchar* lsCompact, __global const uint* offset_LSBack,
                               __global const uchar* lsCompactBack) {
  ls_structure S;
  S.g.res[0] = rx;
  S.g.res[1] = ry;
  S.g.res[2] = rz;
  S.g.voxel_units = voxel_units;
  S.g.patches = patches;
  S.structure = structure;
  S.offset_VoxelCandList = offset_VoxelCandList;
  S.voxelCandList = voxelCandList;
  S.offset_LS = offset_LS;
  S.lineSpaces = lineSpaces;
  S.offset_LSCandList = offset_LSCandList;
  S.lsCandList = lsCandList;
  S.shafts = shafts;
  S.triangles = triangles;
  S.sorted = sorted;
  S.lsCandListBack = lsCandListBack;
  S.has_back = has_back;
  S.method.method = method;
  S.method.k = method_k;
  S.method.min_candidates = min_candidates;
  S.method.plane = plane;
  S.layout = layout;
  S.lsCompact = lsCompact;
  S.offset_LSBack = offset_LSBack;
  S.lsCompactBack = lsCompactBack;
  return S;
}

#define LS_MAKE_STRUCTURE()                                                                                    \
  ls_make_structure(rx, ry, rz, voxel_units, patches, structure, offset_VoxelCandList, voxelCandList, offset_LS, \
                    lineSpaces, offset_LSCandList, lsCandList, shafts, triangles, sorted, lsCandListBack, has_back,  \
                    method, method_k, min_candidates, plane, layout, lsCompact, offset_LSBack, lsCompactBack)

// One pixel of the frame (common/frame.cpp: render_frame's loop body).
__kernel void render_pixels(LS_STRUCTURE_ARGS, uint pixel_count, __global const float* rays,
                            __global const float* albedo, __global const float* lights, uint light_count,
                            __constant ls_shading* shading, __global uchar* rgb, __global uint* ids,
                            __global float* depth, __global uint* lit_lights, __global uint* counters) {
  const uint p = (uint)get_global_id(0);
  if (p >= pixel_count) return;
  const ls_structure S = LS_MAKE_STRUCTURE();
  ls_counts c;
  c.rays = c.triangle_tests = c.shaft_lookups = c.shaft_fallbacks = 0;

  // Trace the primary ray.
  const ls_ray ray = ls_load_ray(rays + 8 * (size_t)p);
  const ls_hit hit = ls_trace_closest(&S, ray, &c);
  ls_vec3f color = shading->background;
  uint id = LS_NO_HIT, lit = 0;
  float t_hit = LS_FLOAT_INF;
  if (hit.primitive != LS_NO_HIT) {
    // Shade: one shadow ray per light that faces the surface.
    __global const float* v = triangles + 9 * (size_t)hit.primitive;
    const ls_surface surface =
        ls_surface_at(ls_load_vec3f(v), ls_load_vec3f(v + 3), ls_load_vec3f(v + 6), ray.o, ray.d, hit.t, shading);
    ls_vec3f light_sum = ls_v3f(0, 0, 0);
    for (uint i = 0; i < light_count; ++i) {
      ls_light light;
      light.position = ls_load_vec3f(lights + 6 * i);
      light.color = ls_load_vec3f(lights + 6 * i + 3);
      ls_ray shadow;
      const float factor = ls_light_factor(surface, light, shading, &shadow);
      if (factor == 0.0f) continue;
      if (shading->cast_shadows && ls_trace_occluded(&S, shadow, &c)) continue;
      lit |= 1u << i;
      light_sum = ls_add(light_sum, ls_scale(light.color, factor));
    }
    color = ls_shade_color(ls_load_vec3f(albedo + 3 * (size_t)hit.primitive), light_sum, shading);
    id = hit.primitive;
    t_hit = hit.t;
  }
  rgb[3 * (size_t)p + 0] = (uchar)ls_to_8bit(color.x);
  rgb[3 * (size_t)p + 1] = (uchar)ls_to_8bit(color.y);
  rgb[3 * (size_t)p + 2] = (uchar)ls_to_8bit(color.z);
  ids[p] = id;
  depth[p] = t_hit;
  lit_lights[p] = lit;
  counters[4 * (size_t)p + 0] = c.rays;
  counters[4 * (size_t)p + 1] = c.triangle_tests;
  counters[4 * (size_t)p + 2] = c.shaft_lookups;
  counters[4 * (size_t)p + 3] = c.shaft_fallbacks;
}

// Single rays (the Tracer interface): occluded == 0 the closest hit (t and
// primitive), occluded == 1 whether anything blocks the ray (primitive 1 or 0).
__kernel void trace_rays(LS_STRUCTURE_ARGS, uint ray_count, __global const float* rays, int occluded,
                         __global float* t_out, __global uint* primitive_out, __global uint* counters) {
  const uint r = (uint)get_global_id(0);
  if (r >= ray_count) return;
  const ls_structure S = LS_MAKE_STRUCTURE();
  ls_counts c;
  c.rays = c.triangle_tests = c.shaft_lookups = c.shaft_fallbacks = 0;
  const ls_ray ray = ls_load_ray(rays + 8 * (size_t)r);
  if (occluded) {
    primitive_out[r] = (uint)ls_trace_occluded(&S, ray, &c);
    t_out[r] = 0.0f;
  } else {
    const ls_hit hit = ls_trace_closest(&S, ray, &c);
    primitive_out[r] = hit.primitive;
    t_out[r] = hit.t;
  }
  counters[4 * (size_t)r + 0] = c.rays;
  counters[4 * (size_t)r + 1] = c.triangle_tests;
  counters[4 * (size_t)r + 2] = c.shaft_lookups;
  counters[4 * (size_t)r + 3] = c.shaft_fallbacks;
}

// Layout check: the host uploads ls_shading as bytes and ls_ray as 8 floats.
__kernel void layout_sizes(__global uint* out) {
  out[0] = (uint)sizeof(ls_shading);
  out[1] = (uint)sizeof(ls_ray);
}
