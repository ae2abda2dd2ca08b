// shaft_clipping.cpp: exact Sutherland-Hodgman clipping of a triangle by a shaft
// (see shaft_clipping.h for why the result is exact).
#include "reference/shaft_clipping.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <map>
#include <memory>
#include <tuple>
#include <stdexcept>
#include <utility>

#include "common/portable/opposite_shafts.h"
#include "common/portable/shaft_blocks.h"
#include "common/portable/shaft_index.h"

namespace ls {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = K::Point_3;
using Plane = K::Plane_3;

// A convex hull of 8 points has at most 2 * 8 - 4 = 12 facets.
constexpr int kMaxPlanes = 12;

// Lattice integers with |x| <= 2^20 are exact in double.
Point to_point(ls_vec3l p) {
  return Point(static_cast<double>(p.x), static_cast<double>(p.y), static_cast<double>(p.z));
}

// The exact point where segment (p, q) crosses `plane`; p and q lie strictly on
// opposite sides, so the intersection is one point.
Point crossing(const Point& p, const Point& q, const Plane& plane) {
  auto result = CGAL::intersection(K::Segment_3(p, q), plane);
  if (!result) throw std::logic_error("shaft clipping: segment does not cross its plane");
#if CGAL_VERSION_NR >= 1060000000
  const Point* x = std::get_if<Point>(&*result);
#else
  const Point* x = boost::get<Point>(&*result);
#endif
  if (!x) throw std::logic_error("shaft clipping: segment lies in its plane");
  return *x;
}

// One Sutherland-Hodgman step: `in` (a convex polygon as a vertex cycle, possibly
// degenerate) ∩ the closed positive side of `plane` -> `out`.
void clip_step(const std::vector<Point>& in, const Plane& plane, std::vector<Point>& out,
               std::vector<CGAL::Oriented_side>& sides) {
  out.clear();
  const size_t n = in.size();
  sides.resize(n);
  for (size_t i = 0; i < n; ++i) sides[i] = plane.oriented_side(in[i]);
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    if (sides[i] != CGAL::ON_NEGATIVE_SIDE) out.push_back(in[i]);
    if ((sides[i] == CGAL::ON_POSITIVE_SIDE && sides[j] == CGAL::ON_NEGATIVE_SIDE) ||
        (sides[i] == CGAL::ON_NEGATIVE_SIDE && sides[j] == CGAL::ON_POSITIVE_SIDE))
      out.push_back(crossing(in[i], in[j], plane));
  }
}

// Clip triangle (a, b, c) by the planes (shaft on the positive side); true when
// anything remains.
bool clip_triangle(const Point& a, const Point& b, const Point& c, const std::vector<Plane>& planes) {
  std::vector<Point> poly{a, b, c}, next;
  std::vector<CGAL::Oriented_side> sides;
  for (const Plane& plane : planes) {
    clip_step(poly, plane, next, sides);
    poly.swap(next);
    if (poly.empty()) return false;
  }
  return true;
}

// States of a shaft in intersecting_shafts_relative's out[]: a miss is 0
// throughout, a hit 1; an open shaft is decided in its phase, before any
// shaft reads it (the lines read shafts of earlier phases only).
constexpr uint8_t kHit = 1;
constexpr uint8_t kOpen = 2;  // left open by the block walk, not decided yet

}  // namespace

