// stress_cases.cpp: the hard cases of issue 6, made in code, and the exact
// checks of a frame traced on them (stress_cases.h).
#include "stress_cases.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>
#include <unistd.h>

#include "common/camera_rays.h"
#include "common/error.h"
#include "common/exact_predicates.h"
#include "common/scene_loader.h"
#include "common/shading.h"
#include "validation/exact_ray_check.h"

namespace ls {

StressSize parse_stress_size(const std::string& name) {
  if (name == "small") return StressSize::small;
  if (name == "full") return StressSize::full;
  throw Error("unknown stress size '" + name + "' (choose small or full)");
}

void validate_rays(const std::vector<ls_ray>& rays) {
  for (size_t i = 0; i < rays.size(); ++i) {
    const ls_ray& r = rays[i];
    const float c[6] = {r.o.x, r.o.y, r.o.z, r.d.x, r.d.y, r.d.z};
    for (int k = 0; k < 6; ++k)
      if (!std::isfinite(c[k]))
        throw Error(fmt::format("ray {} has a non-finite {} ({}, {}, {})", i, k < 3 ? "origin" : "direction",
                                k < 3 ? r.o.x : r.d.x, k < 3 ? r.o.y : r.d.y, k < 3 ? r.o.z : r.d.z));
    if (r.d.x == 0.0f && r.d.y == 0.0f && r.d.z == 0.0f) throw Error(fmt::format("ray {} has a zero direction", i));
    if (std::isnan(r.tmin) || std::isnan(r.tmax) || !(r.tmin <= r.tmax) || !std::isfinite(r.tmin))
      throw Error(fmt::format("ray {} has bad bounds [{}, {}]", i, r.tmin, r.tmax));
  }
}

namespace {

using V = ls_vec3f;
V v3(double x, double y, double z) { return ls_v3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)); }

// Deterministic random numbers (the same on every platform).
struct Rng {
  uint64_t state;
  explicit Rng(uint64_t seed) : state(seed * 0x9E3779B97F4A7C15ull + 1) {}
  uint64_t next() {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  }
  int64_t range(int64_t lo, int64_t hi) { return lo + static_cast<int64_t>(next() % static_cast<uint64_t>(hi - lo + 1)); }
  double uniform() { return static_cast<double>(next() >> 11) / 9007199254740992.0; }
};

// The lattice of a cubic grid of r voxels per axis and n patches, and a
// scene whose world space *is* that lattice (one unit per world unit, origin
// at the grid corner): voxel edges at multiples of u, patch borders at
// multiples of s, the grid spans [0, T] on every axis.
struct Lattice {
  int r, n;
  double u, s, T;
};
Lattice lattice(int r, int n) {
  const int64_t per = (static_cast<int64_t>(LS_LATTICE_MAX_UNITS) / (static_cast<int64_t>(r) * n)) * n;
  return {r, n, static_cast<double>(per), static_cast<double>(per / n), static_cast<double>(per * r)};
}

struct ClosedSpec {
  std::string name;
  uint32_t first, count;
  bool ball;
  bool origins_inside = false;
};

class Builder {
 public:
  Scene s;
  std::vector<ClosedSpec> closed;

  uint32_t tri(V a, V b, V c) {
    const uint32_t base = static_cast<uint32_t>(s.positions.size());
    s.positions.push_back(a);
    s.positions.push_back(b);
    s.positions.push_back(c);
    s.triangles.push_back({base, base + 1, base + 2});
    const uint32_t id = static_cast<uint32_t>(s.triangles.size() - 1);
    // A colour per triangle (a hash), so images of the cases show the structure.
    const uint32_t h = id * 2654435761u;
    s.albedo.push_back(ls_v3f(0.35f + 0.5f * ((h >> 8) & 255) / 255.0f, 0.35f + 0.5f * ((h >> 16) & 255) / 255.0f,
                              0.35f + 0.5f * ((h >> 24) & 255) / 255.0f));
    return id;
  }
  void quad(V a, V b, V c, V d) {
    tri(a, b, c);
    tri(a, c, d);
  }
  // A k x k tiling of the parallelogram o + [0,1] e1 + [0,1] e2 (2 k^2 triangles).
  void tiles(V o, V e1, V e2, int k) {
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) {
        auto at = [&](int a, int b) {
          return v3(o.x + (double)e1.x * a / k + (double)e2.x * b / k, o.y + (double)e1.y * a / k + (double)e2.y * b / k,
                    o.z + (double)e1.z * a / k + (double)e2.z * b / k);
        };
        quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
  }
  // Two degenerate point triangles at the grid's corners (0,0,0) and top: they
  // fix the scene bounds, hence the lattice, to [0, top] (and are themselves
  // degenerate triangles on the grid's outer corners).
  void anchors(V top) {
    tri(v3(0, 0, 0), v3(0, 0, 0), v3(0, 0, 0));
    tri(top, top, top);
  }
  // An axis-aligned box [lo, hi] with each face tiled k x k, outward normals.
  uint32_t box(V lo, V hi, int k) {
    const uint32_t first = count();
    const V dx = v3(hi.x - lo.x, 0, 0), dy = v3(0, hi.y - lo.y, 0), dz = v3(0, 0, hi.z - lo.z);
    tiles(lo, dy, dx, k);                                // z = lo
    tiles(v3(lo.x, lo.y, hi.z), dx, dy, k);              // z = hi
    tiles(lo, dx, dz, k);                                // y = lo
    tiles(v3(lo.x, hi.y, lo.z), dz, dx, k);              // y = hi
    tiles(lo, dz, dy, k);                                // x = lo
    tiles(v3(hi.x, lo.y, lo.z), dy, dz, k);              // x = hi
    return first;
  }
  // A sphere: the octahedron subdivided `level` times, vertices on the sphere.
  uint32_t sphere(std::array<double, 3> c, double r, int level) {
    const uint32_t first = count();
    std::vector<std::array<V, 3>> faces;
    const V X = ls_v3f(1, 0, 0), Y = ls_v3f(0, 1, 0), Z = ls_v3f(0, 0, 1);
    const V nx = ls_v3f(-1, 0, 0), ny = ls_v3f(0, -1, 0), nz = ls_v3f(0, 0, -1);
    const V octa[8][3] = {{X, Y, Z}, {Y, nx, Z}, {nx, ny, Z}, {ny, X, Z}, {Y, X, nz}, {nx, Y, nz}, {ny, nx, nz}, {X, ny, nz}};
    for (const auto& f : octa) faces.push_back({f[0], f[1], f[2]});
    for (int l = 0; l < level; ++l) {
      std::vector<std::array<V, 3>> finer;
      for (const auto& f : faces) {
        const V m01 = ls_normalize(ls_add(f[0], f[1])), m12 = ls_normalize(ls_add(f[1], f[2])),
                m20 = ls_normalize(ls_add(f[2], f[0]));
        finer.push_back({f[0], m01, m20});
        finer.push_back({m01, f[1], m12});
        finer.push_back({m20, m12, f[2]});
        finer.push_back({m01, m12, m20});
      }
      faces = finer;
    }
    auto place = [&](V p) { return v3(c[0] + r * p.x, c[1] + r * p.y, c[2] + r * p.z); };
    for (const auto& f : faces) tri(place(f[0]), place(f[1]), place(f[2]));
    return first;
  }
  // A cube of side `side` centred at c, rotated (Euler angles), faces tiled k x k.
  uint32_t rotated_cube(std::array<double, 3> c, double side, double ax, double ay, double az, int k) {
    const uint32_t first = count();
    const double h = side / 2;
    auto rot = [&](double x, double y, double z) {
      double y1 = y * std::cos(ax) - z * std::sin(ax), z1 = y * std::sin(ax) + z * std::cos(ax);
      double x2 = x * std::cos(ay) + z1 * std::sin(ay), z2 = -x * std::sin(ay) + z1 * std::cos(ay);
      double x3 = x2 * std::cos(az) - y1 * std::sin(az), y3 = x2 * std::sin(az) + y1 * std::cos(az);
      return v3(c[0] + x3, c[1] + y3, c[2] + z2);
    };
    // Each face: a fixed axis at +-h, tiles over the other two; vertices are
    // computed from their integer tile coordinates, so shared vertices coincide.
    for (int axis = 0; axis < 3; ++axis)
      for (int side_sign = -1; side_sign <= 1; side_sign += 2)
        for (int i = 0; i < k; ++i)
          for (int j = 0; j < k; ++j) {
            auto at = [&](int a, int b) {
              double q[3];
              q[axis] = side_sign * h;
              q[(axis + 1) % 3] = -h + side * a / k;
              q[(axis + 2) % 3] = -h + side * b / k;
              return rot(q[0], q[1], q[2]);
            };
            if (side_sign > 0) quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            else quad(at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
          }
    return first;
  }
  uint32_t count() const { return static_cast<uint32_t>(s.triangles.size()); }
  void close(const std::string& name, uint32_t first, bool ball, bool origins_inside = false) {
    closed.push_back({name, first, count() - first, ball, origins_inside});
  }
  void camera(V eye, V target, float fov = 50.0f, V up = ls_v3f(0, 1, 0)) {
    s.camera.eye = eye;
    s.camera.target = target;
    s.camera.up = up;
    s.camera.fov_y_degrees = fov;
  }
  void light(V p) { s.lights.push_back(PointLight{p, ls_v3f(0.8f, 0.8f, 0.8f)}); }
};

Builder lattice_builder(const std::string& name, const Lattice& L, int image, bool flat_z = false) {
  Builder b;
  b.s.name = name;
  b.s.grid.longest_axis = L.r;
  b.s.patches = L.n;
  b.s.width = b.s.height = image;
  b.s.background = ls_v3f(0.05f, 0.05f, 0.1f);
  b.anchors(v3(L.T, L.T, flat_z ? 0.0 : L.T));
  return b;
}

ls_ray ray_od(V o, V d) { return ls_ray{o, d, 0.0f, LS_FLOAT_INF}; }
// The ray from o through p (exactly through p at t = 1 when p - o is exact,
// as for lattice points and half-integers below 2^23).
ls_ray ray_through(V o, V p) { return ray_od(o, ls_sub(p, o)); }

using OwnRays = std::function<void(const GridScene&, std::vector<ls_ray>&)>;

// Rays from each eye through every vertex and every edge midpoint of the
// snapped triangles [first, first + count): rays exactly through shared
// vertices and shared edges.
void rays_through_mesh(const GridScene& gs, uint32_t first, uint32_t count, const std::vector<V>& eyes,
                       std::vector<ls_ray>& out) {
  std::vector<std::array<float, 3>> targets;
  for (uint32_t t = first; t < first + count; ++t) {
    const ls_vec3f* p = &gs.triangle_vertices[3 * static_cast<size_t>(t)];
    for (int i = 0; i < 3; ++i) {
      const ls_vec3f m = ls_scale(ls_add(p[i], p[(i + 1) % 3]), 0.5f);  // exact: half-integers
      targets.push_back({p[i].x, p[i].y, p[i].z});
      targets.push_back({m.x, m.y, m.z});
    }
  }
  std::sort(targets.begin(), targets.end());
  targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
  for (const V& eye : eyes)
    for (const auto& t : targets) out.push_back(ray_through(eye, ls_v3f(t[0], t[1], t[2])));
}

// The 24 axis directions with every sign of zero: (+-0, +-0, +-1) and permutations.
std::vector<V> axis_directions() {
  std::vector<V> dirs;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = 0; sign < 2; ++sign)
      for (int zeros = 0; zeros < 4; ++zeros) {
        float c[3];
        c[axis] = sign ? -1.0f : 1.0f;
        c[(axis + 1) % 3] = (zeros & 1) ? -0.0f : 0.0f;
        c[(axis + 2) % 3] = (zeros & 2) ? -0.0f : 0.0f;
        dirs.push_back(ls_v3f(c[0], c[1], c[2]));
      }
  return dirs;
}

