// load_warning.h: a problem of an input file that the loader worked around.
//
// Meshes from public repositories often have problems that do not stop them
// from being rendered faithfully: a material library that was not shipped
// with the mesh, a face that repeats a corner, a statement of the format that
// linespace does not read. The loader goes on and records each kind of
// problem once, with how often it occurred in the file; the command line
// prints one line per kind and every JSON output lists them. The kinds and
// what is done for each are in the table of scenes/README.md.
#ifndef LINESPACE_LOAD_WARNING_H
#define LINESPACE_LOAD_WARNING_H

#include <cstddef>
#include <string>

namespace ls {

struct LoadWarning {
  std::string kind;     // stable identifier, e.g. "missing_material_library"
  size_t count = 0;     // how many times it occurs in the file
  std::string message;  // one line: the file, the count, the first occurrence, what was done
};

}  // namespace ls

#endif
