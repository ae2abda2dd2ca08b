// elapsed.h: the wall-clock milliseconds since a moment, the one timer behind
// every build step, frame and ray batch time the tool reports.
#ifndef LINESPACE_ELAPSED_H
#define LINESPACE_ELAPSED_H

#include <chrono>

namespace ls {

inline double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace ls

#endif
