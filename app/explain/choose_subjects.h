// choose_subjects.h: the voxel, shaft and pixel the walkthrough follows:
// the user's (--voxel, --shaft or --patches, --pixel), checked, or chosen
// automatically by the rule below (docs/explain.md).
//
// Automatic choice, on the primary rays of a lattice of about 10,000 pixels
// (every k-th pixel along x and y, row-major), each walked exactly
// (ray_walk_record.h):
//   voxel: of the voxels where such a ray took a shaft, the one with the most
//          candidates (ties: the lowest voxel id); if no ray took a shaft,
//          the voxel with a line space with the most candidates;
//   pixel: of those rays that took a shaft in the voxel (the given shaft, if
//          one was given and some ray took it), the one whose shaft holds the
//          most candidates (ties: the first in row-major order); if none, the
//          image's centre pixel;
//   shaft: the shaft the pixel's ray takes in the voxel, if it takes one;
//          else the voxel's shaft with the most candidates (ties: lowest id).
#ifndef LINESPACE_APP_EXPLAIN_CHOOSE_SUBJECTS_H
#define LINESPACE_APP_EXPLAIN_CHOOSE_SUBJECTS_H

#include <optional>
#include <string>

#include "explain_input.h"

namespace ls {

// The options as given ("" = choose automatically).
struct ExplainRequest {
  std::string voxel;    // "X,Y,Z"
  std::string shaft;    // "ID"
  std::string patches;  // "A,B": the shaft between patches A and B
  std::string pixel;    // "X,Y"
};

// The request parsed and checked against the grid and image (ls::Error with
// one line naming the problem: bad format, voxel or pixel outside, shaft id
// or patch out of range, two patches on one face).
struct ParsedRequest {
  std::optional<std::array<int, 3>> cell;
  std::optional<int> shaft;
  std::optional<std::array<int, 2>> pixel;
};
ParsedRequest parse_explain_request(const ExplainRequest& request, const GridScene& gs);

// A requested voxel must hold candidates, and get a line space under the rule
// (min_candidates); ls::Error otherwise.
void check_requested_voxel(const ParsedRequest& request, const VoxelGridBuffers& grid, uint32_t min_candidates,
                           const std::string& rule);

// Fill in.subjects: the request, and the automatic choice for what it leaves open.
void choose_subjects(ExplainInput& in, const ParsedRequest& request);

}  // namespace ls

#endif
