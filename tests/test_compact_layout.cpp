// Tests of the compact layout (common/portable/compact_layout.h): every shaft decodes to
// exactly its thesis list, in order, at every width the encoding can choose;
// distinct lists are stored once; and a tracer on the compact layout returns
// the same hits as on the thesis layout.
#include <catch2/catch.hpp>

#include <filesystem>
#include <random>
#include <set>

#include <nlohmann/json.hpp>

#include "app/structure/auto_settings.h"
#include "cli_runner.h"
#include "common/compact_line_space.h"
#include "common/host_memory.h"
#include "reference/sort_candidates.h"
#include "test_inputs.h"
#include "test_scenes.h"
#include "test_paths.h"

using namespace ls;

namespace {

// The triangles of shaft `s` of voxel v as the compact layout stores them.
std::vector<uint32_t> decoded(const CompactLineSpace& c, const VoxelGridBuffers& grid, uint32_t v, int32_t s,
                              int32_t shafts) {
  const ls_compact_list list = ls_compact_shaft_list(c.lsCompact.data(), c.offset_LS[v], s, shafts, grid.count(v));
  std::vector<uint32_t> out;
  for (uint32_t i = 0; i < list.count; ++i)
    out.push_back(ls_compact_candidate(c.lsCompact.data(), list, i, &grid.voxelCandList[grid.begin(v)]));
  return out;
}

// Every shaft of every line space decodes to its list in `list` (same ranges
// as line_space.lsCandList).
void check_round_trip(const LineSpaceBuffers& ls, const std::vector<uint32_t>& list, const VoxelGridBuffers& grid,
                      const CompactLineSpace& c) {
  REQUIRE(c.offset_LS.size() == ls.offset_LS.size());
  uint64_t shafts_checked = 0;
  for (uint32_t v = 0; v < ls.offset_LS.size(); ++v) {
    if (!ls.has_line_space(v)) {
      CHECK(c.offset_LS[v] == ls.offset_LS[v]);  // the same LS_VOXEL_LIST / LS_NO_LINESPACE
      continue;
    }
    REQUIRE(c.has_line_space(v));
    for (int32_t s = 0; s < ls.shafts_per_voxel; ++s) {
      uint32_t begin, end;
      ls.shaft_range(v, s, begin, end);
      const std::vector<uint32_t> expected(list.begin() + begin, list.begin() + end);
      INFO("voxel " << v << " shaft " << s);
      REQUIRE(decoded(c, grid, v, s, ls.shafts_per_voxel) == expected);
      ++shafts_checked;
    }
  }
  CHECK(shafts_checked > 0);
}

// `count` random triangles inside a 3x3x3 grid of 60-unit voxels.
std::vector<LatticeTriangle> random_soup(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> coord(0, 180);
  std::vector<LatticeTriangle> tris;
  for (int i = 0; i < count; ++i)
    tris.push_back(tri({coord(rng), coord(rng), coord(rng)}, {coord(rng), coord(rng), coord(rng)},
                       {coord(rng), coord(rng), coord(rng)}));
  return tris;
}

// One voxel of `candidates` triangles (ids 1000 + 3 c, ascending) whose
// `shafts` shafts hold `per_shaft` candidates each, chosen pseudo-randomly.
struct Synthetic {
  VoxelGridBuffers grid;
  LineSpaceBuffers ls;
};
Synthetic synthetic(uint32_t candidates, int32_t shafts, uint32_t per_shaft, unsigned seed) {
  Synthetic out;
  out.grid.offset_VoxelCandList = {0, candidates};
  for (uint32_t c = 0; c < candidates; ++c) out.grid.voxelCandList.push_back(1000 + 3 * c);
  out.ls.shafts_per_voxel = shafts;
  out.ls.offset_LS = {0};
  std::mt19937 rng(seed);
  for (int32_t s = 0; s < shafts; ++s) {
    out.ls.lineSpaces.push_back(static_cast<uint32_t>(out.ls.lsCandList.size()));
    std::set<uint32_t> pick;
    while (pick.size() < per_shaft) pick.insert(rng() % candidates);
    for (uint32_t c : pick) out.ls.lsCandList.push_back(out.grid.voxelCandList[c]);
  }
  out.ls.offset_LSCandList = {0, static_cast<uint32_t>(out.ls.lsCandList.size())};
  return out;
}

}  // namespace

TEST_CASE("narrow widths hold their largest value", "[compact]") {
  CHECK(ls_narrow_width(0) == 1);
  CHECK(ls_narrow_width(255) == 1);
  CHECK(ls_narrow_width(256) == 2);
  CHECK(ls_narrow_width(65535) == 2);
  CHECK(ls_narrow_width(65536) == 4);
  CHECK(ls_narrow_width(0xFFFFFFFFu) == 4);
  const uint8_t bytes[] = {0x78, 0x56, 0x34, 0x12, 0xFF};
  CHECK(ls_load_narrow(bytes, 0, 1) == 0x78u);
  CHECK(ls_load_narrow(bytes, 0, 2) == 0x5678u);
  CHECK(ls_load_narrow(bytes, 0, 4) == 0x12345678u);
  CHECK(ls_load_narrow(bytes, 3, 2) == 0xFF12u);
}

