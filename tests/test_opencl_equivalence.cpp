// The OpenCL backend against the reference: every buffer of the voxel grid and
// the line space byte for byte, the sorted lists and distance buffers of every
// sort method byte for byte, and frames (rgb, ids, depth bits, lit masks,
// counters) pixel for pixel for the grid, the exact line space and every trace
// method on every sort, on the Cornell box, the teapot, random triangle soups
// with degenerate and axis-aligned triangles, and extreme lattice coordinates.
// Without any OpenCL platform the tests are reported as skipped (under CI, or
// with LINESPACE_REQUIRE_ALL=1, they fail: tests/test_inputs.h).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>

#include <unistd.h>

#include "common/camera_rays.h"
#include "common/compact_line_space.h"
#include "common/error.h"
#include "common/host_memory.h"
#include "common/secondary_rays.h"
#include "common/frame.h"
#include "common/scene_input/scene_loader.h"
#include "reference/sort_candidates.h"
#include "gpu/opencl_build.h"
#include "gpu/opencl_scan.h"
#include "gpu/opencl_sort.h"
#include "gpu/opencl_tracer.h"
#include "render_comparison.h"
#include "test_inputs.h"
#include "test_scenes.h"
#include "test_paths.h"

using namespace ls;

namespace {

// One context per test process (the kernels are compiled once); null when
// there is no OpenCL device at all.
std::shared_ptr<OpenClContext> device() {
  static std::shared_ptr<OpenClContext> ctx;
  static bool tried = false;
  if (!tried) {
    tried = true;
    if (!list_opencl_devices().empty()) ctx = std::make_shared<OpenClContext>();
  }
  return ctx;
}

#define REQUIRE_OPENCL_OR_SKIP()                 \
  const std::shared_ptr<OpenClContext> ctx = device(); \
  LS_SKIP_UNLESS(ctx, "an OpenCL platform and device")

// Equal buffers, or a failure naming the buffer, the first differing index and both values.
template <class T>
void require_same(const std::string& what, const std::vector<T>& reference, const std::vector<T>& opencl) {
  if (reference.size() != opencl.size())
    FAIL(what << ": reference has " << reference.size() << " entries, OpenCL " << opencl.size());
  if (reference.empty() || std::memcmp(reference.data(), opencl.data(), reference.size() * sizeof(T)) == 0) {
    SUCCEED(what << ": " << reference.size() << " entries identical");
    return;
  }
  for (size_t i = 0; i < reference.size(); ++i)
    if (std::memcmp(&reference[i], &opencl[i], sizeof(T)) != 0)
      FAIL(what << ": first difference at index " << i << " of " << reference.size() << ": reference "
                << +reference[i] << ", OpenCL " << +opencl[i]);
}

void require_same_grid(const std::string& scene, const VoxelGridBuffers& ref, const VoxelGridBuffers& ocl) {
  require_same(scene + " offset_VoxelCandList", ref.offset_VoxelCandList, ocl.offset_VoxelCandList);
  require_same(scene + " voxelCandList", ref.voxelCandList, ocl.voxelCandList);
  require_same(scene + " emptyDistance", ref.emptyDistance, ocl.emptyDistance);
}

void require_same_line_space(const std::string& scene, const LineSpaceBuffers& ref, const LineSpaceBuffers& ocl) {
  REQUIRE(ref.shafts_per_voxel == ocl.shafts_per_voxel);
  require_same(scene + " offset_LS", ref.offset_LS, ocl.offset_LS);
  require_same(scene + " lineSpaces", ref.lineSpaces, ocl.lineSpaces);
  require_same(scene + " offset_LSCandList", ref.offset_LSCandList, ocl.offset_LSCandList);
  require_same(scene + " lsCandList", ref.lsCandList, ocl.lsCandList);
}

// Build both structures with both backends and compare every buffer; returns
// the reference buffers for rendering.
struct Built {
  VoxelGridBuffers grid;
  LineSpaceBuffers line_space;
};
Built check_builds(OpenClContext& ctx, const std::string& name, const GridScene& gs,
                   const OpenClBuildOptions& options = {}) {
  Built ref;
  ref.grid = voxelize(gs);
  const VoxelGridBuffers ocl_grid = opencl_voxelize(ctx, gs);
  require_same_grid(name, ref.grid, ocl_grid);
  ref.line_space = build_line_space(gs, ref.grid, nullptr, options.min_candidates);
  OpenClLineSpaceStats stats;
  const LineSpaceBuffers ocl_ls = opencl_build_line_space(ctx, gs, ocl_grid, options, &stats);
  require_same_line_space(name, ref.line_space, ocl_ls);
  INFO(name << ": " << stats.chunks << " chunks, " << stats.fill_chunks << " fill pieces");
  if (!ref.line_space.lineSpaces.empty()) CHECK(stats.chunks >= 1);
  return ref;
}

void require_same_sorted(const std::string& what, const SortedLineSpace& ref, const SortedLineSpace& ocl) {
  REQUIRE(ref.method == ocl.method);
  require_same(what + " lsCandList (sorted)", ref.lsCandList, ocl.lsCandList);
  require_same(what + " distances (bits)", ref.distances, ocl.distances);
  require_same(what + " lsCandListBack", ref.lsCandListBack, ocl.lsCandListBack);
  require_same(what + " distancesBack (bits)", ref.distancesBack, ocl.distancesBack);
}

void require_same_frames(const std::string& what, const Frame& ref, const Frame& ocl) {
  require_same(what + " rgb", ref.rgb, ocl.rgb);
  require_same(what + " ids", ref.ids, ocl.ids);
  require_same(what + " depth (bits)", ref.depth, ocl.depth);
  require_same(what + " lit lights", ref.lit_lights, ocl.lit_lights);
  CHECK(ref.counters.rays == ocl.counters.rays);
  CHECK(ref.counters.triangle_tests == ocl.counters.triangle_tests);
  CHECK(ref.counters.shaft_lookups == ocl.counters.shaft_lookups);
  CHECK(ref.counters.shaft_fallbacks == ocl.counters.shaft_fallbacks);
}

// The device's frames of `rays` and, with `camera` (whose primary_rays are
// `rays`), of the camera, its rays made on the device, equal the reference's
// frame `r`, in both of OpenClPasses' ways.
void require_device_frames(const std::string& what, const Frame& r, OpenClTracer& ocl, const std::vector<ls_ray>& rays,
                           const Camera* camera) {
  for (const OpenClPasses passes : {OpenClPasses::fused, OpenClPasses::wavefront}) {
    const std::string how = what + (passes == OpenClPasses::fused ? " (fused)" : " (wavefront)");
    ocl.set_passes(passes);
    require_same_frames(how, r, ocl.render(rays));
    if (camera) require_same_frames(how + ", camera rays on the device", r, ocl.render(*camera));
  }
}

// Render with the grid and the line space on both backends and compare.
void check_frames(const std::shared_ptr<OpenClContext>& ctx, const std::string& name, const GridScene& gs,
                  const std::vector<ls_ray>& rays, const Built& built, const Camera* camera = nullptr) {
  {
    const GridTracer ref(gs, built.grid);
    OpenClTracer ocl(ctx, gs, built.grid, nullptr);
    require_device_frames(name + " grid frame", render_frame(gs, rays, ref), ocl, rays, camera);
  }
  {
    const LineSpaceTracer ref(gs, built.grid, built.line_space);
    OpenClTracer ocl(ctx, gs, built.grid, &built.line_space);
    const Frame r = render_frame(gs, rays, ref);
    require_device_frames(name + " line space frame", r, ocl, rays, camera);
    // Some hits and shadows, so the comparison means something.
    size_t hits = 0, lit = 0;
    for (size_t p = 0; p < r.ids.size(); ++p) {
      hits += r.ids[p] != LS_NO_HIT;
      lit += r.lit_lights[p] != 0;
    }
    CHECK(hits > 0);
    CHECK(lit > 0);
    // The single-ray interface gives the same closest hits as the frame.
    TraceCounters counters;
    for (size_t p = 0; p < rays.size(); p += rays.size() / 7 + 1) {
      const Hit h = ocl.closest_hit(rays[p], counters);
      CHECK(h.primitive == r.ids[p]);
    }
  }
}

// The trace methods of common/portable/trace_methods.h the accuracy command runs (k = 2, min-candidates 1).
struct NamedMethod {
  const char* name;
  ls_trace_method method;
};
const NamedMethod kMethods[] = {
    {"closest", {LS_TRACE_CLOSEST, 2, 1, 0}},
    {"first-candidate", {LS_TRACE_FIRST_CANDIDATE, 2, 1, 0}},
    {"first-candidate --plane", {LS_TRACE_FIRST_CANDIDATE, 2, 1, 1}},
    {"first-nk", {LS_TRACE_FIRST_NK, 2, 1, 0}},
    {"first-nk --plane", {LS_TRACE_FIRST_NK, 2, 1, 1}},
    {"first-hit", {LS_TRACE_FIRST_HIT, 2, 1, 0}},
    {"exact-early-out", {LS_TRACE_EXACT_EARLY_OUT, 2, 1, 0}},
};

// For every sort method: the OpenCL sort of the (reference) line space equals
// the reference sort byte for byte; then every trace method on those lists
// renders the same frames on both backends (for none: the unsorted lists, as
// the render command runs them).
void check_sorts_and_methods(const std::shared_ptr<OpenClContext>& ctx, const std::string& name, const GridScene& gs,
                             const std::vector<ls_ray>& rays, const Built& built,
                             const OpenClSortOptions& options = {}) {
  for (SortMethod sort : {SortMethod::none, SortMethod::intersection, SortMethod::projection,
                          SortMethod::mean_projection, SortMethod::depth_bound}) {
    const std::string sort_name = name + " sort " + sort_method_name(sort);
    const SortedLineSpace ref_sorted = sort_line_space(gs, built.line_space, sort);
    OpenClSortStats stats;
    const SortedLineSpace ocl_sorted = opencl_sort_line_space(*ctx, gs, built.line_space, sort, options, &stats);
    require_same_sorted(sort_name, ref_sorted, ocl_sorted);
    if (sort != SortMethod::none && !built.line_space.lsCandList.empty()) CHECK(stats.chunks >= 1);
    const SortedLineSpace* lists = sort == SortMethod::none ? nullptr : &ref_sorted;
    // The same lists in the compact layout (common/compact_line_space.h).
    const CompactLineSpace compact =
        compact_line_space(built.line_space, lists ? lists->lsCandList : built.line_space.lsCandList, built.grid);
    std::unique_ptr<CompactLineSpace> compact_back;
    if (has_back_lists(sort))
      compact_back = std::make_unique<CompactLineSpace>(
          compact_line_space(built.line_space, ref_sorted.lsCandListBack, built.grid));
    uint64_t closest_tests = 0, first_candidate_tests = 0;
    Frame closest_frame;
    for (const NamedMethod& m : kMethods) {
      // The exact early-out walks only its own order (or unsorted lists).
      if (m.method.method == LS_TRACE_EXACT_EARLY_OUT && sort != SortMethod::none && sort != SortMethod::depth_bound)
        continue;
      const LineSpaceTracer ref(gs, built.grid, built.line_space, lists, m.method);
      OpenClTracer ocl(ctx, gs, built.grid, &built.line_space, lists, m.method);
      const Frame r = render_frame(gs, rays, ref);
      require_device_frames(sort_name + " " + m.name + " frame", r, ocl, rays, nullptr);
      // Either layout, either backend: the same frame.
      const LineSpaceTracer ref_compact(gs, built.grid, compact, lists != nullptr, compact_back.get(), m.method);
      OpenClTracer ocl_compact(ctx, gs, built.grid, compact, lists != nullptr, compact_back.get(), m.method);
      require_same_frames(sort_name + " " + m.name + " frame, compact layout (reference)", r,
                          render_frame(gs, rays, ref_compact));
      require_device_frames(sort_name + " " + m.name + " frame, compact layout (OpenCL)", r, ocl_compact, rays,
                            nullptr);
      if (m.method.method == LS_TRACE_CLOSEST) {
        closest_tests = r.counters.triangle_tests;
        closest_frame = r;
      }
      if (m.method.method == LS_TRACE_EXACT_EARLY_OUT) {
        // The exact early-out returns what closest returns, on any lists, with no more tests.
        require_same(sort_name + " exact-early-out = closest, rgb", closest_frame.rgb, r.rgb);
        require_same(sort_name + " exact-early-out = closest, ids", closest_frame.ids, r.ids);
        require_same(sort_name + " exact-early-out = closest, depth (bits)", closest_frame.depth, r.depth);
        require_same(sort_name + " exact-early-out = closest, lit lights", closest_frame.lit_lights, r.lit_lights);
        CHECK(r.counters.triangle_tests <= closest_tests);
      }
      if (m.method.method == LS_TRACE_FIRST_CANDIDATE && !m.method.plane)
        first_candidate_tests = r.counters.triangle_tests;
      // The single-ray interface runs the same method.
      TraceCounters counters;
      for (size_t p = 0; p < rays.size(); p += rays.size() / 5 + 1) {
        const Hit h = ocl.closest_hit(rays[p], counters);
        CHECK(h.primitive == r.ids[p]);
      }
    }
    // The approximate methods do test fewer candidates (where there are shafts at all), so the
    // frames differ in what they compare.
    if (!built.line_space.lineSpaces.empty()) CHECK(first_candidate_tests < closest_tests);
  }
}

GridScene snapped(const std::string& scene_arg, int grid, int patches, int size) {
  Scene scene = load_scene(scene_arg);
  if (grid > 0) scene.grid = GridRequest{grid, {0, 0, 0}};
  if (patches > 0) scene.patches = patches;
  scene.width = scene.height = size;
  resolve_auto_settings(scene, kAutoLineSpaceMinCandidates);  // a bare mesh's "auto"
  return snap_to_lattice(scene, scene.grid, scene.patches);
}

// Random triangles in a 3x3x3 grid of `units`-wide voxels, plus degenerate
// ones (segments, points), triangles in voxel face planes, along voxel edges,
// through voxel corners and on the grid's outer faces.
GridScene random_soup(unsigned seed, int patches, int units, int count) {
  std::mt19937 rng(seed);
  const int top = 3 * units;
  std::uniform_int_distribution<int> coord(0, top), small(-units / 4, units / 4), grid_line(0, 3);
  auto point = [&] { return std::array<int, 3>{coord(rng), coord(rng), coord(rng)}; };
  auto near = [&](std::array<int, 3> p) {
    return std::array<int, 3>{p[0] + small(rng), p[1] + small(rng), p[2] + small(rng)};
  };
  std::vector<LatticeTriangle> tris;
  for (int i = 0; i < count; ++i) {
    const auto a = point();
    tris.push_back(i % 2 ? tri(a, point(), point()) : tri(a, near(a), near(a)));  // large and small
  }
  for (int i = 0; i < 6; ++i) {
    const int plane = grid_line(rng) * units;  // a voxel face plane (or the grid's outer face)
    const int axis = i % 3;
    std::array<int, 3> a = point(), b = point(), c = point();
    a[axis] = b[axis] = c[axis] = plane;
    tris.push_back(tri(a, b, c));
  }
  const int u = units, s = units / patches;
  tris.push_back(tri({u, u, 0}, {u, u, top}, {u, u + 2, u}));          // along the voxel edge x = y = u
  tris.push_back(tri({0, 0, 0}, {top, top, top}, {top, 0, top}));      // through voxel corners
  tris.push_back(tri({u, u, u}, {u, u, u}, {u, u, u}));                // a point on a voxel corner
  tris.push_back(tri({s, 0, s}, {2 * s, 0, 2 * s}, {3 * s, 0, 3 * s}));  // a segment on the outer face
  const auto p = point();
  tris.push_back(tri(p, p, near(p)));                                   // a segment
  tris.push_back(tri({u + s, u, u + s}, {u + 2 * s, u, u + s}, {u + s, u, u + 2 * s}));  // on patch borders
  tris.push_back(tri({0, u, u}, {u, 0, u}, {u, u, 0}));                // touching voxel corners
  TestScene t = make_test_scene(tris, 3, units, patches);
  return t.scene;
}

// 64 x 64 rays into a soup (with one light): from random points around and
// inside the grid towards triangle vertices, centroids, patch corners and
// random points, some along the axes (zero direction components).
std::vector<ls_ray> soup_rays(GridScene& gs, unsigned seed) {
  gs.width = gs.height = 64;
  const float top = static_cast<float>(gs.grid.res[0] * gs.grid.voxel_units);
  gs.lights = {ls_light{ls_v3f(0.9f * top, 1.3f * top, 0.2f * top), ls_v3f(1, 1, 1)}};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> around(-0.5f * top, 1.5f * top);
  std::uniform_int_distribution<int> lattice(0, gs.grid.res[0] * gs.grid.patches);
  std::uniform_int_distribution<size_t> pick(0, gs.triangle_count() - 1);
  const float step = static_cast<float>(gs.grid.voxel_units / gs.grid.patches);
  std::vector<ls_ray> rays(64 * 64);
  for (size_t i = 0; i < rays.size(); ++i) {
    const ls_vec3f o = ls_v3f(around(rng), around(rng), around(rng));
    const ls_vec3f* v = &gs.triangle_vertices[3 * pick(rng)];
    ls_vec3f target;
    switch (i % 4) {
      case 0: target = v[i % 3]; break;
      case 1: target = ls_scale(ls_add(ls_add(v[0], v[1]), v[2]), 1.0f / 3.0f); break;
      case 2: target = ls_v3f(lattice(rng) * step, lattice(rng) * step, lattice(rng) * step); break;
      default: target = ls_v3f(around(rng), around(rng), around(rng)); break;
    }
    ls_vec3f d = ls_sub(target, o);
    if (i % 16 == 3) d = ls_v3f(0.0f, 0.0f, i % 32 == 3 ? 1.0f : -1.0f);  // along an axis
    if (i % 16 == 7) d.y = 0.0f;                                            // in a coordinate plane
    rays[i] = ls_ray{o, d, 0.0f, LS_FLOAT_INF};
  }
  return rays;
}

}  // namespace

