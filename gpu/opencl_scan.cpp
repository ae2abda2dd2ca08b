// opencl_scan.cpp: see opencl_scan.h.
#include "opencl_scan.h"

#include <algorithm>

namespace ls {

DeviceScan::DeviceScan(OpenClContext& ctx)
    : ctx_(ctx),
      segments_(ctx.kernel("prefix_sum.cl", "scan_segments")),
      totals_(ctx.kernel("prefix_sum.cl", "scan_totals")),
      add_(ctx.kernel("prefix_sum.cl", "add_segment_base")) {
  // Work-group size for the scan kernels: a power of two up to 256.
  group_ = std::min(ctx.group_size(segments_, 256), ctx.group_size(totals_, 256));
}

void DeviceScan::segmented(const OpenClBuffer& data, uint64_t n, uint64_t seg_len, const OpenClBuffer& totals) {
  if (n == 0) return;
  const uint64_t segments = (n + seg_len - 1) / seg_len;
  const cl_ulong n_arg = n, len_arg = seg_len;
  segments_
      .arg("data", data)
      .arg("n", n_arg)
      .arg("seg_len", len_arg)
      .arg("totals", totals)
      .arg("tmp", OpenClKernel::LocalBytes{group_ * sizeof(cl_ulong)});
  ctx_.run(segments_, segments * group_, group_);
}

uint64_t DeviceScan::totals(const OpenClBuffer& totals, uint64_t count) {
  const OpenClBuffer grand = ctx_.buffer(sizeof(cl_ulong), "scan total");
  const cl_ulong count_arg = count;
  totals_
      .arg("totals", totals)
      .arg("count", count_arg)
      .arg("grand_total", grand)
      .arg("tmp", OpenClKernel::LocalBytes{group_ * sizeof(cl_ulong)});
  ctx_.run(totals_, group_, group_);
  cl_ulong sum = 0;
  ctx_.read(grand, &sum, sizeof(sum));
  return sum;
}

uint64_t DeviceScan::exclusive(const OpenClBuffer& data, uint64_t n) {
  if (n == 0) return 0;
  const uint64_t seg_len = 16 * group_;
  const uint64_t segments = (n + seg_len - 1) / seg_len;
  const OpenClBuffer bases = ctx_.buffer(segments * sizeof(cl_ulong), "scan segment totals");
  segmented(data, n, seg_len, bases);
  const uint64_t total = totals(bases, segments);
  const cl_ulong n_arg = n, len_arg = seg_len;
  add_
      .arg("data", data)
      .arg("n", n_arg)
      .arg("seg_len", len_arg)
      .arg("bases", bases);
  ctx_.run(add_, n);
  return total;
}

}  // namespace ls
