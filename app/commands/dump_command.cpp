// dump_command.cpp: `linespace dump SCENE --backend reference|opencl [--sort S] -o DIR`:
// every buffer of the structure as a raw little-endian file named after it,
// plus DIR/index.json with the element type and count of each, so that two
// backends' builds can be compared with `cmp` (or `diff -r`: index.json names
// no backend and no timings, so it is the same for equal builds).
// With --sort intersection|projection|mean-projection (thesis §3.2.3) also the
// sorted lists: lsCandList_sorted.bin (uint32) and distances.bin (float32, the
// key of each entry), and for projection lsCandListBack.bin and
// distancesBack.bin; lsCandList.bin stays the unsorted list. --sort none (the
// default) writes no sorted buffers.
// That is the thesis layout (--layout thesis). The compact layout (the
// default, common/portable/compact_layout.h) writes the grid's buffers and offset_LS.bin
// (uint32) and lsCompact.bin (uint8) of the unsorted lists; with --sort also
// offset_LS_sorted.bin and lsCompact_sorted.bin of the sorted lists, and for
// projection offset_LSBack.bin and lsCompactBack.bin (no distances: no tracer
// reads them).
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "app/options/sort_option.h"
#include "commands.h"
#include "app/options/backend_options.h"
#include "app/options/layout_option.h"
#include "app/options/parsed_option.h"
#include "app/options/line_space_rule.h"
#include "app/options/scene_options.h"
#include "app/measure/scene_summary.h"
#include "app/structure/structure_builder.h"
#include "common/compact_line_space.h"
#include "common/elapsed.h"
#include "common/error.h"
#include "common/grid_scene.h"
#include "common/outputs/output_files.h"
#include "reference/sort_candidates.h"
#include "reference/sort_candidates.h"

