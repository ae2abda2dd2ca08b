// stress_scene_builder.cpp: the scene building of the stress cases
// (stress_scene_builder.h). Triangles get a hashed colour each; tiled faces
// compute every vertex from its integer tile coordinates, so vertices shared
// by neighbouring tiles are the same floats; finish() snaps the scene and
// derives each closed mesh's inner body: a ball around the vertex centroid
// inside every face plane, or the mesh's box shrunk by a margin.
#include "stress_scene_builder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/camera_rays.h"
#include "common/portable/exact_predicates.h"
#include "validation/bad_inputs.h"
#include "validation/mesh_shapes.h"

namespace ls::stress {

Lattice lattice(int r, int n) {
  const int64_t per = (static_cast<int64_t>(LS_LATTICE_MAX_UNITS) / (static_cast<int64_t>(r) * n)) * n;
  return {r, n, static_cast<double>(per), static_cast<double>(per / n), static_cast<double>(per * r)};
}

uint32_t Builder::tri(V a, V b, V c) {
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

void Builder::tiles(V o, V e1, V e2, int k) {
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      auto at = [&](int a, int b) {
        return v3(o.x + (double)e1.x * a / k + (double)e2.x * b / k, o.y + (double)e1.y * a / k + (double)e2.y * b / k,
                  o.z + (double)e1.z * a / k + (double)e2.z * b / k);
      };
      quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    }
}

void Builder::anchors(V top) {
  tri(v3(0, 0, 0), v3(0, 0, 0), v3(0, 0, 0));
  tri(top, top, top);
}

uint32_t Builder::box(V lo, V hi, int k) {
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

uint32_t Builder::sphere(std::array<double, 3> c, double r, int level) {
  const uint32_t first = count();
  // The unit sphere's float vertices, scaled and moved in double, rounded once.
  auto place = [&](V p) { return v3(c[0] + r * p.x, c[1] + r * p.y, c[2] + r * p.z); };
  for (const auto& f : unit_sphere_faces(level)) tri(place(f[0]), place(f[1]), place(f[2]));
  return first;
}

uint32_t Builder::rotated_cube(std::array<double, 3> c, double side, double ax, double ay, double az, int k) {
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

void Builder::close(const std::string& name, uint32_t first, bool ball, bool origins_inside) {
  closed.push_back({name, first, count() - first, ball, origins_inside});
}

void Builder::camera(V eye, V target, float fov, V up) {
  s.camera.eye = eye;
  s.camera.target = target;
  s.camera.up = up;
  s.camera.fov_y_degrees = fov;
}

void Builder::light(V p) { s.lights.push_back(PointLight{p, ls_v3f(0.8f, 0.8f, 0.8f)}); }

Builder lattice_builder(const std::string& name, const Lattice& L, int image, bool flat_z) {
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

ls_ray ray_through(V o, V p) { return ray_od(o, ls_sub(p, o)); }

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

namespace {

// The inner body of a closed mesh, from its snapped triangles (grid space).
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

}  // namespace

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

}  // namespace ls::stress