struct CaseParts {
  Builder b;
  std::string aim;
  OwnRays own;
  bool check_shadows = false;
  bool world_is_lattice = true;
};

ClosedBody make_body(const GridScene& gs, const ClosedSpec& spec) {
  ClosedBody body;
  body.name = spec.name;
  body.first = spec.first;
  body.count = spec.count;
  body.ball = spec.ball;
  body.origins_inside = spec.origins_inside;
  std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300}, sum{0, 0, 0};
  for (uint32_t t = spec.first; t < spec.first + spec.count; ++t)
    for (int i = 0; i < 3; ++i) {
      const ls_vec3f p = gs.triangle_vertices[3 * static_cast<size_t>(t) + i];
      const double c[3] = {p.x, p.y, p.z};
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], c[k]);
        hi[k] = std::max(hi[k], c[k]);
        sum[k] += c[k];
      }
    }
  if (spec.ball) {
    for (int k = 0; k < 3; ++k) body.centre[k] = sum[k] / (3.0 * spec.count);
    // The largest ball around the centre inside every face's plane (the mesh is
    // star-shaped around its centre), with a margin.
    double nearest = 1e300;
    for (uint32_t t = spec.first; t < spec.first + spec.count; ++t) {
      const ls_vec3f* p = &gs.triangle_vertices[3 * static_cast<size_t>(t)];
      const double e1[3] = {(double)p[1].x - p[0].x, (double)p[1].y - p[0].y, (double)p[1].z - p[0].z};
      const double e2[3] = {(double)p[2].x - p[0].x, (double)p[2].y - p[0].y, (double)p[2].z - p[0].z};
      const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (len == 0) continue;
      const double dist = std::fabs(n[0] * (p[0].x - body.centre[0]) + n[1] * (p[0].y - body.centre[1]) +
                                    n[2] * (p[0].z - body.centre[2])) / len;
      nearest = std::min(nearest, dist);
    }
    body.radius = 0.9 * nearest - 2.0;
    if (!(body.radius > 0)) throw std::logic_error("closed mesh " + spec.name + " has no inner ball");
  } else {
    for (int k = 0; k < 3; ++k) {
      const double extent = hi[k] - lo[k];
      const double margin = extent > 0 ? std::max(2.0, 1e-3 * extent) : 0.0;
      body.lo[k] = lo[k] + margin;
      body.hi[k] = hi[k] - margin;
    }
  }
  return body;
}

StressCase finish(const std::string& name, CaseParts parts) {
  StressCase c;
  c.name = name;
  c.aim = parts.aim;
  c.scene = parts.b.s;
  c.scene.name = name;
  c.check_shadows = parts.check_shadows;
  c.grid_scene = snap_to_lattice(c.scene, c.scene.grid, c.scene.patches);
  if (parts.world_is_lattice)
    for (int k = 0; k < 3; ++k)
      if (c.grid_scene.units_per_world[k] != 1.0 || c.grid_scene.world_lo[k] != 0.0)
        throw std::logic_error("stress case " + name + ": world space is not the lattice");
  c.rays = primary_rays(c.scene.camera, c.grid_scene);
  c.camera_rays = c.rays.size();
  if (parts.own) parts.own(c.grid_scene, c.rays);
  validate_rays(c.rays);
  c.grid_scene.width = static_cast<int>(c.rays.size());
  c.grid_scene.height = 1;
  for (const ClosedSpec& spec : parts.b.closed) c.closed.push_back(make_body(c.grid_scene, spec));
  return c;
}

// ---------------------------------------------------------------------------
// The cases.

struct Sizes {
  bool full;
  int image;  // camera image width = height
  int pick(int small, int big) const { return full ? big : small; }
};

StressCase face_planes(const Sizes& z) {
  const Lattice L = lattice(4, 4);
  const double u = L.u, s = L.s, T = L.T;
  CaseParts p{lattice_builder("face_planes", L, z.image), "triangles in voxel face planes, rays in and through them", {}};
  Builder& b = p.b;
  b.quad(v3(0, 0, 0), v3(0, 0, T), v3(T, 0, T), v3(T, 0, 0));  // floor y = 0 (outer boundary)
  b.quad(v3(0, 0, 0), v3(0, T, 0), v3(0, T, T), v3(0, 0, T));  // wall x = 0 (outer boundary)
  b.tri(v3(u, 0, u), v3(u, 2 * u, u), v3(u, 0, 3 * u));         // in x = u, vertices on voxel edges
  b.quad(v3(u, 2 * u, 2 * u), v3(3 * u, 2 * u, 2 * u), v3(3 * u, 2 * u, 4 * u), v3(u, 2 * u, 4 * u));  // in y = 2u
  b.tri(v3(2 * u, u, 3 * u), v3(4 * u, u, 3 * u), v3(3 * u, 3 * u, 3 * u));  // in z = 3u
  b.tri(v3(3 * u, u + s, u + s), v3(3 * u, u + 2 * s, u + s), v3(3 * u, u + s, u + 2 * s));  // one patch of x = 3u
  b.tri(v3(2 * u, 0, 0), v3(2 * u, T, 0), v3(2 * u, 0, T));    // x = 2u, half the cross-section
  b.camera(v3(1.45 * T, 1.3 * T, 1.7 * T), v3(0.4 * T, 0.3 * T, 0.5 * T));
  b.light(v3(0.9 * T, 1.6 * T, 1.2 * T));
  p.own = [L](const GridScene& gs, std::vector<ls_ray>& out) {
    const double u = L.u, s = L.s, T = L.T;
    (void)gs;
    const V eye = v3(5 * u + 17, 5 * u + 3, 6 * u + 11);
    // Through patch corners of the face planes x = u, 2u, 3u, y = 2u, z = 3u.
    for (int i = 0; i <= 4 * L.n; ++i)
      for (int j = 0; j <= 4 * L.n; j += 2) {
        out.push_back(ray_through(eye, v3(u, i * s, j * s)));
        out.push_back(ray_through(eye, v3(3 * u, i * s, j * s)));
        out.push_back(ray_through(eye, v3(i * s, 2 * u, j * s)));
        out.push_back(ray_through(eye, v3(i * s, j * s, 3 * u)));
      }
    // Lying in face planes (zero components of both signs), across the in-plane triangles.
    for (int i = 0; i <= 8; ++i) {
      const double y = i * T / 8;
      out.push_back(ray_od(v3(u, y, -0.25 * T), v3(0.0f, 0.01f * i, 1.0f)));
      out.push_back(ray_od(v3(u, y, -0.25 * T), v3(-0.0f, -0.0f, 1.0f)));
      out.push_back(ray_od(v3(-0.25 * T, 2 * u, y), v3(1.0f, 0.0f, 0.1f * i)));
      out.push_back(ray_od(v3(y, 1.25 * T, 3 * u), v3(0.05f * i, -1.0f, -0.0f)));
    }
    // Perpendicular to the face planes through patch corners (rays along axes).
    for (int i = 0; i <= 4 * L.n; i += 3)
      for (int j = 0; j <= 4 * L.n; j += 3) {
        out.push_back(ray_od(v3(1.5 * T, i * s, j * s), v3(-1.0f, 0.0f, -0.0f)));
        out.push_back(ray_od(v3(i * s, j * s, 1.5 * T), v3(-0.0f, 0.0f, -1.0f)));
        out.push_back(ray_od(v3(i * s, 1.5 * T, j * s), v3(0.0f, -1.0f, 0.0f)));
      }
  };
  return finish("face_planes", p);
}

StressCase voxel_edges(const Sizes& z) {
  const Lattice L = lattice(4, 2);
  const double u = L.u, T = L.T;
  CaseParts p{lattice_builder("voxel_edges", L, z.image), "triangles along voxel edges, rays along and through voxel edges", {}};
  Builder& b = p.b;
  b.tri(v3(u, u, 0), v3(u, u, T), v3(2 * u, u, 0.5 * T));            // in y = u, an edge on the voxel edge x = y = u
  b.tri(v3(u, u, 0), v3(u, u, T), v3(u, 2.5 * u, 0.5 * T));          // in x = u, sharing that edge
  b.tri(v3(2 * u, 2 * u, u), v3(3 * u, 3 * u, u), v3(2 * u, 2 * u, 3 * u));  // an edge on x = y = 2u, diagonal plane
  b.tri(v3(3 * u, 0, 2 * u), v3(3 * u, T, 2 * u), v3(3 * u + 5, 0.5 * T, 2 * u + 3));  // a needle along x = 3u, z = 2u
  b.tri(v3(2 * u, 2 * u, u), v3(2 * u, 2 * u, 3 * u), v3(2 * u, 2 * u, 2 * u));  // degenerate: on the edge itself
  b.tri(v3(0, 3 * u, 0), v3(T, 3 * u, T), v3(T, 3 * u + 1, 0));      // crosses voxel edges in y ~ 3u
  b.quad(v3(0, 0, 0), v3(T, 0, 0), v3(T, 0, T), v3(0, 0, T));        // floor
  b.camera(v3(1.6 * T, 1.2 * T, 1.5 * T), v3(0.5 * T, 0.4 * T, 0.5 * T));
  b.light(v3(0.2 * T, 1.5 * T, 1.3 * T));
  p.own = [L](const GridScene&, std::vector<ls_ray>& out) {
    const double u = L.u, T = L.T;
    for (int i = 0; i <= 4; ++i)
      for (int j = 0; j <= 4; ++j) {
        // Along voxel edges, from outside, with both signs of zero.
        out.push_back(ray_od(v3(i * u, j * u, -0.25 * T), v3((i & 1) ? -0.0f : 0.0f, (j & 1) ? -0.0f : 0.0f, 1.0f)));
        out.push_back(ray_od(v3(i * u, 1.25 * T, j * u), v3(0.0f, -1.0f, -0.0f)));
        out.push_back(ray_od(v3(-0.25 * T, i * u, j * u), v3(1.0f, -0.0f, 0.0f)));
      }
    const V eyes[2] = {v3(-u + 7, 5 * u + 1, 5 * u + 2), v3(5 * u + 3, 4.5 * u, -u)};
    for (const V& eye : eyes)
      for (int i = 0; i <= 4; ++i)
        for (int j = 0; j <= 4; ++j)
          for (int k = 0; k < 8; ++k) {
            const double w = (k + 0.5) * T / 8;  // points on voxel edges parallel to z, y and x
            out.push_back(ray_through(eye, v3(i * u, j * u, w)));
            out.push_back(ray_through(eye, v3(i * u, w, j * u)));
            out.push_back(ray_through(eye, v3(w, i * u, j * u)));
          }
    // Touching a voxel only along an edge: in the plane x + y = 2u, direction (1, -1, 0.25).
    for (int k = 0; k < 16; ++k) out.push_back(ray_od(v3(-u, 3 * u, k * T / 16), v3(1.0f, -1.0f, 0.25f)));
  };
  return finish("voxel_edges", p);
}

