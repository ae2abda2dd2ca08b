// embedded_sources.h: the OpenCL kernel sources and the portable common/
// headers they include, embedded into the binary at build time
// (gpu/embed_sources.cmake writes the table), so that the program runs from
// any folder and always compiles exactly the text it was built with.
#ifndef LINESPACE_GPU_EMBEDDED_SOURCES_H
#define LINESPACE_GPU_EMBEDDED_SOURCES_H

#include <cstddef>

namespace ls {

struct EmbeddedSource {
  const char* name;  // file name without folder: "trace.cl", "dda.h", ...
  const char* text;  // NUL-terminated
  size_t size;       // bytes, without the NUL
};

// The table of all embedded files.
const EmbeddedSource* embedded_sources(size_t& count);

}  // namespace ls

#endif
