// shaft_culling.cpp: the coarse hulls of the shaft hierarchy, relative to a voxel corner.
#include "shaft_culling.h"

#include "common/shaft_index.h"

namespace ls {
namespace {

// Prepared hull of two rectangles, each given as 4 corners.
ls_shaft_sat hull(const ls_vec3l first[4], const ls_vec3l second[4]) {
  ls_vec3l points[8];
  for (int i = 0; i < 4; ++i) {
    points[i] = first[i];
    points[4 + i] = second[i];
  }
  ls_shaft_sat s;
  ls_shaft_sat_init(points, &s);
  return s;
}

}  // namespace

ShaftCulling::ShaftCulling(int patches, int64_t voxel_units) : n_(patches), b_alive_(patches * patches) {
  const ls_vec3l origin = ls_v3l(0, 0, 0);
  const int nn = n_ * n_;
  for (int pair = 0; pair < LS_FACE_PAIRS; ++pair) {
    ls_i32 fa, fb;
    ls_face_pair_faces(pair, &fa, &fb);
    // A whole face is the single patch of a 1 x 1 split.
    ls_vec3l face_a[4], face_b[4];
    ls_patch_vertices(fa, 1, voxel_units, origin, face_a);
    ls_patch_vertices(fb, 1, voxel_units, origin, face_b);
    face_pair_.push_back(hull(face_a, face_b));
    for (int local = 0; local < nn; ++local) {
      ls_vec3l patch[4];
      ls_patch_vertices(fa * nn + local, n_, voxel_units, origin, patch);
      patch_to_face_.push_back(hull(patch, face_b));
    }
    for (int local = 0; local < nn; ++local) {
      ls_vec3l patch[4];
      ls_patch_vertices(fb * nn + local, n_, voxel_units, origin, patch);
      face_to_patch_.push_back(hull(face_a, patch));
    }
  }
}

}  // namespace ls
