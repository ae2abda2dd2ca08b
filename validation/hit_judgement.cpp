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

// Distance between the ray's line and the segment [a, b] (double).
double line_segment_distance(const ls_ray& r, ls_vec3f a, ls_vec3f b) {
  const double o[3] = {r.o.x, r.o.y, r.o.z}, d[3] = {r.d.x, r.d.y, r.d.z};
  const double p[3] = {a.x, a.y, a.z}, e[3] = {(double)b.x - a.x, (double)b.y - a.y, (double)b.z - a.z};
  auto dot = [](const double* x, const double* y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
  double w[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
  const double dd = dot(d, d), de = dot(d, e), ee = dot(e, e), dw = dot(d, w), ew = dot(e, w);
  // Minimise |p + s e - (o + t d)| over s in [0, 1], t free: t(s) = (dw + s de) / dd.
  auto dist_at = [&](double s) {
    const double t = (dw + s * de) / dd;
    double q[3];
    for (int k = 0; k < 3; ++k) q[k] = p[k] + s * e[k] - o[k] - t * d[k];
    return std::sqrt(dot(q, q));
  };
  const double den = ee * dd - de * de;
  double best = std::min(dist_at(0.0), dist_at(1.0));
  if (ee > 0 && den > 0) {
    const double s = std::clamp((de * dw - dd * ew) / den, 0.0, 1.0);
    best = std::min(best, dist_at(s));
  }
  return best;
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

}  // namespace

bool ray_near_boundary(const GridScene& gs, const ls_ray& r, uint32_t id) {
  const ls_vec3f* p = &gs.triangle_vertices[3 * static_cast<size_t>(id)];
  const double tol = float_tolerance(r, p);
  for (int i = 0; i < 3; ++i)
    if (line_segment_distance(r, p[i], p[(i + 1) % 3]) <= tol) return true;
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