TEST_CASE("OpenCL build and frames equal the reference on the Cornell box", "[opencl]") {
  REQUIRE_OPENCL_OR_SKIP();
  const GridScene gs = snapped("cornell", 0, 0, 128);
  const Built built = check_builds(*ctx, "cornell", gs);
  Scene scene = load_scene("cornell");
  scene.width = scene.height = 128;
  check_frames(ctx, "cornell", gs, primary_rays(scene.camera, gs), built, &scene.camera);
  // Without shadow rays (the wavefront's list of shadow rays is empty).
  GridScene no_shadows = gs;
  no_shadows.shading.cast_shadows = 0;
  check_frames(ctx, "cornell, no shadows", no_shadows, primary_rays(scene.camera, no_shadows), built, &scene.camera);
  // Every sort and trace method, at 96 x 96.
  GridScene small = gs;
  small.width = small.height = scene.width = scene.height = 96;
  check_sorts_and_methods(ctx, "cornell", small, primary_rays(scene.camera, small), built);
}

TEST_CASE("one OpenCL tracer renders frames of changing sizes as the reference does", "[opencl][preview]") {
  // view's preview while moving: smaller frames between full ones, on buffers
  // kept for the largest frame so far. Each frame equals the reference's at
  // its size, camera rays on the device and given rays alike, both passes.
  REQUIRE_OPENCL_OR_SKIP();
  const GridScene gs = snapped("cornell", 0, 0, 64);
  const Built built = check_builds(*ctx, "cornell", gs);
  const Scene scene = load_scene("cornell");
  const LineSpaceTracer reference(gs, built.grid, built.line_space);
  OpenClTracer ocl(ctx, gs, built.grid, &built.line_space);
  // Given rays come at the scene's size only (OpenClTracer::render).
  const std::vector<ls_ray> scene_rays = primary_rays(scene.camera, gs);
  const Frame scene_frame = render_frame(gs, scene_rays, reference);
  for (const OpenClPasses passes : {OpenClPasses::wavefront, OpenClPasses::fused}) {
    ocl.set_passes(passes);
    for (const ImageSize size : {gs.image_size(), ImageSize{16, 16}, ImageSize{40, 24}, ImageSize{80, 72}, ImageSize{8, 8}}) {
      INFO((passes == OpenClPasses::fused ? "fused " : "wavefront ") << size.width << "x" << size.height);
      const Frame r = render_frame(gs, primary_rays(scene.camera, gs, size), reference, size);
      require_same_frames("camera", r, ocl.render(scene.camera, size));
      require_same_frames("rays at the scene's size", scene_frame, ocl.render(scene_rays));
    }
  }
}

