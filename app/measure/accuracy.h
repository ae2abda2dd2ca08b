// accuracy.h: every method against the Embree truth, error set against run time.
//
// One run renders the truth once with Embree, then the plain grid, the exact
// unsorted line space, and each sort (intersection, projection,
// mean-projection) with each trace method (first-candidate, first-candidate
// --plane, first-nk, first-nk --plane, first-hit, closest). Each row's render
// time is the median of `frames` frames (primary and shadow rays); its error is
// measured against the truth (validation/frame_metrics.h). The points on the
// Pareto front of (render time, wrong-id percentage) are marked. One sort's
// lists are held at a time; a sort refused for memory (common/host_memory.h)
// is a build {"sort", "refused", "predicted_bytes", "limit_bytes"} without
// rows, and the run goes on.
#ifndef LINESPACE_APP_ACCURACY_H
#define LINESPACE_APP_ACCURACY_H

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/structure/render_options.h"
#include "common/scene.h"
#include "common/secondary_rays.h"

namespace ls {

struct AccuracyOptions {
  Backend backend = Backend::reference;  // reference or opencl: who builds and traces the rows
  std::string device;                    // opencl: --device NAME|INDEX
  int frames = 3;
  int k = 2;
  int min_candidates = 1;
  LineSpaceRule line_space;         // which voxels get a line space
  Layout layout = Layout::compact;  // the line space's buffers
  std::string images;  // folder for each method's image and difference image ("" = none)
  std::vector<RayKind> rays;  // secondary ray kinds (ao, bounce) traced by every row too
};

// {"scene":..., "rows":[...], "builds":[...]} as documented in README.md.
nlohmann::json run_accuracy(const Scene& scene, const AccuracyOptions& options);

// The rows of one result as CSV: a header line of the JSON rows' keys, then a
// line per row (what `accuracy` prints and --csv writes).
std::string accuracy_csv(const nlohmann::json& result);

// Write the error-against-time plot of one accuracy result as PNG (Python with
// matplotlib, validation/plot_accuracy.py). Returns false, with a note on
// stderr, when Python or matplotlib is missing.
bool plot_accuracy(const nlohmann::json& result, const std::string& png_path);

}  // namespace ls

#endif
