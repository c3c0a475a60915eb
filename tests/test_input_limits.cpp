// Sizes and input files: grids too large for an int index or for the memory are rejected by
// validation before anything is allocated, naming the sizes and the memory; numbers that do
// not fit an integer and files that are not regular files get messages that say so.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "segwave/core/error.hpp"
#include "segwave/core/input_file.hpp"
#include "segwave/core/memory.hpp"
#include "segwave/grid/deck.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/grid/plot3d.hpp"
#include "segwave/grid/restart.hpp"
#include "segwave/grid/spec.hpp"

using namespace segwave;
using namespace segwave::grid;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(SEGWAVE_BINARY_DIR) / "test_output" / ("limits_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// One segment il x jl whose sides are matched to each other (a torus): valid topology
// without any boundary data, so that only the size can be wrong.
GridSpec torus(int il, int jl) {
  GridSpec spec;
  spec.source = "torus.inp";
  SegmentSpec seg;
  seg.number = 1;
  seg.il = il;
  seg.jl = jl;
  seg.line = 2;
  seg.side(Side::East) = {0, 1, 3, 0, 0, {}, 3};
  seg.side(Side::North) = {0, 1, 4, 0, 0, {}, 4};
  seg.side(Side::West) = {0, 1, 1, 0, 0, {}, 5};
  seg.side(Side::South) = {0, 1, 2, 0, 0, {}, 6};
  spec.segments.push_back(seg);
  return spec;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

void expect_contains(const std::string& text, const std::vector<std::string>& fragments) {
  for (const auto& f : fragments) EXPECT_NE(text.find(f), std::string::npos) << text << "\n  lacks: " << f;
}

const std::int64_t gib = std::int64_t{1} << 30;

}  // namespace

TEST(SizeLimits, ASegmentBeyondTheIndexLimitIsRejectedBeforeTheLinking) {
  const GridSpec big = torus(100000, 100000);  // 1e10 points: il * jl overflows an int
  const auto problems = validate(big, 64 * gib, "test");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0],
            "torus.inp:2: segment 1: IL = 100000, JL = 100000: 10000000000 points, more than the 67108864 a segment "
            "may have");
  expect_contains(message_of([&] { Linking::build(big); }), {"10000000000 points"});
  // The torus itself is a valid grid at a small size.
  EXPECT_TRUE(validate(torus(5, 7), 64 * gib, "test").empty());
  EXPECT_NO_THROW(Linking::build(torus(5, 7)));
}

TEST(SizeLimits, TheTotalOfAllSegmentsIsLimitedToo) {
  GridSpec spec = torus(6000, 6000);  // 3.6e7 points each, 7.2e7 together
  GridSpec second = torus(6000, 6000);
  second.segments[0].number = 2;
  for (Side s : all_sides) second.segments[0].side(s).mseg = 2;
  spec.segments.push_back(second.segments[0]);
  const auto problems = validate(spec, 1024 * gib, "test");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], "torus.inp: the grid has 72000000 points in its 2 segments, more than the 67108864 a grid may have");
}

TEST(SizeLimits, TheMemoryEstimateIsCheckedAgainstTheLimitAndNamed) {
  // 500 x 500 = 250000 points: 16 MiB + 128 n log2 n = 563 MiB by the estimate.
  const auto problems = validate(torus(500, 500), gib / 4, "SEGWAVE_MEMORY_LIMIT");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0],
            "torus.inp:2: segment 1: IL = 500, JL = 500: generating it needs about 563 MiB (estimate for 250000 "
            "points), more than the 256 MiB available (SEGWAVE_MEMORY_LIMIT)");
  EXPECT_TRUE(validate(torus(500, 500), gib, "test").empty());
  // The estimate is above every measured peak (1.7-2.0 kB per point, docs/reliability.md)
  // and grows faster than the points.
  for (std::int64_t n : {10000, 160000, 1000000}) EXPECT_GT(grid_memory_estimate(n), 2000 * n) << n;
  EXPECT_GT(grid_memory_estimate(4000000) / 4000000, grid_memory_estimate(1000000) / 1000000);
}

TEST(SizeLimits, MemoryLimitFromTheEnvironmentOrTheMachine) {
  ::setenv("SEGWAVE_MEMORY_LIMIT", "1.5G", 1);
  EXPECT_EQ(memory_limit().bytes, 3 * gib / 2);
  EXPECT_EQ(memory_limit().source, "SEGWAVE_MEMORY_LIMIT");
  ::setenv("SEGWAVE_MEMORY_LIMIT", "512MiB", 1);
  EXPECT_EQ(memory_limit().bytes, 512 << 20);
  ::setenv("SEGWAVE_MEMORY_LIMIT", "lots", 1);
  expect_contains(message_of([] { memory_limit(); }), {"SEGWAVE_MEMORY_LIMIT = 'lots' is not a size"});
  ::setenv("SEGWAVE_MEMORY_LIMIT", "-1G", 1);
  expect_contains(message_of([] { memory_limit(); }), {"'-1G' is not a size"});
  ::unsetenv("SEGWAVE_MEMORY_LIMIT");
  EXPECT_GT(memory_limit().bytes, 0);
  EXPECT_EQ(bytes_text(1536), "1.5 KiB");
  EXPECT_EQ(bytes_text(100), "100 B");
}

