// choose_subjects.cpp: see choose_subjects.h.
#include "choose_subjects.h"

#include <cmath>
#include <regex>

#include <fmt/format.h>

#include "common/error.h"
#include "markdown_table.h"
#include "ray_walk_record.h"

namespace ls {
namespace {

// "a,b,c" as `count` integers; ls::Error naming the option otherwise.
std::vector<int> parse_integers(const std::string& text, size_t count, const std::string& option) {
  const std::string one = "\\s*(-?[0-9]{1,9})\\s*";
  std::string pattern = one;
  for (size_t i = 1; i < count; ++i) pattern += "," + one;
  std::smatch m;
  if (!std::regex_match(text, m, std::regex(pattern)))
    throw Error(fmt::format("{} takes {} integers separated by commas, not '{}'", option, count, text));
  std::vector<int> values;
  for (size_t i = 1; i <= count; ++i) values.push_back(std::stoi(m[i].str()));
  return values;
}

// A shaft seen by a sampled primary ray.
struct ShaftSighting {
  uint32_t voxel;
  int shaft;
  int x, y;
  uint32_t candidates;
  uint32_t visited;  // voxels the ray's walk visits
};

std::vector<ShaftSighting> sample_shaft_sightings(const ExplainInput& in) {
  const ls_structure S = in.walk(nullptr, {LS_TRACE_CLOSEST, 2, 1, 0});
  const int w = in.gs.width, h = in.gs.height;
  const int stride = std::max(1, static_cast<int>(std::lround(std::sqrt(static_cast<double>(w) * h / 10000.0))));
  std::vector<ShaftSighting> seen;
  for (int y = stride / 2; y < h; y += stride)
    for (int x = stride / 2; x < w; x += stride) {
      const RayWalkRecord walk = record_ray_walk(S, in.rays[static_cast<size_t>(y) * w + x]);
      for (const VoxelVisit& visit : walk.visits)
        if (visit.selection == VoxelSelection::shaft)
          seen.push_back({visit.voxel, visit.shaft, x, y, visit.listed, static_cast<uint32_t>(walk.visits.size())});
    }
  return seen;
}

std::array<int, 3> cell_of(const ls_grid& g, uint32_t voxel) {
  return {static_cast<int>(voxel % g.res[0]), static_cast<int>(voxel / g.res[0] % g.res[1]),
          static_cast<int>(voxel / g.res[0] / g.res[1])};
}

}  // namespace

ParsedRequest parse_explain_request(const ExplainRequest& request, const GridScene& gs) {
  ParsedRequest parsed;
  const ls_grid& g = gs.grid;
  if (!request.voxel.empty()) {
    const std::vector<int> c = parse_integers(request.voxel, 3, "--voxel");
    for (int k = 0; k < 3; ++k)
      if (c[k] < 0 || c[k] >= g.res[k])
        throw Error(fmt::format("--voxel {} is outside the grid of {}x{}x{} voxels", cell_text(c[0], c[1], c[2]),
                                g.res[0], g.res[1], g.res[2]));
    parsed.cell = std::array<int, 3>{c[0], c[1], c[2]};
  }
  if (!request.shaft.empty() && !request.patches.empty()) throw Error("give --shaft or --patches, not both");
  if (!request.shaft.empty()) {
    const int s = parse_integers(request.shaft, 1, "--shaft")[0];
    if (s < 0 || s >= ls_shaft_count(g.patches))
      throw Error(fmt::format("--shaft {} is out of range: a voxel has shafts 0 to {} (15 N^4, N = {})", s,
                              ls_shaft_count(g.patches) - 1, g.patches));
    parsed.shaft = s;
  }
  if (!request.patches.empty()) {
    const std::vector<int> p = parse_integers(request.patches, 2, "--patches");
    for (int q : p)
      if (q < 0 || q >= ls_patch_count(g.patches))
        throw Error(fmt::format("--patches: patch {} is out of range: a voxel has patches 0 to {} (6 N^2, N = {})", q,
                                ls_patch_count(g.patches) - 1, g.patches));
    int front_to_back;
    const int s = ls_shaft_id(p[0], p[1], g.patches, &front_to_back);
    if (s < 0) throw Error(fmt::format("--patches {},{}: both patches lie on face {}, which makes no shaft", p[0], p[1],
                                       ls_patch_face(p[0], g.patches)));
    parsed.shaft = s;
  }
  if (!request.pixel.empty()) {
    const std::vector<int> p = parse_integers(request.pixel, 2, "--pixel");
    if (p[0] < 0 || p[0] >= gs.width || p[1] < 0 || p[1] >= gs.height)
      throw Error(fmt::format("--pixel ({}, {}) is outside the {}x{} image", p[0], p[1], gs.width, gs.height));
    parsed.pixel = std::array<int, 2>{p[0], p[1]};
  }
  return parsed;
}

void check_requested_voxel(const ParsedRequest& request, const VoxelGridBuffers& grid, uint32_t min_candidates,
                           const std::string& rule) {
  if (!request.cell) return;
  const auto& c = *request.cell;
  const uint32_t v = static_cast<uint32_t>(ls_voxel_index(grid.grid, c[0], c[1], c[2]));
  const uint32_t n = grid.count(v);
  if (n == 0) throw Error(fmt::format("--voxel {} is empty: no triangle meets it", cell_text(c[0], c[1], c[2])));
  if (!ls_voxel_gets_line_space(n, min_candidates))
    throw Error(fmt::format("--voxel {} has {} candidates, fewer than the {} of --line-space {}: it keeps its voxel "
                            "list and has no line space (try --line-space all)",
                            cell_text(c[0], c[1], c[2]), n, min_candidates, rule));
}

void choose_subjects(ExplainInput& in, const ParsedRequest& request) {
  ExplainSubjects& s = in.subjects;
  const ls_grid& g = in.gs.grid;
  const std::vector<ShaftSighting> seen =
      request.cell && request.shaft && request.pixel ? std::vector<ShaftSighting>{} : sample_shaft_sightings(in);

  // The voxel.
  if (request.cell) {
    s.cell = *request.cell;
    s.voxel = static_cast<uint32_t>(ls_voxel_index(g, s.cell[0], s.cell[1], s.cell[2]));
    s.voxel_reason = "given (--voxel)";
  } else {
    bool found = false;
    for (const ShaftSighting& q : seen)
      if (!found || in.grid.count(q.voxel) > in.grid.count(s.voxel) ||
          (in.grid.count(q.voxel) == in.grid.count(s.voxel) && q.voxel < s.voxel)) {
        s.voxel = q.voxel;
        found = true;
      }
    s.voxel_reason = "of the voxels where a sampled primary ray takes a shaft, the one with the most candidates";
    if (!found) {
      for (uint32_t v = 0; v < in.line_space.offset_LS.size(); ++v)
        if (in.line_space.has_line_space(v) && (!found || in.grid.count(v) > in.grid.count(s.voxel))) {
          s.voxel = v;
          found = true;
        }
      s.voxel_reason = "no sampled primary ray takes a shaft: the voxel with a line space with the most candidates";
    }
    if (!found)
      throw Error("no voxel of " + in.scene.name + " has a line space under --line-space " + in.line_space_rule +
                  " (try --line-space all)");
    s.cell = cell_of(g, s.voxel);
  }

  // The pixel.
  if (request.pixel) {
    s.pixel = *request.pixel;
    s.pixel_reason = "given (--pixel)";
  } else {
    const ShaftSighting* best = nullptr;
    auto consider = [&](bool given_shaft_only) {
      for (const ShaftSighting& q : seen)
        if (q.voxel == s.voxel && (!given_shaft_only || q.shaft == *request.shaft) &&
            (!best || q.candidates > best->candidates ||
             (q.candidates == best->candidates && q.visited > best->visited)))
          best = &q;
    };
    if (request.shaft) consider(true);  // the given shaft first, then any
    if (!best) consider(false);
    if (best) {
      s.pixel = {best->x, best->y};
      s.pixel_reason = "of the sampled primary rays that take a shaft in the voxel, the one whose shaft holds the "
                       "most candidates (ties: the one that visits the most voxels)";
    } else {
      s.pixel = {in.gs.width / 2, in.gs.height / 2};
      s.pixel_reason = "no sampled primary ray takes a shaft in the voxel: the image's centre";
    }
  }

  // The shaft.
  if (request.shaft) {
    s.shaft = *request.shaft;
    s.shaft_reason = "given (--shaft or --patches)";
    return;
  }
  const ls_structure S = in.walk(nullptr, {LS_TRACE_CLOSEST, 2, 1, 0});
  for (const VoxelVisit& visit : record_ray_walk(S, in.rays[static_cast<size_t>(s.pixel[1]) * in.gs.width + s.pixel[0]]).visits)
    if (visit.voxel == s.voxel && visit.selection == VoxelSelection::shaft) {
      s.shaft = visit.shaft;
      s.shaft_reason = "the shaft the pixel's primary ray takes in the voxel";
      return;
    }
  uint32_t most = 0;
  s.shaft = 0;
  for (int shaft = 0; shaft < in.shafts(); ++shaft) {
    uint32_t begin, end;
    in.line_space.shaft_range(s.voxel, shaft, begin, end);
    if (end - begin > most) {
      most = end - begin;
      s.shaft = shaft;
    }
  }
  s.shaft_reason = "the pixel's ray takes no shaft in the voxel: the voxel's shaft with the most candidates";
}

}  // namespace ls
