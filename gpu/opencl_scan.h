// opencl_scan.h: the parallel exclusive prefix sums of gpu/kernels/prefix_sum.cl,
// host side: the build's "count, prefix sum, fill" (opencl_build.cpp) and the
// wavefront frame's compaction of its shadow rays (opencl_tracer.cpp).
#ifndef LINESPACE_GPU_OPENCL_SCAN_H
#define LINESPACE_GPU_OPENCL_SCAN_H

#include <cstdint>

#include "opencl_context.h"

namespace ls {

class DeviceScan {
 public:
  explicit DeviceScan(OpenClContext& ctx);

  // Exclusive prefix sums of each segment of seg_len of the n uint32 values of
  // `data`, in place; totals[s] (uint64) = the sum of segment s.
  void segmented(const OpenClBuffer& data, uint64_t n, uint64_t seg_len, const OpenClBuffer& totals);

  // Exclusive prefix sums of `count` uint64 values in place; returns their sum.
  uint64_t totals(const OpenClBuffer& totals, uint64_t count);

  // Exclusive prefix sums of the n uint32 values of `data` in place; returns
  // the total (which may exceed 2^32: then the values are not meaningful).
  uint64_t exclusive(const OpenClBuffer& data, uint64_t n);

 private:
  OpenClContext& ctx_;
  OpenClKernel segments_, totals_, add_;
  size_t group_ = 1;
};

}  // namespace ls

#endif
