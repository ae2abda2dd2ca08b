// Tests of the secondary ray kinds (common/secondary_rays.h): seeded and
// repeatable, leaving each hit into the hemisphere of its normal, and traced
// alike by every exact structure (the OpenCL side is in test_opencl_equivalence.cpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "common/camera_rays.h"
#include "common/error.h"
#include "common/frame.h"
#include "common/scene_input/scene_loader.h"
#include "common/secondary_rays.h"
#include "reference/linespace_build.h"
#include "reference/trace_grid.h"
#include "reference/trace_linespace.h"
#include "reference/voxelize.h"
#include "app/options/ray_kind_option.h"

using namespace ls;

namespace {
struct Setup {
  GridScene gs;
  std::vector<ls_ray> primary;
  Frame frame;
};
Setup cornell_setup() {
  Scene scene = load_scene("cornell");
  scene.width = scene.height = 48;
  Setup s{snap_to_lattice(scene, scene.grid, scene.patches), {}, {}};
  s.primary = primary_rays(scene.camera, s.gs);
  const VoxelGridBuffers grid = voxelize(s.gs);
  s.frame = render_frame(s.gs, s.primary, GridTracer(s.gs, grid));
  return s;
}
bool same_rays(const std::vector<ls_ray>& a, const std::vector<ls_ray>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(ls_ray)) == 0;
}
}  // namespace

TEST_CASE("secondary rays: names, seeds, counts and directions", "[rays]") {
  CHECK(parse_ray_kind("ao") == RayKind::ao);
  CHECK(parse_ray_kind("bounce") == RayKind::bounce);
  CHECK(parse_ray_kind("primary+shadow") == RayKind::primary_shadow);
  CHECK_THROWS_AS(parse_ray_kind("glossy"), Error);
  for (RayKind k : {RayKind::primary_shadow, RayKind::ao, RayKind::bounce}) CHECK(parse_ray_kind(ray_kind_name(k)) == k);

  const Setup s = cornell_setup();
  size_t hits = 0;
  for (uint32_t id : s.frame.ids) hits += id != LS_NO_HIT;
  REQUIRE(hits > 1000);
  const std::vector<ls_ray> ao = secondary_rays(s.gs, s.primary, s.frame, RayKind::ao, 3, 5);
  const std::vector<ls_ray> bounce = secondary_rays(s.gs, s.primary, s.frame, RayKind::bounce, 3);
  CHECK(ao.size() == 5 * hits);
  CHECK(bounce.size() == hits);
  // The same seed gives the same rays, another seed others.
  CHECK(same_rays(ao, secondary_rays(s.gs, s.primary, s.frame, RayKind::ao, 3, 5)));
  CHECK_FALSE(same_rays(bounce, secondary_rays(s.gs, s.primary, s.frame, RayKind::bounce, 4)));
  // Each ray leaves its hit into the hemisphere of the normal facing the camera.
  size_t r = 0;
  for (size_t p = 0; p < s.primary.size(); ++p) {
    if (s.frame.ids[p] == LS_NO_HIT) continue;
    const ls_surface surf = pixel_surface(s.gs, s.primary[p], s.frame, p);
    const ls_ray& b = bounce[r++];
    INFO("pixel " << p);
    CHECK(ls_dot(b.d, surf.normal_grid) >= 0.0f);
    CHECK(b.tmax == LS_FLOAT_INF);
    const ls_vec3f off = ls_sub(b.o, surf.point);
    CHECK(std::sqrt(ls_dot(off, off)) <= 2.0f * s.gs.shading.shadow_offset);
  }
  for (const ls_ray& a : ao) CHECK(a.tmax == 1.0f);
  CHECK_THROWS_AS(secondary_rays(s.gs, s.primary, s.frame, RayKind::primary_shadow), Error);
}

TEST_CASE("secondary rays: the grid and the line space answer them alike", "[rays][linespace]") {
  const Setup s = cornell_setup();
  const VoxelGridBuffers grid = voxelize(s.gs);
  const LineSpaceBuffers ls = build_line_space(s.gs, grid);
  const GridTracer g(s.gs, grid);
  const LineSpaceTracer l(s.gs, grid, ls);
  for (RayKind kind : {RayKind::ao, RayKind::bounce}) {
    INFO(ray_kind_name(kind));
    const std::vector<ls_ray> rays = secondary_rays(s.gs, s.primary, s.frame, kind);
    const RayBatch a = g.trace_batch(rays, is_any_hit(kind)), b = l.trace_batch(rays, is_any_hit(kind));
    CHECK(a.blocked == b.blocked);
    REQUIRE(a.hits.size() == b.hits.size());
    size_t differ = 0, found = 0;
    for (size_t i = 0; i < a.hits.size(); ++i) {
      differ += a.hits[i].primitive != b.hits[i].primitive || a.hits[i].t != b.hits[i].t;
      found += a.hits[i].found();
    }
    CHECK(differ == 0);
    if (kind == RayKind::bounce) CHECK(found > rays.size() / 2);  // inside the box most bounces hit a wall
    if (kind == RayKind::ao) {
      size_t blocked = 0;
      for (uint8_t x : a.blocked) blocked += x;
      CHECK(blocked > 0);
      CHECK(blocked < rays.size());
    }
    CHECK(b.counters.triangle_tests < a.counters.triangle_tests);  // the line space tests fewer triangles
  }
}