TEST_CASE("OpenCL build and frames equal the reference on the teapot", "[opencl]") {
  REQUIRE_OPENCL_OR_SKIP();
  const std::string path = checkout_scene("teapot", "teapot.obj");
  LS_SKIP_UNLESS(!path.empty(), "teapot.obj under ../shared/scenes");
  const GridScene gs = snapped(path, 8, 3, 128);
  const Built built = check_builds(*ctx, "teapot", gs);
  Scene scene = load_scene(path);
  scene.width = scene.height = 128;
  check_frames(ctx, "teapot", gs, primary_rays(scene.camera, gs), built, &scene.camera);
  GridScene small = gs;
  small.width = small.height = scene.width = scene.height = 96;
  check_sorts_and_methods(ctx, "teapot", small, primary_rays(scene.camera, small), built);
}

// common/portable/pinhole.h on both sides: the device's camera rays are the host's,
// bit for bit, for cameras looking in any direction, wide and narrow fields of
// view and image sizes that are not square; a camera too far from the scene
// is refused with the host's message. One tracer renders all these frames:
// its frame buffers, kept between frames, are made again when the size
// changes.
TEST_CASE("OpenCL makes the camera rays of the host, bit for bit", "[opencl]") {
  REQUIRE_OPENCL_OR_SKIP();
  const Scene scene = load_scene("cornell");
  GridScene gs = snapped("cornell", 0, 0, 8);
  const Built built = check_builds(*ctx, "cornell", gs);
  Camera below = scene.camera;
  below.eye = ls_v3f(0.3f, -2.0f, 0.7f);
  below.up = ls_v3f(0.2f, 0.1f, 1.0f);
  Camera wide = scene.camera, narrow = scene.camera;
  wide.fov_y_degrees = 150.0f;
  narrow.fov_y_degrees = 0.5f;
  const struct {
    const char* name;
    Camera camera;
    int width, height;
  } cases[] = {{"scene camera", scene.camera, 128, 128}, {"scene camera", scene.camera, 37, 23},
               {"from below, tilted", below, 64, 48},   {"wide", wide, 33, 65},
               {"narrow", narrow, 50, 50}};
  OpenClTracer frames(ctx, gs, built.grid, nullptr);  // gs's size changes below
  for (const auto& c : cases) {
    gs.width = c.width;
    gs.height = c.height;
    const OpenClTracer ocl(ctx, gs, built.grid, nullptr);
    const std::string what = std::string(c.name) + " " + std::to_string(c.width) + "x" + std::to_string(c.height);
    const std::vector<ls_ray> host = primary_rays(c.camera, gs), on_device = ocl.camera_rays(c.camera);
    REQUIRE(host.size() == on_device.size());
    for (size_t i = 0; i < host.size(); ++i) {
      INFO(what << ", pixel " << i);
      REQUIRE(std::memcmp(&host[i], &on_device[i], sizeof(ls_ray)) == 0);
    }
    require_device_frames(what, render_frame(gs, host, GridTracer(gs, built.grid)), frames, host, &c.camera);
  }
  // Far away, the eye leaves float's range in grid space.
  Camera far = scene.camera;
  far.eye = ls_v3f(1e38f, 0.0f, 0.0f);
  const OpenClTracer ocl(ctx, gs, built.grid, nullptr);
  std::string host_error;
  try {
    primary_rays(far, gs);
  } catch (const Error& e) {
    host_error = e.what();
  }
  REQUIRE(host_error.find("is not finite in grid space") != std::string::npos);
  REQUIRE_THROWS_WITH(ocl.camera_rays(far), host_error);
  REQUIRE_THROWS_WITH(ocl.render(far), host_error);
}