StressCase voxel_corners(const Sizes& z) {
  const Lattice L = lattice(4, 2);
  const double u = L.u, T = L.T;
  CaseParts p{lattice_builder("voxel_corners", L, z.image), "triangles through voxel corners, rays through voxel corners", {}};
  Builder& b = p.b;
  b.tri(v3(T, 0, 0), v3(0, T, 0), v3(0, 0, T));  // plane x + y + z = 4u: through voxel corners in its interior
  // A closed octahedron centred on the voxel corner (2u, 2u, 2u), vertices on voxel edges.
  const uint32_t first = b.count();
  const double c = 2 * u, a = 0.5 * u;
  const V px = v3(c + a, c, c), nx = v3(c - a, c, c), py = v3(c, c + a, c), ny = v3(c, c - a, c), pz = v3(c, c, c + a),
          nz = v3(c, c, c - a);
  b.tri(px, py, pz);
  b.tri(py, nx, pz);
  b.tri(nx, ny, pz);
  b.tri(ny, px, pz);
  b.tri(py, px, nz);
  b.tri(nx, py, nz);
  b.tri(ny, nx, nz);
  b.tri(px, ny, nz);
  b.close("octahedron", first, true);
  // Fans with a vertex on voxel corners.
  b.tri(v3(u, u, u), v3(u + 0.7 * u, u, u + 0.2 * u), v3(u, u + 0.6 * u, u + 0.5 * u));
  b.tri(v3(3 * u, u, 3 * u), v3(3 * u - 0.7 * u, u, 3 * u + 0.2 * u), v3(3 * u, u + 0.6 * u, 3 * u - 0.5 * u));
  b.camera(v3(1.5 * T, 1.4 * T, 1.6 * T), v3(0.5 * T, 0.5 * T, 0.5 * T));
  b.light(v3(1.3 * T, 0.9 * T, -0.3 * T));
  p.own = [L](const GridScene&, std::vector<ls_ray>& out) {
    const double u = L.u;
    const V eyes[3] = {v3(5 * u + 1, 5 * u + 2, 6 * u + 3), v3(-u - 5, 5 * u + 7, 4.5 * u), v3(2 * u, 2 * u, 7 * u)};
    for (const V& eye : eyes)
      for (int i = 0; i <= 4; ++i)
        for (int j = 0; j <= 4; ++j)
          for (int k = 0; k <= 4; ++k) out.push_back(ray_through(eye, v3(i * u, j * u, k * u)));
    // Diagonals through chains of voxel corners.
    out.push_back(ray_od(v3(-u, -u, -u), v3(1.0f, 1.0f, 1.0f)));
    out.push_back(ray_od(v3(5 * u, 5 * u, 5 * u), v3(-1.0f, -1.0f, -1.0f)));
    out.push_back(ray_od(v3(-u, 5 * u, -u), v3(1.0f, -1.0f, 1.0f)));
    out.push_back(ray_od(v3(5 * u, -u, 2 * u), v3(-1.0f, 1.0f, -0.0f)));
    out.push_back(ray_od(v3(2 * u, 2 * u, -u), v3(-0.0f, 0.0f, 1.0f)));
    out.push_back(ray_od(v3(2 * u, 2 * u, 5 * u), v3(0.0f, -0.0f, -1.0f)));
    for (int i = 0; i <= 4; ++i) out.push_back(ray_od(v3(-u, i * u, -u), v3(1.0f, 0.0f, 1.0f)));
  };
  return finish("voxel_corners", p);
}

StressCase patch_borders(const Sizes& z) {
  const Lattice L = lattice(3, 5);
  const double u = L.u, s = L.s, T = L.T;
  CaseParts p{lattice_builder("patch_borders", L, z.image),
              "a face of one voxel tiled along its patch borders, triangles through patch corners", {}};
  Builder& b = p.b;
  // The face x = u of voxel (1, 1, 1): one tile per patch, edges on patch borders.
  const uint32_t first = b.count();
  b.tiles(v3(u, u, u), v3(0, u, 0), v3(0, 0, u), L.n);
  b.close("tiled face x = u", first, false);
  b.tri(v3(2 * u, s, 2 * s), v3(2 * u, 4 * s, s), v3(2 * u, s, 4 * s));               // patch corners of x = 2u
  b.tri(v3(0, s, 2 * s), v3(T, 7 * s, 11 * s), v3(3 * s, T, 2 * s));                   // through patch corners
  b.tri(v3(u + s, 2 * u, u + 2 * s), v3(2 * u - s, 2 * u, u + s), v3(u + 2 * s, 2 * u, 2 * u));  // in y = 2u
  b.tri(v3(2 * u + s, 0, 2 * u), v3(2 * u + 4 * s, T, 2 * u), v3(2 * u + 2 * s, 0.5 * T, T));  // patch border z = 2u
  b.camera(v3(-0.9 * T, 0.7 * T, 0.45 * T), v3(u, 0.5 * T, 0.5 * T));
  b.light(v3(-0.5 * T, 1.1 * T, 0.2 * T));
  p.own = [L](const GridScene&, std::vector<ls_ray>& out) {
    const double u = L.u, s = L.s;
    const V eyes[2] = {v3(-u + 1, 1.5 * u + 3, 1.5 * u + 7), v3(-2 * u, 3 * u + 11, -u + 5)};
    for (const V& eye : eyes)
      for (int i = 0; i <= L.n; ++i)
        for (int j = 0; j <= L.n; ++j) out.push_back(ray_through(eye, v3(u, u + i * s, u + j * s)));
    for (int i = 0; i <= L.n; ++i)
      for (int j = 0; j <= L.n; ++j) {
        // Perpendicular through the tile vertices (shared by up to 6 triangles).
        out.push_back(ray_od(v3(-u, u + i * s, u + j * s), v3(1.0f, (i & 1) ? -0.0f : 0.0f, (j & 1) ? -0.0f : 0.0f)));
        out.push_back(ray_od(v3(3 * u + 1, u + i * s, u + j * s), v3(-1.0f, 0.0f, -0.0f)));
        // Lying in the face plane along patch borders.
        out.push_back(ray_od(v3(u, u + i * s, -u), v3(0.0f, 0.0f, 1.0f)));
        // Through patch corners of other faces.
        out.push_back(ray_through(eyes[0], v3(2 * u, i * s, j * s)));
        out.push_back(ray_through(eyes[1], v3(u + i * s, 2 * u, u + j * s)));
      }
  };
  return finish("patch_borders", p);
}

StressCase grid_boundary(const Sizes& z) {
  const Lattice L = lattice(3, 3);
  const double u = L.u, s = L.s, T = L.T;
  CaseParts p{lattice_builder("grid_boundary", L, z.image),
              "a closed box on the grid's outer boundary (tiled on voxel borders), rays from inside, outside and on it", {}};
  Builder& b = p.b;
  const uint32_t first = b.box(v3(0, 0, 0), v3(T, T, T), 3);
  b.close("boundary box", first, false);
  b.tri(v3(0, u, u), v3(u, 2 * u, u + s), v3(u, u + s, 2 * u));   // a vertex on the boundary face x = 0
  b.tri(v3(2 * u, 2 * u, 2 * u), v3(T, 2 * u, T), v3(2 * u, T, T));  // vertices on boundary edges and corner
  b.camera(v3(1.8 * T, 1.4 * T, 1.6 * T), v3(0.5 * T, 0.5 * T, 0.5 * T));
  b.light(v3(1.6 * T, 1.9 * T, 0.4 * T));
  p.own = [L](const GridScene&, std::vector<ls_ray>& out) {
    const double u = L.u, T = L.T;
    // From inside (voxel corners and centres) towards boundary vertices, edges and corners.
    const V inside[3] = {v3(u, u, u), v3(1.5 * u, 1.5 * u, 1.5 * u), v3(2 * u, u, 2 * u)};
    for (const V& o : inside) {
      for (int i = 0; i <= 3; ++i)
        for (int j = 0; j <= 3; ++j) {
          out.push_back(ray_through(o, v3(0, i * u, j * u)));
          out.push_back(ray_through(o, v3(T, i * u, j * u)));
          out.push_back(ray_through(o, v3(i * u, 0, j * u)));
          out.push_back(ray_through(o, v3(i * u, j * u, T)));
        }
      for (const V& d : axis_directions()) out.push_back(ray_od(o, d));
    }
    // Starting on the boundary, going out and going in.
    for (int i = 1; i <= 5; ++i) {
      out.push_back(ray_od(v3(0, i * T / 6, 0.5 * T), v3(-1.0f, 0.0f, 0.0f)));
      out.push_back(ray_od(v3(0, i * T / 6, 0.5 * T), v3(1.0f, -0.0f, 0.0f)));
      out.push_back(ray_od(v3(T, T, i * T / 6), v3(-1.0f, -1.0f, 0.0f)));
    }
    // Grazing: in the boundary planes, from outside.
    for (int i = 0; i <= 6; ++i) {
      out.push_back(ray_od(v3(-0.5 * T, i * T / 6, 0), v3(1.0f, 0.1f, 0.0f)));
      out.push_back(ray_od(v3(i * T / 6, -0.5 * T, T), v3(-0.0f, 1.0f, -0.0f)));
    }
  };
  return finish("grid_boundary", p);
}