bool triangle_intersects_shaft_clipped(ls_vec3l a, ls_vec3l b, ls_vec3l c, const ls_vec3l shaft[8]) {
  Point p[8];
  for (int i = 0; i < 8; ++i) p[i] = to_point(shaft[i]);
  // Support planes through 3 corners, found with exact CGAL predicates and
  // oriented so that the shaft is on the positive side; deduplicated.
  std::vector<Plane> planes;
  std::vector<int> plane_pts;  // the 3 corner indices of each kept plane
  for (int i = 0; i < 8; ++i) {
    for (int j = i + 1; j < 8; ++j) {
      for (int k = j + 1; k < 8; ++k) {
        if (CGAL::collinear(p[i], p[j], p[k])) continue;  // includes repeated corners
        bool pos = false, neg = false;
        for (int m = 0; m < 8; ++m) {
          const CGAL::Orientation o = CGAL::orientation(p[i], p[j], p[k], p[m]);
          pos |= o == CGAL::POSITIVE;
          neg |= o == CGAL::NEGATIVE;
        }
        if (pos && neg) continue;  // corners on both sides: no support plane
        bool dup = false;
        for (size_t q = 0; q < planes.size() && !dup; ++q) {
          const int* t = &plane_pts[3 * q];
          dup = CGAL::coplanar(p[t[0]], p[t[1]], p[t[2]], p[i]) && CGAL::coplanar(p[t[0]], p[t[1]], p[t[2]], p[j]) &&
                CGAL::coplanar(p[t[0]], p[t[1]], p[t[2]], p[k]);
        }
        if (dup) continue;
        Plane plane(p[i], p[j], p[k]);
        // Orient by the plane's own side test, so that orientation conventions cannot mix.
        bool plane_neg = false;
        for (int m = 0; m < 8; ++m) plane_neg |= plane.oriented_side(p[m]) == CGAL::ON_NEGATIVE_SIDE;
        planes.push_back(plane_neg ? plane.opposite() : plane);
        plane_pts.insert(plane_pts.end(), {i, j, k});
      }
    }
  }
  return clip_triangle(to_point(a), to_point(b), to_point(c), planes);
}

ShaftClipper::Hull ShaftClipper::make_hull(const ls_vec3l v[8], std::map<std::tuple<ls_i64, ls_i64, ls_i64, ls_i64>, int>& distinct_ids) {
  Hull h;
  h.lo = v[0];
  h.hi = v[0];
  for (int i = 1; i < 8; ++i) {
    h.lo = ls_v3l(std::min(h.lo.x, v[i].x), std::min(h.lo.y, v[i].y), std::min(h.lo.z, v[i].z));
    h.hi = ls_v3l(std::max(h.hi.x, v[i].x), std::max(h.hi.y, v[i].y), std::max(h.hi.z, v[i].z));
  }
  // Support planes in int64: normal of 3 corners, all 8 corners on one side.
  h.begin = static_cast<int>(planes_.size());
  for (int i = 0; i < 8; ++i) {
    for (int j = i + 1; j < 8; ++j) {
      for (int k = j + 1; k < 8; ++k) {
        ls_vec3l n = ls_crossl(ls_subl(v[j], v[i]), ls_subl(v[k], v[i]));
        if (ls_is_zerol(n)) continue;
        bool pos = false, neg = false;
        for (int m = 0; m < 8; ++m) {
          const ls_i64 d = ls_dotl(n, ls_subl(v[m], v[i]));
          pos |= d > 0;
          neg |= d < 0;
        }
        if (pos && neg) continue;
        if (pos) n = ls_v3l(-n.x, -n.y, -n.z);  // outward: the hull at n . (x - p0) <= 0
        ls_i64 g = 0;
        for (ls_i64 x : {n.x, n.y, n.z}) {
          ls_i64 y = x < 0 ? -x : x;
          while (y != 0) {
            const ls_i64 t = g % y;
            g = y;
            y = t;
          }
        }
        n = ls_v3l(n.x / g, n.y / g, n.z / g);
        bool dup = false;
        for (size_t q = h.begin; q < planes_.size() && !dup; ++q)
          dup = planes_[q].n.x == n.x && planes_[q].n.y == n.y && planes_[q].n.z == n.z;
        if (dup) continue;
        // The plane's number among the distinct planes of all shafts (shafts
        // share most of their facet planes), keyed by normal and offset.
        const ls_i64 offset = ls_dotl(n, v[i]);
        const auto key = std::make_tuple(n.x, n.y, n.z, offset);
        auto found = distinct_ids.find(key);
        if (found == distinct_ids.end()) {
          found = distinct_ids.emplace(key, static_cast<int>(distinct_.size())).first;
          distinct_.push_back(Distinct{n, offset});
        }
        planes_.push_back(Plane{n, v[i], found->second});
      }
    }
  }
  h.end = static_cast<int>(planes_.size());
  if (h.end - h.begin > kMaxPlanes) throw std::logic_error("ShaftClipper: more than 12 facets on a hull");
  return h;
}

