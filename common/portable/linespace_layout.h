// linespace_layout.h: the line space buffers (thesis §3.2.2, Fig. 9) and the
// lookup of a ray's shaft in a voxel (thesis §3.3.1), for every backend.
//
// A non-empty voxel v owns a line space of S = 15 N^4 shafts (shaft_index.h)
// when it holds at least the build's `min_candidates` candidates
// (ls_voxel_gets_line_space below; 1 = every non-empty voxel, the thesis' rule).
// A non-empty voxel below that keeps only its voxel list: offset_LS says
// LS_VOXEL_LIST and the tracer tests the whole list, exactly as the grid does.
//
//   voxel id v:          0        1        2        3   ...   (V voxels)
//                     +--------+--------+--------+--------+
//   offset_LS         |   0    |  NONE  |   S    |   2S   |   first entry of v's line space in
//                     +--------+--------+--------+--------+   lineSpaces (empty voxels: NONE)
//                         |                 |
//                         v                 v
//                     +---+---+---+- -+---+---+---+---+- -+
//   lineSpaces        | 0 | 2 | 2 |...| 0 | 1 | 4 | 4 |...|   per shaft: prefix sum of the
//                     +---+---+---+- -+---+---+---+---+- -+   candidate counts inside its line space
//                      shaft 0 1 2     shaft 0 1 2 3
//
//                     +--------+--------+--------+--------+--------+
//   offset_LSCandList |   0    |   n0   |   n0   | n0+n2  |  ...   |   V+1 entries: prefix sum of
//                     +--------+--------+--------+--------+--------+   the line spaces' list lengths
//                         |                 |
//                         v                 v
//                     +--+--+--+--+- - - - -+--+--+--+--+- - - - -+
//   lsCandList        |89|17|..|  |         | 3|12|40|..|         |   triangle indices, ascending
//                     +--+--+--+--+- - - - -+--+--+--+--+- - - - -+   within each shaft (unsorted)
//
// Shaft `s` of voxel v holds
//   lsCandList[offset_LSCandList[v] + lineSpaces[offset_LS[v] + s]] up to the start of
//   shaft s+1, or for the last shaft up to offset_LSCandList[v+1].
#ifndef LINESPACE_LINESPACE_LAYOUT_H
#define LINESPACE_LINESPACE_LAYOUT_H

#include "grid_layout.h"
#include "ray_triangle.h"
#include "shaft_index.h"

#define LS_NO_LINESPACE 0xFFFFFFFFu  // offset_LS of an empty voxel
#define LS_VOXEL_LIST 0xFFFFFFFEu    // offset_LS of a non-empty voxel left without a line space

// Does a voxel with `candidates` triangles get a line space, under a build
// that gives one to voxels of at least `min_candidates`?
LS_FN int ls_voxel_gets_line_space(ls_u32 candidates, ls_u32 min_candidates) {
  return candidates > 0u && candidates >= min_candidates;
}

// offset_LS of a voxel with `candidates` triangles whose line space, if it
// gets one, starts at lineSpaces entry `first_entry`.
LS_FN ls_u32 ls_voxel_offset_LS(ls_u32 candidates, ls_u32 min_candidates, ls_u32 first_entry) {
  if (ls_voxel_gets_line_space(candidates, min_candidates)) return first_entry;
  return candidates > 0u ? LS_VOXEL_LIST : LS_NO_LINESPACE;
}

// Range [*begin, *end) of shaft `shaft` of voxel v in lsCandList.
LS_FN void ls_shaft_range(LS_GLOBAL const ls_u32* offset_LS, LS_GLOBAL const ls_u32* lineSpaces,
                          LS_GLOBAL const ls_u32* offset_LSCandList, ls_u32 v, ls_i32 shaft, ls_i32 shaft_count,
                          ls_u32* begin, ls_u32* end) {
  ls_u32 base = offset_LS[v];
  ls_u32 list = offset_LSCandList[v];
  *begin = list + lineSpaces[base + (ls_u32)shaft];
  *end = shaft + 1 < shaft_count ? list + lineSpaces[base + (ls_u32)shaft + 1] : offset_LSCandList[v + 1];
}

// Relative float error margin of a point computed on a ray (lattice units per
// unit of |o| + |d t|). The entry and exit points below are o + d t with t from
// one subtraction and one division: relative error of t at most 2^-23, of each
// coordinate of the point at most 2^-23 |d t| + 2^-24 |d t| + 2^-24 |o + d t|,
// below 2^-22 (|o| + |d t|) with |o|, |d| the largest components. The margin
// takes 2^-19, a factor 8 more, which also covers the roundings of the border
// test itself (a subtraction and a product of exact integers).
#define LS_PATCH_MARGIN (1.0f / 524288.0f)

// Result of the shaft lookup for one ray in one voxel.
typedef struct {
  ls_i32 shaft;          // shaft id, or -1: use the voxel's whole list instead
  ls_i32 front_to_back;  // 1 when the ray walks the shaft from its front (patch a)
} ls_shaft_choice;

// Is lattice coordinate x (relative to the voxel corner, in [0, voxel_units])
// within `margin` of a patch border (including the voxel's edges)?
// x_in_patches is x / patch_width, computed once for this test and the patch.
LS_FN int ls_near_patch_border(float x, float x_in_patches, float patch_width, float margin) {
  float k = ls_floorf(x_in_patches + 0.5f);
  return ls_fabsf(x - k * patch_width) <= margin;
}

