// shaft_clipping.h: the reference formulation of triangle-vs-shaft membership
// (thesis §3.2.2): clip the triangle against the shaft's bounding planes with a
// 3D Sutherland-Hodgman pass, using CGAL's Exact_predicates_exact_constructions_kernel;
// the triangle belongs to the shaft when anything remains (a polygon, a segment
// or a single point).
//
// WHY THE RESULT IS EXACT. The inputs are lattice integers (|x| <= 2^20), exact
// in double and so exact as CGAL points; the shaft's planes are built from such
// points, so their coefficients are exact. With the exact kernel every
// intersection point of a polygon edge with a plane is an exact rational point
// and every side test is an exact sign. One Sutherland-Hodgman step therefore
// computes exactly the vertex cycle of (convex polygon) ∩ (closed half-space):
// the vertices that lie on the kept side or on the plane, plus the exact point
// where an edge goes strictly from one side to the other. This holds for
// degenerate "polygons" too (a segment listed as a back-and-forth cycle, a point,
// repeated vertices): the kept points and crossing points span exactly the
// part of the convex hull in the half-space. The shaft is the intersection of
// the closed half-spaces of its facet planes (the support planes through 3 of
// its 8 corners), so after all planes the list is empty iff the closed triangle
// and the closed shaft are disjoint. Points ON a plane are kept: touching counts.
//
// CGAL stays out of this header; the implementation is shaft_clipping.cpp.
#ifndef LINESPACE_REFERENCE_SHAFT_CLIPPING_H
#define LINESPACE_REFERENCE_SHAFT_CLIPPING_H

#include <cstdint>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include "common/portable/portable.h"
#include "common/portable/shaft_index.h"
#include "common/portable/shaft_predicates.h"