// Random triangles: large, small, in face planes, and a few degenerate ones.
void random_soup(Builder& b, const Lattice& L, uint64_t seed, int count) {
  Rng rng(seed);
  const int64_t T = static_cast<int64_t>(L.T), u = static_cast<int64_t>(L.u), s = static_cast<int64_t>(L.s);
  auto point = [&] { return v3(rng.range(0, T), rng.range(0, T), rng.range(0, T)); };
  auto near = [&](V p, int64_t r) {
    return v3(std::clamp<int64_t>(static_cast<int64_t>(p.x) + rng.range(-r, r), 0, T),
              std::clamp<int64_t>(static_cast<int64_t>(p.y) + rng.range(-r, r), 0, T),
              std::clamp<int64_t>(static_cast<int64_t>(p.z) + rng.range(-r, r), 0, T));
  };
  auto on_lattice = [&](int64_t step) { return v3(rng.range(0, T / step) * step, rng.range(0, T / step) * step, rng.range(0, T / step) * step); };
  for (int i = 0; i < count; ++i) {
    switch (i % 5) {
      case 0: b.tri(point(), point(), point()); break;
      case 1: {
        const V a = point();
        b.tri(a, near(a, u / 3), near(a, u / 3));
        break;
      }
      case 2: {  // in a voxel face plane, vertices on patch corners
        V a = on_lattice(s), c = on_lattice(s), d = on_lattice(s);
        const int axis = i % 3;
        const float plane = static_cast<float>(rng.range(0, L.r) * u);
        (axis == 0 ? a.x : axis == 1 ? a.y : a.z) = plane;
        (axis == 0 ? c.x : axis == 1 ? c.y : c.z) = plane;
        (axis == 0 ? d.x : axis == 1 ? d.y : d.z) = plane;
        b.tri(a, c, d);
        break;
      }
      case 3: b.tri(on_lattice(u), on_lattice(s), on_lattice(u)); break;
      default: {
        const V a = on_lattice(s);
        b.tri(a, a, near(a, u));  // degenerate: a repeated vertex
      }
    }
  }
}

StressCase axis_rays(const Sizes& z) {
  const Lattice L = lattice(4, 4);
  CaseParts p{lattice_builder("axis_rays", L, z.image),
              "rays along the axes with +-0.0 components from lattice points, patch corners and voxel edges", {}};
  random_soup(p.b, L, 7, z.pick(60, 200));
  const double T = L.T;
  p.b.camera(v3(1.5 * T, 1.2 * T, 1.8 * T), v3(0.5 * T, 0.5 * T, 0.5 * T));
  p.b.light(v3(0.2 * T, 1.7 * T, 0.9 * T));
  const int origins = z.pick(60, 300);
  p.own = [L, origins](const GridScene&, std::vector<ls_ray>& out) {
    Rng rng(99);
    const int64_t s = static_cast<int64_t>(L.s), u = static_cast<int64_t>(L.u), T = static_cast<int64_t>(L.T);
    const std::vector<V> dirs = axis_directions();
    for (int i = 0; i < origins; ++i) {
      V o;
      switch (i % 4) {
        case 0: o = v3(rng.range(0, L.r) * u, rng.range(0, L.r) * u, rng.range(0, T)); break;      // voxel edges
        case 1: o = v3(rng.range(0, L.r * L.n) * s, rng.range(0, L.r * L.n) * s, rng.range(0, L.r * L.n) * s); break;
        case 2: o = v3(rng.range(-T / 4, T + T / 4), rng.range(-T / 4, T + T / 4), rng.range(-T / 4, T + T / 4)); break;
        default: o = v3(rng.range(0, L.r) * u, rng.range(0, L.r) * u, rng.range(0, L.r) * u); break;  // voxel corners
      }
      for (const V& d : dirs) out.push_back(ray_od(o, d));
    }
  };
  return finish("axis_rays", p);
}

StressCase grazing_rays(const Sizes& z) {
  const Lattice L = lattice(4, 3);
  const double u = L.u, T = L.T;
  CaseParts p{lattice_builder("grazing_rays", L, z.image), "rays grazing triangle planes (slopes 1e-1 .. 1e-7) and lying in them", {}};
  Builder& b = p.b;
  b.tri(v3(0, 0, 0), v3(T, 0, T / 8), v3(0, T, T / 16));           // a tilted plane across the grid
  b.quad(v3(0, 0, 2 * u), v3(T, 0, 2 * u), v3(T, T, 2 * u), v3(0, T, 2 * u));  // the face plane z = 2u, whole grid
  b.tri(v3(u, u, 3 * u), v3(3 * u, u, 3 * u + 1), v3(u, 3 * u, 3 * u + 2));   // nearly in z = 3u
  // The camera just above the plane z = 2u, looking along it.
  b.camera(v3(-0.5 * T, 0.5 * T, 2 * u + 64), v3(T, 0.5 * T, 2 * u), 30.0f, ls_v3f(0, 0, 1));
  b.light(v3(0.5 * T, 0.5 * T, 1.5 * T));
  p.own = [L](const GridScene&, std::vector<ls_ray>& out) {
    const double u = L.u, T = L.T;
    for (int e = 1; e <= 7; ++e) {
      const float slope = static_cast<float>(std::pow(10.0, -e));
      for (int k = 0; k < 8; ++k) {
        const double y = (k + 0.5) * T / 8;
        // Towards the plane z = 2u from above, nearly parallel.
        out.push_back(ray_od(v3(-0.25 * T, y, 2 * u + slope * 0.5 * T), v3(1.0f, 0.0f, -slope)));
        out.push_back(ray_od(v3(1.25 * T, y, 2 * u - slope * 0.5 * T), v3(-1.0f, 0.01f * k, slope)));
        // Grazing the voxel face z = u.
        out.push_back(ray_od(v3(-0.25 * T, y, u + 1), v3(1.0f, 0.3f, -slope)));
        // Nearly parallel to the tilted plane (normal ~ (-1/8, -1/16, 1)).
        out.push_back(ray_od(v3(0.1 * T, y, 0.1 * T / 8 + y / 16 + 1 + slope * T), v3(1.0f, 0.0f, 0.125f - slope)));
      }
    }
    // Exactly in the plane z = 2u (both signs of zero) and in the tilted plane.
    for (int k = 0; k <= 8; ++k) {
      out.push_back(ray_od(v3(-0.25 * T, k * T / 8, 2 * u), v3(1.0f, 0.2f, 0.0f)));
      out.push_back(ray_od(v3(k * T / 8, -0.25 * T, 2 * u), v3(0.1f, 1.0f, -0.0f)));
      out.push_back(ray_od(v3(0, k * T / 8, k * T / 128), v3(8.0f, 0.0f, 1.0f)));
    }
  };
  return finish("grazing_rays", p);
}

StressCase degenerate(const Sizes& z) {
  const Lattice L = lattice(3, 3);
  const double u = L.u, s = L.s, T = L.T;
  CaseParts p{lattice_builder("degenerate", L, z.image),
              "zero-area triangles (collinear, repeated vertices, one point; also after snapping) beside real ones", {}};
  Builder& b = p.b;
  const V a = v3(u + 100, u + 200, u + 300), c = v3(2 * u, 1.5 * u, 2 * u), d = v3(u, 2 * u + 5, 1.2 * u);
  b.tri(a, c, d);                                                           // a real triangle
  b.tri(a, c, v3((a.x + c.x) / 2, (a.y + c.y) / 2, (a.z + c.z) / 2));       // collinear, along its edge
  b.tri(a, a, c);                                                           // repeated vertex, along its edge
  b.tri(d, d, d);                                                           // one point, at its vertex
  b.tri(v3(0, 0, 0), v3(T, T, T), v3(u, u, u));                             // collinear through voxel corners
  b.tri(v3(u, u, 0), v3(u, u, T), v3(u, u, u));                             // collinear on a voxel edge
  b.tri(v3(s, 0, s), v3(2 * s, 0, 2 * s), v3(3 * s, 0, 3 * s));             // collinear on the outer face
  b.tri(v3(2 * u, 2 * u, 2 * u), v3(2 * u, 2 * u, 2 * u), v3(2 * u, 2 * u, 2 * u));  // a point on a voxel corner
  b.tri(v3(2 * u + 0.2, u + 0.3, u + 0.1), v3(2 * u, u, u), v3(2 * u - 0.4, u + 0.2, u));  // distinct, one point when snapped
  b.tri(v3(u, 2 * u, 2 * u), v3(u + 1, 2 * u, 2 * u), v3(u, 2 * u + 1, 2 * u));  // the smallest lattice triangle
  b.tri(v3(0.5 * T, 0.5 * T, 0), v3(0.5 * T, 0.5 * T, T), v3(0.5 * T + 1, 0.5 * T + 1, 0.5 * T));  // a needle
  b.quad(v3(0, 0, 0), v3(T, 0, 0), v3(T, 0, T), v3(0, 0, T));              // floor
  b.camera(v3(0.3 * T, 1.6 * T, 1.9 * T), v3(0.5 * T, 0.5 * T, 0.4 * T));
  b.light(v3(1.5 * T, 1.5 * T, 0.5 * T));
  p.own = [](const GridScene& gs, std::vector<ls_ray>& out) {
    const std::vector<V> eyes = {v3(-300001, 1400003, 1500007), v3(1600001, 900001, -300003)};
    rays_through_mesh(gs, 2, static_cast<uint32_t>(gs.triangle_count()) - 2, eyes, out);
  };
  return finish("degenerate", p);
}

StressCase slivers(const Sizes& z) {
  const Lattice L = lattice(2, 4);
  const double T = L.T;
  CaseParts p{lattice_builder("slivers", L, z.image), "slivers with aspect ratios 1e1 .. 1e12 (1e7 included)", {}};
  Builder& b = p.b;
  struct Sliver {
    double aspect, zc;
    std::array<double, 2> inside;  // (x, y) of a point strictly inside, z = zc
  };
  std::vector<Sliver> list;
  const double len = T - 2;
  int level = 0;
  for (double aspect : {1e1, 1e3, 1e5, 1e6, 1e7, 1e9, 1e12}) {
    const double zc = (level + 1) * T / 10;
    ++level;
    if (aspect <= 1e6) {
      // Base along x, height len / aspect (at least one unit).
      const double h = std::max(1.0, std::round(len / aspect));
      b.tri(v3(1, 1, zc), v3(1 + len, 1, zc), v3(1 + len / 2, 1 + h, zc));
      list.push_back({aspect, zc, {1 + len / 2, 1 + 0.5 * h}});
    } else {
      // A = (1,1), B = A + (p, 1), C = A + (p - c, 1): twice the area is c, aspect ~ p^2 / c.
      const double pl = len, c = std::max(1.0, std::round(pl * pl / aspect));
      b.tri(v3(1, 1, zc), v3(1 + pl, 2, zc), v3(1 + pl - c, 2, zc));
      const double x = std::round((pl - c) / 2);
      // Between the lines y - 1 = (x - 1) / p and y - 1 = (x - 1) / (p - c).
      const double y = 1 + 0.5 * (x / pl + x / (pl - c));
      list.push_back({aspect, zc, {1 + x, y}});
    }
  }
  // A sliver along the grid's diagonal and one across a voxel corner.
  b.tri(v3(0, 0, 0), v3(T, T, T), v3(T, T - 1, T));
  b.tri(v3(0, 0.5 * T, 0.5 * T), v3(T, 0.5 * T + 3, 0.5 * T), v3(0.5 * T, 0.5 * T + 1, 0.5 * T));
  b.camera(v3(0.5 * T, 0.4 * T, 2.2 * T), v3(0.5 * T, 0.0, 0.4 * T));
  b.light(v3(0.5 * T, 1.5 * T, 1.5 * T));
  const int per = z.pick(16, 128);
  p.own = [list, T, per](const GridScene&, std::vector<ls_ray>& out) {
    for (const Sliver& s : list) {
      // Straight down onto a point inside (x and y exact), and obliquely through it.
      const V target = v3(s.inside[0], s.inside[1], s.zc);
      out.push_back(ray_od(v3(s.inside[0], s.inside[1], s.zc + 1000), v3(0.0f, -0.0f, -1.0f)));
      out.push_back(ray_od(v3(s.inside[0], s.inside[1], s.zc - 1000), v3(-0.0f, 0.0f, 1.0f)));
      out.push_back(ray_through(v3(0.3 * T, -0.2 * T, s.zc + 0.7 * T), target));
      // Along the sliver's length, slightly above and in its plane.
      for (int k = 0; k < per; ++k) {
        const double x = (k + 0.5) * T / per;
        out.push_back(ray_od(v3(x, s.inside[1], s.zc + 1), v3(0.0f, 0.0f, -1.0f)));
        out.push_back(ray_od(v3(x, -0.2 * T, s.zc + 0.1 * T), v3(0.0f, 1.0f, -0.5f)));
      }
      out.push_back(ray_od(v3(-0.2 * T, s.inside[1], s.zc), v3(1.0f, 0.0f, 0.0f)));
    }
  };
  return finish("slivers", p);
}