// prefix_sum.cl through DeviceScan (the build's counts, the wavefront's
// shadow rays): the host's sums for lengths around the work-group size and
// segments shorter and longer than it, and a grand total beyond 2^32.
TEST_CASE("OpenCL prefix sums equal the host's", "[opencl]") {
  REQUIRE_OPENCL_OR_SKIP();
  DeviceScan scan(*ctx);
  std::mt19937 rng(12);
  auto host_exclusive = [](const std::vector<uint32_t>& v, size_t seg_len, std::vector<uint64_t>& totals) {
    std::vector<uint32_t> out(v.size());
    for (size_t begin = 0; begin < v.size(); begin += seg_len) {
      uint64_t sum = 0;
      for (size_t i = begin; i < std::min(v.size(), begin + seg_len); ++i) {
        out[i] = static_cast<uint32_t>(sum);
        sum += v[i];
      }
      totals.push_back(sum);
    }
    return out;
  };
  for (const size_t n : {size_t{1}, size_t{5}, size_t{255}, size_t{256}, size_t{257}, size_t{4097}, size_t{100003}}) {
    std::uniform_int_distribution<uint32_t> value(0, 1000);
    std::vector<uint32_t> v(n);
    for (uint32_t& x : v) x = value(rng);
    std::vector<uint64_t> whole;
    const std::vector<uint32_t> expected = host_exclusive(v, n, whole);
    const OpenClBuffer data = ctx->buffer_from(v, "scan test");
    CHECK(scan.exclusive(data, n) == whole[0]);
    require_same("exclusive scan of " + std::to_string(n), expected, ctx->read_vector<uint32_t>(data, n));
    for (const size_t seg_len : {size_t{7}, size_t{240}, size_t{1215}}) {
      std::vector<uint64_t> totals;
      const std::vector<uint32_t> segmented = host_exclusive(v, seg_len, totals);
      const OpenClBuffer d = ctx->buffer_from(v, "segmented scan test");
      const OpenClBuffer t = ctx->buffer(totals.size() * sizeof(cl_ulong), "segment totals");
      scan.segmented(d, n, seg_len, t);
      const std::string what = "segments of " + std::to_string(seg_len) + " of " + std::to_string(n);
      require_same(what, segmented, ctx->read_vector<uint32_t>(d, n));
      require_same(what + ", totals", totals, ctx->read_vector<uint64_t>(t, totals.size()));
    }
  }
  // 2^32 and more: the total is exact (the values beyond 2^32 are not meaningful).
  const std::vector<uint32_t> big(3000, 0x7FFFFFFFu);
  const OpenClBuffer data = ctx->buffer_from(big, "large scan test");
  CHECK(scan.exclusive(data, big.size()) == uint64_t{3000} * 0x7FFFFFFFu);
  // The values below 2^32 are exact too.
  const std::vector<uint32_t> first = ctx->read_vector<uint32_t>(data, 3);
  CHECK(first == std::vector<uint32_t>{0u, 0x7FFFFFFFu, 0xFFFFFFFEu});
}

