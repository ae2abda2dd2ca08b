// render_options.h: what a command asks to be built and traced, as typed
// values.
//
// The command line parses each option once into these (app/options/: the
// spellings, their parsers and the names printed in outputs); from here down
// nothing sees an option's spelling.
#ifndef LINESPACE_APP_RENDER_OPTIONS_H
#define LINESPACE_APP_RENDER_OPTIONS_H

#include <cstdint>
#include <limits>
#include <string>

#include "common/portable/compact_layout.h"
#include "common/portable/trace_methods.h"
#include "common/sorted_line_space.h"
#include "gpu/opencl_tracer.h"

namespace ls {

// Who builds and traces: the single-threaded reference, Embree's BVH (the
// truth), or the OpenCL backend.
enum class Backend { reference, embree, opencl };

// The plain voxel grid, or the line space on top of it.
enum class StructureKind { grid, linespace };

// The line space's buffers: the thesis' four 32-bit buffers
// (common/portable/linespace_layout.h) or the compact layout
// (common/portable/compact_layout.h); the same candidates for every ray.
enum class Layout { thesis = LS_LAYOUT_THESIS, compact = LS_LAYOUT_COMPACT };

// The voxels of fewer candidates than this keep their voxel list under
// --line-space auto (measured: docs/line_space_rule.md).
constexpr uint32_t kAutoLineSpaceMinCandidates = 16;

// Which voxels get a line space (docs/line_space_rule.md): the build gives one
// to the voxels of at least min_candidates() candidates
// (ls_voxel_gets_line_space, common/portable/linespace_layout.h).
//   automatic  the measured rule (kAutoLineSpaceMinCandidates);
//   all        every non-empty voxel: the thesis' rule;
//   none       no voxel: the line space traces as the plain grid;
//   at_least   voxels of at least `count` candidates.
struct LineSpaceRule {
  enum class Kind { automatic, all, none, at_least };
  Kind kind = Kind::automatic;
  uint32_t count = 0;  // at_least only (>= 1)

  static LineSpaceRule all_voxels() { return {Kind::all, 0}; }
  uint32_t min_candidates() const {
    switch (kind) {
      case Kind::all: return 1;
      case Kind::none: return std::numeric_limits<uint32_t>::max();
      case Kind::at_least: return count;
      case Kind::automatic: break;
    }
    return kAutoLineSpaceMinCandidates;
  }
  bool operator==(const LineSpaceRule& o) const { return kind == o.kind && count == o.count; }
};

struct RenderOptions {
  Backend backend = Backend::reference;
  StructureKind structure = StructureKind::linespace;
  LineSpaceRule line_space;                              // which voxels get one
  Layout layout = Layout::compact;                       // the line space's buffers
  std::string device;                                    // opencl: --device NAME|INDEX ("" = default)
  OpenClPasses opencl_passes = OpenClPasses::wavefront;  // opencl: gpu/opencl_tracer.h
  SortMethod sort = SortMethod::none;                    // the order of each shaft's candidates
  // The trace method (LS_TRACE_*) and its parameters: first-nk's k and
  // min_candidates, the plane variant of first-candidate and first-nk.
  ls_trace_method trace{LS_TRACE_CLOSEST, 2, 1, 0};
};

// The defaults, with this backend and structure.
inline RenderOptions render_options(Backend backend, StructureKind structure = StructureKind::linespace) {
  RenderOptions o;
  o.backend = backend;
  o.structure = structure;
  return o;
}

}  // namespace ls

#endif