void ShaftClipper::add_hull(const ls_vec3l v[8], std::map<std::tuple<ls_i64, ls_i64, ls_i64, ls_i64>, int>& distinct_ids) {
  hulls_.push_back(make_hull(v, distinct_ids));
  const Hull& hull = hulls_.back();
  Box box;
  box.first_plane = static_cast<uint32_t>(plane_ids_.size());
  box.planes = static_cast<uint8_t>(hull.end - hull.begin);
  box.unused = 0;
  const ls_i64 size = units_ / n_;  // the patch size: every corner is a multiple of it
  for (int k = 0; k < 3; ++k) {
    box.lo[k] = static_cast<uint8_t>(ls_compl(hull.lo, k) / size);
    box.hi[k] = static_cast<uint8_t>(ls_compl(hull.hi, k) / size);
  }
  boxes_.push_back(box);
  for (int q = hull.begin; q < hull.end; ++q) plane_ids_.push_back(planes_[q].distinct);
  for (int i = 0; i < 8; ++i) {
    const ls_i64 x = v[i].x / size, y = v[i].y / size, z = v[i].z / size;
    corner_points_.push_back(static_cast<uint16_t>((x * (n_ + 1) + y) * (n_ + 1) + z));
  }
  // The hull's edge directions as corner pairs, one pair parallel to each
  // (from the prepared record of the separating-axis test, which is not
  // kept: 1.2 KB a hull). A parallel pair gives the same axis up to scale.
  ls_shaft_sat sat;
  ls_shaft_sat_init(v, &sat);
  uint64_t mask = 0;
  for (int e = 0; e < sat.nedges; ++e) {
    bool found = false;
    for (int i = 0; i < 8 && !found; ++i)
      for (int j = i + 1; j < 8 && !found; ++j) {
        const ls_vec3l d = ls_subl(v[j], v[i]);
        if (ls_is_zerol(d) || !ls_is_zerol(ls_crossl(d, sat.edge_d[e]))) continue;
        mask |= uint64_t{1} << (8 * i + j);
        found = true;
      }
  }
  edge_masks_.push_back(mask);
  // The hull's edges as corner pairs, for the slice test: sat's pairs of
  // distinct points, each point named by its first corner (sat keeps the
  // points in that order).
  int first[8];
  for (int i = 0; i < sat.npts; ++i)
    for (int k = 7; k >= 0; --k)
      if (ls_equall(v[k], sat.pts[i])) first[i] = k;
  uint64_t edges = 0;
  for (int i = 0; i < sat.npts; ++i)
    for (int j = i + 1; j < sat.npts; ++j)
      if ((sat.edge_pairs >> (8 * i + j)) & 1) edges |= uint64_t{1} << (8 * first[i] + first[j]);
  edge_pairs_.push_back(edges);
}