TEST_CASE("compact layout decodes every shaft of a built line space", "[compact]") {
  TestScene s = make_test_scene(random_soup(5, 40), 3, 60, 3);
  s.build_line_space();
  const CompactLineSpace c = compact_line_space(*s.line_space, s.line_space->lsCandList, *s.grid);
  check_round_trip(*s.line_space, s.line_space->lsCandList, *s.grid, c);
  // Distinct lists are stored once: fewer entries than the thesis list, and
  // fewer bytes than its two 32-bit buffers.
  CHECK(c.distinct_entries < s.line_space->lsCandList.size());
  CHECK(c.lsCompact.size() < 4 * (s.line_space->lineSpaces.size() + s.line_space->lsCandList.size()));

  // A sort's lists over the same ranges, the projection sort's back lists too.
  const SortedLineSpace sorted = sort_line_space(s.scene, *s.line_space, SortMethod::projection);
  check_round_trip(*s.line_space, sorted.lsCandList, *s.grid,
                   compact_line_space(*s.line_space, sorted.lsCandList, *s.grid));
  check_round_trip(*s.line_space, sorted.lsCandListBack, *s.grid,
                   compact_line_space(*s.line_space, sorted.lsCandListBack, *s.grid));
}

TEST_CASE("the automatic settings' bound on a compact record holds for every voxel", "[compact][auto]") {
  // app/structure/auto_settings.h prices a voxel's record as if each shaft
  // had a list of its own; the encoder stores each distinct list once, so
  // every record must fit the bound of its candidates, shafts and entries.
  for (unsigned seed : {5u, 9u}) {
    TestScene s = make_test_scene(random_soup(seed, 120), 3, 60, 4);
    s.build_line_space();
    const CompactLineSpace c = compact_line_space(*s.line_space, s.line_space->lsCandList, *s.grid);
    const int32_t shafts = s.line_space->shafts_per_voxel;
    int records = 0;
    for (uint32_t v = 0; v < c.offset_LS.size(); ++v) {
      if (!c.has_line_space(v)) continue;
      const ls_compact_record r = ls_compact_read_record(c.lsCompact.data(), c.offset_LS[v], shafts);
      const double stored = r.entries + r.total * ls_narrow_width(s.grid->count(v) - 1u) - c.offset_LS[v];
      const double entries = s.line_space->offset_LSCandList[v + 1] - s.line_space->offset_LSCandList[v];
      INFO("seed " << seed << ", voxel " << v << ": " << stored << " bytes stored");
      CHECK(stored <= ls::compact_record_bytes_bound(s.grid->count(v), shafts, entries));
      ++records;
    }
    CHECK(records > 0);
  }
}

TEST_CASE("compact layout chooses 1, 2 and 4-byte fields as the voxel needs", "[compact]") {
  // 200 candidates, 15 shafts, 3 each: 1-byte ids, starts and entries.
  const Synthetic small = synthetic(200, 15, 3, 1);
  const CompactLineSpace a = compact_line_space(small.ls, small.ls.lsCandList, small.grid);
  check_round_trip(small.ls, small.ls.lsCandList, small.grid, a);
  CHECK(a.lsCompact.size() == LS_COMPACT_HEADER_BYTES + 15 + a.distinct_lists + a.distinct_entries);

  // 300 candidates and 1215 shafts of 2: more than 256 distinct lists and
  // local indices above 255, so 2-byte ids, starts and entries.
  const Synthetic mid = synthetic(300, 1215, 2, 2);
  const CompactLineSpace b = compact_line_space(mid.ls, mid.ls.lsCandList, mid.grid);
  check_round_trip(mid.ls, mid.ls.lsCandList, mid.grid, b);
  REQUIRE(b.distinct_lists > 256);
  CHECK(b.lsCompact.size() == LS_COMPACT_HEADER_BYTES + 2 * 1215 + 2 * b.distinct_lists + 2 * b.distinct_entries);

  // 70,000 candidates, 15 shafts of 6,000: local indices and starts above 65535.
  const Synthetic big = synthetic(70000, 15, 6000, 3);
  const CompactLineSpace d = compact_line_space(big.ls, big.ls.lsCandList, big.grid);
  check_round_trip(big.ls, big.ls.lsCandList, big.grid, d);
  REQUIRE(d.distinct_entries > 65535);
  CHECK(d.lsCompact.size() == LS_COMPACT_HEADER_BYTES + 15 + 4 * d.distinct_lists + 4 * d.distinct_entries);
}

TEST_CASE("compact layout refuses a list that names a triangle its voxel lacks", "[compact]") {
  Synthetic s = synthetic(20, 15, 2, 4);
  s.ls.lsCandList[3] = 7;  // not among the voxel's ids (1000 + 3 c)
  CHECK_THROWS_WITH(compact_line_space(s.ls, s.ls.lsCandList, s.grid), Catch::Contains("not in the voxel's list"));
}

