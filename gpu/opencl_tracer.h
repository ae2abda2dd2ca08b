// opencl_tracer.h: tracing the voxel grid or the line space on an OpenCL device
// (thesis §3.3.1, §3.3.2), a whole frame at once: the same pixels, ids, depths
// and lit masks as common/frame.cpp with reference/trace_grid.cpp or
// reference/trace_linespace.cpp, for every sort and trace method (kernels in
// gpu/kernels/trace.cl).
#ifndef LINESPACE_GPU_OPENCL_TRACER_H
#define LINESPACE_GPU_OPENCL_TRACER_H

#include <memory>
#include <string>
#include <vector>

#include "common/camera_rays.h"
#include "common/compact_line_space.h"
#include "common/frame.h"
#include "common/grid_scene.h"
#include "common/linespace_buffers.h"
#include "common/portable/trace_methods.h"
#include "common/portable/trace_walk.h"
#include "common/tracer.h"
#include "common/voxel_grid_buffers.h"
#include "gpu/kernels/trace_arguments.h"
#include "gpu/opencl_context.h"
#include "gpu/opencl_scan.h"
#include "common/sorted_line_space.h"

namespace ls {

// The device buffers of the structure a trace kernel walks: one per BUFFER
// row of gpu/kernels/trace_arguments.h, named as the row. A buffer the
// structure does not read stays empty (passed as NULL).
struct OpenClStructureBuffers {
#define LS_HOST_BUFFER(type, name) OpenClBuffer name;
#define LS_NO_MEMBER(name, field)
  LS_TRACE_STRUCTURE(LS_NO_MEMBER, LS_HOST_BUFFER)
#undef LS_HOST_BUFFER
#undef LS_NO_MEMBER
};

// How OpenClTracer::render runs a frame's pixels (gpu/kernels/trace.cl):
// every step of a pixel in one work-item (render_pixels), or the wavefront's
// passes over the whole frame (primary hits, the compacted list of shadow
// rays, shading). Both give the same frame to the bit.
enum class OpenClPasses { fused, wavefront };

// Throws ls::Error unless the device can reproduce the host's float results:
// double precision (cl_khr_fp64, for ray_triangle.h's exact fallback) and
// correctly rounded float division and sqrt; then compiles trace.cl.
void opencl_prepare_trace(OpenClContext& ctx);

class OpenClTracer : public Tracer {
 public:
  // Uploads the scene and the structure: the grid alone when `line_space` is
  // null, else the line space (with the grid it falls back to). The scene and
  // buffers must outlive the tracer. With the line space, `sorted` and
  // `method` choose the lists and the trace method as in
  // reference/trace_linespace.h's LineSpaceTracer (null and closest: the exact
  // method on the unsorted lists); the grid ignores them. Throws ls::Error
  // when the device lacks cl_khr_fp64 or correctly rounded float division and
  // sqrt, or memory.
  OpenClTracer(std::shared_ptr<OpenClContext> ctx, const GridScene& scene, const VoxelGridBuffers& grid,
               const LineSpaceBuffers* line_space, const SortedLineSpace* sorted = nullptr,
               ls_trace_method method = {LS_TRACE_CLOSEST, 2, 1, 0});
  // The compact layout, as LineSpaceTracer's: `lists` encodes the unsorted
  // lists, or with `sorted_lists` a sort's; `back` the projection sort's back
  // lists (or null).
  OpenClTracer(std::shared_ptr<OpenClContext> ctx, const GridScene& scene, const VoxelGridBuffers& grid,
               const CompactLineSpace& lists, bool sorted_lists, const CompactLineSpace* back,
               ls_trace_method method);

  // The whole frame of `camera`, run as set_passes says, its rays made on
  // the device by common/portable/pinhole.h (the rays primary_rays makes on the
  // host); render_ms covers handing over the camera, the kernels and reading
  // the results back. Throws ls::Error as primary_rays does for a camera that
  // makes no image or a ray that cannot be traced.
  Frame render(const Camera& camera) const;
  // The same at another image size than the scene's (a preview).
  Frame render(const Camera& camera, ImageSize size) const;
  // The whole frame of `rays` (one per pixel, row-major: any rays, such as the
  // tests' random ones), uploaded; render_ms includes their upload.
  Frame render(const std::vector<ls_ray>& rays) const;
  // The camera rays render(camera) traces, read back (for the tests).
  std::vector<ls_ray> camera_rays(const Camera& camera) const;
  // How render() runs the pixels; the wavefront until set (measured faster on
  // PoCL: docs/opencl.md).
  void set_passes(OpenClPasses passes) { passes_ = passes; }