StressCase large_triangles(const Sizes& z) {
  const Lattice L = lattice(8, 2);
  const double T = L.T, u = L.u;
  CaseParts p{lattice_builder("large_triangles", L, z.image), "triangles spanning the whole grid, crossing each other", {}};
  Builder& b = p.b;
  b.tri(v3(0, 0, 0), v3(T, T, 0), v3(0, T, T));
  b.tri(v3(T, 0, 0), v3(0, T, 0), v3(T, T, T));
  b.tri(v3(0, 0, T), v3(T, 0, T), v3(0.5 * T, T, 0));
  b.tri(v3(0, 0.5 * T, 0), v3(T, 0.5 * T, 0), v3(0.5 * T, 0.5 * T, T));  // in the face plane y = 4u
  b.tri(v3(0, 0, 0.3 * T), v3(T, 1, 0.3 * T + 1), v3(1, T, 0.3 * T + 2));
  b.camera(v3(1.7 * T, 1.3 * T, 1.9 * T), v3(0.5 * T, 0.5 * T, 0.5 * T));
  b.light(v3(-0.3 * T, 1.4 * T, 1.2 * T));
  p.own = [u, T](const GridScene&, std::vector<ls_ray>& out) {
    const V eye = v3(9 * u + 1, 9 * u + 3, 10 * u + 5);
    for (int i = 0; i <= 8; ++i)
      for (int j = 0; j <= 8; ++j) out.push_back(ray_through(eye, v3(i * u, 0.5 * T, j * u)));  // voxel corners in y = 4u
    for (const V& d : axis_directions()) out.push_back(ray_od(v3(0.5 * T, 0.5 * T, 0.5 * T), d));
  };
  return finish("large_triangles", p);
}

StressCase stacked_voxel(const Sizes& z) {
  const Lattice L = lattice(3, 2);
  const double u = L.u, s = L.s, T = L.T;
  CaseParts p{lattice_builder("stacked_voxel", L, z.image),
              "thousands of triangles stacked in one voxel: one shaft with thousands of candidates", {}};
  Builder& b = p.b;
  const int levels = z.pick(600, 2500);
  const double step = std::floor((u - 2) / levels);
  uint32_t top_first = 0;
  for (int i = 0; i < levels; ++i) {
    const double zc = u + 1 + i * step;
    if (i == levels - 1) top_first = b.count();
    if (i % 10 == 5) {  // slightly tilted
      b.tri(v3(u, u, zc), v3(2 * u, u, zc + step / 2), v3(u, 2 * u, zc));
      b.tri(v3(2 * u, u, zc + step / 2), v3(2 * u, 2 * u, zc + step / 2), v3(u, 2 * u, zc));
    } else {
      b.quad(v3(u, u, zc), v3(2 * u, u, zc), v3(2 * u, 2 * u, zc), v3(u, 2 * u, zc));
    }
  }
  b.close("top level", top_first, false);
  for (int i = 0; i < 6; ++i) b.quad(v3(u, u, u + 1 + (levels - 1) * step), v3(2 * u, u, u + 1 + (levels - 1) * step),
                                     v3(2 * u, 2 * u, u + 1 + (levels - 1) * step), v3(u, 2 * u, u + 1 + (levels - 1) * step));  // duplicates
  b.quad(v3(0, 0, 0), v3(T, 0, 0), v3(T, T, 0), v3(0, T, 0));  // the grid's bottom
  b.camera(v3(1.5 * u + 1000, 1.5 * u - 2000, 2.8 * T), v3(1.5 * u, 1.5 * u, u), 14.0f);
  b.light(v3(0.5 * T, 0.3 * T, 1.4 * T));
  p.own = [u, s, L](const GridScene&, std::vector<ls_ray>& out) {
    for (int i = 0; i <= 2 * L.n; ++i)
      for (int j = 0; j <= 2 * L.n; ++j) {
        const double x = u + i * s / 2, y = u + j * s / 2;  // patch corners and patch centres of voxel (1,1,1)
        out.push_back(ray_od(v3(x, y, 1.2 * L.T), v3((i & 1) ? -0.0f : 0.0f, (j & 1) ? -0.0f : 0.0f, -1.0f)));
        out.push_back(ray_od(v3(x, y, 0.5 * u), v3(0.0f, 0.0f, 1.0f)));
        out.push_back(ray_through(v3(-u, -u, 4 * u), v3(x, y, 2 * u)));
      }
    // Along the diagonal shared by the two triangles of every level.
    for (int k = 0; k <= 16; ++k) out.push_back(ray_od(v3(2 * u - k * u / 16, u + k * u / 16, 1.2 * L.T), v3(0.0f, 0.0f, -1.0f)));
  };
  return finish("stacked_voxel", p);
}

StressCase closed_sphere(const Sizes& z) {
  const Lattice L = lattice(6, 3);
  const double T = L.T;
  CaseParts p{lattice_builder("closed_sphere", L, z.image), "a closed subdivided sphere, rays through every vertex and edge midpoint", {}};
  const uint32_t first = p.b.sphere({0.5 * T, 0.5 * T, 0.5 * T}, 0.36 * T, z.pick(3, 5));
  p.b.close("sphere", first, true);
  p.b.camera(v3(1.3 * T, 1.1 * T, 1.6 * T), v3(0.5 * T, 0.5 * T, 0.5 * T), 38.0f);
  p.b.light(v3(1.5 * T, 1.5 * T, 0.8 * T));
  p.own = [first](const GridScene& gs, std::vector<ls_ray>& out) {
    const std::vector<V> eyes = {v3(1363149, 1153433, 1677721), v3(-419430, 524288, 524288)};
    rays_through_mesh(gs, first, static_cast<uint32_t>(gs.triangle_count()) - first, eyes, out);
  };
  return finish("closed_sphere", p);
}

StressCase closed_cube(const Sizes& z) {
  const Lattice L = lattice(4, 4);
  const double u = L.u, T = L.T;
  CaseParts p{lattice_builder("closed_cube", L, z.image),
              "a closed cube of many small triangles, edges on voxel and patch borders", {}};
  const uint32_t first = p.b.box(v3(u, u, u), v3(3 * u, 3 * u, 3 * u), z.pick(2, 4) * L.n);
  p.b.close("cube", first, false);
  p.b.camera(v3(1.4 * T, 1.2 * T, 1.7 * T), v3(0.5 * T, 0.5 * T, 0.5 * T), 40.0f);
  p.b.light(v3(1.5 * T, 1.7 * T, 0.6 * T));
  p.own = [first](const GridScene& gs, std::vector<ls_ray>& out) {
    const std::vector<V> eyes = {v3(1468007, 1258293, 1782581), v3(2 * 262144, 2 * 262144, 6 * 262144)};
    rays_through_mesh(gs, first, static_cast<uint32_t>(gs.triangle_count()) - first, eyes, out);
  };
  return finish("closed_cube", p);
}

StressCase closed_cube_rotated(const Sizes& z) {
  const Lattice L = lattice(5, 3);
  const double T = L.T;
  CaseParts p{lattice_builder("closed_cube_rotated", L, z.image), "a rotated closed cube of many small triangles", {}};
  const uint32_t first = p.b.rotated_cube({0.5 * T, 0.5 * T, 0.5 * T}, 0.5 * T, 0.3, 0.7, 0.2, z.pick(4, 10));
  p.b.close("rotated cube", first, true);
  p.b.camera(v3(1.4 * T, 1.3 * T, 1.5 * T), v3(0.5 * T, 0.5 * T, 0.5 * T), 40.0f);
  p.b.light(v3(-0.5 * T, 1.5 * T, 1.2 * T));
  p.own = [first](const GridScene& gs, std::vector<ls_ray>& out) {
    const std::vector<V> eyes = {v3(1468007, 1363149, 1572861), v3(-314573, 733003, 209715)};
    rays_through_mesh(gs, first, static_cast<uint32_t>(gs.triangle_count()) - first, eyes, out);
  };
  return finish("closed_cube_rotated", p);
}

// The sphere on a floor in world space, transformed: p -> p * scale + offset.
StressCase transformed(const Sizes& z, const std::string& name, double scale, std::array<double, 3> offset) {
  CaseParts p;
  p.world_is_lattice = false;
  p.check_shadows = true;
  p.aim = scale == 1.0 && offset[0] == 0.0 ? "a closed sphere on a floor, two lights (the base of the transformed copies)"
                                           : "the base scene transformed: results may degrade only by float resolution";
  Builder& b = p.b;
  b.s.name = name;
  b.s.grid.longest_axis = 6;
  b.s.patches = 3;
  b.s.width = b.s.height = z.image;
  auto tf = [&](double x, double y, double zz) { return v3(x * scale + offset[0], y * scale + offset[1], zz * scale + offset[2]); };
  // The sphere's vertices, made in double and transformed once.
  Builder unit;
  const uint32_t first = unit.sphere({0, 0, 0}, 1.0, z.pick(3, 4));
  for (uint32_t t = first; t < unit.count(); ++t) {
    const auto& idx = unit.s.triangles[t];
    const V a = unit.s.positions[idx[0]], c = unit.s.positions[idx[1]], d = unit.s.positions[idx[2]];
    b.tri(tf(a.x, a.y, a.z), tf(c.x, c.y, c.z), tf(d.x, d.y, d.z));
  }
  b.close("sphere", 0, true);
  b.tri(tf(-3, -1, -3), tf(-3, -1, 3), tf(3, -1, 3));
  b.tri(tf(-3, -1, -3), tf(3, -1, 3), tf(3, -1, -3));
  b.camera(tf(2.5, 1.5, 4.0), tf(0, -0.3, 0), 40.0f);
  b.light(tf(3, 4, 2));
  b.light(tf(-6, -0.9, 0.5));  // grazing the floor
  StressCase c = finish(name, p);
  if (name != "transform_base") {
    c.base = "transform_base";
    c.base_scale = scale;
  }
  return c;
}