ShaftClipper::ShaftClipper(int patches, int64_t voxel_units) : n_(patches), units_(voxel_units) {
  if (patches < 1 || voxel_units % patches != 0 || voxel_units > (int64_t{1} << 20))
    throw std::invalid_argument("ShaftClipper: voxel_units must be a positive multiple of the patch count, <= 2^20");
  if (patches > LS_OPPOSITE_MAX_PATCHES)
    throw std::invalid_argument("ShaftClipper: more patches than the opposite pairs' integer bounds allow");
  const int count = ls_shaft_count(patches);
  const ls_vec3l origin = ls_v3l(0, 0, 0);
  // The voxel's patch lattice, numbered as corner_points_ reads it (with
  // N <= LS_OPPOSITE_MAX_PATCHES = 24, at most 25^3 points: 16-bit numbers).
  static_assert((LS_OPPOSITE_MAX_PATCHES + 1) * (LS_OPPOSITE_MAX_PATCHES + 1) * (LS_OPPOSITE_MAX_PATCHES + 1) <= 65536,
                "lattice point numbers are 16 bits");
  const ls_i64 size = voxel_units / patches;
  for (int x = 0; x <= patches; ++x)
    for (int y = 0; y <= patches; ++y)
      for (int z = 0; z <= patches; ++z) lattice_.push_back(ls_v3l(x * size, y * size, z * size));
  // The hulls: the 15 N^4 shafts (hull id = shaft id), then the blocks of
  // levels 1..L (common/portable/shaft_blocks.h; level 0's blocks are the shafts).
  levels_ = ls_block_levels(patches);
  std::map<std::tuple<ls_i64, ls_i64, ls_i64, ls_i64>, int> distinct_ids;
  for (int s = 0; s < count; ++s) {
    ls_vec3l v[8];
    ls_shaft_vertices(s, patches, voxel_units, origin, v);
    add_hull(v, distinct_ids);
  }
  block_first_.assign(levels_ + 1, 0);
  for (int k = 1; k <= levels_; ++k) {
    block_first_[k] = static_cast<int>(hulls_.size());
    for (int b = 0; b < ls_block_count(patches, k); ++b) {
      ls_vec3l v[8];
      ls_block_vertices(b, k, patches, voxel_units, origin, v);
      add_hull(v, distinct_ids);
    }
  }
  // A table of the triangle's distances from the distinct planes pays while
  // the planes are few (1,674 at N = 5, 6,732 at N = 8; they grow as N^3).
  use_table_ = distinct_.size() <= 65536;
  // Each block's children (levels 1..L), listed once.
  children_first_.assign(levels_ + 1, std::vector<int>());
  for (int k = 1; k <= levels_; ++k) {
    children_first_[k].push_back(static_cast<int>(children_.size()));
    for (int b = 0; b < ls_block_count(patches, k); ++b) {
      int children[16];
      const int m = ls_block_children(b, k, patches, children);
      children_.insert(children_.end(), children, children + m);
      children_first_[k].push_back(static_cast<int>(children_.size()));
    }
  }
  opposite_shafts_ = 0;
  for (int pair = 0; pair < LS_FACE_PAIRS; ++pair) opposite_shafts_ += ls_face_pair_is_opposite(pair) * n_ * n_ * n_ * n_;
  // Each shaft's phase and odd coordinates (common/portable/shaft_blocks.h, LINES OF SHAFTS).
  for (int axis = 0; axis < 4; ++axis) axis_stride_[axis] = ls_shaft_axis_stride(patches, axis);
  for (int s = 0; s < count; ++s) {
    Lines l{};
    int coord[4], stride[4];
    l.phase = static_cast<uint8_t>(ls_shaft_odd_axes(s, patches, coord, stride));
    for (int i = 0; i < l.phase; ++i) {
      l.coord[i] = static_cast<uint8_t>(coord[i]);
      int axis = 0;  // the axis of that stride (N >= 2 here: the strides 1, N, N^2, N^3 differ)
      while (axis_stride_[axis] != stride[i]) ++axis;
      l.axes |= static_cast<uint8_t>(axis << (2 * i));
    }
    shaft_lines_.push_back(l);
  }
}

void ShaftClipper::corners(int hull, ls_vec3l out[8]) const {
  const uint16_t* k = &corner_points_[static_cast<size_t>(hull) * 8];
  for (int i = 0; i < 8; ++i) out[i] = lattice_[k[i]];
}

