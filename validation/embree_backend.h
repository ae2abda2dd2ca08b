// embree_backend.h: Embree's tracer for code that must also link without
// Embree. The full build defines these in embree_tracer.cpp; a build that
// leaves Embree out (the GPU bundle, CMakeLists.txt's linespace_bundle) links
// embree_left_out.cpp instead, whose make_embree_tracer refuses with one line.
#ifndef LINESPACE_VALIDATION_EMBREE_BACKEND_H
#define LINESPACE_VALIDATION_EMBREE_BACKEND_H

#include <memory>

#include "common/grid_scene.h"
#include "common/tracer.h"

namespace ls {

// Whether this build has Embree (bench leaves it out of its default backends if not).
bool embree_in_build();

// Embree's tracer of the scene (embree_tracer.h), or an ls::Error where this build has none.
std::unique_ptr<Tracer> make_embree_tracer(const GridScene& scene);

}  // namespace ls

#endif