TEST_CASE("OpenCL build and frames equal the reference on random triangle soups", "[opencl]") {
  REQUIRE_OPENCL_OR_SKIP();
  const struct {
    unsigned seed;
    int patches, units, count;
  } soups[] = {{1, 2, 60, 40}, {2, 3, 60, 40}, {3, 5, 60, 20}, {4, 4, 120, 30}, {5, 1, 30, 60}};
  for (const auto& s : soups) {
    GridScene gs = random_soup(s.seed, s.patches, s.units, s.count);
    const std::string name = "soup " + std::to_string(s.seed) + " (N = " + std::to_string(s.patches) + ")";
    const Built built = check_builds(*ctx, name, gs);
    const std::vector<ls_ray> rays = soup_rays(gs, s.seed);
    check_frames(ctx, name, gs, rays, built);
    check_sorts_and_methods(ctx, name, gs, rays, built);
  }
}

TEST_CASE("OpenCL traces the ao and bounce rays as the reference, ray for ray", "[opencl]") {
  REQUIRE_OPENCL_OR_SKIP();
  for (const std::string& name : {std::string("cornell"), checkout_scene("teapot", "teapot.obj")}) {
    LS_SKIP_UNLESS(!name.empty(), "teapot.obj under ../shared/scenes");
    const GridScene gs = snapped(name, name == "cornell" ? 0 : 8, name == "cornell" ? 0 : 3, 64);
    Scene scene = load_scene(name);
    scene.width = scene.height = 64;
    const std::vector<ls_ray> primary = primary_rays(scene.camera, gs);
    const Built built = check_builds(*ctx, name, gs);
    const Frame frame = render_frame(gs, primary, GridTracer(gs, built.grid));
    const CompactLineSpace compact = compact_line_space(built.line_space, built.line_space.lsCandList, built.grid);
    for (RayKind kind : {RayKind::ao, RayKind::bounce}) {
      const std::vector<ls_ray> rays = secondary_rays(gs, primary, frame, kind, 7);
      REQUIRE(!rays.empty());
      const bool any = is_any_hit(kind);
      const std::string what = name + " " + ray_kind_name(kind);
      auto same = [&](const std::string& structure, const Tracer& ref, const Tracer& ocl) {
        const RayBatch a = ref.trace_batch(rays, any), b = ocl.trace_batch(rays, any);
        require_same(what + " " + structure + " blocked", a.blocked, b.blocked);
        REQUIRE(a.hits.size() == b.hits.size());
        for (size_t i = 0; i < a.hits.size(); ++i) {
          INFO(what << " " << structure << " ray " << i);
          REQUIRE(a.hits[i].primitive == b.hits[i].primitive);
          REQUIRE(std::memcmp(&a.hits[i].t, &b.hits[i].t, sizeof(float)) == 0);
        }
        CHECK(a.counters.rays == rays.size());
        CHECK(a.counters.triangle_tests == b.counters.triangle_tests);
        CHECK(a.counters.shaft_lookups == b.counters.shaft_lookups);
      };
      same("grid", GridTracer(gs, built.grid), OpenClTracer(ctx, gs, built.grid, nullptr));
      same("line space", LineSpaceTracer(gs, built.grid, built.line_space),
           OpenClTracer(ctx, gs, built.grid, &built.line_space));
      const ls_trace_method closest{LS_TRACE_CLOSEST, 2, 1, 0};
      same("compact line space", LineSpaceTracer(gs, built.grid, compact, false, nullptr, closest),
           OpenClTracer(ctx, gs, built.grid, compact, false, nullptr, closest));
    }
  }
}

