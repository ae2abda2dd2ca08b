// opencl_tracer.cpp: host side of gpu/kernels/trace.cl.
#include "opencl_tracer.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <type_traits>

#include <fmt/format.h>

#include "common/buffer_bytes.h"
#include "common/elapsed.h"
#include "common/error.h"
#include "common/portable/pixel.h"
#include "common/portable/trace_walk.h"
#include "common/walk_structure.h"

namespace ls {
namespace {

// Records of 4 counters (rays, triangle tests, shaft lookups, fallbacks),
// summed: the kernels' per-ray counters, or sum_counters' per-group sums.
template <typename Count>
TraceCounters summed_counters(const std::vector<Count>& c) {
  TraceCounters sum;
  for (size_t i = 0; i + 3 < c.size(); i += 4) {
    sum.rays += c[i];
    sum.triangle_tests += c[i + 1];
    sum.shaft_lookups += c[i + 2];
    sum.shaft_fallbacks += c[i + 3];
  }
  return sum;
}

// Work-groups of sum_counters: enough to keep every compute unit busy.
constexpr size_t kCounterGroups = 64;

static_assert(sizeof(ls_ray) == 8 * sizeof(float) && std::is_trivially_copyable_v<ls_ray>,
              "trace.cl reads a ray as 8 floats: o, d, tmin, tmax");
static_assert(sizeof(ls_vec3f) == 3 * sizeof(float) && std::is_trivially_copyable_v<ls_vec3f>,
              "trace.cl reads vectors as 3 floats (triangles: 9 floats each)");
static_assert(std::is_trivially_copyable_v<ls_shading> && std::is_trivially_copyable_v<ls_light> &&
                  std::is_trivially_copyable_v<ls_pinhole>,
              "ls_shading, ls_light and ls_pinhole are uploaded as bytes");

std::vector<float> floats_of(const std::vector<ls_ray>& rays) {
  std::vector<float> out(8 * rays.size());
  if (!rays.empty()) std::memcpy(out.data(), rays.data(), out.size() * sizeof(float));
  return out;
}

}  // namespace

void opencl_prepare_trace(OpenClContext& ctx) {
  const OpenClDeviceInfo& d = ctx.device();
  if (!d.fp64)
    throw Error("OpenCL device " + d.name +
                " does not support double precision (cl_khr_fp64), which the watertight ray-triangle test "
                "(common/portable/ray_triangle.h) needs for its exact fallback; choose another --device");
  if (!d.correctly_rounded_sqrt)
    throw Error("OpenCL device " + d.name +
                " has no correctly rounded float division and sqrt (CL_FP_CORRECTLY_ROUNDED_DIVIDE_SQRT), so its "
                "images could not match the reference; choose another --device");
  ctx.kernel("trace.cl", "render_pixels");
}

OpenClTracer::OpenClTracer(std::shared_ptr<OpenClContext> ctx, const GridScene& scene, const VoxelGridBuffers& grid,
                           const LineSpaceBuffers* line_space, const SortedLineSpace* sorted, ls_trace_method method)
    : ctx_(std::move(ctx)),
      scene_(scene),
      grid_(grid),
      ls_(line_space),
      sorted_(line_space ? sorted : nullptr),
      sorted_lists_(sorted_ != nullptr),
      method_(line_space ? method : ls_trace_method{LS_TRACE_CLOSEST, 2, 1, 0}) {
  if (sorted_ && (sorted_->lsCandList.size() != ls_->lsCandList.size() ||
                  (has_back_lists(sorted_->method) &&
                   sorted_->lsCandListBack.size() != ls_->lsCandList.size())))
    throw Error("OpenCL tracer: the sorted lists do not belong to the line space");
  require_lists_of_method(method_.method, sorted_);
  const bool has_back = sorted_ && !sorted_->lsCandListBack.empty();
  // The walk's scalars as the reference's (a line space without any voxel
  // that has one walks as the grid, linespace_buffers.h).
  walk_ = ls_ ? thesis_walk_structure(scene_, grid_, *ls_, sorted_, method_) : grid_walk_structure(scene_, grid_);
  uint64_t bytes = 0, largest = 0;
  if (ls_) {
    bytes += (ls_->offset_LS.size() + ls_->lineSpaces.size() + ls_->offset_LSCandList.size() + ls_->lsCandList.size()) * 4;
    largest = std::max<uint64_t>({uint64_t{ls_->lineSpaces.size() * 4}, uint64_t{ls_->lsCandList.size() * 4}});
    if (has_back) bytes += sorted_->lsCandListBack.size() * 4;
  }
  upload_scene_and_grid(bytes, largest);
  if (!ls_) return;  // the grid reads no line space buffer
  buffers_.offset_LS = ctx_->buffer_from(ls_->offset_LS, "offset_LS");
  buffers_.lineSpaces = ctx_->buffer_from(ls_->lineSpaces, "lineSpaces");
  buffers_.offset_LSCandList = ctx_->buffer_from(ls_->offset_LSCandList, "offset_LSCandList");
  // A sorted list replaces the unsorted one (the reference reads only the sorted lists then).
  buffers_.lsCandList = ctx_->buffer_from(sorted_ ? sorted_->lsCandList : ls_->lsCandList,
                                          sorted_ ? "lsCandList (sorted)" : "lsCandList");
  if (has_back) buffers_.lsCandListBack = ctx_->buffer_from(sorted_->lsCandListBack, "lsCandListBack");
}

OpenClTracer::OpenClTracer(std::shared_ptr<OpenClContext> ctx, const GridScene& scene, const VoxelGridBuffers& grid,
                           const CompactLineSpace& lists, bool sorted_lists, const CompactLineSpace* back,
                           ls_trace_method method)
    : ctx_(std::move(ctx)),
      scene_(scene),
      grid_(grid),
      compact_(&lists),
      compact_back_(back),
      sorted_lists_(sorted_lists),
      method_(method) {
  walk_ = compact_walk_structure(scene_, grid_, lists, sorted_lists_, back, method_);
  uint64_t bytes = lists.bytes() + (back ? back->bytes() : 0);
  uint64_t largest = std::max<uint64_t>(lists.lsCompact.size(), back ? back->lsCompact.size() : 0);
  upload_scene_and_grid(bytes, largest);
  // Device buffers take no zero sizes: an all-voxel-list line space has no
  // records (and reads none), so its record buffers stay unset.
  auto records = [this](const CompactLineSpace& c, const char* name) {
    return c.lsCompact.empty() ? OpenClBuffer() : ctx_->buffer(c.lsCompact.size(), name, c.lsCompact.data());
  };
  buffers_.offset_LS = ctx_->buffer_from(lists.offset_LS, "offset_LS (compact)");
  buffers_.lsCompact = records(lists, "lsCompact");
  if (!back) return;
  buffers_.offset_LSBack = ctx_->buffer_from(back->offset_LS, "offset_LSBack");
  buffers_.lsCompactBack = records(*back, "lsCompactBack");
}

void OpenClTracer::upload_scene_and_grid(uint64_t structure_bytes, uint64_t largest_structure_buffer) {
  if (method_.k < 1) throw Error("OpenCL tracer: k must be at least 1");
  opencl_prepare_trace(*ctx_);
  const OpenClDeviceInfo& d = ctx_->device();
  // The device's layout of what the host uploads as bytes.
  {
    OpenClKernel sizes = ctx_->kernel("trace.cl", "layout_sizes");
    const OpenClBuffer out = ctx_->buffer(24, "layout sizes");
    sizes
        .arg("out", out);
    ctx_->run(sizes, 1);
    uint32_t got[6] = {0, 0, 0, 0, 0, 0};
    ctx_->read(out, got, sizeof(got));
    if (got[0] != sizeof(ls_shading) || got[1] != sizeof(ls_ray) || got[2] != sizeof(ls_light) ||
        got[3] != sizeof(ls_vec3f) || got[4] != sizeof(ls_pinhole) || got[5] != sizeof(ls_pixel))
      throw Error(fmt::format("OpenCL device {}: struct layouts differ from the host's (ls_shading {} vs {} bytes, "
                              "ls_ray {} vs {}, ls_light {} vs {}, ls_vec3f {} vs {}, ls_pinhole {} vs {}, "
                              "ls_pixel {} vs {})",
                              d.name, got[0], sizeof(ls_shading), got[1], sizeof(ls_ray), got[2], sizeof(ls_light),
                              got[3], sizeof(ls_vec3f), got[4], sizeof(ls_pinhole), got[5], sizeof(ls_pixel)));
  }
  const uint64_t triangle_bytes = scene_.triangle_vertices.size() * sizeof(ls_vec3f);
  const uint64_t bytes = triangle_bytes + scene_.albedo.size() * sizeof(ls_vec3f) +
                         scene_.lights.size() * sizeof(ls_light) +
                         (grid_.offset_VoxelCandList.size() + grid_.voxelCandList.size()) * 4 + structure_bytes;
  const uint64_t largest =
      std::max<uint64_t>({triangle_bytes, grid_.voxelCandList.size() * 4, largest_structure_buffer});
  ctx_->require_memory(bytes, largest, "tracing this structure");
  buffers_.offset_VoxelCandList = ctx_->buffer_from(grid_.offset_VoxelCandList, "offset_VoxelCandList");
  buffers_.voxelCandList = ctx_->buffer_from(grid_.voxelCandList, "voxelCandList");
  if (!grid_.emptyDistance.empty()) buffers_.emptyDistance = ctx_->buffer_from(grid_.emptyDistance, "emptyDistance");
  buffers_.triangles = ctx_->buffer_from(scene_.triangle_vertices, "triangles");
  albedo_ = ctx_->buffer_from(scene_.albedo, "albedo");
  lights_ = ctx_->buffer_from(scene_.lights, "lights");
  shading_ = ctx_->buffer(sizeof(ls_shading), "shading", &scene_.shading);
}

namespace {

// Sets the structure's kernel arguments, the rows of trace_arguments.h's
// table by name: the scalars from the walk's ls_structure, the buffers from
// OpenClStructureBuffers.
void set_structure_arguments(OpenClKernel& k, const ls_structure& S, const OpenClStructureBuffers& b) {
#define LS_SET_SCALAR(name, field)                                                                      \
  static_assert(std::is_same_v<std::remove_cv_t<std::remove_reference_t<decltype(S.field)>>, ls_i32>, \
                #name ": an ls_i32 field");                                                           \
  k.arg(#name, cl_int{S.field});
#define LS_SET_BUFFER(type, name)                                                                     \
  static_assert(std::is_same_v<decltype(S.name), const type*>, #name ": the field's type is the row's"); \
  k.arg(#name, b.name);
  LS_TRACE_STRUCTURE(LS_SET_SCALAR, LS_SET_BUFFER)
#undef LS_SET_SCALAR
#undef LS_SET_BUFFER
}

}  // namespace

OpenClKernel OpenClTracer::kernel_with_structure(const char* name) const {
  OpenClKernel k = ctx_->kernel("trace.cl", name);
  set_structure_arguments(k, walk_, buffers_);
  return k;
}

Frame OpenClTracer::render(const Camera& camera) const { return render(camera, scene_.image_size()); }

Frame OpenClTracer::render(const Camera& camera, ImageSize size) const {
  return render_frame(nullptr, pinhole_camera(camera, scene_, size));
}

Frame OpenClTracer::render(const std::vector<ls_ray>& rays) const {
  const size_t pixels = static_cast<size_t>(scene_.width) * scene_.height;
  if (rays.size() != pixels)
    throw Error(fmt::format("OpenCL render: {} rays for {} pixels", rays.size(), pixels));
  ls_pinhole size_only{};  // the kernel reads no camera when it has rays
  size_only.width = scene_.width;
  size_only.height = scene_.height;
  return render_frame(&rays, size_only);
}

void OpenClTracer::check_camera_rays(const OpenClBuffer& bad_pixel, int width) const {
  cl_uint p = 0;
  ctx_->read(bad_pixel, &p, sizeof(p));
  if (p != UINT32_MAX) throw_bad_camera_ray(static_cast<int>(p % width), static_cast<int>(p / width));
}

OpenClTracer::FrameBuffers& OpenClTracer::frame_buffers(size_t pixels, bool with_rays) const {
  // The buffers are kept for the largest frame so far: a smaller one (view's
  // preview while moving) uses their beginning, so switching between the
  // preview and the full frame allocates nothing.
  if (pixels > frames_.capacity) {
    if (pixels > UINT32_MAX) throw Error("OpenCL render: too many pixels");
    frames_ = FrameBuffers();
    ctx_->require_memory(pixels * (3 + 4 + 4 + 4 + 16), pixels * 16, "rendering this frame");
    frames_.capacity = pixels;
    frames_.camera = ctx_->buffer(sizeof(ls_pinhole), "camera");
    frames_.bad_pixel = ctx_->buffer(sizeof(cl_uint), "bad pixel");
    frames_.rgb = ctx_->buffer(3 * pixels, "rgb");
    frames_.ids = ctx_->buffer(4 * pixels, "ids");
    frames_.depth = ctx_->buffer(4 * pixels, "depth");
    frames_.lit = ctx_->buffer(4 * pixels, "lit lights");
    frames_.counters = ctx_->buffer(16 * pixels, "counters");
    frames_.counter_sums = ctx_->buffer(4 * kCounterGroups * sizeof(cl_ulong), "counter sums");
    frames_.render_pixels = ctx_->kernel("trace.cl", "render_pixels");
    frames_.sum_counters = ctx_->kernel("trace.cl", "sum_counters");
  }
  frames_.pixels = pixels;
  if (with_rays && !frames_.rays.get()) {
    const size_t bytes = frames_.capacity * sizeof(ls_ray);
    ctx_->require_memory(bytes, bytes, "uploading the rays of this frame");
    frames_.rays = ctx_->buffer(bytes, "primary rays");
  }
  return frames_;
}

Frame OpenClTracer::render_frame(const std::vector<ls_ray>* rays, const ls_pinhole& camera) const {
  // The frame's size is the camera's (the scene's, or a preview's).
  Frame frame;
  frame.width = camera.width;
  frame.height = camera.height;
  const size_t pixels = static_cast<size_t>(camera.width) * camera.height;
  FrameBuffers& b = frame_buffers(pixels, rays != nullptr);
  b.width = camera.width;

  const auto start = std::chrono::steady_clock::now();
  // What changes per frame goes to the device: the camera (or the rays), and
  // "no pixel with a bad camera ray yet".
  if (rays) ctx_->write(b.rays, rays->data(), pixels * sizeof(ls_ray));
  else ctx_->write(b.camera, &camera, sizeof(camera));
  const cl_uint none = UINT32_MAX;
  ctx_->write(b.bad_pixel, &none, sizeof(none));
  frame.kernel_ms = passes_ == OpenClPasses::fused ? run_fused(b, rays != nullptr) : run_wavefront(b, rays != nullptr);

  frame.rgb = ctx_->read_vector<uint8_t>(b.rgb, 3 * pixels);
  frame.ids = ctx_->read_vector<uint32_t>(b.ids, pixels);
  frame.depth = ctx_->read_vector<float>(b.depth, pixels);
  frame.lit_lights = ctx_->read_vector<uint32_t>(b.lit, pixels);
  frame.counters = summed_on_device(b);
  frame.render_ms = ms_since(start);
  return frame;
}

TraceCounters OpenClTracer::summed_on_device(FrameBuffers& b) const {
  OpenClKernel& k = b.sum_counters;
  const size_t local = ctx_->group_size(k, 64);
  k
      .arg("count", static_cast<cl_uint>(b.pixels))
      .arg("counters", b.counters)
      .arg("partial", b.counter_sums)
      .arg("sums", OpenClKernel::LocalBytes{4 * local * sizeof(cl_ulong)});
  ctx_->run(k, kCounterGroups * local, local);
  return summed_counters(ctx_->read_vector<cl_ulong>(b.counter_sums, 4 * kCounterGroups));
}

// Work-groups of 64 work-items (or the most the kernel allows): on PoCL's 2
// CPU threads 8-12% faster than letting the runtime choose (render_pixels,
// teapot, 850 x 850: kernel 162 ms at 64, 164 at 8, 166 at 1, 178 with no
// local size); for the wavefront's passes no other size was faster on all of
// cornell, the teapot and the bunny, and no local size 8% slower on the
// teapot (docs/opencl.md). 64 is also a common good size on GPUs. The
// images do not depend on it.
constexpr size_t kGroupSize = 64;

double OpenClTracer::run_fused(FrameBuffers& b, bool with_rays) const {
  OpenClKernel& k = b.render_pixels;
  set_structure_arguments(k, walk_, buffers_);
  const cl_uint pixel_count = static_cast<cl_uint>(b.pixels), light_count = static_cast<cl_uint>(scene_.lights.size());
  const OpenClBuffer no_rays;
  k
      .arg("pixel_count", pixel_count)
      .arg("rays", with_rays ? b.rays : no_rays)
      .arg("camera", b.camera)
      .arg("bad_pixel", b.bad_pixel)
      .arg("albedo", albedo_)
      .arg("lights", lights_)
      .arg("light_count", light_count)
      .arg("shading", shading_)
      .arg("rgb", b.rgb)
      .arg("ids", b.ids)
      .arg("depth", b.depth)
      .arg("lit_lights", b.lit)
      .arg("counters", b.counters);
  const double ms = ctx_->run_timed(k, b.pixels, ctx_->group_size(k, kGroupSize));
  check_camera_rays(b.bad_pixel, b.width);
  return ms;
}

void OpenClTracer::prepare_wavefront(FrameBuffers& b) const {
  if (b.scan) return;
  ctx_->require_memory(b.capacity * (sizeof(ls_pixel) + 4), b.capacity * sizeof(ls_pixel), "the wavefront's pixel states");
  b.pixel_states = ctx_->buffer(b.capacity * sizeof(ls_pixel), "pixel states");
  b.shadow_start = ctx_->buffer(b.capacity * 4, "first shadow ray of each pixel");
  b.primary_pass = ctx_->kernel("trace.cl", "primary_pass");
  b.shadow_rays_pass = ctx_->kernel("trace.cl", "shadow_rays_pass");
  b.trace_rays = ctx_->kernel("trace.cl", "trace_rays");
  b.shade_pass = ctx_->kernel("trace.cl", "shade_pass");
  b.scan = std::make_unique<DeviceScan>(*ctx_);
}

double OpenClTracer::run_wavefront(FrameBuffers& b, bool with_rays) const {
  prepare_wavefront(b);
  const cl_uint pixel_count = static_cast<cl_uint>(b.pixels), light_count = static_cast<cl_uint>(scene_.lights.size());
  const OpenClBuffer no_rays;
  // 1. Every pixel's primary hit and state, and how many shadow rays it needs.
  OpenClKernel& primary = b.primary_pass;
  set_structure_arguments(primary, walk_, buffers_);
  primary
      .arg("pixel_count", pixel_count)
      .arg("rays", with_rays ? b.rays : no_rays)
      .arg("camera", b.camera)
      .arg("bad_pixel", b.bad_pixel)
      .arg("lights", lights_)
      .arg("light_count", light_count)
      .arg("shading", shading_)
      .arg("pixels", b.pixel_states)
      .arg("shadow_start", b.shadow_start)
      .arg("counters", b.counters);
  double ms = ctx_->run_timed(primary, b.pixels, ctx_->group_size(primary, kGroupSize));
  check_camera_rays(b.bad_pixel, b.width);
  // 2. The counts become each pixel's first slot in the frame's list of shadow rays.
  const uint64_t shadow_rays = b.scan->exclusive(b.shadow_start, b.pixels);
  if (shadow_rays > UINT32_MAX) throw Error("OpenCL render: more than 2^32 shadow rays in one frame");
  if (shadow_rays > b.shadow_capacity) {
    ctx_->require_memory(shadow_rays * (sizeof(ls_ray) + 4 + 4 + 16), shadow_rays * sizeof(ls_ray),
                         "the shadow rays of this frame");
    for (OpenClBuffer* old : {&b.shadow_rays, &b.blocked, &b.shadow_t, &b.shadow_counters}) *old = OpenClBuffer();
    b.shadow_rays = ctx_->buffer(shadow_rays * sizeof(ls_ray), "shadow rays");
    b.blocked = ctx_->buffer(shadow_rays * 4, "shadow ray blocked");
    b.shadow_t = ctx_->buffer(shadow_rays * 4, "shadow ray t");
    b.shadow_counters = ctx_->buffer(shadow_rays * 16, "shadow ray counters");
    b.shadow_capacity = shadow_rays;
  }
  // 3. The shadow rays, into the list.
  b.shadow_rays_pass
      .arg("pixel_count", pixel_count)
      .arg("lights", lights_)
      .arg("light_count", light_count)
      .arg("shading", shading_)
      .arg("pixels", b.pixel_states)
      .arg("shadow_start", b.shadow_start)
      .arg("shadow_rays", b.shadow_rays);
  ms += ctx_->run_timed(b.shadow_rays_pass, b.pixels, ctx_->group_size(b.shadow_rays_pass, kGroupSize));
  // 4. Any hit for each.
  OpenClKernel& shadows = b.trace_rays;
  set_structure_arguments(shadows, walk_, buffers_);
  shadows
      .arg("ray_count", static_cast<cl_uint>(shadow_rays))
      .arg("rays", b.shadow_rays)
      .arg("occluded", cl_int{1})
      .arg("t_out", b.shadow_t)
      .arg("primitive_out", b.blocked)
      .arg("counters", b.shadow_counters);
  ms += ctx_->run_timed(shadows, shadow_rays, ctx_->group_size(shadows, kGroupSize));
  // 5. Each pixel takes its answers in light order, and writes its outputs.
  b.shade_pass
      .arg("pixel_count", pixel_count)
      .arg("albedo", albedo_)
      .arg("lights", lights_)
      .arg("light_count", light_count)
      .arg("shading", shading_)
      .arg("pixels", b.pixel_states)
      .arg("shadow_start", b.shadow_start)
      .arg("blocked", b.blocked)
      .arg("shadow_counters", b.shadow_counters)
      .arg("rgb", b.rgb)
      .arg("ids", b.ids)
      .arg("depth", b.depth)
      .arg("lit_lights", b.lit)
      .arg("counters", b.counters);
  ms += ctx_->run_timed(b.shade_pass, b.pixels, ctx_->group_size(b.shade_pass, kGroupSize));
  return ms;
}

std::vector<ls_ray> OpenClTracer::camera_rays(const Camera& camera) const {
  const ls_pinhole c = pinhole_camera(camera, scene_);
  const size_t pixels = static_cast<size_t>(scene_.width) * scene_.height;
  OpenClKernel k = ctx_->kernel("trace.cl", "camera_rays");
  const cl_uint none = UINT32_MAX;
  const OpenClBuffer camera_buffer = ctx_->buffer(sizeof(c), "camera", &c);
  const OpenClBuffer bad_pixel = ctx_->buffer(sizeof(none), "bad pixel", &none);
  const OpenClBuffer out = ctx_->buffer(pixels * sizeof(ls_ray), "camera rays");
  k
      .arg("pixel_count", static_cast<cl_uint>(pixels))
      .arg("camera", camera_buffer)
      .arg("bad_pixel", bad_pixel)
      .arg("rays", out);
  ctx_->run(k, pixels);
  check_camera_rays(bad_pixel, scene_.width);
  return ctx_->read_vector<ls_ray>(out, pixels);
}

RayBatch OpenClTracer::trace_batch(const std::vector<ls_ray>& rays, bool any_hit) const {
  RayBatch batch;
  if (rays.empty()) return batch;
  OpenClKernel k = kernel_with_structure("trace_rays");
  const size_t n = rays.size();
  const OpenClBuffer ray_buffer = ctx_->buffer_from(floats_of(rays), "rays");
  const OpenClBuffer t_out = ctx_->buffer(4 * n, "t");
  const OpenClBuffer p_out = ctx_->buffer(4 * n, "primitive");
  const OpenClBuffer c_out = ctx_->buffer(16 * n, "counters");
  const cl_uint count = static_cast<cl_uint>(n);
  const cl_int mode = any_hit ? 1 : 0;
  k
      .arg("ray_count", count)
      .arg("rays", ray_buffer)
      .arg("occluded", mode)
      .arg("t_out", t_out)
      .arg("primitive_out", p_out)
      .arg("counters", c_out);
  batch.kernel_ms = ctx_->run_timed(k, n, ctx_->group_size(k, 64));
  const std::vector<float> t = ctx_->read_vector<float>(t_out, n);
  const std::vector<uint32_t> p = ctx_->read_vector<uint32_t>(p_out, n);
  const std::vector<uint32_t> c = ctx_->read_vector<uint32_t>(c_out, 4 * n);
  if (any_hit) batch.blocked.resize(n);
  else batch.hits.resize(n);
  for (size_t r = 0; r < n; ++r) {
    if (any_hit) batch.blocked[r] = p[r] != 0;
    else batch.hits[r] = Hit{t[r], p[r]};
  }
  batch.counters = summed_counters(c);
  return batch;
}

Hit OpenClTracer::closest_hit(const ls_ray& ray, TraceCounters& counters) const {
  const RayBatch b = trace_batch({ray}, false);
  counters += b.counters;
  return b.hits[0];
}

bool OpenClTracer::occluded(const ls_ray& ray, TraceCounters& counters) const {
  const RayBatch b = trace_batch({ray}, true);
  counters += b.counters;
  return b.blocked[0] != 0;
}

std::map<std::string, uint64_t> OpenClTracer::buffer_bytes() const {
  return line_space_buffer_bytes(scene_, grid_, ls_, sorted_, compact_, compact_back_);
}

}  // namespace ls
