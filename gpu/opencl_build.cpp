// opencl_build.cpp: host side of the parallel build (kernels in gpu/kernels/
// voxelize.cl, linespace_build.cl, prefix_sum.cl).
#include "opencl_build.h"

#include <algorithm>
#include <chrono>
#include <cstring>

#include <fmt/format.h>

#include "common/elapsed.h"
#include "common/error.h"
#include "common/host_memory.h"
#include "common/portable/opposite_shafts.h"
#include "common/portable/shaft_blocks.h"
#include "opencl_scan.h"

namespace ls {
namespace {

cl_uint checked_u32(uint64_t value, const char* what) {
  if (value > UINT32_MAX) throw Error(fmt::format("{} exceeds 2^32", what));
  return static_cast<cl_uint>(value);
}

}  // namespace

void opencl_prepare_build(OpenClContext& ctx) {
  ctx.kernel("prefix_sum.cl", "scan_segments");
  ctx.kernel("voxelize.cl", "count_voxels");
  ctx.kernel("linespace_build.cl", "count_shafts");
}

VoxelGridBuffers opencl_voxelize(OpenClContext& ctx, const GridScene& scene) {
  const ls_grid& g = scene.grid;
  const uint64_t voxels = static_cast<uint64_t>(g.res[0]) * g.res[1] * g.res[2];
  if (voxels >= UINT32_MAX) throw Error("grid has too many voxels for 32-bit voxel ids");
  const cl_uint V = static_cast<cl_uint>(voxels);
  const cl_uint T = checked_u32(scene.triangle_count(), "triangle count");
  const std::vector<int32_t> tri_host = scene.packed_lattice_triangles();
  // The device's buffers before the candidates are counted, and the host's copy of the result
  // (offsets and empty distances) that is read back at the end.
  const uint64_t device_bytes = tri_host.size() * 4 + 3 * (voxels + 1) * 4 + 2 * voxels;
  ctx.require_memory(device_bytes, std::max<uint64_t>(tri_host.size() * 4, (V + 1) * 4), "the voxel grid build");
  constexpr uint64_t kHostVoxelBytes = 4 + 1;  // offset_VoxelCandList, emptyDistance
  require_voxel_grid_memory(voxels, kHostVoxelBytes, 0);

  OpenClKernel count = ctx.kernel("voxelize.cl", "count_voxels");
  OpenClKernel fill = ctx.kernel("voxelize.cl", "fill_voxels");
  OpenClKernel sort = ctx.kernel("voxelize.cl", "sort_voxel_slices");
  DeviceScan scan(ctx);

  const OpenClBuffer tri = ctx.buffer_from(tri_host, "lattice triangles");
  const OpenClBuffer offsets = ctx.buffer((static_cast<size_t>(V) + 1) * 4, "offset_VoxelCandList");
  ctx.fill_zero(offsets);
  const cl_int rx = g.res[0], ry = g.res[1], rz = g.res[2], units = g.voxel_units, n = g.patches;

  // Pass 1: count, one work-item per triangle.
  count
      .arg("tri", tri)
      .arg("triangle_count", T)
      .arg("rx", rx)
      .arg("ry", ry)
      .arg("rz", rz)
      .arg("voxel_units", units)
      .arg("patches", n)
      .arg("counts", offsets);
  ctx.run(count, T);

  // Exclusive prefix sums on the device: the start of each voxel's slice.
  const uint64_t total = scan.exclusive(offsets, V);
  if (total > UINT32_MAX)
    throw Error(fmt::format("candidate list exceeds 2^32 entries; use a coarser grid or fewer patches"));
  const cl_uint total32 = static_cast<cl_uint>(total);
  ctx.require_memory(device_bytes + total * 4, std::max<uint64_t>(total * 4, (V + 1) * 4), "the voxel grid's candidates");
  require_voxel_grid_memory(voxels, kHostVoxelBytes, total);
  ctx.write(offsets, &total32, 4, static_cast<size_t>(V) * 4);

  // Pass 2: fill through atomic cursors, then sort each slice.
  const OpenClBuffer cursor = ctx.buffer(static_cast<size_t>(V) * 4, "voxel cursors");
  cl_check(clEnqueueCopyBuffer(ctx.queue(), offsets.get(), cursor.get(), 0, 0, static_cast<size_t>(V) * 4, 0, nullptr,
                               nullptr),
           "clEnqueueCopyBuffer");
  const OpenClBuffer list = ctx.buffer(static_cast<size_t>(total) * 4, "voxelCandList");
  fill
      .arg("tri", tri)
      .arg("triangle_count", T)
      .arg("rx", rx)
      .arg("ry", ry)
      .arg("rz", rz)
      .arg("voxel_units", units)
      .arg("patches", n)
      .arg("cursor", cursor)
      .arg("voxelCandList", list);
  ctx.run(fill, T);
  sort
      .arg("offset_VoxelCandList", offsets)
      .arg("voxel_count", V)
      .arg("voxelCandList", list);
  ctx.run(sort, V);

  // Pass 3: the empty distances, seeded from the counts, one pass per axis.
  OpenClKernel seed = ctx.kernel("voxelize.cl", "empty_distance_seed");
  OpenClKernel pass = ctx.kernel("voxelize.cl", "empty_distance_pass");
  OpenClBuffer distance[2] = {ctx.buffer(V, "emptyDistance"), ctx.buffer(V, "emptyDistance (pass)")};
  seed
      .arg("offset_VoxelCandList", offsets)
      .arg("voxel_count", V)
      .arg("emptyDistance", distance[0]);
  ctx.run(seed, V);
  for (cl_int axis = 0; axis < 3; ++axis) {
    pass
        .arg("rx", rx)
        .arg("ry", ry)
        .arg("rz", rz)
        .arg("voxel_units", units)
        .arg("patches", n)
        .arg("axis", axis)
        .arg("in", distance[axis % 2])
        .arg("out", distance[(axis + 1) % 2]);
    ctx.run(pass, V);
  }

  VoxelGridBuffers out;
  out.grid = g;
  out.offset_VoxelCandList = ctx.read_vector<uint32_t>(offsets, static_cast<size_t>(V) + 1);
  out.voxelCandList = ctx.read_vector<uint32_t>(list, total);
  out.emptyDistance = ctx.read_vector<uint8_t>(distance[1], V);
  return out;
}

LineSpaceBuffers opencl_build_line_space(OpenClContext& ctx, const GridScene& scene, const VoxelGridBuffers& grid,
                                         const OpenClBuildOptions& options, OpenClLineSpaceStats* stats) {
  const ls_grid& g = scene.grid;
  const int n = g.patches;
  const cl_uint S = static_cast<cl_uint>(ls_shaft_count(n));
  const cl_uint V = static_cast<cl_uint>(ls_voxel_count(g));
  // The blocks of levels 1..L (common/portable/shaft_blocks.h), level after level.
  const int levels = ls_block_levels(n);
  std::vector<cl_uint> level_first(levels + 2, 0);
  for (int k = 1; k <= levels; ++k) level_first[k + 1] = level_first[k] + ls_block_count(n, k);
  const cl_uint H = level_first[levels + 1];
  if (grid.offset_VoxelCandList.size() != static_cast<size_t>(V) + 1)
    throw Error("OpenCL line space build: the voxel grid does not belong to the scene");
  const cl_int rx = g.res[0], ry = g.res[1], units = g.voxel_units, patches = n;

  OpenClKernel mark = ctx.kernel("linespace_build.cl", "mark_nonempty");
  OpenClKernel assign = ctx.kernel("linespace_build.cl", "assign_line_spaces");
  OpenClKernel sat_size = ctx.kernel("linespace_build.cl", "shaft_sat_size");
  OpenClKernel init_table = ctx.kernel("linespace_build.cl", "init_shaft_table");
  OpenClKernel init_blocks = ctx.kernel("linespace_build.cl", "init_block_table");
  OpenClKernel cull = ctx.kernel("linespace_build.cl", "cull_blocks");
  OpenClKernel count = ctx.kernel("linespace_build.cl", "count_shafts");
  OpenClKernel count_opposite = ctx.kernel("linespace_build.cl", "count_opposite_shafts");
  OpenClKernel fill = ctx.kernel("linespace_build.cl", "fill_shafts");
  OpenClKernel scatter = ctx.kernel("linespace_build.cl", "scatter_totals");
  DeviceScan scan(ctx);
  // One work-group size for the count kernels whatever the chunk (the global
  // sizes are padded; the kernels skip ids past the end): PoCL compiles a
  // kernel once per work-group size, and sizes picked per launch differ.
  const size_t group =
      std::min({ctx.group_size(cull, 64), ctx.group_size(count, 64), ctx.group_size(count_opposite, 64)});

  // The voxels that get a line space, in ascending id (host copy for planning the chunks).
  std::vector<uint32_t> nonempty_host;
  uint32_t largest_count = 0;
  for (uint32_t v = 0; v < V; ++v)
    if (ls_voxel_gets_line_space(grid.count(v), options.min_candidates)) {
      nonempty_host.push_back(v);
      largest_count = std::max(largest_count, grid.count(v));
    }
  const uint64_t nonempty = nonempty_host.size();
  if (nonempty * S > UINT32_MAX) throw Error("line space exceeds 2^32 shaft entries; use a coarser grid");

  // Size of the shaft table entries on this device.
  const cl_uint sat_bytes = ctx.run_for_value(sat_size);

  // Memory that stays on the device for the whole build, and the least a chunk
  // of one voxel needs: checked before any work starts.
  const std::vector<int32_t> tri_host = scene.packed_lattice_triangles();
  const uint64_t resident = tri_host.size() * 4 + (static_cast<uint64_t>(V) + 1) * 4 * 5 +
                            grid.voxelCandList.size() * 4 + static_cast<uint64_t>(S + H) * sat_bytes + S * 4 + (1u << 16);
  const uint64_t largest_words = (largest_count + 31) / 32;
  const uint64_t one_voxel = static_cast<uint64_t>(S) * 4 + largest_words * (S + 2 * H) * 4;
  ctx.require_memory(resident + one_voxel,
                     std::max<uint64_t>({largest_words * S * 4, static_cast<uint64_t>(S + H) * sat_bytes,
                                         tri_host.size() * 4, grid.voxelCandList.size() * 4}),
                     "the line space build");
  const uint64_t free_bytes = ctx.device().global_memory - resident;
  uint64_t budget = std::min<uint64_t>(ctx.device().max_alloc, free_bytes / 2);
  if (options.chunk_bytes) budget = std::min<uint64_t>(budget, options.chunk_bytes);

  const OpenClBuffer tri = ctx.buffer_from(tri_host, "lattice triangles");
  const OpenClBuffer offV = ctx.buffer_from(grid.offset_VoxelCandList, "offset_VoxelCandList");
  const OpenClBuffer cand = ctx.buffer_from(grid.voxelCandList, "voxelCandList");

  // Pass 1: offset_LS from the prefix sums of the flags of the voxels that get a line space.
  const OpenClBuffer index = ctx.buffer(static_cast<size_t>(V) * 4, "line space flags");
  mark
      .arg("offset_VoxelCandList", offV)
      .arg("voxel_count", V)
      .arg("min_candidates", options.min_candidates)
      .arg("flags", index);
  ctx.run(mark, V);
  const uint64_t counted = scan.exclusive(index, V);
  if (counted != nonempty) throw Error("OpenCL line space build: the count of voxels with a line space differs from the host's");
  const OpenClBuffer offset_LS = ctx.buffer(static_cast<size_t>(V) * 4, "offset_LS");
  const OpenClBuffer nonempty_voxels = ctx.buffer(std::max<size_t>(nonempty, 1) * 4, "non-empty voxel ids");
  assign
      .arg("offset_VoxelCandList", offV)
      .arg("index", index)
      .arg("voxel_count", V)
      .arg("shafts", S)
      .arg("min_candidates", options.min_candidates)
      .arg("offset_LS", offset_LS)
      .arg("nonempty_voxels", nonempty_voxels);
  ctx.run(assign, V);

  // The shaft ids by phase, then by id (common/portable/shaft_blocks.h, LINES OF
  // SHAFTS): count_shafts runs once per phase, for the shafts of adjacent
  // faces (count_opposite_shafts decides the others a row at a time).
  std::vector<cl_uint> phase_order;
  cl_uint phase_first[6] = {0, 0, 0, 0, 0, 0};
  for (int phase = 0; phase <= 4; ++phase) {
    for (cl_uint s = 0; s < S; ++s)
      if (ls_shaft_phase(static_cast<ls_i32>(s), n) == phase &&
          !ls_face_pair_is_opposite(static_cast<ls_i32>(s) / (n * n * n * n)))
        phase_order.push_back(s);
    phase_first[phase + 1] = static_cast<cl_uint>(phase_order.size());
  }
  const OpenClBuffer phase_shafts = ctx.buffer_from(phase_order, "shafts by phase");

  // The shafts relative to a voxel's corner, prepared once.
  const OpenClBuffer table = ctx.buffer(static_cast<size_t>(S) * sat_bytes, "shaft table");
  init_table
      .arg("patches", patches)
      .arg("voxel_units", units)
      .arg("table", table);
  ctx.run(init_table, S);
  const OpenClBuffer block_table = ctx.buffer(std::max<size_t>(H, 1) * sat_bytes, "block table");
  if (H > 0) {
    init_blocks
        .arg("patches", patches)
        .arg("voxel_units", units)
        .arg("blocks_total", H)
        .arg("table", block_table);
    ctx.run(init_blocks, H);
  }

  LineSpaceBuffers out;
  out.grid = g;
  out.shafts_per_voxel = static_cast<int32_t>(S);
  out.min_candidates = options.min_candidates;
  out.offset_LS = ctx.read_vector<uint32_t>(offset_LS, V);
  const uint64_t fixed_bytes = static_cast<uint64_t>(nonempty) * S * 4 + static_cast<uint64_t>(V) * 8;
  require_host_memory(fixed_bytes, fmt::format("the line space of {} voxels ({} shafts each)", nonempty, S));
  out.lineSpaces.assign(nonempty * S, 0);
  const OpenClBuffer voxel_totals = ctx.buffer((static_cast<size_t>(V) + 1) * 4, "offset_LSCandList");
  ctx.fill_zero(voxel_totals);

  // Passes 2-4 over chunks of consecutive non-empty voxels.
  uint64_t list_total = 0;
  OpenClLineSpaceStats local_stats;
  for (uint64_t k0 = 0; k0 < nonempty;) {
    // The chunk: as many voxels as fit the budget (at least one).
    std::vector<cl_ulong> bit_base, hull_base;
    uint64_t bytes = 0, words = 0, hull_words = 0, k1 = k0;
    while (k1 < nonempty) {
      const uint64_t per = (grid.count(nonempty_host[k1]) + 31) / 32;
      const uint64_t w = per * S, hw = per * 2 * H;  // shaft bits; block bits (open-or-sure and sure)
      const uint64_t need = static_cast<uint64_t>(S) * 4 + (w + hw) * 4;
      if (k1 > k0 && (bytes + need > budget || (words + w) * 4 > ctx.device().max_alloc ||
                      (k1 - k0 + 1) * S * 4 > ctx.device().max_alloc))
        break;
      bit_base.push_back(words);
      hull_base.push_back(hull_words);
      words += w;
      hull_words += hw;
      bytes += need;
      ++k1;
    }
    const cl_uint chunk_first = static_cast<cl_uint>(k0), chunk_voxels = static_cast<cl_uint>(k1 - k0);
    ++local_stats.chunks;

    // Pass 2: count each shaft's candidates: the blocks level by level (one
    // work-item per (voxel, block)), then one work-item per (voxel, shaft).
    const OpenClBuffer bases = ctx.buffer_from(bit_base, "membership bit offsets");
    const OpenClBuffer bits = ctx.buffer(words * 4, "membership bits");
    const OpenClBuffer hull_bases = ctx.buffer_from(hull_base, "hull bit offsets");
    const OpenClBuffer hull_bits = ctx.buffer(std::max<uint64_t>(hull_words, 1) * 4, "block bits");
    const OpenClBuffer counts = ctx.buffer(static_cast<size_t>(chunk_voxels) * S * 4, "lineSpaces (chunk)");
    const auto count_start = std::chrono::steady_clock::now();
    // The arguments the count kernels share: the chunk's voxels, their
    // candidates and the grid (an argument keeps its value between launches).
    for (OpenClKernel* k : {&cull, &count_opposite, &count})
      k->arg("chunk_first", chunk_first)
          .arg("chunk_voxels", chunk_voxels)
          .arg("nonempty_voxels", nonempty_voxels)
          .arg("offset_VoxelCandList", offV)
          .arg("voxelCandList", cand)
          .arg("tri", tri)
          .arg("rx", rx)
          .arg("ry", ry)
          .arg("voxel_units", units)
          .arg("patches", patches);
    // The blocks from the face pairs (level L) down to level 1, then the shafts.
    cull.arg("blocks_total", H).arg("block_table", block_table).arg("hull_base", hull_bases).arg("hull_bits", hull_bits);
    for (int k = levels; k >= 1; --k) {
      const cl_int level = k;
      const cl_uint first_k = level_first[k], parent_first = k < levels ? level_first[k + 1] : 0;
      cull.arg("level", level).arg("level_first", first_k).arg("parent_first", parent_first);
      ctx.run(cull, static_cast<size_t>(chunk_voxels) * ls_block_count(n, k), group);
    }
    count_opposite.arg("shafts", S).arg("bit_base", bases).arg("bits", bits).arg("counts", counts);
    ctx.run(count_opposite, static_cast<size_t>(chunk_voxels) * 3 * (2 * n - 1) * (2 * n - 1), group);
    count.arg("shafts", S)
        .arg("phase_order", phase_shafts)
        .arg("blocks_total", H)
        .arg("table", table)
        .arg("hull_base", hull_bases)
        .arg("hull_bits", hull_bits)
        .arg("bit_base", bases)
        .arg("bits", bits)
        .arg("counts", counts);
    for (int phase = 0; phase <= 4; ++phase) {
      const cl_uint size = phase_first[phase + 1] - phase_first[phase];
      if (size == 0) continue;
      count.arg("phase_first", phase_first[phase]).arg("phase_size", size);
      ctx.run(count, static_cast<size_t>(chunk_voxels) * size, group);
    }
    ctx.finish();
    local_stats.count_ms += ms_since(count_start);

    // Pass 3: prefix sums within each line space, then of the line spaces.
    const OpenClBuffer totals = ctx.buffer((static_cast<size_t>(chunk_voxels) + 1) * 8, "line space totals");
    scan.segmented(counts, static_cast<uint64_t>(chunk_voxels) * S, S, totals);
    scatter
        .arg("chunk_first", chunk_first)
        .arg("chunk_voxels", chunk_voxels)
        .arg("nonempty_voxels", nonempty_voxels)
        .arg("totals", totals)
        .arg("voxel_totals", voxel_totals);
    ctx.run(scatter, chunk_voxels);
    const uint64_t chunk_total = scan.totals(totals, chunk_voxels);
    if (list_total + chunk_total > UINT32_MAX)
      throw Error("shaft candidate list exceeds 2^32 entries; use a coarser grid");
    std::vector<cl_ulong> list_base = ctx.read_vector<cl_ulong>(totals, chunk_voxels);
    list_base.push_back(chunk_total);
    ctx.read(counts, out.lineSpaces.data() + k0 * S, static_cast<size_t>(chunk_voxels) * S * 4);

    // Pass 4: fill, in pieces whose part of lsCandList fits the budget.
    require_host_memory(fixed_bytes + (list_total + chunk_total) * 4,
                        fmt::format("the line space's candidate lists ({} entries so far)", list_total + chunk_total));
    out.lsCandList.resize(list_total + chunk_total);
    for (uint64_t a = 0; a < chunk_voxels;) {
      uint64_t b = a + 1;
      while (b < chunk_voxels && (list_base[b + 1] - list_base[a]) * 4 <= std::min(budget, ctx.device().max_alloc)) ++b;
      const uint64_t piece = list_base[b] - list_base[a];
      const OpenClBuffer part = ctx.buffer(piece * 4, "lsCandList (chunk)");
      fill
          .arg("chunk_first", chunk_first)
          .arg("k_begin", static_cast<cl_uint>(a))
          .arg("k_end", static_cast<cl_uint>(b))
          .arg("nonempty_voxels", nonempty_voxels)
          .arg("offset_VoxelCandList", offV)
          .arg("voxelCandList", cand)
          .arg("shafts", S)
          .arg("bit_base", bases)
          .arg("bits", bits)
          .arg("line_spaces", counts)
          .arg("list_base", totals)
          .arg("out", part);
      ctx.run(fill, static_cast<size_t>(b - a) * S);
      ctx.read(part, out.lsCandList.data() + list_total + list_base[a], piece * 4);
      ++local_stats.fill_chunks;
      a = b;
    }
    list_total += chunk_total;
    k0 = k1;
  }

  // The prefix sums of the line spaces' totals: offset_LSCandList, V+1 entries.
  const uint64_t total = scan.exclusive(voxel_totals, V);
  if (total != list_total) throw Error("OpenCL line space build: list totals disagree (internal error)");
  const cl_uint total32 = static_cast<cl_uint>(total);
  ctx.write(voxel_totals, &total32, 4, static_cast<size_t>(V) * 4);
  out.offset_LSCandList = ctx.read_vector<uint32_t>(voxel_totals, static_cast<size_t>(V) + 1);
  if (stats) *stats = local_stats;
  return out;
}

}  // namespace ls
