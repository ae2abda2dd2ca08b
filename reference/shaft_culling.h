// shaft_culling.h: exact hierarchical rejection of shafts a triangle cannot meet.
//
// The shafts of a voxel nest: the shaft between patches A and B lies inside
// conv(A u F_b) and inside conv(F_a u B), with F_a, F_b the whole faces of A
// and B, and those lie inside conv(F_a u F_b). A triangle that misses a coarse
// hull misses every shaft inside it. The coarse hulls are tested with the exact
// int64 separating-axis test (shaft_predicates.h), so a rejection is a proof,
// never an approximation: the set of shafts left for the exact clipping is a
// superset of the shafts the triangle meets, and the build's result is the same
// as clipping every shaft.
#ifndef LINESPACE_REFERENCE_SHAFT_CULLING_H
#define LINESPACE_REFERENCE_SHAFT_CULLING_H

#include <cstdint>
#include <vector>

#include "common/shaft_index.h"
#include "common/shaft_predicates.h"

namespace ls {

class ShaftCulling {
 public:
  ShaftCulling(int patches, int64_t voxel_units);

  // Call visit(shaft) for every shaft of the voxel that the triangle (relative
  // to the voxel's lower corner) may meet, in ascending shaft id.
  template <class Visit>
  void for_each_candidate_shaft(ls_vec3l a, ls_vec3l b, ls_vec3l c, Visit visit) const {
    ls_tri_sat t;
    ls_tri_sat_init(a, b, c, &t);
    const int nn = n_ * n_;
    for (int pair = 0; pair < LS_FACE_PAIRS; ++pair) {
      if (!ls_triangle_overlaps_shaft_pre(&t, &face_pair_[pair])) continue;
      // Which patches of face b survive against the whole face a.
      for (int lb = 0; lb < nn; ++lb) b_alive_[lb] = ls_triangle_overlaps_shaft_pre(&t, &face_to_patch_[pair * nn + lb]);
      for (int la = 0; la < nn; ++la) {
        if (!ls_triangle_overlaps_shaft_pre(&t, &patch_to_face_[pair * nn + la])) continue;
        for (int lb = 0; lb < nn; ++lb)
          if (b_alive_[lb]) visit(pair * nn * nn + la * nn + lb);
      }
    }
  }

 private:
  int n_;
  std::vector<ls_shaft_sat> face_pair_;      // conv(F_a u F_b), per face pair
  std::vector<ls_shaft_sat> patch_to_face_;  // conv(A u F_b), per (pair, patch a)
  std::vector<ls_shaft_sat> face_to_patch_;  // conv(F_a u B), per (pair, patch b)
  mutable std::vector<char> b_alive_;
};

}  // namespace ls

#endif