namespace ls {

// Full clipping, nothing precomputed, no shortcuts: the planes are found with
// CGAL predicates and the triangle is clipped by every one of them. Slow; the
// definition the fast paths are checked against. Points in any frame with
// |coordinates| <= 2^20 (exact in double).
bool triangle_intersects_shaft_clipped(ls_vec3l a, ls_vec3l b, ls_vec3l c, const ls_vec3l shaft[8]);

// Counters of the decision paths taken (for tuning and tests).
struct ShaftClipStats {
  uint64_t pairs = 0;           // pairs decided one by one (intersects*)
  uint64_t hull_skips = 0;      // pairs skipped by intersecting_shafts_relative's block culls
  uint64_t block_tests = 0;     // block hulls tested by intersecting_shafts_relative
  uint64_t block_accepts = 0;   // pairs accepted there as part of a whole block
  uint64_t line_accepts = 0;    // open pairs proven hits by their line (between two hits)
  uint64_t line_rejects = 0;    // open pairs proven misses by their line (beyond a hit and a miss)
  uint64_t bbox_rejects = 0;    // bounding boxes disjoint
  uint64_t plane_rejects = 0;   // all 3 vertices strictly outside one plane
  uint64_t vertex_accepts = 0;  // a vertex inside every plane
  uint64_t edge_accepts = 0;    // a triangle edge meets the shaft (exact 1D clipping)
  uint64_t triangle_plane_rejects = 0;  // all shaft corners strictly on one side of the triangle's plane
  uint64_t shaft_segment_accepts = 0;   // a segment between shaft corners crosses the triangle
  uint64_t slice_rejects = 0;   // the triangle's plane cuts the shaft, a triangle edge separates the slice
  uint64_t slice_accepts = 0;   // ... and none does
  uint64_t edge_axis_rejects = 0;       // an axis (triangle edge) x (shaft edge) separates
  uint64_t clipped = 0;         // CGAL clipping ran (against the cutting planes only)
  uint64_t clipped_hits = 0;    // ... and something remained
  uint64_t opposite_directions = 0;  // directions of opposite face pairs prepared (opposite_shafts.h)
  uint64_t opposite_rows = 0;        // ... and their rows decided
};

// All 15 N^4 shafts of a voxel, planes precomputed once relative to the voxel's
// lower corner (the shafts of every voxel are the same up to translation; the
// triangle is translated instead, exactly, by subtracting voxel_lo).
//
// intersects() equals triangle_intersects_shaft_clipped() on the same points
// always; it decides with exact integer shortcuts first and runs CGAL
// constructions only for the planes that actually cut the triangle:
//   * bounding boxes disjoint -> no;
//   * all 3 vertices strictly outside one plane -> no;
//   * planes with all 3 vertices inside (or on) are skipped: clipping by them
//     is the identity, since the clipped polygon stays inside the triangle;
//   * a vertex inside (or on) every plane -> yes (it is a common point); this
//     covers "exactly one plane cuts the triangle": a vertex on that plane's
//     kept side exists and is inside every other plane;
//   * all 8 shaft corners strictly on one side of the triangle's plane -> no;
//   * corners strictly on both sides (the plane cuts the shaft's interior,
//     nearly every pair left): the slice test decides, yes or no
//     (ls_triangle_edge_separates_slice, common/portable/shaft_predicates.h:
//     with no facet separating, the triangle and the slice polygon are
//     disjoint iff a triangle edge has every point where the plane meets a
//     shaft edge strictly beyond it; int64, exact);
//   * left: a degenerate triangle, or a plane that touches the shaft without
//     cutting it:
//     * a triangle edge meets the shaft -> yes: the edge is clipped in 1D, exact
//       (ls_segment_meets_planes: the crossing parameters dp / (dp - dq) are
//       compared as fractions by exact 128-bit products);
//     * an axis (triangle edge) x (shaft edge) strictly separates the two -> no
//       (ls_edge_axes_separate, common/portable/shaft_predicates.h: int64,
//       exact; on the teapot it once decided all of the 5.5 million pairs that
//       went to CGAL, every one of them a miss);
//     * a segment between two shaft corners crosses the closed triangle -> yes;
//     * otherwise CGAL clips the triangle by the cutting planes, in order (with
//       the steps above it ran for no pair of cornell, teapot or bunny, nor of
//       the random tests: the int64 steps are, in effect, a complete decision;
//       CGAL stays the fallback of the definition).
// Plane tests are n . (v - p0) with n and v - p0 below 2^41 and 2^20 in
// magnitude, so int64 is exact (see shaft_predicates.h for the bound).
// Thread safety: the member functions are const, keep no mutable state and
// build their own CGAL objects on every call (none are stored), so one
// ShaftClipper can serve several threads as far as CGAL's exact kernel itself
// is thread-safe (CGAL_HAS_THREADS).
class ShaftClipper {
 public:
  ShaftClipper(int patches, int64_t voxel_units);

  int patches() const { return n_; }
  int64_t voxel_units() const { return units_; }
  int shaft_count() const { return ls_shaft_count(n_); }
  // Number of bounding planes (facets) of a shaft.
  int plane_count(int shaft) const { return hulls_[shaft].end - hulls_[shaft].begin; }

  // Does the closed triangle (a, b, c), absolute grid space, intersect shaft
  // `shaft` of the voxel whose lower corner is voxel_lo?
  bool intersects(int shaft, ls_vec3l a, ls_vec3l b, ls_vec3l c, ls_vec3l voxel_lo,
                  ShaftClipStats* stats = nullptr) const;
  // The same with the triangle already relative to the voxel's lower corner.
  bool intersects_relative(int shaft, ls_vec3l a, ls_vec3l b, ls_vec3l c, ShaftClipStats* stats = nullptr) const;

