// opencl_tracer.cpp: host side of gpu/kernels/trace.cl.
#include "opencl_tracer.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <type_traits>

#include <fmt/format.h>

#include "common/error.h"
#include "common/trace_walk.h"

namespace ls {
namespace {

// The kernels' per-ray counters (4 per work-item: rays, triangle tests, shaft
// lookups, fallbacks), summed.
TraceCounters summed_counters(const std::vector<uint32_t>& c) {
  TraceCounters sum;
  for (size_t i = 0; i + 3 < c.size(); i += 4) {
    sum.rays += c[i];
    sum.triangle_tests += c[i + 1];
    sum.shaft_lookups += c[i + 2];
    sum.shaft_fallbacks += c[i + 3];
  }
  return sum;
}

static_assert(sizeof(ls_ray) == 8 * sizeof(float) && std::is_trivially_copyable_v<ls_ray>,
              "trace.cl reads a ray as 8 floats: o, d, tmin, tmax");
static_assert(sizeof(ls_vec3f) == 3 * sizeof(float), "trace.cl reads vectors as 3 floats");
static_assert(std::is_trivially_copyable_v<ls_shading>, "ls_shading is uploaded as bytes");

std::vector<float> floats_of(const std::vector<ls_vec3f>& v) {
  std::vector<float> out(3 * v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    out[3 * i + 0] = v[i].x;
    out[3 * i + 1] = v[i].y;
    out[3 * i + 2] = v[i].z;
  }
  return out;
}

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
                "(common/ray_triangle.h) needs for its exact fallback; choose another --device");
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
      method_(line_space ? method : ls_trace_method{LS_TRACE_CLOSEST, 2, 1, 0}),
      // A line space without any voxel that has one walks as the grid (linespace_buffers.h).
      walks_line_space_(line_space && any_line_space(line_space->offset_LS)) {
  if (sorted_ && (sorted_->lsCandList.size() != ls_->lsCandList.size() ||
                  (has_back_lists(sorted_->method) &&
                   sorted_->lsCandListBack.size() != ls_->lsCandList.size())))
    throw Error("OpenCL tracer: the sorted lists do not belong to the line space");
  require_lists_of_method(method_.method, sorted_);
  uint64_t bytes = 0, largest = 0;
  if (ls_) {
    bytes += (ls_->offset_LS.size() + ls_->lineSpaces.size() + ls_->offset_LSCandList.size() + ls_->lsCandList.size()) * 4;
    largest = std::max<uint64_t>({uint64_t{ls_->lineSpaces.size() * 4}, uint64_t{ls_->lsCandList.size() * 4}});
    if (sorted_ && !sorted_->lsCandListBack.empty()) bytes += sorted_->lsCandListBack.size() * 4;
  }
  upload_scene_and_grid(bytes, largest);
  if (ls_) {
    offLS_ = ctx_->buffer_from(ls_->offset_LS, "offset_LS");
    lineSpaces_ = ctx_->buffer_from(ls_->lineSpaces, "lineSpaces");
    offLSCand_ = ctx_->buffer_from(ls_->offset_LSCandList, "offset_LSCandList");
    // A sorted list replaces the unsorted one (the reference reads only the sorted lists then).
    lsCand_ = ctx_->buffer_from(sorted_ ? sorted_->lsCandList : ls_->lsCandList,
                                sorted_ ? "lsCandList (sorted)" : "lsCandList");
    if (sorted_ && !sorted_->lsCandListBack.empty())
      lsCandBack_ = ctx_->buffer_from(sorted_->lsCandListBack, "lsCandListBack");
    else
      lsCandBack_ = ctx_->buffer(8, "lsCandListBack (unused)");
  } else {  // unused by the grid kernels, but every argument needs a buffer
    offLS_ = ctx_->buffer(8, "offset_LS (unused)");
    lineSpaces_ = ctx_->buffer(8, "lineSpaces (unused)");
    offLSCand_ = ctx_->buffer(8, "offset_LSCandList (unused)");
    lsCand_ = ctx_->buffer(8, "lsCandList (unused)");
    lsCandBack_ = ctx_->buffer(8, "lsCandListBack (unused)");
  }
  lsCompact_ = ctx_->buffer(8, "lsCompact (unused)");
  offLSBack_ = ctx_->buffer(8, "offset_LSBack (unused)");
  lsCompactBack_ = ctx_->buffer(8, "lsCompactBack (unused)");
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
      method_(method),
      walks_line_space_(any_line_space(lists.offset_LS)) {
  uint64_t bytes = lists.bytes() + (back ? back->bytes() : 0);
  uint64_t largest = std::max<uint64_t>(lists.lsCompact.size(), back ? back->lsCompact.size() : 0);
  upload_scene_and_grid(bytes, largest);
  // Device buffers take no zero sizes: an all-voxel-list line space has no records.
  auto bytes_or_unused = [this](const CompactLineSpace* c, const char* name) {
    if (!c || c->lsCompact.empty()) return ctx_->buffer(8, name);
    return ctx_->buffer(c->lsCompact.size(), name, c->lsCompact.data());
  };
  offLS_ = ctx_->buffer_from(lists.offset_LS, "offset_LS (compact)");
  lsCompact_ = bytes_or_unused(&lists, "lsCompact");
  offLSBack_ = back ? ctx_->buffer_from(back->offset_LS, "offset_LSBack") : ctx_->buffer(8, "offset_LSBack (unused)");
  lsCompactBack_ = bytes_or_unused(back, "lsCompactBack");
  lineSpaces_ = ctx_->buffer(8, "lineSpaces (unused)");
  offLSCand_ = ctx_->buffer(8, "offset_LSCandList (unused)");
  lsCand_ = ctx_->buffer(8, "lsCandList (unused)");
  lsCandBack_ = ctx_->buffer(8, "lsCandListBack (unused)");
}

void OpenClTracer::upload_scene_and_grid(uint64_t structure_bytes, uint64_t largest_structure_buffer) {
  if (method_.k < 1) throw Error("OpenCL tracer: k must be at least 1");
  opencl_prepare_trace(*ctx_);
  const OpenClDeviceInfo& d = ctx_->device();
  // The device's layout of what the host uploads as bytes.
  {
    OpenClKernel sizes = ctx_->kernel("trace.cl", "layout_sizes");
    const OpenClBuffer out = ctx_->buffer(8, "layout sizes");
    sizes.args(out);
    ctx_->run(sizes, 1);
    uint32_t got[2] = {0, 0};
    ctx_->read(out, got, sizeof(got));
    if (got[0] != sizeof(ls_shading) || got[1] != sizeof(ls_ray))
      throw Error(fmt::format("OpenCL device {}: struct layouts differ from the host's (ls_shading {} vs {} bytes, "
                              "ls_ray {} vs {} bytes)",
                              d.name, got[0], sizeof(ls_shading), got[1], sizeof(ls_ray)));
  }
  const std::vector<float> triangles = floats_of(scene_.triangle_vertices);
  const std::vector<float> albedo = floats_of(scene_.albedo);
  std::vector<float> lights;
  for (const ls_light& l : scene_.lights)
    for (float f : {l.position.x, l.position.y, l.position.z, l.color.x, l.color.y, l.color.z}) lights.push_back(f);
  const uint64_t bytes = (triangles.size() + albedo.size() + lights.size()) * 4 +
                         (grid_.offset_VoxelCandList.size() + grid_.voxelCandList.size()) * 4 + structure_bytes;
  const uint64_t largest =
      std::max<uint64_t>({triangles.size() * 4, grid_.voxelCandList.size() * 4, largest_structure_buffer});
  ctx_->require_memory(bytes, largest, "tracing this structure");
  offV_ = ctx_->buffer_from(grid_.offset_VoxelCandList, "offset_VoxelCandList");
  cand_ = ctx_->buffer_from(grid_.voxelCandList, "voxelCandList");
  triangles_ = ctx_->buffer_from(triangles, "triangles");
  albedo_ = ctx_->buffer_from(albedo, "albedo");
  lights_ = ctx_->buffer_from(lights, "lights");
  shading_ = ctx_->buffer(sizeof(ls_shading), "shading", &scene_.shading);
}

OpenClKernel OpenClTracer::kernel_with_structure(const char* name) const {
  OpenClKernel k = ctx_->kernel("trace.cl", name);
  const ls_grid& g = scene_.grid;
  const bool line_space = ls_ || compact_;
  const cl_int structure = walks_line_space_ ? LS_STRUCTURE_LINE_SPACE : LS_STRUCTURE_GRID;
  const cl_int shafts = line_space ? ls_shaft_count(g.patches) : 0;
  const cl_int sorted = sorted_lists_ ? 1 : 0;
  const cl_int has_back = (sorted_ && !sorted_->lsCandListBack.empty()) || compact_back_ ? 1 : 0;
  const cl_int layout = compact_ ? LS_LAYOUT_COMPACT : LS_LAYOUT_THESIS;
  k.args(cl_int{g.res[0]}, cl_int{g.res[1]}, cl_int{g.res[2]}, cl_int{g.voxel_units}, cl_int{g.patches}, structure,
         offV_, cand_, offLS_, lineSpaces_, offLSCand_, lsCand_, shafts, triangles_, sorted, lsCandBack_, has_back,
         cl_int{method_.method}, cl_int{method_.k}, cl_int{method_.min_candidates}, cl_int{method_.plane}, layout,
         lsCompact_, offLSBack_, lsCompactBack_);
  return k;
}

// Kernel arguments after the 25 of the structure.
constexpr cl_uint kStructureArgs = 25;

Frame OpenClTracer::render(const std::vector<ls_ray>& rays) const {
  Frame frame;
  frame.width = scene_.width;
  frame.height = scene_.height;
  const size_t pixels = static_cast<size_t>(scene_.width) * scene_.height;
  if (rays.size() != pixels)
    throw Error(fmt::format("OpenCL render: {} rays for {} pixels", rays.size(), pixels));
  if (pixels > UINT32_MAX) throw Error("OpenCL render: too many pixels");
  ctx_->require_memory(pixels * (32 + 3 + 4 + 4 + 4 + 16), pixels * 32, "rendering this frame");

  OpenClKernel k = kernel_with_structure("render_pixels");
  const auto start = std::chrono::steady_clock::now();
  const OpenClBuffer ray_buffer = ctx_->buffer_from(floats_of(rays), "primary rays");
  const OpenClBuffer rgb = ctx_->buffer(3 * pixels, "rgb");
  const OpenClBuffer ids = ctx_->buffer(4 * pixels, "ids");
  const OpenClBuffer depth = ctx_->buffer(4 * pixels, "depth");
  const OpenClBuffer lit = ctx_->buffer(4 * pixels, "lit lights");
  const OpenClBuffer counters = ctx_->buffer(16 * pixels, "counters");
  const cl_uint pixel_count = static_cast<cl_uint>(pixels), light_count = static_cast<cl_uint>(scene_.lights.size());
  // Arguments after the structure's (set one by one: OpenClKernel::args starts at 0).
  const cl_mem mems_before[] = {ray_buffer.get(), albedo_.get(), lights_.get()};
  cl_uint i = kStructureArgs;
  cl_check(clSetKernelArg(k.get(), i++, sizeof(cl_uint), &pixel_count), "clSetKernelArg(render_pixels)");
  for (cl_mem m : mems_before) cl_check(clSetKernelArg(k.get(), i++, sizeof(cl_mem), &m), "clSetKernelArg(render_pixels)");
  cl_check(clSetKernelArg(k.get(), i++, sizeof(cl_uint), &light_count), "clSetKernelArg(render_pixels)");
  const cl_mem mems_after[] = {shading_.get(), rgb.get(), ids.get(), depth.get(), lit.get(), counters.get()};
  for (cl_mem m : mems_after) cl_check(clSetKernelArg(k.get(), i++, sizeof(cl_mem), &m), "clSetKernelArg(render_pixels)");
  // Work-groups of 64 pixels (or the most the kernel allows): on PoCL's 2 CPU
  // threads 8-12% faster than letting the runtime choose (teapot, 850 x 850:
  // kernel 162 ms at 64, 164 at 8, 166 at 1, 178 with no local size); 64 is
  // also a common good size on GPUs. The images do not depend on it.
  frame.kernel_ms = ctx_->run_timed(k, pixels, ctx_->group_size(k, 64));

  frame.rgb = ctx_->read_vector<uint8_t>(rgb, 3 * pixels);
  frame.ids = ctx_->read_vector<uint32_t>(ids, pixels);
  frame.depth = ctx_->read_vector<float>(depth, pixels);
  frame.lit_lights = ctx_->read_vector<uint32_t>(lit, pixels);
  const std::vector<uint32_t> c = ctx_->read_vector<uint32_t>(counters, 4 * pixels);
  frame.render_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  frame.counters = summed_counters(c);
  return frame;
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
  cl_uint i = kStructureArgs;
  const cl_mem rb = ray_buffer.get(), tb = t_out.get(), pb = p_out.get(), cb = c_out.get();
  cl_check(clSetKernelArg(k.get(), i++, sizeof(cl_uint), &count), "clSetKernelArg(trace_rays)");
  cl_check(clSetKernelArg(k.get(), i++, sizeof(cl_mem), &rb), "clSetKernelArg(trace_rays)");
  cl_check(clSetKernelArg(k.get(), i++, sizeof(cl_int), &mode), "clSetKernelArg(trace_rays)");
  for (cl_mem m : {tb, pb, cb}) cl_check(clSetKernelArg(k.get(), i++, sizeof(cl_mem), &m), "clSetKernelArg(trace_rays)");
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
  std::map<std::string, uint64_t> out = {
      {"offset_VoxelCandList", grid_.offset_VoxelCandList.size() * sizeof(uint32_t)},
      {"voxelCandList", grid_.voxelCandList.size() * sizeof(uint32_t)},
      {"triangles", scene_.triangle_vertices.size() * sizeof(ls_vec3f)}};
  if (compact_) add_compact_buffer_bytes(*compact_, compact_back_, out);  // as the reference: what the tracer reads
  if (ls_) {
    out["offset_LS"] = ls_->offset_LS.size() * sizeof(uint32_t);
    out["lineSpaces"] = ls_->lineSpaces.size() * sizeof(uint32_t);
    out["offset_LSCandList"] = ls_->offset_LSCandList.size() * sizeof(uint32_t);
    out["lsCandList"] = ls_->lsCandList.size() * sizeof(uint32_t);
    // As the reference: the sorted list replaces the unsorted one; its
    // distance buffers (host only: no trace method reads them) and the
    // projection sort's second pair come on top.
    if (sorted_ && sorted_->method != SortMethod::none) {
      out["distances"] = sorted_->distances.size() * sizeof(float);
      if (has_back_lists(sorted_->method)) {
        out["lsCandListBack"] = sorted_->lsCandListBack.size() * sizeof(uint32_t);
        out["distancesBack"] = sorted_->distancesBack.size() * sizeof(float);
      }
    }
  }
  return out;
}

}  // namespace ls
