// sort_candidates.cpp: thesis §3.2.3, sorting the candidate lists.
//
// The thesis, in short: since the line space consists of direction-based
// shafts, a shaft's candidates can be sorted by their position in the shaft,
// and trace methods can then test only part of a list (§3.3.2). A distance
// buffer beside the candidate list holds one key per entry (same index as the
// candidate); the lists are sorted while the line space is initialised. Three
// keys:
//   1. Intersection: intersect the candidate with the shaft's centre ray - hits
//      on the triangle's plane outside the triangle count - and measure the
//      distance from the ray's origin; repeat for the four corner rays; the key
//      is the arithmetic mean of the five distances (Fig. 10).
//   2. Orthogonal projection: clip the candidate with the shaft, project the
//      resulting polygon's points orthogonally onto the centre ray and measure
//      their distance from its origin; the smallest is the ray's value; repeat
//      for the four corner rays and store the mean of the five (Fig. 11). Seen
//      from the other end the order differs (Fig. 12: the orange triangle lies
//      before the green one seen from the front AND seen from the back), so a
//      second distance list and a second candidate list are built for
//      traversal from the back: three times the memory of the sorting data.
//   3. Mean orthogonal projection: as 2, but the mean of all projected
//      distances instead of the smallest (Fig. 13); one list serves both
//      directions.
//   4. Not the thesis': the depth bound of the exact early-out, a front and a
//      back list, common/portable/early_out.h.
// The thesis sorts with selection sort, "absteigend" (descending); here the
// order is ascending distance from the front (nearest first, the order a
// tracer needs), with any deterministic sort. The exact definitions - rays,
// front and back, formulas, fallbacks, tie order - are in common/portable/sort_keys.h,
// which the OpenCL backend includes as well.
//
// Reference algorithm, line space by line space:
//   * the key geometry of all 15 N^4 shafts (rays, facet planes) is the same in
//     every voxel relative to its lower corner, so it is made once;
//   * for keys 2 and 3 the first 6 clipping steps (the voxel box) are the same
//     for every shaft of a voxel: each candidate is clipped by the box once per
//     voxel, each shaft then continues from that polygon (same operations, same
//     bits as ls_sort_clipped_polygon);
//   * each slice is sorted by (key, triangle index) with std::sort.
#include "sort_candidates.h"

#include <algorithm>
#include <utility>

#include "common/error.h"
#include "common/portable/early_out.h"
#include "common/portable/trace_methods.h"
#include "common/portable/sort_keys.h"