  // All shafts of the voxel at once, for one triangle relative to the voxel's
  // lower corner: out[s] = intersects_relative(s, a, b, c) for every s in
  // [0, shaft_count()); returns how many are set. Output-sensitive: the 3
  // pairs of opposite faces are decided a row at a time (common/
  // opposite_shafts.h: their shafts are boxes in sheared coordinates, and a
  // row's hits are one run found by integer comparisons); for the 12 pairs
  // of adjacent faces it walks
  // the blocks of common/portable/shaft_blocks.h from the face pairs down (a block
  // = a tile of patches on each face, its hull conv(tile A ∪ tile B) holds
  // all its shafts), and per block
  //   * the triangle disjoint from the hull (ls_triangle_overlaps_shaft_pre,
  //     the exact separating-axis test) -> every shaft of the block is a miss;
  //   * the triangle covers the block (ls_triangle_covers_block, proof in
  //     common/portable/shaft_blocks.h) -> every shaft of the block is a hit;
  //   * otherwise its children are visited; a shaft (level 0) is left open.
  // Then the open shafts are decided phase after phase (LINES OF SHAFTS in
  // common/portable/shaft_blocks.h): along each of its 4 patch coordinates, a shaft
  // between two hits is a hit, one beyond a hit and then a miss is a miss;
  // the others are decided by intersects_relative.
  // All these decisions are proofs, so out[] is the per-pair answer.
  int intersecting_shafts_relative(ls_vec3l a, ls_vec3l b, ls_vec3l c, uint8_t* out,
                                   ShaftClipStats* stats = nullptr) const;

 private:
  struct Plane {
    ls_vec3l n;    // outward normal (gcd 1): the hull is where n . (x - p0) <= 0
    ls_vec3l p0;   // a hull corner on the plane, relative to the voxel corner
    int distinct;  // its index in distinct_
  };
  struct Distinct {  // a plane n . x = offset shared by shafts
    ls_vec3l n;
    ls_i64 offset;
  };
  struct Hull {
    int begin, end;   // planes_[begin .. end)
    ls_vec3l lo, hi;  // bounding box, relative
  };
  Hull make_hull(const ls_vec3l v[8], std::map<std::tuple<ls_i64, ls_i64, ls_i64, ls_i64>, int>& distinct_ids);
  void add_hull(const ls_vec3l v[8], std::map<std::tuple<ls_i64, ls_i64, ls_i64, ls_i64>, int>& distinct_ids);
  // A triangle relative to the voxel's lower corner, prepared once for all
  // the hulls it is decided against: its corners and its bounding box in
  // patch units. Every hull corner is a multiple of the patch size s
  // (voxel_units / N), so for a hull coordinate k s and a lattice value x,
  //   x < k s  iff  floor(x / s) < k,   x > k s  iff  ceil(x / s) > k
  // (floor(x / s) <= x / s < k; and floor(x / s) <= k - 1 gives
  // x < (floor(x / s) + 1) s <= k s; ceil alike): the box test on patch
  // units is the box test on lattice units, exactly.
  struct Triangle {
    ls_vec3l a, b, c;
    ls_vec3l normal;                   // (b - a) x (c - a)
    int32_t cell_min[3], cell_max[3];  // ceil(min / s), floor(max / s) per axis
  };
  Triangle prepare(ls_vec3l a, ls_vec3l b, ls_vec3l c) const;
  // The exact decision for hull `hull` (a shaft, or a block: see hulls_);
  // table: the triangle's vertices against the distinct planes, filled as
  // needed, or null to compute them.
  struct PlaneDistances {  // per triangle, for plane q of distinct_:
    std::unique_ptr<ls_i64[]> d;  // d[3 q .. 3 q + 2]: n . v - offset of a, b, c, once code[q] != 0
    std::vector<uint8_t> code;    // 0: not computed yet; else 8 | bit v for each vertex v strictly outside
    // ... and the lattice points against the triangle's plane: sides[i] =
    // normal . (lattice_[i] - a), all filled when a hull first needs them.
    std::unique_ptr<ls_i64[]> sides;
  };
  bool decide(int hull, const Triangle& t, PlaneDistances* table, ShaftClipStats* stats) const;
  int accept_block(int level, int block, uint8_t* out) const;
  // The shafts of opposite face pair `pair`, a row at a time (common/portable/opposite_shafts.h): out[s] = kHit
  // for each hit; returns how many.
  int opposite_pair_shafts(int pair, ls_vec3l a, ls_vec3l b, ls_vec3l c, uint8_t* out, ShaftClipStats* stats) const;
  int visit_block(int level, int block, const Triangle& t, PlaneDistances* table, uint8_t* out,
                  std::vector<int>* open, ShaftClipStats* stats) const;  // returns the shafts accepted with blocks

