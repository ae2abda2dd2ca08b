// stress_checks.cpp: the exact checks of a frame traced on a stress case
// (stress_checks.h). Per pixel, with CGAL's exact kernel: the verdict of the
// ray against the method's and Embree's triangles and the exact parameters of
// the two hits, decide who is wrong; a ray through a closed mesh's inner body
// that misses or hits beyond its entry is a hole; for each light the exact
// segment from the hit point and the traced shadow ray are classified against
// every triangle (cached per case: the same rays come back for every method).
#include "stress_checks.h"

#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <memory>

#include <fmt/format.h>

#include "common/portable/shading.h"
#include "validation/exact_kernel.h"
#include "validation/exact_ray_check.h"
#include "validation/hit_judgement.h"

namespace ls {

namespace {

using exact::K;
using exact::collinear_triangle;
using exact::point;

// [t0, t1] of the ray's line inside the body; false when it misses it.
bool body_interval(const ClosedBody& body, const ls_ray& r, double& t0, double& t1) {
  const double o[3] = {r.o.x, r.o.y, r.o.z}, d[3] = {r.d.x, r.d.y, r.d.z};
  if (body.ball) {
    double oc[3], a = 0, bq = 0, c = 0;
    for (int k = 0; k < 3; ++k) {
      oc[k] = o[k] - body.centre[k];
      a += d[k] * d[k];
      bq += oc[k] * d[k];
      c += oc[k] * oc[k];
    }
    c -= body.radius * body.radius;
    const double disc = bq * bq - a * c;
    if (!(disc > 0)) return false;
    const double root = std::sqrt(disc);
    t0 = (-bq - root) / a;
    t1 = (-bq + root) / a;
    return true;
  }
  t0 = -1e300;
  t1 = 1e300;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0) {
      if (body.lo[k] == body.hi[k] || o[k] < body.lo[k] || o[k] > body.hi[k]) return false;  // in a flat body's plane: no crossing
      continue;
    }
    double ta = (body.lo[k] - o[k]) / d[k], tb = (body.hi[k] - o[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1;
}

std::string describe_ray(size_t p, const ls_ray& r) {
  return fmt::format("ray {} o=({:.9g}, {:.9g}, {:.9g}) d=({:.9g}, {:.9g}, {:.9g})", p, r.o.x, r.o.y, r.o.z, r.d.x, r.d.y,
                     r.d.z);
}

std::string describe_hit(uint32_t id, float t) {
  return id == LS_NO_HIT ? std::string("miss") : fmt::format("id {} t={:.9g}", id, t);
}

// Per pixel: does the frame see through a closed mesh there?
std::vector<char> find_holes(const StressCase& c, const Frame& f) {
  std::vector<char> holes(c.rays.size(), 0);
  for (size_t p = 0; p < c.rays.size(); ++p) {
    const bool miss = f.ids[p] == LS_NO_HIT;
    bool hole = false;
    for (const ClosedBody& body : c.closed) {
      if (body.origins_inside) {
        hole |= miss;
        continue;
      }
      double t0, t1;
      if (!body_interval(body, c.rays[p], t0, t1) || t1 < 0) continue;
      if (t0 <= 0) hole |= miss;                                   // starts inside: must hit
      else hole |= miss || static_cast<double>(f.depth[p]) > t0 * (1 + 1e-5);  // saw through the surface
    }
    holes[p] = hole;
  }
  return holes;
}

// The exact shadow truth of the segment from P to a light.
enum class ShadowTruth { free, blocked, touching };

struct ExactTriangles {
  std::vector<std::array<double, 6>> box;  // lo, hi
  std::vector<char> degenerate;
  std::map<std::pair<size_t, uint32_t>, std::vector<ShadowTruth>> cache;  // (pixel, hit id) -> per light
  std::map<std::array<uint32_t, 4>, ShadowTruth> ray_cache;  // (pixel, hit id, depth bits, light) -> traced ray's truth
  std::map<std::pair<size_t, uint32_t>, double> t_cache;     // (pixel, hit id) -> exact t of the hit plane (NaN: none)
};

// The segment [P, L] against every triangle. With ends_count false the
// segment's own ends do not count (the ideal segment from a surface point to a
// light); with ends_count true they do (a traced shadow ray, t in [0, tmax]).
// With `deciders` every triangle the segment crosses or touches is listed
// (and the scan does not stop at the first crossing).
ShadowTruth segment_truth(const GridScene& gs, const ExactTriangles& ex, const K::Point_3& P, const K::Point_3& L,
                          bool ends_count = false, std::vector<size_t>* deciders = nullptr) {
  const K::Segment_3 seg(P, L);
  double lo[3], hi[3];
  const CGAL::Bbox_3 sb = seg.bbox();
  lo[0] = sb.xmin() - 1; lo[1] = sb.ymin() - 1; lo[2] = sb.zmin() - 1;
  hi[0] = sb.xmax() + 1; hi[1] = sb.ymax() + 1; hi[2] = sb.zmax() + 1;
  ShadowTruth truth = ShadowTruth::free;
  for (size_t t = 0; t < gs.triangle_count(); ++t) {
    const auto& b = ex.box[t];
    if (b[0] > hi[0] || b[3] < lo[0] || b[1] > hi[1] || b[4] < lo[1] || b[2] > hi[2] || b[5] < lo[2]) continue;
    const ls_vec3f* p = &gs.triangle_vertices[3 * t];
    const K::Point_3 a = point(p[0]), bb = point(p[1]), c = point(p[2]);
    if (ex.degenerate[t]) {
      // No interior: any contact is with its boundary.
      for (const K::Segment_3& e : {K::Segment_3(a, bb), K::Segment_3(bb, c), K::Segment_3(c, a)}) {
        const bool contact = e.is_degenerate() ? seg.has_on(e.source()) : CGAL::do_intersect(seg, e);
        if (contact && (ends_count || !(e.is_degenerate() && (e.source() == P || e.source() == L)))) {
          truth = ShadowTruth::touching;
          if (deciders) deciders->push_back(t);
        }
      }
      continue;
    }
    const K::Triangle_3 tri(a, bb, c);
    if (!CGAL::do_intersect(seg, tri)) continue;
    const auto result = CGAL::intersection(seg, tri);
    if (!result) continue;
    if (const K::Point_3* q = boost::get<K::Point_3>(&*result)) {
      if (!ends_count && (*q == P || *q == L)) continue;  // the segment's own ends (the hit point, a light on a surface)
      if (ends_count) {
        // A crossing within float resolution of the traced ray's ends is a tie:
        // the tracer computes t in float and compares it with 0 and 1.
        const double along = std::sqrt(CGAL::to_double(CGAL::squared_distance(P, *q)) /
                                       CGAL::to_double(CGAL::squared_distance(P, L)));
        if (along < 1.0 / 262144.0 || along > 1.0 - 1.0 / 262144.0) {
          if (truth != ShadowTruth::blocked) truth = ShadowTruth::touching;
          if (deciders) deciders->push_back(t);
          continue;
        }
      }
      bool on_edge = false;
      for (const K::Segment_3& e : {K::Segment_3(a, bb), K::Segment_3(bb, c), K::Segment_3(c, a)}) on_edge |= e.has_on(*q);
      if (deciders) deciders->push_back(t);
      if (!on_edge) {
        if (!deciders) return ShadowTruth::blocked;
        truth = ShadowTruth::blocked;
      } else if (truth != ShadowTruth::blocked) {
        truth = ShadowTruth::touching;
      }
    } else {
      if (truth != ShadowTruth::blocked) truth = ShadowTruth::touching;  // the segment runs inside the triangle's plane
      if (deciders) deciders->push_back(t);
    }
  }
  return truth;
}

// Whether the boundary of one of the `deciders` passes within `reach` of the
// segment [P, L]. The traced shadow ray runs within the shadow offset of the
// ideal segment from start to end, so their answers can only differ because of
// a triangle whose boundary passes that close: the offset cannot decide there.
bool boundary_within(const GridScene& gs, const std::vector<size_t>& deciders, const K::Point_3& P,
                     const K::Point_3& L, double reach) {
  const K::Segment_3 seg(P, L);
  const K::FT reach2 = K::FT(reach) * K::FT(reach);
  for (size_t t : deciders) {
    const ls_vec3f* p = &gs.triangle_vertices[3 * t];
    const K::Point_3 a = point(p[0]), b = point(p[1]), c = point(p[2]);
    for (const K::Segment_3& e : {K::Segment_3(a, b), K::Segment_3(b, c), K::Segment_3(c, a)}) {
      const K::FT d2 = e.is_degenerate() ? CGAL::squared_distance(seg, e.source()) : CGAL::squared_distance(seg, e);
      if (d2 <= reach2) return true;
    }
  }
  return false;
}

}  // namespace

struct StressExactCache {
  ExactTriangles triangles;
  std::vector<char> tie_possible;  // per ray: near_tie_possible (hit_judgement.h)
  uint64_t near_tie_rays = 0;      // how many
};

namespace {

// The case's exact cache, made on first use.
StressExactCache& exact_cache(const StressCase& c) {
  if (c.exact) return *c.exact;
  const GridScene& gs = c.grid_scene;
  c.exact = std::make_shared<StressExactCache>();
  ExactTriangles& ex = c.exact->triangles;
  for (size_t t = 0; t < gs.triangle_count(); ++t) {
    const ls_vec3f* v = &gs.triangle_vertices[3 * t];
    ex.box.push_back({std::min({v[0].x, v[1].x, v[2].x}), std::min({v[0].y, v[1].y, v[2].y}),
                      std::min({v[0].z, v[1].z, v[2].z}), std::max({v[0].x, v[1].x, v[2].x}),
                      std::max({v[0].y, v[1].y, v[2].y}), std::max({v[0].z, v[1].z, v[2].z})});
    ex.degenerate.push_back(collinear_triangle(v));
  }
  for (const ls_ray& r : c.rays) c.exact->tie_possible.push_back(near_tie_possible(gs, r));
  c.exact->near_tie_rays = std::count(c.exact->tie_possible.begin(), c.exact->tie_possible.end(), 1);
  return *c.exact;
}

}  // namespace

FrameCheck check_frame(const StressCase& c, const Frame& f, const Frame& e) {
  const GridScene& gs = c.grid_scene;
  FrameCheck out;
  out.rays = c.rays.size();
  StressExactCache& cache = exact_cache(c);
  ExactTriangles& ex = cache.triangles;
  out.near_tie_rays = cache.near_tie_rays;
  auto describe = [&](size_t p) {
    const HitJudgement j = judge_hits(gs, c.rays[p], f.ids[p], e.ids[p]);
    return describe_ray(p, c.rays[p]) + ": method " + describe_hit(f.ids[p], f.depth[p]) + " (exact: " + to_string(j.va) +
           "), Embree " + describe_hit(e.ids[p], e.depth[p]) + " (exact: " + to_string(j.vb) + ");";
  };
  // Holes: the ray passes through a closed mesh's inner body, so the exact
  // answer is a hit on that mesh no later than the body's entry.
  const std::vector<char> holes = find_holes(c, f), truth_holes = &f == &e ? holes : find_holes(c, e);
  for (size_t p = 0; p < c.rays.size(); ++p)
    if (holes[p] && ++out.holes <= 3)
      out.hole_examples += " " + describe_ray(p, c.rays[p]) + ": " + describe_hit(f.ids[p], f.depth[p]) + ";";
  for (size_t p = 0; p < c.rays.size(); ++p) {
    if (f.ids[p] != e.ids[p]) {
      ++out.differ_from_embree;
      HitJudgement j = judge_hits(gs, c.rays[p], f.ids[p], e.ids[p]);
      if (holes[p] && !truth_holes[p]) j.a = HitSide::wrong;
      if (truth_holes[p] && !holes[p]) j.b = HitSide::wrong;
      if (j.a == HitSide::wrong) {
        ++out.method_proven_wrong;
        if (out.method_proven_wrong <= 3) out.examples += " " + describe(p);
      } else if (j.b == HitSide::wrong) {
        ++out.embree_proven_wrong;
        if (out.embree_proven_wrong <= 3) out.embree_examples += " " + describe(p);
      } else if (j.a == HitSide::near || j.b == HitSide::near) {
        ++out.near_ties;
        out.ties_without_cause += !cache.tie_possible[p];
      } else {
        ++out.ties;
        out.ties_without_cause += !cache.tie_possible[p];
      }
    } else if (f.lit_lights[p] != e.lit_lights[p]) {
      ++out.shadow_differ;
    }
    // Depth: the frame's t against the exact parameter where the ray meets the
    // plane of the triangle it reports.
    if (f.ids[p] != LS_NO_HIT) {
      const auto key = std::make_pair(p, f.ids[p]);
      auto it = ex.t_cache.find(key);
      if (it == ex.t_cache.end()) {
        K::FT t;
        const ls_vec3f* v = &gs.triangle_vertices[3 * static_cast<size_t>(f.ids[p])];
        const bool plane = !ex.degenerate[f.ids[p]] && exact::hit_parameter(c.rays[p], v, t);
        it = ex.t_cache.emplace(key, plane ? CGAL::to_double(t) : std::numeric_limits<double>::quiet_NaN()).first;
      }
      const double exact = it->second, traced = f.depth[p];
      const double err = exact > 0 ? std::fabs(traced - exact) / exact : std::fabs(traced - exact);
      if (err > out.worst_depth_rel_err) {  // false for NaN: no plane, no error
        out.worst_depth_rel_err = err;
        out.worst_depth_example = fmt::format("{}: method {}, exact t={:.17g}", describe_ray(p, c.rays[p]),
                                              describe_hit(f.ids[p], f.depth[p]), exact);
      }
    }
  }
  if (c.check_shadows) {
    for (size_t p = 0; p < c.rays.size(); ++p) {
      const uint32_t id = f.ids[p];
      if (id == LS_NO_HIT) continue;
      const ls_vec3f* v = &gs.triangle_vertices[3 * static_cast<size_t>(id)];
      const ls_ray& r = c.rays[p];
      auto key = std::make_pair(p, id);
      auto it = ex.cache.find(key);
      K::FT t_exact;
      const bool has_point = !ex.degenerate[id] && exact::hit_parameter(r, v, t_exact);
      const K::Point_3 P = has_point ? point(r.o) + K::Vector_3(r.d.x, r.d.y, r.d.z) * t_exact : K::Point_3(0, 0, 0);
      if (it == ex.cache.end()) {
        std::vector<ShadowTruth> truths(gs.lights.size(), ShadowTruth::touching);
        if (has_point)
          for (size_t i = 0; i < gs.lights.size(); ++i) truths[i] = segment_truth(gs, ex, P, point(gs.lights[i].position));
        it = ex.cache.emplace(key, truths).first;
      }
      bool acne = false, leak = false;
      int acne_seen = 0, leaks_seen = 0;
      out.acne_by_light.resize(gs.lights.size(), 0);
      out.leaks_by_light.resize(gs.lights.size(), 0);
      for (size_t i = 0; i < gs.lights.size(); ++i) {
        // The renderer's own shadow ray for this hit and light (frame.h).
        ls_ray shadow;
        if (!pixel_shadow_ray(gs, r, f, p, i, &shadow)) continue;  // light behind: no ray
        const ls_vec3f so = shadow.o, sd = shadow.d;
        ++out.shadow_checked;
        const bool lit = (f.lit_lights[p] >> i) & 1u;
        // The traced shadow ray itself, exactly: is the tracer right about it?
        uint32_t depth_bits;
        std::memcpy(&depth_bits, &f.depth[p], sizeof depth_bits);
        const std::array<uint32_t, 4> ray_key{static_cast<uint32_t>(p), id, depth_bits, static_cast<uint32_t>(i)};
        auto rt = ex.ray_cache.find(ray_key);
        if (rt == ex.ray_cache.end())
          rt = ex.ray_cache.emplace(ray_key, segment_truth(gs, ex, point(so), point(so) + K::Vector_3(sd.x, sd.y, sd.z) * K::FT(shadow.tmax), true)).first;
        if ((rt->second == ShadowTruth::blocked && lit) || (rt->second == ShadowTruth::free && !lit)) {
          if (++out.shadow_rays_wrong <= 3)
            out.shadow_examples += fmt::format(" shadow ray wrong: {}, light {}, o=({:.9g}, {:.9g}, {:.9g}) d=({:.9g}, {:.9g}, {:.9g}): "
                                               "traced {}, exact {};", describe_ray(p, r), i, so.x, so.y, so.z, sd.x, sd.y,
                                               sd.z, lit ? "lit" : "shadowed", lit ? "blocked" : "free");
        }
        // Acne or leak, unless the offset ray cannot decide: the deciding
        // triangles' boundary passes within the shadow offset (plus float
        // resolution of the shadow ray's origin) of the ideal segment.
        const ShadowTruth ideal = it->second[i];
        if ((ideal == ShadowTruth::free && !lit) || (ideal == ShadowTruth::blocked && lit)) {
          const K::Point_3 light = point(gs.lights[i].position);
          std::vector<size_t> deciders;
          if (ideal == ShadowTruth::free)
            segment_truth(gs, ex, point(so), point(so) + K::Vector_3(sd.x, sd.y, sd.z) * K::FT(shadow.tmax), true, &deciders);
          else
            segment_truth(gs, ex, P, light, false, &deciders);
          const double magnitude = std::max({std::fabs(so.x), std::fabs(so.y), std::fabs(so.z),
                                             std::fabs(gs.lights[i].position.x), std::fabs(gs.lights[i].position.y),
                                             std::fabs(gs.lights[i].position.z)});
          const double reach = gs.shading.shadow_offset + magnitude * 0x1p-18;
          if (boundary_within(gs, deciders, P, light, reach)) {
            ++out.shadow_offset_ties;
            continue;
          }
        }
        switch (ideal) {
          case ShadowTruth::free:
            acne |= !lit;
            out.acne_by_light[i] += !lit;
            if (!lit && out.acne + acne_seen++ < 3)
              out.shadow_examples += fmt::format(" acne: {}: {}, light {}, shadow ray o=({:.9g}, {:.9g}, {:.9g}) d=({:.9g}, {:.9g}, {:.9g});",
                                                 describe_ray(p, r), describe_hit(id, f.depth[p]), i, so.x, so.y, so.z, sd.x, sd.y, sd.z);
            break;
          case ShadowTruth::blocked:
            leak |= lit;
            out.leaks_by_light[i] += lit;
            if (lit && out.leaks + leaks_seen++ < 3)
              out.shadow_examples += fmt::format(" leak: {}: {}, light {}, shadow ray o=({:.9g}, {:.9g}, {:.9g}) d=({:.9g}, {:.9g}, {:.9g});",
                                                 describe_ray(p, r), describe_hit(id, f.depth[p]), i, so.x, so.y, so.z, sd.x, sd.y, sd.z);
            break;
          case ShadowTruth::touching: ++out.shadow_ties; break;
        }
      }
      out.acne += acne;
      out.leaks += leak;
    }
  }
  return out;
}

GridComparison compare_with_grid(const StressCase& c, const Frame& f, const Frame& g) {
  GridComparison out;
  const std::vector<char>& tie_possible = exact_cache(c).tie_possible;
  for (size_t p = 0; p < c.rays.size(); ++p) {
    if (f.ids[p] == g.ids[p]) continue;
    ++out.differ;
    const HitJudgement j = judge_hits(c.grid_scene, c.rays[p], f.ids[p], g.ids[p]);
    out.method_wrong += j.a == HitSide::wrong;
    out.grid_wrong += j.b == HitSide::wrong;
    const bool possible = tie_possible[p];
    if (j.a == HitSide::right && j.b == HitSide::right) {
      ++out.ties;
      out.ties_without_cause += !possible;
      continue;
    }
    const bool near_tie = j.a != HitSide::wrong && j.b != HitSide::wrong;
    out.near_ties += near_tie;
    out.ties_without_cause += near_tie && !possible;
    if (out.differ - out.ties <= 3)
      out.examples += " " + describe_ray(p, c.rays[p]) + ": line space " + describe_hit(f.ids[p], f.depth[p]) + " (exact: " +
                      to_string(j.va) + "), grid " + describe_hit(g.ids[p], g.depth[p]) + " (exact: " + to_string(j.vb) + ");";
  }
  return out;
}

BaseComparison compare_with_base(const StressCase& c, const Frame& f, const Frame& base) {
  BaseComparison out;
  const size_t n = std::min(c.camera_rays, base.ids.size());
  for (size_t p = 0; p < n; ++p) {
    if (f.ids[p] != base.ids[p]) {
      ++out.differ;
      continue;
    }
    if (f.ids[p] == LS_NO_HIT) continue;
    const double t = f.depth[p] / c.base_scale, tb = base.depth[p];
    out.worst_depth_rel_err = std::max(out.worst_depth_rel_err, tb > 0 ? std::fabs(t - tb) / tb : std::fabs(t - tb));
  }
  return out;
}

}  // namespace ls
