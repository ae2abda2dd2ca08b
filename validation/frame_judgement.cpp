// frame_judgement.cpp: see frame_judgement.h.
#include "frame_judgement.h"

#include "common/error.h"

namespace ls {

PixelJudgement judge_pixel(const GridScene& gs, const ls_ray& ray, uint32_t a, uint32_t b) {
  PixelJudgement p;
  p.hits = judge_hits(gs, ray, a, b);
  p.a_wrong = p.hits.a == HitSide::wrong;
  p.b_wrong = p.hits.b == HitSide::wrong;
  p.tie = p.hits.a == HitSide::right && p.hits.b == HitSide::right;
  p.near_tie = !p.tie && !p.a_wrong && !p.b_wrong;
  return p;
}

FrameJudgement judge_frames(const GridScene& gs, const std::vector<ls_ray>& rays, const std::vector<uint32_t>& a,
                            const std::vector<uint32_t>& b) {
  if (a.size() != rays.size() || b.size() != rays.size())
    throw Error("id maps of " + std::to_string(a.size()) + " and " + std::to_string(b.size()) +
                " pixels cannot be judged against " + std::to_string(rays.size()) + " rays");
  FrameJudgement f;
  f.pixels = rays.size();
  auto keep = [](std::vector<size_t>& examples, size_t p) {
    if (examples.size() < FrameJudgement::kExamples) examples.push_back(p);
  };
  for (size_t p = 0; p < f.pixels; ++p) {
    if (a[p] == b[p]) continue;
    ++f.differ;
    const PixelJudgement j = judge_pixel(gs, rays[p], a[p], b[p]);
    if (j.tie) ++f.ties, keep(f.tie_examples, p);
    if (j.near_tie) ++f.near_ties, keep(f.near_tie_examples, p);
    if (j.a_wrong) ++f.a_proven_wrong, keep(f.a_wrong_examples, p);
    if (j.b_wrong) ++f.b_proven_wrong, keep(f.b_wrong_examples, p);
    f.both_proven_wrong += j.a_wrong && j.b_wrong;
  }
  return f;
}

}  // namespace ls