TEST_CASE("compact layout is refused before its records would pass the memory limit", "[compact][memory]") {
  TestScene s = make_test_scene(random_soup(5, 40), 3, 60, 3);
  s.build_line_space();
  const CompactLineSpace whole = compact_line_space(*s.line_space, s.line_space->lsCandList, *s.grid);
  // What the encoding holds besides its records: the thesis layout, the grid, its per-voxel,
  // per-triangle and per-shaft arrays. Under a limit of that plus half the records it stops
  // part-way, naming the step; with the records' bytes to spare it gives the same records.
  const LineSpaceBuffers& ls = *s.line_space;
  const uint64_t held = 4 * (ls.offset_LS.size() + ls.lineSpaces.size() + ls.offset_LSCandList.size() +
                             ls.lsCandList.size() + s.grid->offset_VoxelCandList.size() + s.grid->voxelCandList.size() +
                             2 * ls.offset_LS.size() + s.scene.triangle_count() + ls.shafts_per_voxel) +
                        s.grid->emptyDistance.size();
  struct Restore { ~Restore() { set_host_memory_limit(0); } } restore;
  set_host_memory_limit(held + whole.lsCompact.size() / 2);
  CHECK_THROWS_AS(compact_line_space(ls, ls.lsCandList, *s.grid), MemoryRefused);
  CHECK_THROWS_WITH(compact_line_space(ls, ls.lsCandList, *s.grid),
                    Catch::Contains("the compact layout's records") && Catch::Contains("--max-memory"));
  set_host_memory_limit(held + 2 * whole.lsCompact.size() + (1 << 20));
  CHECK(compact_line_space(ls, ls.lsCandList, *s.grid).lsCompact == whole.lsCompact);
}

TEST_CASE("the line space tracer returns the same hits on both layouts", "[compact]") {
  TestScene s = make_test_scene(random_soup(9, 30), 3, 60, 2);
  std::mt19937 rng(10);
  s.build_line_space();
  const CompactLineSpace c = compact_line_space(*s.line_space, s.line_space->lsCandList, *s.grid);
  const LineSpaceTracer compact_tracer(s.scene, *s.grid, c, false, nullptr, {LS_TRACE_CLOSEST, 2, 1, 0});
  std::uniform_real_distribution<float> pos(-100.0f, 280.0f);
  TraceCounters thesis_counts, compact_counts;
  size_t hits = 0;
  for (int i = 0; i < 5000; ++i) {
    const ls_vec3f o = ls_v3f(pos(rng), pos(rng), pos(rng)), t = ls_v3f(pos(rng), pos(rng), pos(rng));
    const ls_ray r{o, ls_sub(t, o), 0.0f, LS_FLOAT_INF};
    const Hit a = s.ls_tracer->closest_hit(r, thesis_counts);
    const Hit b = compact_tracer.closest_hit(r, compact_counts);
    hits += a.found();
    REQUIRE(a.primitive == b.primitive);
    REQUIRE(a.t == b.t);
    REQUIRE(s.ls_tracer->occluded(r, thesis_counts) == compact_tracer.occluded(r, compact_counts));
  }
  CHECK(hits > 100);
  CHECK(thesis_counts.triangle_tests == compact_counts.triangle_tests);
  CHECK(thesis_counts.shaft_lookups == compact_counts.shaft_lookups);
}

TEST_CASE("the compact layout holds at most 25% of the thesis layout's bytes on the teapot, all voxels",
          "[compact][cli]") {
  // The target of issue 10 (README, "Where the targets stand"): all buffers
  // the tracer reads, triangles and voxel grid included (bench's
  // bytes_total), at the scene file's grid and N. docs/compact_layout.md
  // measured 17.5% on the teapot (auto rule) and 14.6-20.2% elsewhere.
  LS_SKIP_UNLESS(!ls::test::shared_scene_file("teapot.obj").empty(), "teapot.obj under ../shared/scenes");
  const std::string scene = std::string(test_source_dir()) + "/scenes/teapot.json";
  auto bytes_of = [&](const std::string& layout) {
    const std::filesystem::path json = ls::test::cli_scratch() / ("compact_bytes_" + layout + ".json");
    const ls::test::CliResult r =
        ls::test::run_linespace("bench " + scene + " --backends reference --frames 1 --size 16x16 --line-space all --layout " +
                                layout + " --json " + json.string());
    INFO(r.err);
    REQUIRE(r.status == 0);
    const nlohmann::json j = nlohmann::json::parse(ls::test::read_text_file(json));
    for (const nlohmann::json& run : j["runs"])
      if (run["structure"] == "linespace") {
        REQUIRE(run["layout"] == layout);
        return run["bytes_total"].get<uint64_t>();
      }
    FAIL("no line space row in " << json);
    return uint64_t{0};
  };
  const uint64_t thesis = bytes_of("thesis"), compact = bytes_of("compact");
  INFO("thesis layout " << thesis << " bytes, compact " << compact);
  CHECK(compact * 4 <= thesis);
  CHECK(compact > 0);
}
