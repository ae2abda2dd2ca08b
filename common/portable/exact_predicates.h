// exact_predicates.h: exact yes/no decisions on the integer lattice of grid space.
//
// Design (README.md, "Exactness in one paragraph"):
//   * Every vertex is snapped once, on the host, to an integer lattice point of
//     grid space (grid_scene.h). Voxel corners and patch corners are lattice points
//     too, because a voxel is `voxel_units` wide and voxel_units is a multiple of
//     the patch count N.
//   * All coordinates lie in [0, 2^20]. A difference of two of them is below 2^20
//     in magnitude, a cross product component below 2^41, and a dot product of a
//     cross product with a point below 3 * 2^61 < 2^63. So every decision below is
//     the sign of an int64 expression that cannot overflow: it is exact, and it
//     is the same on every device that has 64-bit integers (OpenCL `long`).
//   * "Intersects" means the closed sets share at least one point: a triangle
//     that only touches a voxel face, edge or corner belongs to the voxel.
//
// Proof sketch for the triangle-box test: two closed convex sets are disjoint
// iff a separating plane exists; for a triangle and a box its normal can be
// taken among the box axes, the triangle normal and the 9 cross products of box
// axes with triangle edges (Akenine-Moeller 2001). "Separated" is tested as
// strictly disjoint projection intervals. Axes that are zero (degenerate
// triangle, edge parallel to a box axis) separate nothing and are skipped; a
// degenerate triangle (segment or point) is still decided exactly because a
// segment's separating axes are among the remaining ones.
#ifndef LINESPACE_EXACT_PREDICATES_H
#define LINESPACE_EXACT_PREDICATES_H

#include "portable.h"

// Largest lattice coordinate for which the int64 bounds above hold.
#define LS_LATTICE_MAX_UNITS (1 << 20)

// Projection interval of the box [lo, hi] onto `axis`: the corner chosen per
// component by the sign of the axis gives the minimum, the opposite the maximum.
LS_FN void ls_box_interval(ls_vec3l lo, ls_vec3l hi, ls_vec3l axis, ls_i64* out_min, ls_i64* out_max) {
  ls_i64 mn = 0, mx = 0;
  mn += axis.x >= 0 ? axis.x * lo.x : axis.x * hi.x;
  mx += axis.x >= 0 ? axis.x * hi.x : axis.x * lo.x;
  mn += axis.y >= 0 ? axis.y * lo.y : axis.y * hi.y;
  mx += axis.y >= 0 ? axis.y * hi.y : axis.y * lo.y;
  mn += axis.z >= 0 ? axis.z * lo.z : axis.z * hi.z;
  mx += axis.z >= 0 ? axis.z * hi.z : axis.z * lo.z;
  *out_min = mn;
  *out_max = mx;
}

// True when the projections of the triangle and of the box onto `axis` are
// strictly disjoint, i.e. `axis` is the normal of a separating plane.
LS_FN int ls_axis_separates_triangle_box(ls_vec3l a, ls_vec3l b, ls_vec3l c, ls_vec3l lo, ls_vec3l hi,
                                         ls_vec3l axis) {
  if (ls_is_zerol(axis)) return 0;
  ls_i64 pa = ls_dotl(axis, a), pb = ls_dotl(axis, b), pc = ls_dotl(axis, c);
  ls_i64 tmin = pa < pb ? (pa < pc ? pa : pc) : (pb < pc ? pb : pc);
  ls_i64 tmax = pa > pb ? (pa > pc ? pa : pc) : (pb > pc ? pb : pc);
  ls_i64 bmin, bmax;
  ls_box_interval(lo, hi, axis, &bmin, &bmax);
  return tmax < bmin || tmin > bmax;
}

// Does the closed triangle (a, b, c) intersect the closed box [lo, hi]?
LS_FN int ls_triangle_overlaps_box(ls_vec3l a, ls_vec3l b, ls_vec3l c, ls_vec3l lo, ls_vec3l hi) {
  // Box axes: compare the triangle's bounding box with the box.
  for (int k = 0; k < 3; ++k) {
    ls_i64 pa = ls_compl(a, k), pb = ls_compl(b, k), pc = ls_compl(c, k);
    ls_i64 tmin = pa < pb ? (pa < pc ? pa : pc) : (pb < pc ? pb : pc);
    ls_i64 tmax = pa > pb ? (pa > pc ? pa : pc) : (pb > pc ? pb : pc);
    if (tmax < ls_compl(lo, k) || tmin > ls_compl(hi, k)) return 0;
  }
  // Triangle normal.
  ls_vec3l e0 = ls_subl(b, a), e1 = ls_subl(c, b), e2 = ls_subl(a, c);
  if (ls_axis_separates_triangle_box(a, b, c, lo, hi, ls_crossl(e0, ls_subl(c, a)))) return 0;
  // Cross products of each triangle edge with each box axis.
  ls_vec3l edges[3];
  edges[0] = e0;
  edges[1] = e1;
  edges[2] = e2;
  for (int i = 0; i < 3; ++i) {
    ls_vec3l e = edges[i];
    if (ls_axis_separates_triangle_box(a, b, c, lo, hi, ls_v3l(0, -e.z, e.y))) return 0;  // e x X
    if (ls_axis_separates_triangle_box(a, b, c, lo, hi, ls_v3l(e.z, 0, -e.x))) return 0;  // e x Y
    if (ls_axis_separates_triangle_box(a, b, c, lo, hi, ls_v3l(-e.y, e.x, 0))) return 0;  // e x Z
  }
  return 1;
}

#endif
