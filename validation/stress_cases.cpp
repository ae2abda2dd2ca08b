// stress_cases.cpp: the catalogue of the hard cases of issue 6 (stress_cases.h).
// Each function below makes one case in code with the scene builder
// (stress_scene_builder.h): the triangles, camera and lights of its
// difficulty, the closed meshes whose holes are counted, and the rays of its
// own; make_stress_cases makes them in a fixed order, filtered by name.
#include "stress_cases.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

#include <fmt/format.h>

#include "common/error.h"
#include "validation/stress_scene_builder.h"

namespace ls {

namespace {

using namespace stress;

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

// The point k float steps from x (k < 0: downwards).
float float_steps(float x, int k) {
  for (int i = 0; i < std::abs(k); ++i) x = std::nextafter(x, k > 0 ? LS_FLOAT_INF : -LS_FLOAT_INF);
  return x;
}

// Triangles just outside shafts, and rays within float resolution of their
// edges: the gap between what the line space proves (the chosen shaft holds
// every triangle whose closed geometry meets the exact segment in the voxel)
// and what the grid does (it tests the voxel's whole list, so a float hit on a
// triangle the exact ray misses can reach it and not the line space).
//
// In voxel (2, 2, 2) of a 4^3 grid (coordinates in [2^19, 2^20), the binade
// where float resolution is coarsest) a straight and a tilted shaft between
// the faces x = lo and x = lo + u are taken. Their cross-section at every x is a square
// of side s; along each of its four lateral edges lies a triangle whose edge
// is that lateral edge moved one lattice unit outward in y and z (outside the
// closed shaft, at distance sqrt(2)), its third vertex farther out. Rays from
// two eyes (beyond the far corner, and at the lattice origin's side) aim at
// points of those edges moved by -3 .. 3 float steps across the edge: the
// exact segments pass within about 1e-7 of the edge, on both sides.
StressCase shaft_outside(const Sizes& z, const std::string& name, int n) {
  const Lattice L = lattice(4, n);
  const int64_t u = static_cast<int64_t>(L.u), s = static_cast<int64_t>(L.s), lo = 2 * u;
  CaseParts p{lattice_builder(name, L, z.image),
              fmt::format("N = {}: triangles one lattice unit outside a straight and a tilted shaft of a voxel in "
                          "[2^19, 2^20), rays within float resolution of their edges", n),
              {}};
  Builder& b = p.b;
  // The shafts: patch (ia, ja) of face x = lo to patch (ib, jb) of face x = lo + u.
  struct Shaft { int64_t ia, ja, ib, jb; };
  // For N > 2 the tilted shaft keeps one patch from the voxel's edges, so that
  // its triangles stay inside the voxel (three non-empty voxels in all: the
  // build at N = 24 stays affordable).
  std::vector<Shaft> shafts = {{n / 3, n / 2, n / 3, n / 2}};
  if (n == 2) shafts.push_back({0, 1, 1, 0});
  if (n > 2) shafts.push_back({1, n - 2, n - 2, n / 3});
  struct Edge { std::array<double, 3> a, b, out; };
  std::vector<Edge> edges;
  for (const Shaft& sh : shafts)
    for (int corner = 0; corner < 4; ++corner) {
      const int cy = corner == 1 || corner == 2, cz = corner >= 2;
      const double oy = 2 * cy - 1, oz = 2 * cz - 1;  // outward, in y and z
      // The lateral edge of the shaft, moved one unit outward.
      const std::array<double, 3> a{double(lo), double(lo + (sh.ia + cy) * s) + oy, double(lo + (sh.ja + cz) * s) + oz};
      const std::array<double, 3> c{double(lo + u), double(lo + (sh.ib + cy) * s) + oy, double(lo + (sh.jb + cz) * s) + oz};
      const double w = double(s / 2);
      const V far = v3(double(lo + u / 2), std::floor((a[1] + c[1]) / 2) + oy * w, std::floor((a[2] + c[2]) / 2) + oz * w);
      b.tri(v3(a[0], a[1], a[2]), v3(c[0], c[1], c[2]), far);
      edges.push_back({a, c, {0.0, oy, oz}});
    }
  const double T = L.T;
  b.camera(v3(1.35 * T, 1.25 * T, 1.3 * T), v3(lo + 0.5 * u, lo + 0.5 * u, lo + 0.5 * u), 30.0f);
  b.light(v3(1.2 * T, 1.5 * T, 0.9 * T));
  const int fractions = z.pick(5, 17);
  p.own = [edges, T, fractions](const GridScene&, std::vector<ls_ray>& out) {
    const V eyes[2] = {v3(1.4 * T + 3, 1.2 * T + 5, 1.3 * T + 7), v3(-0.2 * T + 11, -0.1 * T + 13, -0.3 * T + 17)};
    for (const Edge& e : edges)
      for (int f = 1; f <= fractions; ++f) {
        const double along = double(f) / (fractions + 1);
        float q[3];
        for (int k = 0; k < 3; ++k) q[k] = static_cast<float>(e.a[k] + along * (e.b[k] - e.a[k]));
        for (int steps = -3; steps <= 3; ++steps) {
          // Across the edge: outward (into the triangle) for steps > 0, towards the shaft for steps < 0.
          const V target = ls_v3f(q[0], float_steps(q[1], steps * static_cast<int>(e.out[1])),
                                  float_steps(q[2], steps * static_cast<int>(e.out[2])));
          for (const V& eye : eyes) out.push_back(ray_through(eye, target));
        }
      }
  };
  return finish(name, p);
}

// A triangle the walk may not reach where the ray passes it, seen from far
// away. Rays from 3e7 to 3e8 lattice units away pass the vertical voxel edge
// x = y = 2u, a few units away on either side (their origins a few float
// steps apart). The triangle's vertex lies one unit diagonally off that edge
// in voxel (1, 1, 1); the triangle keeps out of every other voxel the rays
// walk near the edge and reaches, as a sliver, into voxel (2, 1, 2), which
// they walk later, far from their shaft there. At that distance the float
// test's error (a few units) exceeds the distance to the vertex. Where the
// walk goes through (2, 2, 1), not (1, 1, 1) (exactly, or by rounding at a
// tie of the two boundary parameters), and the float test reports a hit the
// exact ray does not have, the grid reports the triangle (tested from the
// list of (2, 1, 2)) and the line space the wall behind it: a near tie
// between them, no error of either.
StressCase unwalked_neighbour(const Sizes& z) {
  const Lattice L = lattice(4, 2);
  const double u = L.u, T = L.T;
  CaseParts p{lattice_builder("unwalked_neighbour", L, z.image),
              "rays from 3e7 to 3e8 units away past a voxel edge, a triangle one unit off it reaching a later voxel", {}};
  Builder& b = p.b;
  const double X0 = 2 * u, Y0 = 2 * u, z0 = 1.5 * u, top = std::floor(2.6 * u);
  b.tri(v3(X0 - 1, Y0 - 1, z0), v3(X0 + 1, Y0 - 1 - u / 4, top), v3(X0 - 1 - std::floor(u / 3), Y0 - 1, top));
  b.quad(v3(3 * u, 0, 0), v3(3 * u, T, 0), v3(3 * u, T, T), v3(3 * u, 0, T));  // a wall behind, x = 3u
  b.camera(v3(-0.6 * T, 1.3 * T, 0.2 * T), v3(X0, Y0, z0), 40.0f);
  b.light(v3(-0.5 * T, 1.5 * T, 1.2 * T));
  const int reach = z.pick(12, 20), lift = z.pick(2, 3);
  const std::vector<double> distances = z.full ? std::vector<double>{3e7, 1e8, 3e8} : std::vector<double>{3e7, 1e8};
  p.own = [X0, Y0, z0, reach, lift, distances](const GridScene&, std::vector<ls_ray>& out) {
    const V d = ls_v3f(1.0f, -0.8123f, 0.7711f);
    for (double R : distances) {
      const V o0 = v3(X0 - R * d.x, Y0 - R * d.y, z0 - R * d.z);
      for (int i = -reach; i <= reach; ++i)
        for (int j = -reach; j <= reach; ++j)
          for (int k = -lift; k <= lift; ++k)
            out.push_back(ray_od(ls_v3f(float_steps(o0.x, i), float_steps(o0.y, j), float_steps(o0.z, k)), d));
    }
  };
  return finish("unwalked_neighbour", p);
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
      {"shaft_outside_n1", [&] { return shaft_outside(z, "shaft_outside_n1", 1); }},
      {"shaft_outside_n2", [&] { return shaft_outside(z, "shaft_outside_n2", 2); }},
      {"shaft_outside_n5", [&] { return shaft_outside(z, "shaft_outside_n5", 5); }},
      {"shaft_outside_n7", [&] { return shaft_outside(z, "shaft_outside_n7", 7); }},
      {"shaft_outside_nmax", [&] { return shaft_outside(z, "shaft_outside_nmax", z.pick(12, kMaxPatches)); }},
      {"unwalked_neighbour", [&] { return unwalked_neighbour(z); }},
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

}  // namespace ls
