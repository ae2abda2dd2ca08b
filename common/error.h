// error.h: the one error type of linespace.
//
// Every problem the user can cause (bad file, bad scene key, bad option) is
// thrown as ls::Error with a one-line message that names the problem. The
// command line catches it in one place, prints "linespace: <message>" to
// stderr and exits with status 1.
#ifndef LINESPACE_ERROR_H
#define LINESPACE_ERROR_H

#include <stdexcept>
#include <string>

namespace ls {

struct Error : std::runtime_error {
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace ls

#endif
