// opencl_sort.cpp: host side of gpu/kernels/sort_candidates.cl.
#include "opencl_sort.h"

#include <algorithm>

#include <fmt/format.h>

#include "common/error.h"

namespace ls {
namespace {

// Work-group size of the sort kernel: at most 64 (see the private memory note
// in sort_candidates.cl).
constexpr size_t kSortGroupCap = 64;

cl_int device_method(SortMethod method) {
  switch (method) {
    case SortMethod::intersection: return 1;
    case SortMethod::projection: return 2;
    case SortMethod::mean_projection: return 3;
    case SortMethod::depth_bound: return 4;
    case SortMethod::none: break;
  }
  return 0;
}

}  // namespace

void opencl_prepare_sort(OpenClContext& ctx) {
  if (!ctx.device().fp64)
    throw Error("OpenCL device " + ctx.device().name +
                " does not support double precision (cl_khr_fp64), which the sort keys (common/portable/sort_keys.h) need; "
                "choose another --device");
  // Compile, and launch each kernel once on no work with the local size of the
  // real launches: PoCL finishes compiling a kernel for a work-group size at
  // its first launch, which would otherwise land in the sort's time.
  OpenClKernel init = ctx.kernel("sort_candidates.cl", "init_sort_shafts");
  OpenClKernel sort = ctx.kernel("sort_candidates.cl", "sort_shafts");
  const OpenClBuffer dummy = ctx.buffer(8, "sort warm-up");
  init
      .arg("patches", cl_int{1})
      .arg("voxel_units", cl_int{1})
      .arg("shafts", cl_uint{0})
      .arg("geometry", dummy);
  const size_t init_group = ctx.group_size(init, kSortGroupCap), sort_group = ctx.group_size(sort, kSortGroupCap);
  ctx.run(init, init_group, init_group);
  sort
      .arg("chunk_voxels", cl_uint{0})
      .arg("voxel_ids", dummy)
      .arg("list_offset", dummy)
      .arg("line_spaces", dummy)
      .arg("shafts", cl_uint{1})
      .arg("rx", cl_int{1})
      .arg("ry", cl_int{1})
      .arg("voxel_units", cl_int{1})
      .arg("patches", cl_int{1})
      .arg("method", cl_int{1})
      .arg("tri", dummy)
      .arg("geometry", dummy)
      .arg("list", dummy)
      .arg("keys", dummy)
      .arg("distances", dummy)
      .arg("list_back", dummy)
      .arg("keys_back", dummy)
      .arg("distances_back", dummy);
  ctx.run(sort, sort_group, sort_group);
  ctx.finish();
}

SortedLineSpace opencl_sort_line_space(OpenClContext& ctx, const GridScene& scene, const LineSpaceBuffers& ls,
                                       SortMethod method, const OpenClSortOptions& options, OpenClSortStats* stats) {
  const ls_grid& g = scene.grid;
  if (ls.grid.patches != g.patches || ls.grid.voxel_units != g.voxel_units || ls.grid.res[0] != g.res[0] ||
      ls.grid.res[1] != g.res[1] || ls.grid.res[2] != g.res[2])
    throw Error("sort: the line space was built for another grid");
  require_sort_memory(ls, method);
  SortedLineSpace sorted;
  sorted.method = method;
  OpenClSortStats local_stats;
  if (method == SortMethod::none || ls.lsCandList.empty()) {
    sorted.lsCandList = ls.lsCandList;
    if (method != SortMethod::none) sorted.distances.assign(ls.lsCandList.size(), 0.0f);
    if (has_back_lists(method)) {
      sorted.lsCandListBack = ls.lsCandList;
      sorted.distancesBack.assign(ls.lsCandList.size(), 0.0f);
    }
    if (stats) *stats = local_stats;
    return sorted;
  }
  if (!ctx.device().fp64)
    throw Error("OpenCL device " + ctx.device().name +
                " does not support double precision (cl_khr_fp64), which the sort keys (common/portable/sort_keys.h) need; "
                "choose another --device");
  const bool two_lists = has_back_lists(method);
  const uint32_t S = static_cast<uint32_t>(ls.shafts_per_voxel);
  const uint32_t V = static_cast<uint32_t>(ls_voxel_count(g));
  if (ls.offset_LS.size() != V || ls.offset_LSCandList.size() != static_cast<size_t>(V) + 1)
    throw Error("sort: the line space buffers do not belong to the scene's grid");

  OpenClKernel size_kernel = ctx.kernel("sort_candidates.cl", "sort_shaft_size");
  OpenClKernel init = ctx.kernel("sort_candidates.cl", "init_sort_shafts");
  OpenClKernel sort = ctx.kernel("sort_candidates.cl", "sort_shafts");
  const size_t group = ctx.group_size(sort, kSortGroupCap);

  // The line spaces, in ascending voxel id (their lists are consecutive in lsCandList).
  std::vector<uint32_t> voxels;
  for (uint32_t v = 0; v < V; ++v)
    if (ls.has_line_space(v)) voxels.push_back(v);

  const cl_uint shaft_bytes = ctx.run_for_value(size_kernel);

  // Memory for the whole sort, and the least a chunk of one line space needs,
  // checked before any work starts.
  const std::vector<int32_t> tri_host = scene.packed_lattice_triangles();
  const uint64_t entry_bytes = two_lists ? 2 * (4 + 8 + 4) : 4 + 8 + 4;  // list, double key, float distance
  const uint64_t resident = tri_host.size() * 4 + static_cast<uint64_t>(S) * shaft_bytes + (1u << 16);
  uint64_t largest_voxel = 0;
  for (uint32_t v : voxels)
    largest_voxel = std::max<uint64_t>(largest_voxel, ls.offset_LSCandList[v + 1] - ls.offset_LSCandList[v]);
  ctx.require_memory(resident + static_cast<uint64_t>(S) * 4 + 16 + largest_voxel * entry_bytes,
                     std::max<uint64_t>({largest_voxel * 8, static_cast<uint64_t>(S) * shaft_bytes,
                                         tri_host.size() * 4, static_cast<uint64_t>(S) * 4}),
                     "sorting the line space");
  // At most 512 MiB per chunk: chunks of that size keep any device busy, and
  // on a CPU device (PoCL) device memory is host memory, beside the host's
  // copies of the line space and the sorted lists.
  uint64_t budget = std::min<uint64_t>({ctx.device().max_alloc, (ctx.device().global_memory - resident) / 2,
                                        uint64_t{512} << 20});
  if (options.chunk_bytes) budget = std::min<uint64_t>(budget, options.chunk_bytes);

  const OpenClBuffer tri = ctx.buffer_from(tri_host, "lattice triangles");
  const OpenClBuffer geometry = ctx.buffer(static_cast<size_t>(S) * shaft_bytes, "sort shaft geometry");
  const cl_int patches = g.patches, units = g.voxel_units, rx = g.res[0], ry = g.res[1];
  const cl_int device_sort = device_method(method);
  init
      .arg("patches", patches)
      .arg("voxel_units", units)
      .arg("shafts", cl_uint{S})
      .arg("geometry", geometry);
  ctx.run(init, S, ctx.group_size(init, kSortGroupCap));

  const size_t entries = ls.lsCandList.size();
  sorted.lsCandList.resize(entries);
  sorted.distances.resize(entries);
  if (two_lists) {
    sorted.lsCandListBack.resize(entries);
    sorted.distancesBack.resize(entries);
  }
  for (size_t k0 = 0; k0 < voxels.size();) {
    // The chunk: as many consecutive line spaces as fit the budget (at least one).
    size_t k1 = k0;
    uint64_t bytes = 0;
    const uint64_t first_entry = ls.offset_LSCandList[voxels[k0]];
    while (k1 < voxels.size()) {
      const uint64_t n = ls.offset_LSCandList[voxels[k1] + 1] - ls.offset_LSCandList[voxels[k1]];
      const uint64_t need = static_cast<uint64_t>(S) * 4 + 8 + n * entry_bytes;
      const uint64_t chunk_entries = ls.offset_LSCandList[voxels[k1] + 1] - first_entry;
      if (k1 > k0 && (bytes + need > budget || chunk_entries * 8 > ctx.device().max_alloc ||
                      (k1 - k0 + 1) * S * 4 > ctx.device().max_alloc))
        break;
      bytes += need;
      ++k1;
    }
    ++local_stats.chunks;
    const cl_uint chunk_voxels = static_cast<cl_uint>(k1 - k0);
    const uint64_t last_entry = ls.offset_LSCandList[voxels[k1 - 1] + 1];
    const size_t n_entries = static_cast<size_t>(last_entry - first_entry);

    std::vector<uint32_t> ids(voxels.begin() + k0, voxels.begin() + k1);
    std::vector<uint32_t> list_offset(chunk_voxels + 1);
    std::vector<uint32_t> line_spaces(static_cast<size_t>(chunk_voxels) * S);
    for (size_t k = 0; k < chunk_voxels; ++k) {
      const uint32_t v = ids[k];
      list_offset[k] = static_cast<uint32_t>(ls.offset_LSCandList[v] - first_entry);
      std::copy(ls.lineSpaces.begin() + ls.offset_LS[v], ls.lineSpaces.begin() + ls.offset_LS[v] + S,
                line_spaces.begin() + k * S);
    }
    list_offset[chunk_voxels] = static_cast<uint32_t>(n_entries);

    const OpenClBuffer ids_b = ctx.buffer_from(ids, "line space voxel ids (chunk)");
    const OpenClBuffer offset_b = ctx.buffer_from(list_offset, "offset_LSCandList (chunk)");
    const OpenClBuffer spaces_b = ctx.buffer_from(line_spaces, "lineSpaces (chunk)");
    const OpenClBuffer list_b = ctx.buffer(n_entries * 4, "lsCandList (chunk)", ls.lsCandList.data() + first_entry);
    const OpenClBuffer keys_b = ctx.buffer(n_entries * 8, "sort keys (chunk)");
    const OpenClBuffer dist_b = ctx.buffer(n_entries * 4, "distances (chunk)");
    const OpenClBuffer back_b = ctx.buffer(two_lists ? n_entries * 4 : 8, "lsCandListBack (chunk)");
    const OpenClBuffer back_keys_b = ctx.buffer(two_lists ? n_entries * 8 : 8, "back sort keys (chunk)");
    const OpenClBuffer back_dist_b = ctx.buffer(two_lists ? n_entries * 4 : 8, "distancesBack (chunk)");
    sort
        .arg("chunk_voxels", chunk_voxels)
        .arg("voxel_ids", ids_b)
        .arg("list_offset", offset_b)
        .arg("line_spaces", spaces_b)
        .arg("shafts", cl_uint{S})
        .arg("rx", rx)
        .arg("ry", ry)
        .arg("voxel_units", units)
        .arg("patches", patches)
        .arg("method", device_sort)
        .arg("tri", tri)
        .arg("geometry", geometry)
        .arg("list", list_b)
        .arg("keys", keys_b)
        .arg("distances", dist_b)
        .arg("list_back", back_b)
        .arg("keys_back", back_keys_b)
        .arg("distances_back", back_dist_b);
    ctx.run(sort, static_cast<size_t>(chunk_voxels) * S, group);
    ctx.read(list_b, sorted.lsCandList.data() + first_entry, n_entries * 4);
    ctx.read(dist_b, sorted.distances.data() + first_entry, n_entries * 4);
    if (two_lists) {
      ctx.read(back_b, sorted.lsCandListBack.data() + first_entry, n_entries * 4);
      ctx.read(back_dist_b, sorted.distancesBack.data() + first_entry, n_entries * 4);
    }
    k0 = k1;
  }
  if (stats) *stats = local_stats;
  return sorted;
}

}  // namespace ls
