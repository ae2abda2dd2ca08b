// embree_left_out.cpp: embree_backend.h for a build without Embree (the GPU
// bundle): `--backend embree` is refused with one line.
#include "common/error.h"
#include "embree_backend.h"

namespace ls {

bool embree_in_build() { return false; }

std::unique_ptr<Tracer> make_embree_tracer(const GridScene&) {
  throw Error("backend 'embree' is not in this build (the GPU bundle leaves Embree out); choose reference or opencl");
}

}  // namespace ls