namespace ls {

namespace {

// A candidate's polygon after the voxel-box steps of the plane sequence.
struct BoxPolygon {
  int count = 0;
  bool emptied = false;  // the box emptied it: the shaft facets are not applied
  ls_sort_vec3d v[LS_SORT_POLY_MAX];
};

// An entry of a slice with its key; sorted by key, then triangle index.
struct Keyed {
  double key;
  uint32_t triangle;
};
bool key_less(const Keyed& p, const Keyed& q) {
  return p.key < q.key || (p.key == q.key && p.triangle < q.triangle);
}

// Sort `entries` and write triangles and float keys to out / out_keys.
void write_sorted(std::vector<Keyed>& entries, uint32_t* out, float* out_keys) {
  std::sort(entries.begin(), entries.end(), key_less);
  for (size_t e = 0; e < entries.size(); ++e) {
    out[e] = entries[e].triangle;
    out_keys[e] = static_cast<float>(entries[e].key);
  }
}

}  // namespace

SortedLineSpace sort_line_space(const GridScene& scene, const LineSpaceBuffers& ls, SortMethod method) {
  const ls_grid& g = scene.grid;
  if (ls.grid.patches != g.patches || ls.grid.voxel_units != g.voxel_units || ls.grid.res[0] != g.res[0] ||
      ls.grid.res[1] != g.res[1] || ls.grid.res[2] != g.res[2])
    throw Error("sort: the line space was built for another grid");
  const int n = g.patches;
  const int32_t shafts = ls.shafts_per_voxel;
  const uint32_t voxels = static_cast<uint32_t>(ls_voxel_count(g));

  require_sort_memory(ls, method);
  SortedLineSpace sorted;
  sorted.method = method;
  sorted.lsCandList = ls.lsCandList;
  if (method == SortMethod::none) return sorted;
  sorted.distances.assign(ls.lsCandList.size(), 0.0f);
  const bool two_lists = has_back_lists(method);
  if (two_lists) {
    sorted.lsCandListBack = ls.lsCandList;
    sorted.distancesBack.assign(ls.lsCandList.size(), 0.0f);
  }

  // Compute the key geometry of every shaft once, relative to the voxel corner.
  std::vector<ls_sort_shaft> geometry(static_cast<size_t>(shafts));
  for (int32_t s = 0; s < shafts; ++s) ls_sort_shaft_make(s, n, g.voxel_units, &geometry[s]);

  // Per voxel, the box-clipped polygon of each candidate, found by triangle.
  std::vector<uint32_t> cached_voxel(scene.triangle_count(), LS_NO_LINESPACE);
  std::vector<uint32_t> cached_slot(scene.triangle_count(), 0);
  std::vector<BoxPolygon> box_polygons;
  std::vector<Keyed> front, back;

  for (uint32_t v = 0; v < voxels; ++v) {
    if (!ls.has_line_space(v)) continue;
    const int32_t x = static_cast<int32_t>(v % g.res[0]);
    const int32_t y = static_cast<int32_t>((v / g.res[0]) % g.res[1]);
    const int32_t z = static_cast<int32_t>(v / (static_cast<uint32_t>(g.res[0]) * g.res[1]));
    const ls_vec3l lo = ls_voxel_lo(g, x, y, z);
    box_polygons.clear();

    for (int32_t s = 0; s < shafts; ++s) {
      uint32_t begin, end;
      ls.shaft_range(v, s, begin, end);
      if (begin == end) continue;
      const ls_sort_shaft& shaft = geometry[s];
      front.clear();
      back.clear();
      for (uint32_t e = begin; e < end; ++e) {
        const uint32_t t = ls.lsCandList[e];
        // Translate the triangle into the voxel's frame (exact).
        ls_vec3l a, b, c;
        scene.lattice_triangle(t, a, b, c);
        a = ls_subl(a, lo);
        b = ls_subl(b, lo);
        c = ls_subl(c, lo);
        if (method == SortMethod::intersection) {
          front.push_back({ls_sort_key_intersection(&shaft, a, b, c), t});
          continue;
        }
        if (method == SortMethod::depth_bound) {
          double key_front, key_back;
          ls_early_out_keys(s, n, g.voxel_units, a, b, c, &key_front, &key_back);
          front.push_back({key_front, t});
          back.push_back({key_back, t});
          continue;
        }

        // Clip the triangle by the voxel box (once per voxel), then by the shaft's facets.
        if (cached_voxel[t] != v) {
          cached_voxel[t] = v;
          cached_slot[t] = static_cast<uint32_t>(box_polygons.size());
          box_polygons.emplace_back();
          BoxPolygon& bp = box_polygons.back();
          ls_sort_vec3d scratch[LS_SORT_POLY_MAX];
          int emptied;
          bp.count = ls_sort_clip_triangle_box(a, b, c, g.voxel_units, bp.v, scratch, &emptied);
          bp.emptied = emptied != 0;
        }
        const BoxPolygon& bp = box_polygons[cached_slot[t]];
        ls_sort_vec3d poly[LS_SORT_POLY_MAX], scratch[LS_SORT_POLY_MAX];
        std::copy(bp.v, bp.v + bp.count, poly);
        int count = bp.count, emptied = 0;
        if (!bp.emptied) count = ls_sort_clip_planes(poly, count, shaft.facet, shaft.facet_count, scratch, &emptied);

        // Project the polygon onto the five rays.
        if (two_lists) {
          double key_front, key_back;
          ls_sort_keys_projection(&shaft, poly, count, &key_front, &key_back);
          front.push_back({key_front, t});
          back.push_back({key_back, t});
        } else {
          front.push_back({ls_sort_key_mean_projection(&shaft, poly, count), t});
        }
      }

      // Sort the slice front-to-back (and, for projection, the second list from the back).
      write_sorted(front, &sorted.lsCandList[begin], &sorted.distances[begin]);
      if (two_lists) write_sorted(back, &sorted.lsCandListBack[begin], &sorted.distancesBack[begin]);
    }
  }
  return sorted;
}

}  // namespace ls
