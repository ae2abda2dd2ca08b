// trace_linespace.h: the reference line space tracer (thesis §3.3.1, §3.3.2).
#ifndef LINESPACE_REFERENCE_TRACE_LINESPACE_H
#define LINESPACE_REFERENCE_TRACE_LINESPACE_H

#include "common/compact_line_space.h"
#include "common/dda.h"
#include "common/grid_scene.h"
#include "common/linespace_buffers.h"
#include "common/trace_methods.h"
#include "common/tracer.h"
#include "common/voxel_grid_buffers.h"
#include "sort_candidates.h"

namespace ls {

// The exact method (closest hit on the unsorted lists) unless a sorted line
// space and another trace method are given. Either layout: the thesis'
// buffers (with the sorted lists, if any), or the compact layout of the lists
// the method reads (common/compact_line_space.h).
class LineSpaceTracer : public Tracer {
 public:
  // The thesis layout.
  LineSpaceTracer(const GridScene& scene, const VoxelGridBuffers& grid, const LineSpaceBuffers& line_space,
                  const SortedLineSpace* sorted = nullptr, ls_trace_method method = {LS_TRACE_CLOSEST, 2, 1, 0})
      : scene_(scene), grid_(grid), ls_(&line_space), sorted_(sorted), method_(method),
        offset_LS_(line_space.offset_LS.data()), sorted_lists_(sorted != nullptr) {}
  // The compact layout: `lists` encodes the unsorted lists, or with
  // `sorted_lists` a sort's lists; `back` the projection sort's back lists.
  LineSpaceTracer(const GridScene& scene, const VoxelGridBuffers& grid, const CompactLineSpace& lists,
                  bool sorted_lists, const CompactLineSpace* back, ls_trace_method method)
      : scene_(scene), grid_(grid), method_(method), offset_LS_(lists.offset_LS.data()), compact_(&lists),
        compact_back_(back), sorted_lists_(sorted_lists) {}
  Hit closest_hit(const ls_ray& ray, TraceCounters& counters) const override;
  bool occluded(const ls_ray& ray, TraceCounters& counters) const override;
  std::map<std::string, uint64_t> buffer_bytes() const override;

 private:
  // The candidates the method tests in the DDA's current voxel, in the order
  // the ray walks them: entries first, first + step, ... (count of them) of a
  // list of triangle ids, or of a compact list of local indices.
  struct Selection {
    const uint32_t* list;  // triangle ids (thesis layout and voxel lists), else null
    const uint8_t* compact = nullptr;  // compact layout: lsCompact ...
    ls_compact_list compact_list{};    // ... the shaft's list in it,
    const uint32_t* voxel_list = nullptr;  // ... and the voxel's candidates its local indices name
    int64_t first = 0, step = 1;
    uint32_t count = 0;
    bool exact = false;  // the voxel's whole list (fallback) or the exact method: closest hit, triangles
    uint32_t triangle(uint32_t i) const {
      const int64_t at = first + step * static_cast<int64_t>(i);
      if (!compact) return list[at];
      return ls_compact_candidate(compact, compact_list, static_cast<uint32_t>(at), voxel_list);
    }
  };
  Selection select(const ls_ray& ray, const ls_dda& walk, uint32_t voxel, TraceCounters& counters) const;
  // The voxel's whole list, exactly (as the grid tests it).
  Selection voxel_list(uint32_t voxel) const;
  // The shaft's list in the compact layout, walked forwards or backwards.
  Selection compact_shaft(uint32_t voxel, int32_t shaft, bool front_to_back) const;
  bool hit_candidate(const ls_ray& ray, const ls_ray_shear& shear, const ls_dda& walk, const Selection& sel,
                     uint32_t triangle, float& t) const;
  const GridScene& scene_;
  const VoxelGridBuffers& grid_;
  const LineSpaceBuffers* ls_ = nullptr;  // thesis layout
  const SortedLineSpace* sorted_ = nullptr;
  ls_trace_method method_;
  const uint32_t* offset_LS_;  // of the layout in use
  const CompactLineSpace* compact_ = nullptr;  // compact layout
  const CompactLineSpace* compact_back_ = nullptr;
  bool sorted_lists_;
};

}  // namespace ls

#endif
