// structure_builder.h: the one way every command builds a structure and gets
// its tracers.
//
// A StructureBuilder builds on the chosen backend (reference or opencl) step
// by step, as the thesis does: the voxel grid (§3.1), the line space on top
// of it (§3.2), a sort of its lists (§3.2.3); and it makes a tracer of any
// trace method over the lists built, on the same backend. Both backends build
// the same bits (tests/test_opencl_equivalence.cpp). build_backend
// (backend_factory.h) builds the structure one command line asked for with
// it; dump, explain, accuracy and stress call its steps themselves, because
// they look at the buffers or trace several sorts and layouts of one line
// space.
#ifndef LINESPACE_APP_STRUCTURE_BUILDER_H
#define LINESPACE_APP_STRUCTURE_BUILDER_H

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/structure/render_options.h"
#include "common/compact_line_space.h"
#include "common/frame.h"
#include "common/grid_scene.h"
#include "common/linespace_buffers.h"
#include "common/sorted_line_space.h"
#include "common/tracer.h"
#include "common/voxel_grid_buffers.h"
#include "reference/linespace_build.h"

namespace ls {

class OpenClContext;

// The lists one tracer reads: the grid alone (line_space and compact null),
// or a line space over it in one layout. Thesis layout: `line_space`, with a
// sort's lists in place of the unsorted ones when `sorted` is given. Compact
// layout: `compact` (a sort's lists when `sorted_lists`), with the projection
// sort's `compact_back` lists when given.
struct TraceLists {
  const VoxelGridBuffers* grid = nullptr;
  const LineSpaceBuffers* line_space = nullptr;
  const SortedLineSpace* sorted = nullptr;
  const CompactLineSpace* compact = nullptr;
  const CompactLineSpace* compact_back = nullptr;
  bool sorted_lists = false;

  static TraceLists grid_only(const VoxelGridBuffers& grid) {
    TraceLists l;
    l.grid = &grid;
    return l;
  }
  static TraceLists thesis(const VoxelGridBuffers& grid, const LineSpaceBuffers& line_space,
                           const SortedLineSpace* sorted) {
    TraceLists l = grid_only(grid);
    l.line_space = &line_space;
    l.sorted = sorted;
    l.sorted_lists = sorted != nullptr;
    return l;
  }
  static TraceLists compact_layout(const VoxelGridBuffers& grid, const CompactLineSpace& lists, bool sorted_lists,
                                   const CompactLineSpace* back) {
    TraceLists l = grid_only(grid);
    l.compact = &lists;
    l.compact_back = back;
    l.sorted_lists = sorted_lists;
    return l;
  }
};

class StructureBuilder {
 public:
  // backend: reference or opencl (device: the OpenCL device, "" = default);
  // ls::Error for Embree, which builds no such buffers.
  StructureBuilder(Backend backend, const std::string& device);
  ~StructureBuilder();

  // OpenCL: create the context and compile the build kernels (and the sort's
  // with `with_sort`, the trace kernels with `with_trace`) now, so that a
  // caller can time them apart; the steps below do it on demand otherwise.
  // The reference has nothing to prepare.
  void prepare(bool with_sort, bool with_trace = false);

  VoxelGridBuffers voxelize(const GridScene& scene);
  // Voxels of at least min_candidates candidates get a line space
  // (LineSpaceRule). The reference counts its decisions into `stats`.
  LineSpaceBuffers line_space(const GridScene& scene, const VoxelGridBuffers& grid, uint32_t min_candidates,
                              ShaftClipStats* stats = nullptr);
  SortedLineSpace sort(const GridScene& scene, const LineSpaceBuffers& line_space, SortMethod method);

  // A tracer of `method` over `lists` on this backend: the reference's
  // GridTracer or LineSpaceTracer, or the OpenCL tracer (the lists uploaded,
  // its frames run as `passes` says). The scene and lists must outlive it.
  std::unique_ptr<Tracer> tracer(const GridScene& scene, const TraceLists& lists, ls_trace_method method,
                                 OpenClPasses passes = OpenClPasses::wavefront);

  // Milliseconds of the latest call of each step, by the name every command's
  // output gives it: voxel_grid, line_space, sort; and for OpenCL
  // opencl_setup, all the time spent making the context and the kernels.
  const std::map<std::string, double>& step_ms() const { return step_ms_; }

  // OpenCL: the device's name (the context is made if it is not yet).
  std::string device_name();

 private:
  Backend backend_;
  std::string device_;
  std::shared_ptr<OpenClContext> ctx_;
  bool build_ready_ = false, sort_ready_ = false, trace_ready_ = false;
  std::map<std::string, double> step_ms_;
};

// One frame of `rays` (one per pixel) with `tracer`: on the device in one go
// for the OpenCL tracer, else ray by ray on the host (common/frame.h).
Frame trace_frame(const GridScene& scene, const std::vector<ls_ray>& rays, const Tracer& tracer);

}  // namespace ls

#endif