// --line-space N: only voxels of at least N candidates get a line space; the
// others are traced with their voxel list. Both backends build the same
// buffers, and every exact image equals the one of a line space in every voxel.
TEST_CASE("OpenCL build and frames equal the reference when only some voxels get a line space", "[opencl]") {
  REQUIRE_OPENCL_OR_SKIP();
  Scene cornell = load_scene("cornell");
  cornell.width = cornell.height = 96;
  GridScene soup = random_soup(3, 3, 60, 40);
  const std::vector<ls_ray> soup_rays_3 = soup_rays(soup, 3);  // sets the soup's size and light
  const struct {
    std::string name;
    GridScene gs;
    std::vector<ls_ray> rays;
  } cases[] = {{"cornell", snapped("cornell", 0, 0, 96), {}}, {"soup 3 (N = 3)", soup, soup_rays_3}};
  for (auto c : cases) {
    if (c.rays.empty()) c.rays = primary_rays(cornell.camera, c.gs);
    const Built all = check_builds(*ctx, c.name, c.gs);
    const Frame all_frame = render_frame(c.gs, c.rays, LineSpaceTracer(c.gs, all.grid, all.line_space));
    for (uint32_t min_candidates : {2u, 4u, 8u, 1000u}) {
      const std::string name = c.name + ", line spaces from " + std::to_string(min_candidates) + " candidates";
      OpenClBuildOptions options;
      options.min_candidates = min_candidates;
      const Built some = check_builds(*ctx, name, c.gs, options);
      // Exactly the voxels of at least min_candidates candidates got a line space.
      size_t without = 0;
      for (uint32_t v = 0; v < some.line_space.offset_LS.size(); ++v) {
        without += some.line_space.uses_voxel_list(v);
        CHECK(some.line_space.has_line_space(v) == (some.grid.count(v) >= min_candidates));
        CHECK(some.line_space.is_empty(v) == (some.grid.count(v) == 0));
      }
      if (min_candidates == 1000) CHECK(without > 0);
      check_frames(ctx, name, c.gs, c.rays, some);
      check_sorts_and_methods(ctx, name, c.gs, c.rays, some);
      const Frame frame = render_frame(c.gs, c.rays, LineSpaceTracer(c.gs, some.grid, some.line_space));
      require_same(name + ": image against a line space in every voxel", all_frame.rgb, frame.rgb);
      require_same(name + ": ids against a line space in every voxel", all_frame.ids, frame.ids);
      require_same(name + ": lit lights against a line space in every voxel", all_frame.lit_lights, frame.lit_lights);
    }
  }
}

TEST_CASE("OpenCL build equals the reference at extreme lattice coordinates", "[opencl]") {
  REQUIRE_OPENCL_OR_SKIP();
  // Two voxels of 2^19 units: coordinates up to 2^20, the bound of exact_predicates.h.
  const int u = 1 << 19, t = 1 << 20;
  const std::vector<LatticeTriangle> tris = {
      tri({0, 0, 0}, {t, t, t}, {t, 0, 0}),      tri({t, t, t}, {t, t, 0}, {0, t, t}),
      tri({u, 0, 0}, {u, t, 0}, {u, 0, t}),      tri({1, 1, 1}, {t - 1, 2, 3}, {5, t - 1, t - 2}),
      tri({u - 1, u + 1, u}, {u + 1, u - 1, u}, {u, u, u + 1}), tri({0, t, 0}, {t, 0, t}, {t, 0, t}),
      tri({u, u, u}, {u, u, u}, {u, u, u})};
  const TestScene s = make_test_scene(tris, 2, u, 4);
  check_builds(*ctx, "extreme coordinates", s.scene);
}

TEST_CASE("OpenCL line space build in many small chunks equals the reference", "[opencl]") {
  REQUIRE_OPENCL_OR_SKIP();
  const GridScene gs = random_soup(11, 3, 60, 50);
  OpenClBuildOptions options;
  options.chunk_bytes = 64 * 1024;  // a few voxels per chunk and per fill piece
  const VoxelGridBuffers grid = voxelize(gs);
  const LineSpaceBuffers ref = build_line_space(gs, grid);
  OpenClLineSpaceStats stats;
  const LineSpaceBuffers ocl = opencl_build_line_space(*ctx, gs, grid, options, &stats);
  require_same_line_space("chunked soup", ref, ocl);
  CHECK(stats.chunks > 3);
  CHECK(stats.fill_chunks > stats.chunks);
}

TEST_CASE("OpenCL on a device lowered by --max-device-memory builds in more chunks, the same buffers", "[opencl][memory]") {
  REQUIRE_OPENCL_OR_SKIP();
  const GridScene gs = random_soup(11, 3, 60, 50);
  const VoxelGridBuffers grid = voxelize(gs);
  const LineSpaceBuffers ref = build_line_space(gs, grid);
  OpenClLineSpaceStats full, lowered;
  require_same_line_space("whole device", ref, opencl_build_line_space(*ctx, gs, grid, {}, &full));
  // A context made under the limit sees a device that small, and its build
  // plans its chunks by it. Start at 64 KiB and raise the limit past each
  // refusal's need (a buffer, or all resident buffers with one voxel's chunk)
  // until the build fits: that device is barely large enough, so it needs more chunks.
  struct Restore { ~Restore() { set_device_memory_limit(0); } } restore;
  uint64_t limit = 1 << 16;
  int refusals = 0;
  for (;;) {
    set_device_memory_limit(limit);
    OpenClContext small;
    REQUIRE(small.device().memory_lowered);
    CHECK(small.device().global_memory == limit);
    CHECK(small.device().max_alloc <= limit);
    try {
      const LineSpaceBuffers ocl = opencl_build_line_space(small, gs, grid, {}, &lowered);
      require_same_line_space("lowered device", ref, ocl);
      break;
    } catch (const MemoryRefused& e) {
      ++refusals;
      INFO(e.what());
      CHECK_THAT(e.what(), Catch::Contains("lowered to " + std::to_string(limit) + " bytes by --max-device-memory"));
      REQUIRE(e.need > limit);
      limit = e.need + e.need / 4;
    }
  }
  INFO(full.chunks << " chunks on the whole device, " << lowered.chunks << " on " << limit << " bytes");
  CHECK(refusals >= 1);
  CHECK(lowered.chunks > full.chunks);
}

