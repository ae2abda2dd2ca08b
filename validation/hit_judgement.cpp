// hit_judgement.cpp: see hit_judgement.h.
#include "hit_judgement.h"

#include <algorithm>
#include <cmath>

#include "validation/exact_kernel.h"

namespace ls {
namespace {

ExactVerdict verdict(const GridScene& gs, const ls_ray& r, uint32_t id) {
  if (id == LS_NO_HIT) return ExactVerdict::miss;
  const ls_vec3f* p = &gs.triangle_vertices[3 * static_cast<size_t>(id)];
  return exact_ray_triangle(r, p[0], p[1], p[2]);
}

// The float resolution of a test of this ray against triangle p: a few ulps of
// the magnitudes involved (the watertight test shears the translated vertices
// in float, Embree does similar float work).
double float_tolerance(const ls_ray& r, const ls_vec3f* p) {
  double m = std::max({std::fabs(r.o.x), std::fabs(r.o.y), std::fabs(r.o.z)});
  for (int i = 0; i < 3; ++i)
    m = std::max({m, std::fabs((double)p[i].x - r.o.x), std::fabs((double)p[i].y - r.o.y), std::fabs((double)p[i].z - r.o.z)});
  return m * (1.0 / 262144.0);  // 2^-18
}

// The least distance between the ray's points o + t d, t in [t0, t1], and the
// segment [a, b] (double; t0 may be -inf, t1 +inf).
double ray_part_segment_distance(const ls_ray& r, double t0, double t1, ls_vec3f a, ls_vec3f b) {
  const double o[3] = {r.o.x, r.o.y, r.o.z}, d[3] = {r.d.x, r.d.y, r.d.z};
  const double p[3] = {a.x, a.y, a.z}, e[3] = {(double)b.x - a.x, (double)b.y - a.y, (double)b.z - a.z};
  auto dot = [](const double* x, const double* y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
  const double w[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
  const double dd = dot(d, d), de = dot(d, e), ee = dot(e, e), dw = dot(d, w), ew = dot(e, w);
  auto dist = [&](double s, double t) {
    double q[3];
    for (int k = 0; k < 3; ++k) q[k] = p[k] + s * e[k] - o[k] - t * d[k];
    return std::sqrt(dot(q, q));
  };
  // For a point of the segment, the nearest ray parameter (clamped); for a ray
  // parameter, the nearest point of the segment (clamped). The minimum over
  // the box [0, 1] x [t0, t1] of the convex distance lies on the unclamped
  // optimum or on one of the box's sides: try each.
  auto t_for = [&](double s) { return std::clamp((dw + s * de) / dd, t0, t1); };
  auto s_for = [&](double t) { return ee > 0 ? std::clamp((t * de - ew) / ee, 0.0, 1.0) : 0.0; };
  double best = std::min(dist(0.0, t_for(0.0)), dist(1.0, t_for(1.0)));
  if (std::isfinite(t0)) best = std::min(best, dist(s_for(t0), t0));
  if (std::isfinite(t1)) best = std::min(best, dist(s_for(t1), t1));
  const double den = ee * dd - de * de;
  if (ee > 0 && den > 0) {
    const double s = std::clamp((de * dw - dd * ew) / den, 0.0, 1.0);
    best = std::min(best, dist(s, t_for(s)));
  }
  return best;
}

}  // namespace

bool near_tie_possible(const GridScene& gs, const ls_ray& r) {
  // Float resolution as judge_hits takes it (2^-18 of the magnitudes), written
  // out again on purpose: this bound must not follow a change of the
  // judgement's tolerance, so that a widened judgement fails the tests.
  constexpr double kResolution = 1.0 / 262144.0;
  const double span = kResolution * std::max(std::fabs((double)r.tmin), std::isfinite(r.tmax) ? std::fabs((double)r.tmax) : 0.0);
  const double t0 = r.tmin - span, t1 = std::isfinite(r.tmax) ? r.tmax + span : r.tmax;
  const double origin = std::max({std::fabs(r.o.x), std::fabs(r.o.y), std::fabs(r.o.z)});
  std::vector<double> crossings;  // ray parameters where it crosses a triangle's interior
  for (size_t id = 0; id < gs.triangle_count(); ++id) {
    const ls_vec3f* p = &gs.triangle_vertices[3 * id];
    double magnitude = origin;
    for (int i = 0; i < 3; ++i)
      magnitude = std::max({magnitude, std::fabs((double)p[i].x - r.o.x), std::fabs((double)p[i].y - r.o.y),
                            std::fabs((double)p[i].z - r.o.z)});
    const double tol = kResolution * magnitude;
    // The boundary within float resolution of the ray's part in range.
    for (int i = 0; i < 3; ++i)
      if (ray_part_segment_distance(r, t0, t1, p[i], p[(i + 1) % 3]) <= tol) return true;
    // Where the ray crosses the triangle's interior, in range.
    const double a[3] = {p[0].x, p[0].y, p[0].z}, b[3] = {p[1].x, p[1].y, p[1].z}, c[3] = {p[2].x, p[2].y, p[2].z};
    const double o[3] = {r.o.x, r.o.y, r.o.z}, d[3] = {r.d.x, r.d.y, r.d.z};
    double e1[3], e2[3], n[3], ao[3];
    for (int k = 0; k < 3; ++k) e1[k] = b[k] - a[k], e2[k] = c[k] - a[k], ao[k] = a[k] - o[k];
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    const double den = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
    if (den == 0) continue;
    const double t = (n[0] * ao[0] + n[1] * ao[1] + n[2] * ao[2]) / den;
    if (!(t >= t0 && t <= t1)) continue;
    double q[3];
    for (int k = 0; k < 3; ++k) q[k] = o[k] + t * d[k];
    // Inside: q on the inner side of each edge (its boundary is handled above).
    bool inside = true;
    const double* v[3] = {a, b, c};
    for (int i = 0; i < 3 && inside; ++i) {
      const double* u = v[i];
      const double* w = v[(i + 1) % 3];
      const double eu[3] = {w[0] - u[0], w[1] - u[1], w[2] - u[2]}, qu[3] = {q[0] - u[0], q[1] - u[1], q[2] - u[2]};
      const double cr[3] = {eu[1] * qu[2] - eu[2] * qu[1], eu[2] * qu[0] - eu[0] * qu[2], eu[0] * qu[1] - eu[1] * qu[0]};
      inside = cr[0] * n[0] + cr[1] * n[1] + cr[2] * n[2] >= 0;
    }
    if (inside) crossings.push_back(t);
  }
  // Two crossings at distances that agree to float resolution (equal in
  // double, they may still differ exactly: counted too).
  std::sort(crossings.begin(), crossings.end());
  for (size_t i = 1; i < crossings.size(); ++i) {
    const double x = crossings[i - 1], y = crossings[i];
    if (std::fabs(y - x) <= kResolution * std::max(std::fabs(x), std::fabs(y))) return true;
  }
  return false;
}

size_t count_near_tie_rays(const GridScene& gs, const std::vector<ls_ray>& rays) {
  size_t n = 0;
  for (const ls_ray& r : rays) n += near_tie_possible(gs, r);
  return n;
}

bool ray_near_boundary(const GridScene& gs, const ls_ray& r, uint32_t id) {
  const ls_vec3f* p = &gs.triangle_vertices[3 * static_cast<size_t>(id)];
  const double tol = float_tolerance(r, p);
  for (int i = 0; i < 3; ++i)
    if (ray_part_segment_distance(r, -INFINITY, INFINITY, p[i], p[(i + 1) % 3]) <= tol) return true;  // the whole line
  return false;
}

HitJudgement judge_hits(const GridScene& gs, const ls_ray& r, uint32_t a, uint32_t b) {
  HitJudgement j;
  j.va = verdict(gs, r, a);
  j.vb = verdict(gs, r, b);
  const bool ha = a != LS_NO_HIT, hb = b != LS_NO_HIT;
  auto worse = [](HitSide& s, HitSide v) { s = static_cast<int>(v) > static_cast<int>(s) ? v : s; };
  // A claimed hit the ray misses; a miss where the other's triangle is met in its interior.
  if (ha && j.va == ExactVerdict::miss) worse(j.a, ray_near_boundary(gs, r, a) ? HitSide::near : HitSide::wrong);
  if (!ha && j.vb == ExactVerdict::interior) worse(j.a, ray_near_boundary(gs, r, b) ? HitSide::near : HitSide::wrong);
  if (hb && j.vb == ExactVerdict::miss) worse(j.b, ray_near_boundary(gs, r, b) ? HitSide::near : HitSide::wrong);
  if (!hb && j.va == ExactVerdict::interior) worse(j.b, ray_near_boundary(gs, r, a) ? HitSide::near : HitSide::wrong);
  if (ha && hb && j.va != ExactVerdict::miss && j.vb != ExactVerdict::miss) {
    exact::K::FT ta, tb;
    const bool ka = exact::hit_parameter(r, &gs.triangle_vertices[3 * static_cast<size_t>(a)], ta);
    const bool kb = exact::hit_parameter(r, &gs.triangle_vertices[3 * static_cast<size_t>(b)], tb);
    if (ka && kb) {
      // The farther hit missed the nearer triangle; wrong unless that one is met only on its boundary.
      const double da = CGAL::to_double(ta), db = CGAL::to_double(tb);
      const bool close = std::fabs(da - db) <= (1.0 / 262144.0) * std::max(std::fabs(da), std::fabs(db));
      if (tb < ta && j.vb == ExactVerdict::interior) worse(j.a, close || ray_near_boundary(gs, r, b) ? HitSide::near : HitSide::wrong);
      if (ta < tb && j.va == ExactVerdict::interior) worse(j.b, close || ray_near_boundary(gs, r, a) ? HitSide::near : HitSide::wrong);
    }
  }
  return j;
}

}  // namespace ls