  int n_;
  int64_t units_;
  int opposite_shafts_;  // the shafts of the 3 opposite face pairs (3 N^4)
  int levels_;  // L = ls_block_levels(N): level L's blocks are the face pairs
  // Hulls: conv of 8 corners; ids 0 .. 15 N^4 - 1 are the shafts (by shaft
  // id), then the blocks of level k from block_first_[k] (k = 1..L, by block id).
  std::vector<Hull> hulls_;
  std::vector<int> block_first_;
  std::vector<Plane> planes_;       // the hulls' facets, hulls_[h].begin .. end
  std::vector<Distinct> distinct_;  // the distinct planes of all hulls
  bool use_table_;                  // few enough distinct planes for a table per triangle
  // What decide() reads first, compact (the hot data of all hulls then fits
  // a core's cache; the full planes would not): the bounding box relative to
  // the voxel's corner in patch units (all hull corners are multiples of the
  // patch size), the number of planes and where their numbers in distinct_
  // start in plane_ids_.
  struct Box {
    uint32_t first_plane;
    uint8_t lo[3], hi[3], planes, unused;
  };
  std::vector<Box> boxes_;            // by hull id
  std::vector<int32_t> plane_ids_;    // the hulls' planes as numbers in distinct_
  std::vector<int> children_;         // the children of block b of level k >= 1: children_first_[k][b] ..
  std::vector<std::vector<int>> children_first_;  // .. children_first_[k][b + 1] (ls_block_children's order)
  // Every hull corner (ls_shaft_vertices, ls_block_vertices) is a point of
  // the voxel's patch lattice: relative to the voxel's corner, multiples of
  // the patch size, 0..N per axis. lattice_ holds those (N + 1)^3 points in
  // lattice units, point (x, y, z) at (x (N + 1) + y) (N + 1) + z; a hull's
  // 8 corners are 8 numbers of them (2 bytes each, so that all hulls'
  // corners stay in the cache); corners() gives them as points.
  std::vector<ls_vec3l> lattice_;
  std::vector<uint16_t> corner_points_;  // 8 per hull
  void corners(int hull, ls_vec3l out[8]) const;
  // side[m] = the triangle's normal . (corners[m] - a) for the hull's corners:
  // from the triangle's table when there is one (filled at its first use),
  // else from the corners (normal not zero).
  void corner_sides(int hull, const Triangle& t, PlaneDistances* table, const ls_vec3l corners[8],
                    ls_i64 side[8]) const;
  std::vector<uint64_t> edge_masks_;   // per hull: bit 8 i + j (i < j) for a corner pair along each edge direction
  std::vector<uint64_t> edge_pairs_;   // per hull: bit 8 i + j (i < j) for each edge, corners i and j (the slice test)
  struct Lines {  // a shaft's phase and its odd coordinates among (ia, ja, ib, jb), common/portable/shaft_blocks.h
    uint8_t phase;     // how many of the 4 coordinates are odd
    uint8_t coord[4];  // coord[0 .. phase): the odd coordinates' values
    uint8_t axes;      // ... and their axes, 2 bits each (6 bytes a shaft, so that all stay in the cache)
  };
  std::vector<Lines> shaft_lines_;  // by shaft id
  int32_t axis_stride_[4];          // the stride of the shaft id along each axis (ls_shaft_axis_stride)
};

}  // namespace ls

#endif