void ShaftClipper::corner_sides(int hull, const Triangle& t, PlaneDistances* table, const ls_vec3l corners[8],
                                ls_i64 side[8]) const {
  // Without a table (large N): the 8 corners alone.
  if (!table) {
    for (int m = 0; m < 8; ++m) side[m] = ls_dotl(t.normal, ls_subl(corners[m], t.a));
    return;
  }
  // The triangle's plane at every lattice point, once per triangle.
  if (!table->sides) {
    table->sides.reset(new ls_i64[lattice_.size()]);
    for (size_t i = 0; i < lattice_.size(); ++i) table->sides[i] = ls_dotl(t.normal, ls_subl(lattice_[i], t.a));
  }
  const uint16_t* k = &corner_points_[static_cast<size_t>(hull) * 8];
  for (int m = 0; m < 8; ++m) side[m] = table->sides[k[m]];
}

// out[s] = 1 for every shaft s of block `block` of level `level`; returns how many.
int ShaftClipper::accept_block(int level, int block, uint8_t* out) const {
  if (level == 0) {
    out[block] = kHit;
    return 1;
  }
  int count = 0;
  const std::vector<int>& first = children_first_[level];
  for (int i = first[block]; i < first[block + 1]; ++i) count += accept_block(level - 1, children_[i], out);
  return count;
}

int ShaftClipper::visit_block(int level, int block, const Triangle& t, PlaneDistances* table,
                              uint8_t* out, std::vector<int>* open, ShaftClipStats* stats) const {
  if (level == 0) {  // a shaft: left open, decided after the walk in its phase
    out[block] = kOpen;
    open[shaft_lines_[block].phase].push_back(block);
    return 0;
  }
  if (stats) stats->block_tests++;
  // Disjoint from the block's hull (the exact decision of a pair, decide(),
  // for the hull of the block's 8 corners): every shaft of the block is a miss.
  const int hull = block_first_[level] + block;
  if (!decide(hull, t, table, nullptr)) return 0;
  ls_vec3l corners[8];
  this->corners(hull, corners);
  if (!ls_is_zerol(t.normal)) {
    ls_i64 side[8];
    corner_sides(hull, t, table, corners, side);
    if (ls_triangle_covers_block_sides(t.a, t.b, t.c, corners, side)) return accept_block(level, block, out);
  }
  int accepted = 0;
  const std::vector<int>& first = children_first_[level];
  for (int i = first[block]; i < first[block + 1]; ++i)
    accepted += visit_block(level - 1, children_[i], t, table, out, open, stats);
  return accepted;
}

ShaftClipper::Triangle ShaftClipper::prepare(ls_vec3l a, ls_vec3l b, ls_vec3l c) const {
  Triangle t;
  t.a = a;
  t.b = b;
  t.c = c;
  t.normal = ls_crossl(ls_subl(b, a), ls_subl(c, a));
  const ls_i64 size = units_ / n_;
  for (int k = 0; k < 3; ++k) {
    const ls_i64 pa = ls_compl(a, k), pb = ls_compl(b, k), pc = ls_compl(c, k);
    t.cell_min[k] = static_cast<int32_t>(-ls_floor_div(-ls_min3l(pa, pb, pc), size));  // ceil(min / s)
    t.cell_max[k] = static_cast<int32_t>(ls_floor_div(ls_max3l(pa, pb, pc), size));
  }
  return t;
}