TEST_CASE("OpenCL sort in many small chunks equals the reference", "[opencl]") {
  REQUIRE_OPENCL_OR_SKIP();
  const GridScene gs = random_soup(12, 3, 60, 50);
  const VoxelGridBuffers grid = voxelize(gs);
  const LineSpaceBuffers ls = build_line_space(gs, grid);
  OpenClSortOptions options;
  options.chunk_bytes = 64 * 1024;  // a few line spaces per chunk
  for (SortMethod sort : {SortMethod::intersection, SortMethod::projection, SortMethod::mean_projection,
                          SortMethod::depth_bound}) {
    OpenClSortStats stats;
    const SortedLineSpace ocl = opencl_sort_line_space(*ctx, gs, ls, sort, options, &stats);
    require_same_sorted(std::string("chunked soup ") + sort_method_name(sort), sort_line_space(gs, ls, sort), ocl);
    CHECK(stats.chunks > 3);
  }
  // A line space of another grid is refused, as by the reference.
  GridScene other = gs;
  other.grid.patches = 1;
  CHECK_THROWS_WITH(opencl_sort_line_space(*ctx, other, ls, SortMethod::intersection), Catch::Contains("another grid"));
}

TEST_CASE("OpenCL sorts equal the reference on the bunny at a reduced grid", "[opencl]") {
  REQUIRE_OPENCL_OR_SKIP();
  const std::string path = checkout_scene("bunny", "bun_zipper.ply");
  LS_SKIP_UNLESS(!path.empty(), "bun_zipper.ply under ../shared/scenes");
  const GridScene gs = snapped(path, 6, 2, 64);
  const VoxelGridBuffers grid = voxelize(gs);
  const LineSpaceBuffers ls = build_line_space(gs, grid);
  for (SortMethod sort : {SortMethod::intersection, SortMethod::projection, SortMethod::mean_projection,
                          SortMethod::depth_bound})
    require_same_sorted(std::string("bunny ") + sort_method_name(sort), sort_line_space(gs, ls, sort),
                        opencl_sort_line_space(*ctx, gs, ls, sort));
}

TEST_CASE("OpenCL device choice and errors", "[opencl]") {
  REQUIRE_OPENCL_OR_SKIP();
  const std::vector<OpenClDeviceInfo> devices = list_opencl_devices();
  CHECK(choose_opencl_device(devices, "0").index == 0);
  CHECK(&choose_opencl_device(devices, devices[0].name) == &devices[0]);
  CHECK_THROWS_WITH(choose_opencl_device(devices, "99"), Catch::Contains("only"));
  CHECK_THROWS_WITH(choose_opencl_device(devices, "no-such-device-name"), Catch::Contains("no OpenCL device"));
  CHECK_THROWS_WITH(ctx->kernel("trace.cl", "no_such_kernel"), Catch::Contains("CL_INVALID_KERNEL_NAME"));
  CHECK_THROWS_WITH(ctx->kernel("no_such_file.cl", "k"), Catch::Contains("not embedded"));
  // Too little device memory is an error naming the bytes, before any work.
  CHECK_THROWS_WITH(ctx->require_memory(uint64_t{1} << 62, 8, "a test"),
                    Catch::Contains("a test needs 4611686018427387904 bytes") && Catch::Contains("GLOBAL_MEM_SIZE"));
  CHECK_THROWS_WITH(ctx->buffer(size_t{1} << 62, "a huge buffer"), Catch::Contains("MAX_MEM_ALLOC_SIZE"));
  // Every kernel file starts with the pragma that keeps a*b+c from fusing,
  // before anything it includes.
  for (const std::string file : {"voxelize.cl", "linespace_build.cl", "prefix_sum.cl", "trace.cl", "sort_candidates.cl"}) {
    const std::string source = expand_embedded_source(file);
    INFO(file);
    CHECK(source.rfind("#line 1 \"" + file + "\"\n#pragma OPENCL FP_CONTRACT OFF\n", 0) == 0);
  }
}

TEST_CASE("OpenCL kernel arguments are set by name and checked against the kernel", "[opencl]") {
  REQUIRE_OPENCL_OR_SKIP();
  // mark_nonempty(__global const uint* offset_VoxelCandList, uint voxel_count,
  //               uint min_candidates, __global uint* flags)
  OpenClKernel k = ctx->kernel("linespace_build.cl", "mark_nonempty");
  const std::vector<uint32_t> offsets = {0, 2, 2, 5};
  const OpenClBuffer offsets_buffer = ctx->buffer_from(offsets, "offsets");
  const OpenClBuffer flags = ctx->buffer(3 * 4, "flags");
  CHECK_THROWS_WITH(k.arg("voxel_cnt", cl_uint{3}),
                    Catch::Contains("mark_nonempty has no parameter 'voxel_cnt'"));
  CHECK_THROWS_WITH(k.arg("voxel_count", cl_int{3}), Catch::Contains("'voxel_count' is uint, not the host's int"));
  CHECK_THROWS_WITH(k.arg("voxel_count", flags), Catch::Contains("is not a __global or __constant buffer"));
  CHECK_THROWS_WITH(k.arg("flags", cl_uint{0}), Catch::Contains("'flags' is uint*, not the host's uint"));
  CHECK_THROWS_WITH(k.arg("flags", OpenClKernel::LocalBytes{16}), Catch::Contains("is not __local"));
  // Three of four set: the launch is refused, naming the fourth.
  k.arg("offset_VoxelCandList", offsets_buffer).arg("voxel_count", cl_uint{3}).arg("flags", flags);
  CHECK_THROWS_WITH(ctx->run(k, 3), Catch::Contains("parameter 'min_candidates' was not set"));
  // All four, in any order: it runs (a voxel gets a line space with at least 2 candidates).
  k.arg("min_candidates", cl_uint{2});
  ctx->run(k, 3);
  CHECK(ctx->read_vector<uint32_t>(flags, 3) == std::vector<uint32_t>{1, 0, 1});
}

