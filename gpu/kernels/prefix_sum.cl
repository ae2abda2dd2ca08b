#pragma OPENCL FP_CONTRACT OFF
// prefix_sum.cl: the parallel exclusive prefix sums of the build (thesis
// §3.2.1-§3.2.2: "count, prefix sum, fill"). Mirrors the sequential sums of
// common/voxel_grid_buffers.cpp (exclusive_prefix_sum) and of
// reference/linespace_build.cpp (pass 3), which are integer sums and so give
// the same numbers in any order of addition.
//
// A scan of n uint32 values runs in three steps (gpu/opencl_build.cpp):
//   1. scan_segments: one work-group per segment of seg_len values scans it in
//      place (exclusive) and writes the segment's total as a 64-bit value;
//   2. scan_totals: one work-group scans the segment totals (64-bit, exclusive)
//      and writes their sum, the grand total, which the host checks against
//      2^32 before using the result (exactly as the reference throws);
//   3. add_segment_base: every value gets its segment's start added.
// The line space's per-voxel sums (lineSpaces) are step 1 alone with
// seg_len = 15 N^4, one segment per line space.
// In scan_segments each work-item of a segment's work-group takes one run of
// consecutive values (a run of ceil(segment / group size)): it adds up its
// run, the group scans the runs' sums (Hillis-Steele in local memory), and
// the work-item writes its run's prefix sums from its run's start, reading
// each value once more. scan_totals is Hillis-Steele over chunks of the group
// size with a running carry. All sums are 64-bit.

// Inclusive scan of tmp[0 .. L) in local memory; every work-item calls it.
void ls_local_inclusive_scan(__local ulong* tmp, uint lid, uint L) {
  for (uint off = 1; off < L; off <<= 1) {
    ulong y = lid >= off ? tmp[lid - off] : 0;
    barrier(CLK_LOCAL_MEM_FENCE);
    tmp[lid] += y;
    barrier(CLK_LOCAL_MEM_FENCE);
  }
}

__kernel void scan_segments(__global uint* data, ulong n, ulong seg_len, __global ulong* totals,
                            __local ulong* tmp) {
  const uint lid = (uint)get_local_id(0), L = (uint)get_local_size(0);
  const ulong seg = get_group_id(0);
  const ulong begin = seg * seg_len;
  const ulong len = (begin + seg_len < n ? begin + seg_len : n) - begin;
  // This work-item's run [lo, hi) of the segment.
  const ulong run = (len + L - 1) / L;
  const ulong lo = begin + (lid * run < len ? lid * run : len);
  const ulong hi = begin + ((lid + 1) * run < len ? (lid + 1) * run : len);
  ulong sum = 0;
  for (ulong i = lo; i < hi; ++i) sum += data[i];
  tmp[lid] = sum;
  barrier(CLK_LOCAL_MEM_FENCE);
  ls_local_inclusive_scan(tmp, lid, L);
  // tmp[lid] - sum: the sum of the runs before this one.
  ulong carry = tmp[lid] - sum;
  for (ulong i = lo; i < hi; ++i) {
    const ulong x = data[i];
    data[i] = (uint)carry;
    carry += x;
  }
  if (lid == 0) totals[seg] = tmp[L - 1];
}

// One work-group: exclusive scan of totals[0 .. count) in place; *grand_total = the sum.
__kernel void scan_totals(__global ulong* totals, ulong count, __global ulong* grand_total, __local ulong* tmp) {
  const uint lid = (uint)get_local_id(0), L = (uint)get_local_size(0);
  ulong carry = 0;
  for (ulong base = 0; base < count; base += L) {
    const ulong i = base + lid;
    const ulong x = i < count ? totals[i] : 0;
    tmp[lid] = x;
    barrier(CLK_LOCAL_MEM_FENCE);
    ls_local_inclusive_scan(tmp, lid, L);
    if (i < count) totals[i] = carry + tmp[lid] - x;
    carry += tmp[L - 1];
    barrier(CLK_LOCAL_MEM_FENCE);
  }
  if (lid == 0) *grand_total = carry;
}

__kernel void add_segment_base(__global uint* data, ulong n, ulong seg_len, __global const ulong* bases) {
  const ulong i = get_global_id(0);
  if (i >= n) return;
  data[i] = (uint)((ulong)data[i] + bases[i / seg_len]);
}