int ShaftClipper::opposite_pair_shafts(int pair, ls_vec3l a, ls_vec3l b, ls_vec3l c, uint8_t* out,
                                       ShaftClipStats* stats) const {
  int fa, fb;
  ls_face_pair_faces(pair, &fa, &fb);
  ls_opposite_triangle t;
  ls_opposite_triangle_init(a, b, c, ls_face_axis(fa), n_, &t);
  if (!ls_opposite_pair_reached(&t, units_)) return 0;
  // The conditions on one index: the columns ia of each di, the rows ja of each dj.
  int col_lo[2 * LS_OPPOSITE_MAX_PATCHES], col_hi[2 * LS_OPPOSITE_MAX_PATCHES];
  int row_lo[2 * LS_OPPOSITE_MAX_PATCHES], row_hi[2 * LS_OPPOSITE_MAX_PATCHES];
  for (int d = 1 - n_; d < n_; ++d) {
    ls_opposite_index_range(&t, t.nu3, n_, units_, d, &col_lo[d + n_], &col_hi[d + n_]);
    ls_opposite_index_range(&t, t.nv3, n_, units_, d, &row_lo[d + n_], &row_hi[d + n_]);
  }
  // Every direction (di, dj) with columns and rows left: its hits, row by row, are runs of ia.
  int hits = 0;
  for (int dj = 1 - n_; dj < n_; ++dj) {
    if (row_lo[dj + n_] > row_hi[dj + n_]) continue;
    for (int di = 1 - n_; di < n_; ++di) {
      const int ia_lo = col_lo[di + n_], ia_hi = col_hi[di + n_];
      if (ia_lo > ia_hi) continue;
      if (stats) stats->opposite_directions++;
      ls_opposite_direction d;
      ls_opposite_direction_init(&t, n_, units_, di, dj, &d);
      for (int ja = row_lo[dj + n_]; ja <= row_hi[dj + n_]; ++ja) {
        if (stats) stats->opposite_rows++;
        int lo, hi;
        ls_opposite_row(&d, ja, ia_lo, ia_hi, &lo, &hi);
        for (int ia = lo; ia <= hi; ++ia) out[ls_opposite_shaft_id(pair, n_, ia, ja, di, dj)] = kHit;
        if (hi >= lo) hits += hi - lo + 1;
      }
    }
  }
  return hits;
}

int ShaftClipper::intersecting_shafts_relative(ls_vec3l a, ls_vec3l b, ls_vec3l c, uint8_t* out,
                                               ShaftClipStats* stats) const {
  std::fill(out, out + shaft_count(), uint8_t{0});
  const Triangle t = prepare(a, b, c);
  // The triangle's vertices against the distinct planes (hulls share most of
  // their planes: 1,674 distinct planes for the 63,150 facets of the 9,375
  // shafts at N = 5, and the blocks' facets are among them), each computed
  // when a hull first needs it and then looked up (for large N, where the
  // planes outnumber the pairs a triangle reaches, each pair computes its own).
  PlaneDistances distances;
  PlaneDistances* table = nullptr;
  if (use_table_) {
    distances.d.reset(new ls_i64[3 * distinct_.size()]);
    distances.code.assign(distinct_.size(), 0);
    table = &distances;
  }
  // Level L's blocks are the 15 face pairs (ids 0..14). The walk leaves the
  // shafts it cannot decide open, listed by phase.
  // Opposite face pairs are decided a row at a time (opposite_shafts.h:
  // their shafts are boxes in sheared coordinates), the others by the walk.
  std::vector<int> open[5];
  int block_hits = 0;  // shafts accepted with a covered block
  int row_hits = 0;    // shafts accepted a row at a time
  for (int pair = 0; pair < LS_FACE_PAIRS; ++pair) {
    if (ls_face_pair_is_opposite(pair))
      row_hits += opposite_pair_shafts(pair, a, b, c, out, stats);
    else
      block_hits += visit_block(levels_, pair, t, table, out, open, stats);
  }
  // The open shafts, phase after phase (common/portable/shaft_blocks.h, LINES OF
  // SHAFTS): a shaft between two hits of its line is a hit, one beyond a hit
  // and a miss is a miss; only the others are decided pair by pair. A shaft's
  // lines are read where its coordinate is odd, at the even coordinates:
  // shafts of the phase before, all decided.
  int tested = 0, hits = block_hits + row_hits;
  for (int phase = 0; phase <= 4; ++phase) {
    for (const int s : open[phase]) {
      ++tested;
      uint32_t sure_hit = 0, sure_miss = 0;
      const Lines& line = shaft_lines_[s];
      for (int i = 0; i < line.phase; ++i) {
        const int coord = line.coord[i], stride = axis_stride_[(line.axes >> (2 * i)) & 3];
        uint32_t hit[32];
        for (int u = 0; u < n_; u += 2) hit[u] = out[s + (u - coord) * stride];
        ls_line_inference(hit, n_, coord, &sure_hit, &sure_miss);
      }
      if (sure_hit) {
        out[s] = kHit;
        if (stats) stats->line_accepts++;
      } else if (sure_miss) {
        out[s] = 0;
        if (stats) stats->line_rejects++;
      } else {
        out[s] = decide(s, t, table, stats) ? kHit : 0;
      }
      hits += out[s];
    }
  }
  if (stats) {
    stats->block_accepts += block_hits;
    stats->hull_skips += shaft_count() - tested - block_hits - opposite_shafts_;
  }
  return hits;
}