TEST_CASE("an OpenCL launch out of resources is one line naming the kernel's buffers and their sizes", "[opencl]") {
  REQUIRE_OPENCL_OR_SKIP();
  // The message itself: a real out-of-resources launch cannot be made safely
  // here (PoCL 3.1 aborts on a kernel given more local memory than it has).
  OpenClKernel k = ctx->kernel("trace.cl", "sum_counters");
  const OpenClBuffer counters = ctx->buffer(4 << 20, "counters");
  const OpenClBuffer partial = ctx->buffer(64, "partial");
  k.arg("count", cl_uint{16}).arg("counters", counters).arg("partial", partial);
  CHECK(k.buffer_sizes() == "counters 4.00 MiB, partial 0.00 MiB");  // largest first
  for (const cl_int status : {CL_OUT_OF_RESOURCES, CL_MEM_OBJECT_ALLOCATION_FAILURE, CL_OUT_OF_HOST_MEMORY}) {
    const std::string message = launch_failure(k, 16, status);
    INFO(message);
    CHECK(message.find("kernel sum_counters (16 work-items) failed: CL_") != std::string::npos);
    CHECK(message.find("its buffers: counters 4.00 MiB, partial 0.00 MiB") != std::string::npos);
    CHECK(message.find("use a coarser --grid") != std::string::npos);
    CHECK(message.find('\n') == std::string::npos);
  }
  CHECK(launch_failure(k, 16, CL_INVALID_WORK_GROUP_SIZE).find("clEnqueueNDRangeKernel(sum_counters, 16 work-items)") !=
        std::string::npos);
}

TEST_CASE("dump writes identical buffers for the reference and OpenCL", "[opencl][cli]") {
  REQUIRE_OPENCL_OR_SKIP();
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("linespace_dump_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  auto read = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::vector<std::string> grid_files = {"index.json", "offset_VoxelCandList.bin", "voxelCandList.bin",
                                               "offset_LS.bin"};
  for (const std::string layout : {"thesis", "compact"}) {
    for (const std::string sort : {"none", "intersection", "projection", "mean-projection", "all-voxels"}) {
      // "all-voxels": the unsorted line space of the thesis' rule, a line space in every non-empty voxel.
      const std::string options =
          (sort == "all-voxels" ? "--line-space all" : "--sort " + sort) + " --layout " + layout;
      const fs::path out = dir / layout / sort;
      for (const char* backend : {"reference", "opencl"}) {
        const std::string command = std::string(test_binary_path()) + " dump cornell --grid 4 --patches 2 --backend " +
                                    backend + " " + options + " -o " + (out / backend).string() + " 2> /dev/null";
        REQUIRE(std::system(command.c_str()) == 0);
      }
      const bool sorted = sort != "none" && sort != "all-voxels";
      std::vector<std::string> files = grid_files;
      if (layout == "thesis") {
        files.insert(files.end(), {"lineSpaces.bin", "offset_LSCandList.bin", "lsCandList.bin"});
        if (sorted) files.insert(files.end(), {"lsCandList_sorted.bin", "distances.bin"});
        if (sort == "projection") files.insert(files.end(), {"lsCandListBack.bin", "distancesBack.bin"});
      } else {
        files.insert(files.end(), {"lsCompact.bin"});
        if (sorted) files.insert(files.end(), {"offset_LS_sorted.bin", "lsCompact_sorted.bin"});
        if (sort == "projection") files.insert(files.end(), {"offset_LSBack.bin", "lsCompactBack.bin"});
      }
      for (const std::string& file : files) {
        INFO(layout << ", " << sort << ": " << file);
        REQUIRE(fs::exists(out / "reference" / file));
        CHECK(read(out / "reference" / file) == read(out / "opencl" / file));
        if (file != "index.json")
          CHECK(read(out / "reference" / "index.json").find("\"" + file + "\"") != std::string::npos);
      }
      // Each layout writes its own buffers only.
      CHECK(fs::exists(out / "reference" / "lineSpaces.bin") == (layout == "thesis"));
      CHECK(fs::exists(out / "reference" / "lsCompact.bin") == (layout == "compact"));
      if (sort == "none") CHECK(!fs::exists(out / "reference" / "distances.bin"));
      // The sorted list holds the same entries as the unsorted one, and the distances one float each.
      if (sorted && layout == "thesis") {
        const std::string list = read(out / "reference" / "lsCandList.bin");
        CHECK(read(out / "reference" / "lsCandList_sorted.bin").size() == list.size());
        CHECK(read(out / "reference" / "distances.bin").size() == list.size());
        CHECK(read(out / "reference" / "index.json").find("\"float32\"") != std::string::npos);
      }
    }
    CHECK(read(dir / layout / "none" / "reference" / "index.json").find("\"count\"") != std::string::npos);
  }
  // The default rule (auto) left some voxels without a line space.
  CHECK(read(dir / "thesis" / "all-voxels" / "reference" / "lineSpaces.bin").size() >
        read(dir / "thesis" / "none" / "reference" / "lineSpaces.bin").size());
  CHECK(read(dir / "compact" / "all-voxels" / "reference" / "lsCompact.bin").size() >
        read(dir / "compact" / "none" / "reference" / "lsCompact.bin").size());
  // The compact layout is smaller than the thesis layout of the same line space.
  CHECK(read(dir / "compact" / "all-voxels" / "reference" / "lsCompact.bin").size() <
        read(dir / "thesis" / "all-voxels" / "reference" / "lineSpaces.bin").size() +
            read(dir / "thesis" / "all-voxels" / "reference" / "lsCandList.bin").size());
  fs::remove_all(dir);
}