StressCase grazing_light(const Sizes& z) {
  const Lattice L = lattice(4, 2);
  const double u = L.u, T = L.T;
  CaseParts p{lattice_builder("grazing_light", L, z.image), "a tiled floor lit at grazing angles (down to 1e-6 rad), a low box", {}};
  p.check_shadows = true;
  Builder& b = p.b;
  b.tiles(v3(0, 0, 0), v3(0, 0, T), v3(T, 0, 0), 8);  // the floor y = 0, normal +y
  const uint32_t first = b.box(v3(1.5 * u, 0, 1.5 * u), v3(2.5 * u, 0.2 * u, 2.5 * u), 2);
  b.close("low box", first, false);
  b.camera(v3(0.5 * T, 1.6 * T, 1.4 * T), v3(0.5 * T, 0, 0.45 * T), 45.0f);
  b.light(v3(-2 * T, 0.001 * T, 0.5 * T));   // far and low: about 2e-4 rad
  b.light(v3(0.5 * T, 1, 0.3 * T));           // one unit above the floor: grazing nearby
  b.light(v3(T + 5, 0.25 * T, 0.5 * T));      // just outside the grid
  return finish("grazing_light", p);
}

StressCase light_on_surface(const Sizes& z) {
  const Lattice L = lattice(4, 2);
  const double u = L.u, s = L.s, T = L.T;
  CaseParts p{lattice_builder("light_on_surface", L, z.image),
              "lights exactly on a wall, on a shared edge, on a floor vertex and on a voxel corner of the wall", {}};
  p.check_shadows = true;
  Builder& b = p.b;
  b.tiles(v3(0, 0, 0), v3(0, 0, T), v3(T, 0, 0), 4);  // floor y = 0, normal +y
  b.tiles(v3(0, 0, 0), v3(T, 0, 0), v3(0, T, 0), 4);  // wall z = 0, normal +z
  b.camera(v3(0.7 * T, 0.9 * T, 1.8 * T), v3(0.45 * T, 0.2 * T, 0.2 * T), 50.0f);
  b.light(v3(0.5 * T + s + 3, 0.3 * T + 7, 0));  // on the wall, inside a tile
  b.light(v3(0.25 * T, 0.6 * T, 0));             // on a shared tile edge of the wall
  b.light(v3(0.5 * T, 0, 0.75 * T));             // on a floor vertex (in the floor's plane)
  b.light(v3(2 * u, u, 0));                      // on a voxel corner on the wall
  return finish("light_on_surface", p);
}

StressCase light_inside_grid(const Sizes& z) {
  const Lattice L = lattice(4, 4);
  const double u = L.u, s = L.s, T = L.T;
  CaseParts p{lattice_builder("light_inside_grid", L, z.image),
              "point lights inside the grid (a voxel centre, a voxel corner, a patch corner) over a closed occluder", {}};
  p.check_shadows = true;
  Builder& b = p.b;
  b.tiles(v3(0, 0, 0), v3(0, 0, T), v3(T, 0, 0), 4);  // floor
  const uint32_t first = b.box(v3(1.25 * u, u, 1.25 * u), v3(2.75 * u, 1.5 * u, 2.75 * u), 3);
  b.close("occluder", first, false);
  b.camera(v3(0.5 * T, 1.5 * T, 1.5 * T), v3(0.5 * T, 0, 0.5 * T), 50.0f);
  b.light(v3(2.5 * u, 2.5 * u, 2.5 * u));    // a voxel centre
  b.light(v3(2 * u, 3 * u, 2 * u));          // a voxel corner
  b.light(v3(2 * u, 3 * u + s, 2 * u + 2 * s));  // a patch corner
  return finish("light_inside_grid", p);
}

StressCase light_inside_closed_mesh(const Sizes& z) {
  const Lattice L = lattice(4, 3);
  const double T = L.T;
  CaseParts p{lattice_builder("light_inside_closed_mesh", L, z.image), "a light inside a closed sphere: nothing outside may be lit", {}};
  p.check_shadows = true;
  Builder& b = p.b;
  b.tiles(v3(0, 0, 0), v3(0, 0, T), v3(T, 0, 0), 4);
  const uint32_t first = b.sphere({0.5 * T, 0.45 * T, 0.5 * T}, 0.3 * T, z.pick(3, 4));
  b.close("sphere", first, true);
  b.camera(v3(0.5 * T, 1.4 * T, 1.6 * T), v3(0.5 * T, 0.2 * T, 0.5 * T), 55.0f);
  b.light(v3(0.5 * T, 0.45 * T, 0.5 * T));
  return finish("light_inside_closed_mesh", p);
}

StressCase camera_inside_grid(const Sizes& z) {
  const Lattice L = lattice(4, 3);
  const double u = L.u, T = L.T;
  CaseParts p{lattice_builder("camera_inside_grid", L, z.image),
              "a closed room on the grid boundary, the camera and ray origins inside (voxel centres, corners, edges)", {}};
  Builder& b = p.b;
  const uint32_t first = b.box(v3(0, 0, 0), v3(T, T, T), 4);
  b.close("room", first, false);
  b.tri(v3(u, u, u), v3(3 * u, u, 1.5 * u), v3(2 * u, 3 * u, u));
  b.tri(v3(2 * u, 0, 3 * u), v3(3 * u, 2 * u, 3 * u), v3(T, 0, 2 * u));
  b.camera(v3(2.5 * u, 1.5 * u, 2.5 * u), v3(1.3 * u, 1.5 * u, 0.2 * u), 90.0f);  // in an empty voxel's centre
  b.light(v3(1.5 * u, 3.5 * u, 2.5 * u));
  p.own = [u](const GridScene&, std::vector<ls_ray>& out) {
    const V origins[4] = {v3(2 * u, 2 * u, 2 * u), v3(3 * u, u, 2.5 * u), v3(u, 2 * u + 7, 3 * u), v3(0.5 * u, 3.5 * u, 0.5 * u)};
    for (const V& o : origins) {
      for (const V& d : axis_directions()) out.push_back(ray_od(o, d));
      for (int i = 0; i <= 4; ++i)
        for (int j = 0; j <= 4; ++j) {
          out.push_back(ray_through(o, v3(i * u, j * u, 0)));
          out.push_back(ray_through(o, v3(4 * u, i * u, j * u)));
          out.push_back(ray_through(o, v3(i * u, 4 * u, j * u)));
        }
    }
  };
  return finish("camera_inside_grid", p);
}

StressCase camera_inside_voxel(const Sizes& z) {
  const Lattice L = lattice(6, 3);
  const double u = L.u;
  CaseParts p{lattice_builder("camera_inside_voxel", L, z.image),
              "the camera inside a closed sphere, in a voxel the surface passes through", {}};
  const uint32_t first = p.b.sphere({3 * u, 3 * u, 3 * u}, 2.7 * u, z.pick(3, 5));
  p.b.close("sphere", first, true, true);
  p.b.camera(v3(5.5 * u, 3.5 * u, 3.5 * u), v3(3 * u, 3 * u, 3 * u), 100.0f);
  p.b.light(v3(3 * u, 3 * u, 3 * u));
  p.own = [first, u](const GridScene& gs, std::vector<ls_ray>& out) {
    const std::vector<V> eyes = {v3(5.5 * u, 3.5 * u, 3.5 * u)};
    rays_through_mesh(gs, first, static_cast<uint32_t>(gs.triangle_count()) - first, eyes, out);
  };
  return finish("camera_inside_voxel", p);
}

StressCase grid_1x1x1(const Sizes& z) {
  const Lattice L = lattice(1, 5);
  const double s = L.s, T = L.T;
  CaseParts p{lattice_builder("grid_1x1x1", L, z.image), "a grid of one voxel: a closed tetrahedron on its faces", {}};
  Builder& b = p.b;
  const V o = v3(0, 0, 0), X = v3(T, 0, 0), Y = v3(0, T, 0), Z = v3(0, 0, T);
  const uint32_t first = b.count();
  b.tri(o, Y, X);
  b.tri(o, X, Z);
  b.tri(o, Z, Y);
  b.tri(X, Y, Z);
  b.close("tetrahedron", first, true);
  b.tri(v3(s, s, 0.6 * T), v3(2 * s, 4 * s, 0.6 * T), v3(4 * s, s, 0.8 * T));
  b.camera(v3(1.6 * T, 1.3 * T, 1.9 * T), v3(0.4 * T, 0.4 * T, 0.4 * T));
  b.light(v3(1.2 * T, 1.5 * T, 0.3 * T));
  p.own = [L](const GridScene&, std::vector<ls_ray>& out) {
    const double s = L.s, T = L.T;
    const V eyes[2] = {v3(2 * T + 1, 1.5 * T + 3, 2 * T + 5), v3(-T, 0.2 * T, 0.3 * T)};
    for (const V& eye : eyes)
      for (int i = 0; i <= L.n; ++i)
        for (int j = 0; j <= L.n; ++j) {
          out.push_back(ray_through(eye, v3(i * s, j * s, 0)));
          out.push_back(ray_through(eye, v3(0, i * s, j * s)));
          out.push_back(ray_through(eye, v3(i * s, j * s, T - i * s - j * s)));  // on the diagonal face
        }
  };
  return finish("grid_1x1x1", p);
}

StressCase flat_scene(const Sizes& z) {
  const Lattice L = lattice(6, 3);
  const double s = L.s, T = L.T;
  CaseParts p{lattice_builder("flat_scene", L, z.image, true), "a flat scene: a grid one voxel thick, tiles in its bottom face", {}};
  Builder& b = p.b;
  const uint32_t first = b.count();
  b.tiles(v3(0, 0, 0), v3(T, 0, 0), v3(0, T, 0), 6);
  b.close("tiled plane", first, false);
  b.tri(v3(s, s, 0), v3(5 * s, 2 * s, 0), v3(2 * s, 6 * s, 0));  // overlapping the tiles, coplanar
  b.camera(v3(0.3 * T, -0.6 * T, 0.9 * T), v3(0.5 * T, 0.5 * T, 0), 50.0f, ls_v3f(0, 0, 1));
  b.light(v3(0.6 * T, 0.2 * T, 0.8 * T));
  p.own = [L](const GridScene&, std::vector<ls_ray>& out) {
    const double s = L.s, T = L.T;
    for (int i = 0; i <= 3 * L.r; ++i)
      for (int j = 0; j <= 3 * L.r; j += 2) {
        const V at = v3(i * s, j * s, 0);
        out.push_back(ray_od(v3(at.x, at.y, 0.5 * T), v3((i & 1) ? -0.0f : 0.0f, 0.0f, -1.0f)));
        out.push_back(ray_od(v3(at.x, at.y, -0.5 * T), v3(0.0f, -0.0f, 1.0f)));
        out.push_back(ray_through(v3(-0.3 * T, 0.4 * T, 0.2 * T), at));
        out.push_back(ray_od(v3(at.x, -0.1 * T, 0), v3(0.01f * i, 1.0f, 0.0f)));  // in the plane
      }
  };
  return finish("flat_scene", p);
}