// Patch id of the point p (grid space) that lies on face `face` of the voxel
// with lower corner lo; *ambiguous is set when p lies within `margin` of a
// patch border, where rounding could have moved it to the neighbouring patch.
LS_FN ls_i32 ls_patch_of_point(ls_vec3f p, ls_i32 face, ls_vec3f lo, ls_i32 n, float voxel_units, float margin,
                               int* ambiguous) {
  ls_i32 axis = ls_face_axis(face);
  ls_i32 u = axis == 2 ? 0 : axis + 1, v = u == 2 ? 0 : u + 1;
  float patch_width = voxel_units / (float)n;
  // The face's two coordinates, indexed (the face, and so u and v, changes
  // from voxel to voxel: ls_comp would branch on it).
  const float pc[3] = {p.x, p.y, p.z}, lc[3] = {lo.x, lo.y, lo.z};
  float pu = pc[u] - lc[u], pv = pc[v] - lc[v];
  float qu = pu / patch_width, qv = pv / patch_width;
  if (ls_near_patch_border(pu, qu, patch_width, margin) | ls_near_patch_border(pv, qv, patch_width, margin))
    *ambiguous = 1;
  ls_i32 i = (ls_i32)ls_floorf(qu), j = (ls_i32)ls_floorf(qv);
  i = i < 0 ? 0 : (i > n - 1 ? n - 1 : i);
  j = j < 0 ? 0 : (j > n - 1 ? n - 1 : j);
  return ls_patch_id(face, i, j, n);
}

// The shaft the ray's line passes through in voxel (x, y, z): intersect the
// line (all t, so an origin inside the voxel extends backwards) with the voxel
// box, take the faces and patches of the entry and exit points, and the shaft
// between them. The choice is -1 (use the voxel's list) when it is not certain:
// an entry or exit point within the rounding margin of a patch border or voxel
// edge, or a line that misses or grazes the box.
//
// What a chosen shaft guarantees (docs/line_space.md): the exact
// segment of the ray's line inside the closed voxel lies in the closed shaft.
// The float entry point is within the bound of LS_PATCH_MARGIN of the exact
// point o + d t on the plane of the entry face, and lies farther than the
// margin from every patch border of that face, the voxel's edges included; so
// the exact point lies inside the same patch, hence inside the face, hence it
// is the exact entry point (had another axis decided the exact entry, the
// point would lie within the error bound of a voxel edge). The same holds for
// the exit point, and the segment between two points of the closed patches
// lies in their convex hull, the shaft. Membership in a shaft is exact, so
// every triangle whose closed geometry meets that segment is a candidate of
// the shaft. Not guaranteed: that the float triangle test reports nothing
// else; near a triangle's edge it can report a triangle the exact segment
// misses, which the grid (testing the voxel's whole list) then finds and the
// shaft may not hold.
//
// The entry and exit faces always differ: on the same axis the entry is the
// face the ray comes through and the exit the opposite one, so no check for a
// line entering and leaving through one face is needed.
//
// t_near[k] and t_far[k] are where the line crosses the voxel's two slab faces
// along axis k, nearer first (the 3D-DDA has them: dda.h); axes with a zero
// direction component are skipped.
LS_FN ls_shaft_choice ls_choose_shaft_between(ls_grid g, ls_ray ray, ls_i32 x, ls_i32 y, ls_i32 z,
                                              const float* t_near, const float* t_far) {
  ls_shaft_choice choice;
  choice.shaft = -1;
  choice.front_to_back = 1;
  float unit = (float)g.voxel_units;
  ls_vec3f lo = ls_v3f((float)x * unit, (float)y * unit, (float)z * unit);

  // Entry and exit parameter of the line, and the axis that decides each.
  float t_in = -LS_FLOAT_INF, t_out = LS_FLOAT_INF;
  int axis_in = -1, axis_out = -1;
  for (int k = 0; k < 3; ++k) {
    if (ls_comp(ray.d, k) == 0.0f) continue;
    if (t_near[k] > t_in) {
      t_in = t_near[k];
      axis_in = k;
    }
    if (t_far[k] < t_out) {
      t_out = t_far[k];
      axis_out = k;
    }
  }
  if (axis_in < 0 || !(t_in < t_out)) return choice;
  const float d[3] = {ray.d.x, ray.d.y, ray.d.z};
  ls_i32 face_in = 2 * axis_in + (d[axis_in] > 0.0f ? 0 : 1);
  ls_i32 face_out = 2 * axis_out + (d[axis_out] > 0.0f ? 1 : 0);

  // Entry and exit patches, each with its rounding margin.
  float o_max = ls_fabsf(ray.o.x);
  o_max = ls_fabsf(ray.o.y) > o_max ? ls_fabsf(ray.o.y) : o_max;
  o_max = ls_fabsf(ray.o.z) > o_max ? ls_fabsf(ray.o.z) : o_max;
  float d_max = ls_fabsf(ray.d.x);
  d_max = ls_fabsf(ray.d.y) > d_max ? ls_fabsf(ray.d.y) : d_max;
  d_max = ls_fabsf(ray.d.z) > d_max ? ls_fabsf(ray.d.z) : d_max;
  int ambiguous = 0;
  float margin_in = LS_PATCH_MARGIN * (o_max + d_max * ls_fabsf(t_in));
  float margin_out = LS_PATCH_MARGIN * (o_max + d_max * ls_fabsf(t_out));
  ls_vec3f p_in = ls_add(ray.o, ls_scale(ray.d, t_in));
  ls_vec3f p_out = ls_add(ray.o, ls_scale(ray.d, t_out));
  ls_i32 patch_in = ls_patch_of_point(p_in, face_in, lo, g.patches, unit, margin_in, &ambiguous);
  ls_i32 patch_out = ls_patch_of_point(p_out, face_out, lo, g.patches, unit, margin_out, &ambiguous);
  if (ambiguous) return choice;
  choice.shaft = ls_shaft_id(patch_in, patch_out, g.patches, &choice.front_to_back);
  return choice;
}

#endif