  // One ray per kernel launch: correct but slow; render() and trace_batch()
  // are the fast paths.
  Hit closest_hit(const ls_ray& ray, TraceCounters& counters) const override;
  bool occluded(const ls_ray& ray, TraceCounters& counters) const override;
  // All rays in one launch (trace.cl's trace_rays), one work-item per ray.
  RayBatch trace_batch(const std::vector<ls_ray>& rays, bool any_hit) const override;
  std::map<std::string, uint64_t> buffer_bytes() const override;

  OpenClContext& context() const { return *ctx_; }

 private:
  // Kernel `name` of trace.cl with the structure's arguments set (by name,
  // trace_arguments.h); the caller sets the kernel's own.
  OpenClKernel kernel_with_structure(const char* name) const;
  // What every structure uploads: the checks, the scene and the grid.
  void upload_scene_and_grid(uint64_t structure_bytes, uint64_t largest_structure_buffer);
  // A frame from `rays` (uploaded) or, when null, from `camera`.
  Frame render_frame(const std::vector<ls_ray>* rays, const ls_pinhole& camera) const;
  // The device buffers of a frame, made at the first frame of a size and
  // kept for the frames after it, so that a frame moves only what changes:
  // the camera (or the rays) to the device, the outputs back.
  struct FrameBuffers {
    size_t capacity = 0;  // pixels the buffers hold: the largest frame so far
    size_t pixels = 0;    // of the frame being traced (at most capacity)
    int width = 0;      // of the frame being traced, for the message of a bad camera ray
    OpenClBuffer rays;  // made at the first frame that comes as rays
    OpenClBuffer camera, bad_pixel, rgb, ids, depth, lit, counters;
    OpenClBuffer counter_sums;  // 4 per work-group of sum_counters
    OpenClKernel render_pixels, sum_counters;
    // The wavefront's: the pixels' states and first shadow slots, made at its
    // first frame; the list of shadow rays (ray, answer, t, counters), grown
    // to the most shadow rays a frame has had.
    OpenClBuffer pixel_states, shadow_start;
    size_t shadow_capacity = 0;
    OpenClBuffer shadow_rays, blocked, shadow_t, shadow_counters;
    OpenClKernel primary_pass, shadow_rays_pass, trace_rays, shade_pass;
    std::unique_ptr<DeviceScan> scan;
  };
  // frames_, for a frame of `pixels` pixels (and its rays): made again only
  // for a frame larger than any before.
  FrameBuffers& frame_buffers(size_t pixels, bool with_rays) const;
  // The frame's pixels into b's outputs and counters, from its rays or its
  // camera (already on the device); each returns the kernels' time in ms.
  double run_fused(FrameBuffers& b, bool with_rays) const;
  double run_wavefront(FrameBuffers& b, bool with_rays) const;
  // The wavefront's buffers, made once for the buffers' capacity.
  void prepare_wavefront(FrameBuffers& b) const;
  // The sums of b's per-pixel counters, added up on the device.
  TraceCounters summed_on_device(FrameBuffers& b) const;
  // Throws the error of primary_rays when the frame's kernel found a camera
  // ray it could not trace (bad_pixel: its least pixel, UINT32_MAX for none).
  void check_camera_rays(const OpenClBuffer& bad_pixel, int width) const;

  std::shared_ptr<OpenClContext> ctx_;
  const GridScene& scene_;
  const VoxelGridBuffers& grid_;
  const LineSpaceBuffers* ls_ = nullptr;  // thesis layout
  const SortedLineSpace* sorted_ = nullptr;
  const CompactLineSpace* compact_ = nullptr;  // compact layout
  const CompactLineSpace* compact_back_ = nullptr;
  bool sorted_lists_ = false;
  ls_trace_method method_;
  // The walk's scalars (its pointers stay null: the buffers are buffers_).
  ls_structure walk_{};
  OpenClStructureBuffers buffers_;
  OpenClBuffer albedo_, lights_, shading_;
  OpenClPasses passes_ = OpenClPasses::wavefront;
  mutable FrameBuffers frames_;  // a cache: render() is const
};

}  // namespace ls

#endif