bool ShaftClipper::intersects(int shaft, ls_vec3l a, ls_vec3l b, ls_vec3l c, ls_vec3l voxel_lo,
                              ShaftClipStats* stats) const {
  return intersects_relative(shaft, ls_subl(a, voxel_lo), ls_subl(b, voxel_lo), ls_subl(c, voxel_lo), stats);
}

bool ShaftClipper::intersects_relative(int shaft, ls_vec3l a, ls_vec3l b, ls_vec3l c, ShaftClipStats* stats) const {
  return decide(shaft, prepare(a, b, c), nullptr, stats);
}

bool ShaftClipper::decide(int hull, const Triangle& t, PlaneDistances* table, ShaftClipStats* stats) const {
  if (stats) stats->pairs++;
  const ls_vec3l a = t.a, b = t.b, c = t.c;
  // The hull's compact record (bounding box, plane numbers). (Below, "the
  // shaft" is the hull: a shaft, or a block's hull for the block walk.)
  // Bounding boxes, in patch units (exact: see Triangle).
  const Box& h = boxes_[hull];
  for (int k = 0; k < 3; ++k)
    if (t.cell_max[k] < h.lo[k] || t.cell_min[k] > h.hi[k]) {
      if (stats) stats->bbox_rejects++;
      return false;
    }
  // Classify the vertices against every plane (exact int64): code bit v set
  // when vertex v is strictly outside. A plane with all 3 outside rejects; a
  // vertex outside no plane is inside the shaft.
  const ls_i64* d[kMaxPlanes];  // n . (v - p0) of a, b, c
  uint8_t code[kMaxPlanes];
  ls_i64 own[kMaxPlanes][3];
  const int32_t* ids = &plane_ids_[h.first_plane];
  unsigned outside = 0;
  for (int q = 0; q < h.planes; ++q) {
    // n . a - offset = n . (a - p0) for a hull corner p0 on the plane: both
    // terms and the result are below 3 * 2^61 in magnitude (the bound of
    // shaft_predicates.h), so int64 neither overflows nor rounds.
    const int id = ids[q];
    ls_i64* dist = table ? &table->d[3 * static_cast<size_t>(id)] : own[q];
    uint8_t cq = table ? table->code[id] : 0;
    if (cq == 0) {
      const Distinct& pl = distinct_[id];
      dist[0] = ls_dotl(pl.n, a) - pl.offset;
      dist[1] = ls_dotl(pl.n, b) - pl.offset;
      dist[2] = ls_dotl(pl.n, c) - pl.offset;
      cq = static_cast<uint8_t>(8 | (dist[0] > 0) | (dist[1] > 0) << 1 | (dist[2] > 0) << 2);
      if (table) table->code[id] = cq;
    }
    if ((cq & 7) == 7) {
      if (stats) stats->plane_rejects++;
      return false;
    }
    outside |= cq;
    d[q] = dist;
    code[q] = cq;
  }
  if ((outside & 7) != 7) {
    if (stats) stats->vertex_accepts++;
    return true;
  }
  // The triangle's plane against the shaft's corners: all strictly on one side
  // means no. Products of lattice differences (below 2^20) stay below
  // 3 * 2^61: exact in int64.
  ls_vec3l v[8];
  corners(hull, v);
  const ls_vec3l tn = t.normal;
  ls_i64 side[8];
  if (!ls_is_zerol(tn)) {
    corner_sides(hull, t, table, v, side);
    const int cut = ls_plane_cuts_sides(side, 8);
    if (cut < 0) {
      if (stats) stats->triangle_plane_rejects++;
      return false;
    }
    if (cut > 0) {
      // Corners strictly on both sides: the triangle's plane cuts the
      // shaft's interior, no facet separated, so a triangle edge separates
      // the slice or nothing does (the slice test, shaft_predicates.h).
      const bool separated = ls_triangle_edge_separates_slice(a, b, c, v, side, edge_pairs_[hull]);
      if (stats) ++(separated ? stats->slice_rejects : stats->slice_accepts);
      return !separated;
    }
  }
  // Left: a degenerate triangle, or a triangle's plane that touches the
  // shaft without cutting it. The cutting planes: some vertex strictly outside.
  int cutting[kMaxPlanes];
  ls_i64 dist[3][kMaxPlanes];
  int ncut = 0;
  for (int q = 0; q < h.planes; ++q) {
    if ((code[q] & 7) == 0) continue;
    dist[0][ncut] = d[q][0];
    dist[1][ncut] = d[q][1];
    dist[2][ncut] = d[q][2];
    cutting[ncut++] = q;
  }
  // A triangle edge that meets the shaft: exact 1D clipping of the edge.
  for (int e = 0; e < 3; ++e)
    if (ls_segment_meets_planes(dist[e], dist[(e + 1) % 3], ncut)) {
      if (stats) stats->edge_accepts++;
      return true;
    }
  // A separating axis (triangle edge) x (shaft edge) proves a miss; exact
  // int64 (shaft_predicates.h for the bound). These are the pairs that only
  // an edge-edge axis separates: without it they would all go to CGAL. (It
  // runs before the costlier search for a crossing shaft segment below,
  // which accepted far fewer pairs than this rejected when every pair came
  // this way, before the slice test: on the teapot 36,000 against 1.4 million.)
  {
    ls_vec3l dirs[LS_SHAFT_MAX_EDGES];
    int ndirs = 0;
    for (uint64_t m = edge_masks_[hull]; m != 0 && ndirs < LS_SHAFT_MAX_EDGES; m &= m - 1) {
      const int bit = __builtin_ctzll(m);
      dirs[ndirs++] = ls_subl(v[bit % 8], v[bit / 8]);
    }
    ls_tri_sat sat;
    ls_tri_sat_init(a, b, c, &sat);
    if (ls_edge_axes_separate_points(&sat, v, 8, dirs, ndirs)) {
      if (stats) stats->edge_axis_rejects++;
      return false;
    }
  }
  // A segment between two corners (inside the shaft, which is convex) that
  // crosses the triangle's plane inside the closed triangle means yes.
  if (!ls_is_zerol(tn))
    for (int m1 = 0; m1 < 8; ++m1)
      for (int m2 = m1 + 1; m2 < 8; ++m2) {
        if ((side[m1] > 0 && side[m2] > 0) || (side[m1] < 0 && side[m2] < 0)) continue;
        if (side[m1] == 0 && side[m2] == 0) continue;  // segment in the plane: undecided here
        if (ls_line_meets_triangle(v[m1], v[m2], a, b, c)) {
          if (stats) stats->shaft_segment_accepts++;
          return true;
        }
      }
  // (Exactly one cutting plane never gets here: a vertex on its kept side is
  // inside every plane, and not all vertices are strictly outside it.)
  // CGAL: clip by the cutting planes only, the shaft on the positive side.
  std::vector<K::Plane_3> planes;
  planes.reserve(ncut);
  for (int i = 0; i < ncut; ++i) {
    const Plane& pl = planes_[hulls_[hull].begin + cutting[i]];
    planes.emplace_back(to_point(pl.p0), K::Vector_3(static_cast<double>(-pl.n.x), static_cast<double>(-pl.n.y),
                                                     static_cast<double>(-pl.n.z)));
  }
  const bool hit = clip_triangle(to_point(a), to_point(b), to_point(c), planes);
  if (stats) {
    stats->clipped++;
    stats->clipped_hits += hit;
  }
  return hit;
}

}  // namespace ls