StressCase patches_1(const Sizes& z) {
  const Lattice L = lattice(4, 1);
  CaseParts p{lattice_builder("patches_1", L, z.image), "N = 1: one patch per face, shafts between whole faces", {}};
  random_soup(p.b, L, 3, z.pick(40, 150));
  const double T = L.T;
  p.b.camera(v3(1.5 * T, 1.3 * T, 1.7 * T), v3(0.5 * T, 0.5 * T, 0.5 * T));
  p.b.light(v3(0.3 * T, 1.6 * T, 1.2 * T));
  p.own = [L](const GridScene&, std::vector<ls_ray>& out) {
    const double u = L.u;
    const V eye = v3(5 * u + 3, 4 * u + 5, 6 * u + 1);
    for (int i = 0; i <= 4; ++i)
      for (int j = 0; j <= 4; ++j)
        for (int k = 0; k <= 4; ++k) out.push_back(ray_through(eye, v3(i * u, j * u, k * u)));
  };
  return finish("patches_1", p);
}

StressCase patches_max(const Sizes& z) {
  // The largest N supported (kMaxPatches, limited by the reference build's
  // memory for the shaft planes) in the full size; 12 in the small one.
  const int n = z.pick(12, kMaxPatches);
  const Lattice L = lattice(1, n);
  const double s = L.s, T = L.T;
  CaseParts p{lattice_builder("patches_max", L, z.image),
              fmt::format("N = {} patches (15 N^4 = {} shafts) in a 1x1x1 grid", n, 15LL * n * n * n * n), {}};
  Builder& b = p.b;
  b.tri(v3(0, 0, 0.5 * T), v3(T, 0, 0.3 * T), v3(0, T, 0.7 * T));
  b.tri(v3(T, T, 0.2 * T), v3(0, T, 0.9 * T), v3(T, 0, 0.6 * T));
  b.tri(v3(s, s, s), v3(2 * s, s, s), v3(s, 2 * s, s));  // one patch's size, on patch borders
  b.camera(v3(1.6 * T, 1.4 * T, 1.8 * T), v3(0.5 * T, 0.5 * T, 0.5 * T));
  b.light(v3(0.5 * T, 1.5 * T, 1.5 * T));
  p.own = [L](const GridScene&, std::vector<ls_ray>& out) {
    const double s = L.s, T = L.T;
    const int step = std::max(1, L.n / 16);
    const V eye = v3(1.5 * T + 1, 1.25 * T + 3, 2 * T + 7);
    for (int i = 0; i <= L.n; i += step)
      for (int j = 0; j <= L.n; j += step) {
        out.push_back(ray_through(eye, v3(i * s, j * s, 0)));
        out.push_back(ray_od(v3(i * s, j * s, 1.5 * T), v3(0.0f, -0.0f, -1.0f)));
      }
    out.push_back(ray_through(eye, v3(1.5 * s, 1.5 * s, s)));
  };
  return finish("patches_max", p);
}

}  // namespace

std::vector<StressCase> make_stress_cases(StressSize size, const std::string& filter) {
  const Sizes z{size == StressSize::full, size == StressSize::full ? 160 : 40};
  using Maker = std::function<StressCase()>;
  const std::vector<std::pair<std::string, Maker>> makers = {
      {"face_planes", [&] { return face_planes(z); }},
      {"voxel_edges", [&] { return voxel_edges(z); }},
      {"voxel_corners", [&] { return voxel_corners(z); }},
      {"patch_borders", [&] { return patch_borders(z); }},
      {"grid_boundary", [&] { return grid_boundary(z); }},
      {"axis_rays", [&] { return axis_rays(z); }},
      {"grazing_rays", [&] { return grazing_rays(z); }},
      {"degenerate", [&] { return degenerate(z); }},
      {"slivers", [&] { return slivers(z); }},
      {"large_triangles", [&] { return large_triangles(z); }},
      {"stacked_voxel", [&] { return stacked_voxel(z); }},
      {"closed_sphere", [&] { return closed_sphere(z); }},
      {"closed_cube", [&] { return closed_cube(z); }},
      {"closed_cube_rotated", [&] { return closed_cube_rotated(z); }},
      {"transform_base", [&] { return transformed(z, "transform_base", 1.0, {0, 0, 0}); }},
      {"translate_1e4", [&] { return transformed(z, "translate_1e4", 1.0, {1e4, -1e4, 1e4}); }},
      {"translate_1e6", [&] { return transformed(z, "translate_1e6", 1.0, {1e6, -1e6, 1e6}); }},
      {"scale_1e-6", [&] { return transformed(z, "scale_1e-6", 1e-6, {0, 0, 0}); }},
      {"scale_1e6", [&] { return transformed(z, "scale_1e6", 1e6, {0, 0, 0}); }},
      {"grazing_light", [&] { return grazing_light(z); }},
      {"light_on_surface", [&] { return light_on_surface(z); }},
      {"light_inside_grid", [&] { return light_inside_grid(z); }},
      {"light_inside_closed_mesh", [&] { return light_inside_closed_mesh(z); }},
      {"camera_inside_grid", [&] { return camera_inside_grid(z); }},
      {"camera_inside_voxel", [&] { return camera_inside_voxel(z); }},
      {"grid_1x1x1", [&] { return grid_1x1x1(z); }},
      {"flat_scene", [&] { return flat_scene(z); }},
      {"patches_1", [&] { return patches_1(z); }},
      {"patches_max", [&] { return patches_max(z); }},
  };
  std::vector<StressCase> cases;
  bool base_needed = false;
  for (const auto& [name, make] : makers)
    if (filter.empty() || name.find(filter) != std::string::npos) base_needed |= name.rfind("translate", 0) == 0 || name.rfind("scale", 0) == 0;
  for (const auto& [name, make] : makers)
    if (filter.empty() || name.find(filter) != std::string::npos || (base_needed && name == "transform_base"))
      cases.push_back(make());
  if (cases.empty()) throw Error("no stress case matches '" + filter + "'");
  return cases;
}

// ---------------------------------------------------------------------------
// Bad inputs.

namespace {

Scene one_triangle() {
  Scene s;
  s.name = "bad";
  s.positions = {ls_v3f(0, 0, 0), ls_v3f(1, 0, 0), ls_v3f(0, 1, 0)};
  s.triangles = {{0, 1, 2}};
  s.albedo = {ls_v3f(0.5f, 0.5f, 0.5f)};
  s.camera.eye = ls_v3f(0.3f, 0.3f, 2.0f);
  s.camera.target = ls_v3f(0.3f, 0.3f, 0.0f);
  s.lights = {PointLight{ls_v3f(0, 0, 3), ls_v3f(1, 1, 1)}};
  s.grid.longest_axis = 2;
  s.patches = 2;
  s.width = s.height = 4;
  return s;
}

// Snap the scene and make its camera rays: the path of every scene made in code.
void snap_and_trace(const Scene& s) {
  const GridScene gs = snap_to_lattice(s, s.grid, s.patches);
  validate_rays(primary_rays(s.camera, gs));
}

}  // namespace

std::vector<BadInput> bad_inputs() {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  std::vector<BadInput> list;
  auto scene_case = [&](const std::string& name, const std::string& expected, std::function<void(Scene&)> edit) {
    list.push_back({name, expected, [edit] {
                      Scene s = one_triangle();
                      edit(s);
                      snap_and_trace(s);
                    }});
  };
  scene_case("nan_vertex", "non-finite coordinate", [=](Scene& s) { s.positions[1].y = nan; });
  scene_case("inf_vertex", "non-finite coordinate", [=](Scene& s) { s.positions[2].x = inf; });
  scene_case("minus_inf_vertex", "non-finite coordinate", [=](Scene& s) { s.positions[0].z = -inf; });
  scene_case("index_out_of_range", "only 3 vertices", [](Scene& s) { s.triangles[0][2] = 7; });
  scene_case("albedo_missing", "albedo", [](Scene& s) { s.albedo.clear(); });
  scene_case("nan_light", "light 0 has a non-finite position", [=](Scene& s) { s.lights[0].position.x = nan; });
  scene_case("nan_camera_eye", "camera eye has a non-finite", [=](Scene& s) { s.camera.eye.y = nan; });
  scene_case("inf_camera_target", "camera target has a non-finite", [=](Scene& s) { s.camera.target.z = inf; });
  scene_case("nan_camera_up", "camera up has a non-finite", [=](Scene& s) { s.camera.up.x = nan; });
  scene_case("nan_fov", "fov_y", [=](Scene& s) { s.camera.fov_y_degrees = nan; });
  scene_case("camera_too_far", "not finite in grid space", [](Scene& s) { s.camera.eye = ls_v3f(3e38f, 0.3f, 2.0f); });
  scene_case("extent_too_small_for_float", "too small or too large", [](Scene& s) {
    s.positions = {ls_v3f(0, 0, 0), ls_v3f(1e-38f, 0, 0), ls_v3f(0, 1e-38f, 0)};
  });
  scene_case("no_extent", "no extent", [](Scene& s) { s.positions[1] = s.positions[2] = s.positions[0]; });
  scene_case("no_triangles", "no triangles", [](Scene& s) {
    s.triangles.clear();
    s.albedo.clear();
  });
  scene_case("patches_0", fmt::format("patches must be in 1..{}", kMaxPatches), [](Scene& s) { s.patches = 0; });
  scene_case(fmt::format("patches_{}", kMaxPatches + 1), fmt::format("patches must be in 1..{}", kMaxPatches),
             [](Scene& s) { s.patches = kMaxPatches + 1; });
  scene_case("grid_too_fine", "too fine", [](Scene& s) {
    s.grid.per_axis = {300000, 1, 1};
    s.patches = 4;
  });
  scene_case("too_many_voxels", "more than 2^31 - 1 voxels", [](Scene& s) {
    s.grid.per_axis = {100000, 100000, 1};
    s.patches = 1;
  });
  auto ray_case = [&](const std::string& name, const std::string& expected, ls_ray r) {
    list.push_back({name, expected, [r] { validate_rays({ls_ray{ls_v3f(0, 0, 0), ls_v3f(0, 0, 1), 0, 1}, r}); }});
  };
  ray_case("nan_ray_direction", "ray 1 has a non-finite direction", ls_ray{ls_v3f(0, 0, 0), ls_v3f(nan, 0, 1), 0, LS_FLOAT_INF});
  ray_case("inf_ray_direction", "ray 1 has a non-finite direction", ls_ray{ls_v3f(0, 0, 0), ls_v3f(0, -inf, 1), 0, LS_FLOAT_INF});
  ray_case("nan_ray_origin", "ray 1 has a non-finite origin", ls_ray{ls_v3f(0, nan, 0), ls_v3f(0, 0, 1), 0, LS_FLOAT_INF});
  ray_case("zero_ray_direction", "zero direction", ls_ray{ls_v3f(0, 0, 0), ls_v3f(0.0f, -0.0f, 0.0f), 0, LS_FLOAT_INF});
  ray_case("nan_ray_bounds", "bad bounds", ls_ray{ls_v3f(0, 0, 0), ls_v3f(0, 0, 1), 0, nan});
  // A mesh file with a NaN vertex: refused by the loader.
  list.push_back({"nan_vertex_in_obj_file", "non-finite", [] {
                    const std::filesystem::path path =
                        std::filesystem::temp_directory_path() / fmt::format("linespace_stress_nan_{}.obj", ::getpid());
                    {
                      std::ofstream out(path);
                      out << "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n";
                    }
                    struct Remove {
                      std::filesystem::path p;
                      ~Remove() { std::filesystem::remove(p); }
                    } remove{path};
                    const Scene s = load_scene(path.string());
                    snap_and_trace(s);
                  }});
  return list;
}