namespace ls {
namespace {

struct DumpArgs {
  std::string scene = "cornell";
  Backend backend = Backend::reference;
  StructureKind structure = StructureKind::linespace;
  std::string device;
  SceneOverrides overrides;  // --grid, --patches
  std::string folder;
  SortMethod sort = SortMethod::none;
  LineSpaceRule line_space;
  Layout layout = Layout::compact;
};

// May dump replace `folder`? When it is a folder of index.json and .bin files
// only (an earlier dump), or empty.
bool earlier_dump(const std::string& folder) { return holds_only(folder, {"index.json", "*.bin"}); }

// One little-endian float32 per element (the bits as they are).
void write_floats(const std::string& path, const std::vector<float>& values) {
  static_assert(sizeof(float) == sizeof(uint32_t), "float32");
  std::vector<uint32_t> bits(values.size());
  if (!values.empty()) std::memcpy(bits.data(), values.data(), values.size() * sizeof(float));
  write_ids(path, bits);
}

void run_dump(const DumpArgs& args) {
  StructureBuilder builder(args.backend, args.device);
  if (args.folder.empty()) throw Error("dump needs an output folder: -o DIR");
  const SortMethod sort = args.sort;
  const bool with_line_space = args.structure == StructureKind::linespace;
  if (sort != SortMethod::none && !with_line_space) throw Error("--sort needs --structure linespace");
  const uint32_t min_candidates = args.line_space.min_candidates();
  const bool compact = args.layout == Layout::compact;
  const Scene scene = load_scene_with(args.scene, args.overrides, args.line_space);
  // The buffers go into a folder of their own, put in place once all are
  // written; an existing DIR is replaced only if it holds an earlier dump.
  StagedFolder staged(args.folder, earlier_dump, "is not an earlier dump (index.json and .bin files only)");
  const GridScene gs = snap_to_lattice(scene, scene.grid, scene.patches);

  // Build with the chosen backend, which times each step (OpenCL: the context
  // and kernel compilation apart, as "setup").
  VoxelGridBuffers grid;
  LineSpaceBuffers line_space;
  SortedLineSpace sorted;
  builder.prepare(sort != SortMethod::none);
  grid = builder.voxelize(gs);
  if (with_line_space) line_space = builder.line_space(gs, grid, min_candidates);
  if (sort != SortMethod::none) sorted = builder.sort(gs, line_space, sort);
  auto step = [&builder](const char* name) {
    const auto it = builder.step_ms().find(name);
    return it == builder.step_ms().end() ? 0.0 : it->second;
  };
  const double setup_ms = step("opencl_setup"), grid_ms = step("voxel_grid"), ls_ms = step("line_space"),
               sort_ms = step("sort");
  const auto compact_start = std::chrono::steady_clock::now();
  // The compact layout: the same encoding for both backends (common/compact_line_space.h).
  CompactLineSpace compact_unsorted, compact_sorted, compact_back;
  if (compact && with_line_space) {
    compact_unsorted = compact_line_space(line_space, line_space.lsCandList, grid);
    if (sort != SortMethod::none) compact_sorted = compact_line_space(line_space, sorted.lsCandList, grid);
    if (has_back_lists(sort)) compact_back = compact_line_space(line_space, sorted.lsCandListBack, grid);
  }
  const double compact_ms = ms_since(compact_start);
  const double ms = grid_ms + ls_ms + sort_ms + compact_ms;

  // Write the buffers, then the index.
  std::vector<std::pair<std::string, const std::vector<uint32_t>*>> buffers = {
      {"offset_VoxelCandList", &grid.offset_VoxelCandList}, {"voxelCandList", &grid.voxelCandList}};
  std::vector<std::pair<std::string, const std::vector<uint8_t>*>> byte_buffers = {
      {"emptyDistance", &grid.emptyDistance}};
  if (with_line_space && compact) {
    buffers.push_back({"offset_LS", &compact_unsorted.offset_LS});
    byte_buffers.push_back({"lsCompact", &compact_unsorted.lsCompact});
    if (sort != SortMethod::none) {
      buffers.push_back({"offset_LS_sorted", &compact_sorted.offset_LS});
      byte_buffers.push_back({"lsCompact_sorted", &compact_sorted.lsCompact});
    }
    if (has_back_lists(sort)) {
      buffers.push_back({"offset_LSBack", &compact_back.offset_LS});
      byte_buffers.push_back({"lsCompactBack", &compact_back.lsCompact});
    }
  } else if (with_line_space) {
    buffers.push_back({"offset_LS", &line_space.offset_LS});
    buffers.push_back({"lineSpaces", &line_space.lineSpaces});
    buffers.push_back({"offset_LSCandList", &line_space.offset_LSCandList});
    buffers.push_back({"lsCandList", &line_space.lsCandList});
  }
  std::vector<std::pair<std::string, const std::vector<float>*>> float_buffers;
  if (sort != SortMethod::none && !compact) {
    buffers.push_back({"lsCandList_sorted", &sorted.lsCandList});
    float_buffers.push_back({"distances", &sorted.distances});
    if (has_back_lists(sort)) {
      buffers.push_back({"lsCandListBack", &sorted.lsCandListBack});
      float_buffers.push_back({"distancesBack", &sorted.distancesBack});
    }
  }
  nlohmann::json index = scene_summary(scene, gs);
  index["voxel_units"] = gs.grid.voxel_units;
  index["structure"] = structure_name(args.structure);
  if (with_line_space) {
    index["shafts_per_voxel"] = line_space.shafts_per_voxel;
    index["line_space"] = line_space_rule_name(args.line_space);
    index["line_space_min_candidates"] = line_space.min_candidates;
    index["layout"] = layout_name(args.layout);
  }
  index["sort"] = sort_method_name(sort);
  index["buffers"] = nlohmann::json::array();
  const std::filesystem::path folder(staged.path());
  for (const auto& [name, data] : buffers) {
    write_ids((folder / (name + ".bin")).string(), *data);  // one little-endian uint32 per element
    index["buffers"].push_back(
        {{"name", name}, {"file", name + ".bin"}, {"type", "uint32"}, {"byte_order", "little"}, {"count", data->size()}});
  }
  for (const auto& [name, data] : float_buffers) {
    write_floats((folder / (name + ".bin")).string(), *data);
    index["buffers"].push_back(
        {{"name", name}, {"file", name + ".bin"}, {"type", "float32"}, {"byte_order", "little"}, {"count", data->size()}});
  }
  for (const auto& [name, data] : byte_buffers) {
    write_bytes((folder / (name + ".bin")).string(), *data);
    index["buffers"].push_back({{"name", name}, {"file", name + ".bin"}, {"type", "uint8"}, {"count", data->size()}});
  }
  write_text((folder / "index.json").string(), index.dump(2) + "\n");
  staged.commit();
  std::fprintf(stderr,
               "%s: %s build of %s in %.1f ms (voxel grid %.1f ms, line space %.1f ms, sort %s %.1f ms, %s layout %.1f "
               "ms; setup %.1f ms apart), %zu buffers -> %s\n",
               scene.name.c_str(), backend_name(args.backend), structure_name(args.structure), ms, grid_ms, ls_ms,
               sort_method_name(sort), sort_ms, layout_name(args.layout), compact_ms, setup_ms,
               buffers.size() + float_buffers.size() + byte_buffers.size(), args.folder.c_str());
}

}  // namespace

void add_dump_command(CLI::App& app) {
  auto args = std::make_shared<DumpArgs>();
  CLI::App* cmd = app.add_subcommand("dump", "Build SCENE's buffers and write each as a raw little-endian file");
  cmd->add_option("scene", args->scene, "Built-in name (cornell), scene .json or mesh file")->capture_default_str();
  add_building_backend_option(cmd, args->backend, "reference | opencl");
  add_parsed_option(cmd, "--structure", args->structure, parse_structure, structure_name,
                    "grid | linespace (the grid's buffers, or all)");
  cmd->add_option("--device", args->device, "OpenCL device: index or name (see 'linespace devices')");
  add_scene_options(cmd, args->overrides, /*with_frame=*/false);
  add_line_space_option(cmd, args->line_space);
  add_layout_option(cmd, args->layout);
  add_sort_option(cmd, args->sort,
                  "none | intersection | projection | mean-projection | depth-bound: also write the sorted lists and "
                  "distances");
  cmd->add_option("-o,--output", args->folder, "Output folder (made whole at the end; replaces an earlier dump)")
      ->required();
  cmd->callback([args] { run_dump(*args); });
}

}  // namespace ls
