// stress.h: run the generated hard cases (validation/stress_cases.h) on the
// backends and every trace method, against Embree, as `linespace stress` and
// tests/test_stress.cpp do.
//
// Per case: Embree renders the truth; the reference builds the grid, the line
// space and its three sorts once, and renders every method; OpenCL (where a
// device exists) builds the grid and line space on the device, its buffers are
// compared byte for byte with the reference's, and renders the grid and the
// line space (the unsorted exact methods) from them; its other methods go
// through build_backend. Each (case, backend, method) gives one row
// (stress_checks.h, FrameCheck) with "pass" for the exact methods: nothing
// proven wrong, no holes, no acne, no leaks, no shadow ray answered wrong,
// OpenCL buffers and frames identical to the reference's.
#ifndef LINESPACE_APP_STRESS_H
#define LINESPACE_APP_STRESS_H

#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/structure/render_options.h"
#include "validation/stress_cases.h"

namespace ls {

struct StressMethod {
  std::string name;  // grid, linespace, <sort>_closest, <sort>_<trace>[_plane]
  StructureKind structure = StructureKind::linespace;
  SortMethod sort = SortMethod::none;
  ls_trace_method trace = RenderOptions().trace;
  bool exact = false;  // grid, unsorted line space, closest on a sort
};
// The exact methods, then (if `approximate`) every sort x first-candidate,
// first-candidate plane, first-nk, first-nk plane, first-hit.
std::vector<StressMethod> stress_methods(bool approximate);

struct StressOptions {
  std::string backend = "reference";  // reference | opencl | all
  StressSize size = StressSize::small;
  std::string only;                   // run only the cases whose name contains this
  bool approximate = true;            // also the approximate trace methods
  bool opencl_all_methods = true;     // OpenCL: also sorted and approximate methods (through build_backend)
  std::string device;                 // OpenCL device ("" = default)
};

// {"size", "cases":[row...], "bad_inputs":[{"name","rejected","message"}...],
//  "opencl": "..." (why OpenCL was skipped, if it was), "failures": n}.
// Progress lines go to `progress` (may be null).
nlohmann::json run_stress(const StressOptions& options, std::FILE* progress);

// The table of the rows, one line per row, for the terminal.
std::string stress_table(const nlohmann::json& result);

}  // namespace ls

#endif