// ---------------------------------------------------------------------------
// Exact checks.

namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;

K::Point_3 kp(ls_vec3f p) { return K::Point_3(p.x, p.y, p.z); }

bool collinear_triangle(const ls_vec3f* p) {
  return CGAL::collinear(kp(p[0]), kp(p[1]), kp(p[2]));
}

// Exact ray parameter where the ray meets the plane of triangle p (which it
// meets, exact_ray_triangle says so); false for a degenerate triangle or a ray
// in the plane.
bool exact_hit_parameter(const ls_ray& r, const ls_vec3f* p, K::FT& t) {
  if (collinear_triangle(p)) return false;
  const K::Vector_3 n = CGAL::cross_product(kp(p[1]) - kp(p[0]), kp(p[2]) - kp(p[0]));
  const K::Vector_3 d(r.d.x, r.d.y, r.d.z);
  const K::FT den = n * d;
  if (den == 0) return false;
  t = (n * (kp(p[0]) - kp(r.o))) / den;
  return true;
}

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

// Does the ray's line pass within float resolution of the triangle's boundary?
bool near_boundary(const GridScene& gs, const ls_ray& r, uint32_t id) {
  const ls_vec3f* p = &gs.triangle_vertices[3 * static_cast<size_t>(id)];
  const double tol = float_tolerance(r, p);
  for (int i = 0; i < 3; ++i)
    if (line_segment_distance(r, p[i], p[(i + 1) % 3]) <= tol) return true;
  return false;
}

// Which of two hits is proven wrong: the method (a) or Embree (b). Each side
// is right, wrong, or wrong only within float resolution ("near": the ray
// passes within a few ulps of an edge or vertex of the triangle in question,
// or the two hit distances agree to a few ulps).
enum class Side { right, near, wrong };
struct Judgement {
  Side a = Side::right, b = Side::right;
  ExactVerdict va = ExactVerdict::miss, vb = ExactVerdict::miss;
};
Judgement judge(const GridScene& gs, const ls_ray& r, uint32_t a, uint32_t b) {
  Judgement j;
  j.va = verdict(gs, r, a);
  j.vb = verdict(gs, r, b);
  const bool ha = a != LS_NO_HIT, hb = b != LS_NO_HIT;
  auto worse = [](Side& s, Side v) { s = static_cast<int>(v) > static_cast<int>(s) ? v : s; };
  // A claimed hit the ray misses; a miss where the other's triangle is met in its interior.
  if (ha && j.va == ExactVerdict::miss) worse(j.a, near_boundary(gs, r, a) ? Side::near : Side::wrong);
  if (!ha && j.vb == ExactVerdict::interior) worse(j.a, near_boundary(gs, r, b) ? Side::near : Side::wrong);
  if (hb && j.vb == ExactVerdict::miss) worse(j.b, near_boundary(gs, r, b) ? Side::near : Side::wrong);
  if (!hb && j.va == ExactVerdict::interior) worse(j.b, near_boundary(gs, r, a) ? Side::near : Side::wrong);
  if (ha && hb && j.va != ExactVerdict::miss && j.vb != ExactVerdict::miss) {
    K::FT ta, tb;
    const bool ka = exact_hit_parameter(r, &gs.triangle_vertices[3 * static_cast<size_t>(a)], ta);
    const bool kb = exact_hit_parameter(r, &gs.triangle_vertices[3 * static_cast<size_t>(b)], tb);
    if (ka && kb) {
      // The farther hit missed the nearer triangle; wrong unless that one is met only on its boundary.
      const double da = CGAL::to_double(ta), db = CGAL::to_double(tb);
      const bool close = std::fabs(da - db) <= (1.0 / 262144.0) * std::max(std::fabs(da), std::fabs(db));
      if (tb < ta && j.vb == ExactVerdict::interior) worse(j.a, close || near_boundary(gs, r, b) ? Side::near : Side::wrong);
      if (ta < tb && j.va == ExactVerdict::interior) worse(j.b, close || near_boundary(gs, r, a) ? Side::near : Side::wrong);
    }
  }
  return j;
}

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
ShadowTruth segment_truth(const GridScene& gs, const ExactTriangles& ex, const K::Point_3& P, const K::Point_3& L,
                          bool ends_count = false) {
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
    const K::Point_3 a = kp(p[0]), bb = kp(p[1]), c = kp(p[2]);
    if (ex.degenerate[t]) {
      // No interior: any contact is with its boundary.
      for (const K::Segment_3& e : {K::Segment_3(a, bb), K::Segment_3(bb, c), K::Segment_3(c, a)}) {
        const bool contact = e.is_degenerate() ? seg.has_on(e.source()) : CGAL::do_intersect(seg, e);
        if (contact && (ends_count || !(e.is_degenerate() && (e.source() == P || e.source() == L))))
          truth = ShadowTruth::touching;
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
          truth = ShadowTruth::touching;
          continue;
        }
      }
      bool on_edge = false;
      for (const K::Segment_3& e : {K::Segment_3(a, bb), K::Segment_3(bb, c), K::Segment_3(c, a)}) on_edge |= e.has_on(*q);
      if (!on_edge) return ShadowTruth::blocked;
      truth = ShadowTruth::touching;
    } else {
      truth = ShadowTruth::touching;  // the segment runs inside the triangle's plane
    }
  }
  return truth;
}

}  // namespace

struct StressExactCache {
  ExactTriangles triangles;
};

FrameCheck check_frame(const StressCase& c, const Frame& f, const Frame& e) {
  const GridScene& gs = c.grid_scene;
  FrameCheck out;
  out.rays = c.rays.size();
  if (!c.exact) {
    c.exact = std::make_shared<StressExactCache>();
    ExactTriangles& ex = c.exact->triangles;
    for (size_t t = 0; t < gs.triangle_count(); ++t) {
      const ls_vec3f* v = &gs.triangle_vertices[3 * t];
      ex.box.push_back({std::min({v[0].x, v[1].x, v[2].x}), std::min({v[0].y, v[1].y, v[2].y}),
                        std::min({v[0].z, v[1].z, v[2].z}), std::max({v[0].x, v[1].x, v[2].x}),
                        std::max({v[0].y, v[1].y, v[2].y}), std::max({v[0].z, v[1].z, v[2].z})});
      ex.degenerate.push_back(collinear_triangle(v));
    }
  }
  ExactTriangles& ex = c.exact->triangles;
  auto describe = [&](size_t p) {
    const Judgement j = judge(gs, c.rays[p], f.ids[p], e.ids[p]);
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
      Judgement j = judge(gs, c.rays[p], f.ids[p], e.ids[p]);
      if (holes[p] && !truth_holes[p]) j.a = Side::wrong;
      if (truth_holes[p] && !holes[p]) j.b = Side::wrong;
      if (j.a == Side::wrong) {
        ++out.method_proven_wrong;
        if (out.method_proven_wrong <= 3) out.examples += " " + describe(p);
      } else if (j.b == Side::wrong) {
        ++out.embree_proven_wrong;
        if (out.embree_proven_wrong <= 3) out.embree_examples += " " + describe(p);
      } else if (j.a == Side::near || j.b == Side::near) {
        ++out.near_ties;
      } else {
        ++out.ties;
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
        const bool plane = !ex.degenerate[f.ids[p]] && exact_hit_parameter(c.rays[p], v, t);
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
      // The renderer's own shading decisions for this hit (frame.cpp).
      const ls_surface surface = ls_surface_at(v[0], v[1], v[2], r.o, r.d, f.depth[p], &gs.shading);
      auto key = std::make_pair(p, id);
      auto it = ex.cache.find(key);
      if (it == ex.cache.end()) {
        std::vector<ShadowTruth> truths(gs.lights.size(), ShadowTruth::touching);
        K::FT t;
        if (!ex.degenerate[id] && exact_hit_parameter(r, v, t)) {
          const K::Point_3 P = kp(r.o) + K::Vector_3(r.d.x, r.d.y, r.d.z) * t;
          for (size_t i = 0; i < gs.lights.size(); ++i) truths[i] = segment_truth(gs, ex, P, kp(gs.lights[i].position));
        }
        it = ex.cache.emplace(key, truths).first;
      }
      bool acne = false, leak = false;
      int acne_seen = 0, leaks_seen = 0;
      out.acne_by_light.resize(gs.lights.size(), 0);
      out.leaks_by_light.resize(gs.lights.size(), 0);
      for (size_t i = 0; i < gs.lights.size(); ++i) {
        ls_ray shadow;
        if (ls_light_factor(surface, gs.lights[i], &gs.shading, &shadow) == 0.0f) continue;  // light behind: no ray
        const ls_vec3f so = shadow.o, sd = shadow.d;
        ++out.shadow_checked;
        const bool lit = (f.lit_lights[p] >> i) & 1u;
        // The traced shadow ray itself, exactly: is the tracer right about it?
        uint32_t depth_bits;
        std::memcpy(&depth_bits, &f.depth[p], sizeof depth_bits);
        const std::array<uint32_t, 4> ray_key{static_cast<uint32_t>(p), id, depth_bits, static_cast<uint32_t>(i)};
        auto rt = ex.ray_cache.find(ray_key);
        if (rt == ex.ray_cache.end())
          rt = ex.ray_cache.emplace(ray_key, segment_truth(gs, ex, kp(so), kp(so) + K::Vector_3(sd.x, sd.y, sd.z) * K::FT(shadow.tmax), true)).first;
        if ((rt->second == ShadowTruth::blocked && lit) || (rt->second == ShadowTruth::free && !lit)) {
          if (++out.shadow_rays_wrong <= 3)
            out.shadow_examples += fmt::format(" shadow ray wrong: {}, light {}, o=({:.9g}, {:.9g}, {:.9g}) d=({:.9g}, {:.9g}, {:.9g}): "
                                               "traced {}, exact {};", describe_ray(p, r), i, so.x, so.y, so.z, sd.x, sd.y,
                                               sd.z, lit ? "lit" : "shadowed", lit ? "blocked" : "free");
        }
        switch (it->second[i]) {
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