TEST(DeckNumbers, IntegersThatDoNotFitAndSizesSaySo) {
  const std::string card1 = "0.001 0.001 100 1.5 0\n";
  // IL = 1e9 is a whole number that fits an int: the size is what is wrong.
  expect_contains(message_of([&] { parse_deck(card1 + "1 1e9 5\n", "d.inp"); }),
                  {"d.inp:2: segment 1: IL = 1000000000, JL = 5: 5000000000 points, more than the 67108864"});
  expect_contains(message_of([&] { parse_deck(card1 + "1 2e9 5\n", "d.inp"); }),
                  {"d.inp:2: segment 1: IL = 2000000000, JL = 5: 10000000000 points"});
  expect_contains(message_of([&] { parse_deck(card1 + "1 3e9 5\n", "d.inp"); }),
                  {"d.inp:2: '3e9' is out of the range of an integer (-2147483648 to 2147483647) for IL of card (2) of "
                   "segment 1"});
  expect_contains(message_of([&] { parse_deck(card1 + "1 -4294967318 5\n", "d.inp"); }),
                  {"'-4294967318' is out of the range of an integer"});
  expect_contains(message_of([&] { parse_deck(card1 + "1 3.5 5\n", "d.inp"); }),
                  {"d.inp:2: '3.5' is not a whole number (IL of card (2) of segment 1)"});
  expect_contains(message_of([&] { parse_deck(card1 + "1 2 5\n", "d.inp"); }),
                  {"d.inp:2: segment 1: IL = 2, JL = 5: each must be 3 or more"});
  expect_contains(message_of([&] { parse_deck("1e400 0.001 100 1.5 0\n", "d.inp"); }),
                  {"d.inp:1: '1e400' is out of the range of a double (E1 of card (1))"});
  expect_contains(message_of([&] { parse_deck(card1 + "1 100000 100000\n", "d.inp"); }),
                  {"IL = 100000, JL = 100000: 10000000000 points"});
}

TEST(InputFiles, DirectoriesAndMissingFilesAreNamedAsSuch) {
  const fs::path dir = fresh_dir("files");
  fs::create_directories(dir / "deck.inp");
  expect_contains(message_of([&] { read_deck(dir / "deck.inp"); }), {"deck.inp: is a directory, not a deck"});
  expect_contains(message_of([&] { read_deck(dir / "none.inp"); }),
                  {"none.inp: cannot read the deck: No such file or directory"});
  expect_contains(message_of([&] { read_restart(dir / "deck.inp"); }), {"is a directory, not a restart file"});
  expect_contains(message_of([&] { read_plot3d(dir / "deck.inp"); }), {"is a directory, not a Plot3D file"});
  expect_contains(message_of([] { read_deck("/dev/null"); }), {"/dev/null: is not a regular file, so not a deck"});
  std::ofstream(dir / "empty.inp").flush();
  expect_contains(message_of([&] { read_deck(dir / "empty.inp"); }), {"empty.inp:1: the deck ends"});
}

TEST(RestartSizes, AHugeStoredGridIsRejectedBeforeItsMeshIsRead) {
  const fs::path dir = fresh_dir("restart");
  std::ofstream(dir / "huge.sgw") << "segwave-restart 1\n0.001 0.001 100 1.5 0\n1 30000 30000\n"
                                  << "1 0 1 3 0 0\n2 0 1 4 0 0\n3 0 1 1 0 0\n4 0 1 2 0 0\nmesh\n30000 30000\n0 0\n";
  expect_contains(message_of([&] { read_restart(dir / "huge.sgw"); }),
                  {"huge.sgw:3: segment 1: IL = 30000, JL = 30000: 900000000 points, more than the 67108864"});
  // A stored grid that is not valid names the restart file.
  std::ofstream(dir / "invalid.sgw") << "segwave-restart 1\n0.001 0.001 100 1.5 0\n1 5 5\n"
                                     << "1 0 1 3 0 0\n2 0 1 4 0 0\n3 0 1 1 0 0\n4 0 1 3 0 0\nmesh\n";
  expect_contains(message_of([&] { read_restart(dir / "invalid.sgw"); }), {"invalid.sgw:7: segment 1, side 4 (South)"});
  std::ofstream(dir / "nan.sgw") << "segwave-restart 1\n0.001 0.001 100 1.5 0\n1 3 3\n"
                                 << "1 0 1 3 0 0\n2 0 1 4 0 0\n3 0 1 1 0 0\n4 0 1 2 0 0\nmesh\n3 3\n0 0\n1 nan\n";
  expect_contains(message_of([&] { read_restart(dir / "nan.sgw"); }),
                  {"nan.sgw: mesh block 1: point 2 is missing or not a finite number"});
}

TEST(Plot3dSizes, BlockDimensionsBeyondTheLimitAreAnErrorNotAnAllocation) {
  const fs::path dir = fresh_dir("plot3d");
  std::ofstream(dir / "big.xyz") << "1\n100000 100000\n0 0 0\n";
  expect_contains(message_of([&] { read_plot3d(dir / "big.xyz"); }),
                  {"big.xyz: block 1 is 100000 x 100000; the blocks have more than the 67108864 points"});
  std::ofstream(dir / "short.xyz") << "1\n2 2\n0 1 0 1\n0 0\n";
  expect_contains(message_of([&] { read_plot3d(dir / "short.xyz"); }), {"block 1: value 3 of y is missing"});
}
