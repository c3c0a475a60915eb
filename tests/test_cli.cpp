// Input checking and the `segwave grid` command: every problem reported at once,
// naming segment and side; nothing written for invalid input; outputs of a good run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "grid_fixtures.hpp"
#include "grid_input.hpp"
#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/deck.hpp"
#include "segwave/core/error.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/grid/plot3d.hpp"

using namespace segwave;
using namespace segwave::grid;
namespace fs = std::filesystem;

namespace {

Point unit(int I, int J) { return {0.1 * I, 0.1 * J}; }

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(SEGWAVE_BINARY_DIR) / "test_output" / name;
  fs::remove_all(d);
  return d;
}

bool contains(const std::vector<std::string>& v, const std::string& a, const std::string& b) {
  for (const auto& s : v)
    if (s.find(a) != std::string::npos && s.find(b) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(Validation, CollectsEveryTopologyProblemNamingSegmentAndSide) {
  auto spec = test::partition(13, 9, unit, {{0, 6, 0, 8, 0}, {5, 12, 0, 8, 0}}).spec;
  ASSERT_TRUE(validate(spec).empty());
  // 1: segment 2's East data one point short; 2: segment 1's East matched to a side
  // with another number of points, not pointing back; 3: a control side that is matched.
  spec.segments[1].side(Side::East).points.pop_back();
  spec.segments[0].side(Side::East).msid = static_cast<int>(Side::South);
  spec.segments[0].side(Side::North).kseg = 2, spec.segments[0].side(Side::North).ksid = 3;
  const auto problems = validate(spec);
  EXPECT_GE(problems.size(), 4u);
  EXPECT_TRUE(contains(problems, "segment 2, side 1 (East)", "8 data points, but the side has 9"));
  EXPECT_TRUE(contains(problems, "segment 1, side 1 (East)", "9 points, but its match segment 2, side 4 (South) has 8"));
  EXPECT_TRUE(contains(problems, "segment 1, side 1 (East)", "matches must be symmetric"));
  EXPECT_TRUE(contains(problems, "segment 1, side 2 (North)", "control side segment 2, side 3 (West) is not a fixed side"));
  EXPECT_THROW(Linking::build(spec), InputError);
}

TEST(Validation, MirroredMatchIsRejectedWithTheRightMsid) {
  auto spec = test::partition(13, 9, unit, {{0, 6, 0, 8, 0}, {5, 12, 0, 8, 0}}).spec;
  spec.segments[0].side(Side::East).msid = -3;
  spec.segments[1].side(Side::West).msid = -1;
  const auto problems = validate(spec);
  EXPECT_TRUE(contains(problems, "segment 1, side 1 (East)", "use MSID = 3"));
  EXPECT_TRUE(contains(problems, "segment 2, side 3 (West)", "use MSID = 1"));
}

TEST(DeckFormat, FormatAndParseRoundTripGivesTheSameSpec) {
  const auto spec = test::partition(13, 9, unit, {{0, 6, 0, 8, 0}, {5, 12, 0, 8, 2}}).spec;
  const Deck deck = parse_deck(format_deck(spec), "roundtrip.inp");
  ASSERT_EQ(deck.spec.n_segments(), 2);
  EXPECT_FALSE(deck.restart);
  for (int s = 0; s < 2; ++s)
    for (Side side : all_sides) {
      const auto& a = spec.segments[s].side(side);
      const auto& b = deck.spec.segments[s].side(side);
      EXPECT_EQ(std::abs(a.ntyp), b.ntyp);
      EXPECT_EQ(a.msid, b.msid);
      ASSERT_EQ(a.points.size(), b.points.size());
      for (std::size_t k = 0; k < a.points.size(); ++k) EXPECT_EQ(a.points[k].x, b.points[k].x);
    }
}

TEST(DeckFormat, ErrorsNameTheLineAndTheCard) {
  // card (3) of segment 1, side 2 has NTYP 7; the parser stops there, naming line 4.
  const std::string text = "0.001 0.01 100 1.5 0\n1 3 3\n1 1 0 0 0 0\n0 0\n1 0\n2 0\n2 7 0 0 0 0\n";
  try {
    parse_deck(text, "bad.inp");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.inp:7: segment 1, side 2 (North): NTYP = 7"), std::string::npos)
        << e.what();
  }
  try {
    parse_deck("0.001 0.01 100 1.5 0\n1 3 3\n1 1 0 0 0 0\n0 0\n1 zero\n", "bad.inp");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.inp:5: 'zero' is not a number (y of boundary point 2 of 3 of segment 1, side 1 (East))"),
              std::string::npos)
        << e.what();
  }
}

TEST(GridCommand, InvalidInputWritesNothingAndExitsNonZero) {
  const fs::path dir = fresh_dir("invalid");
  fs::create_directories(dir);
  const fs::path input = dir / "bad.toml";
  std::ofstream(input) << "[[segment]]\nil = 5\njl = 5\n[segment.east]\ntype = \"match\"\nsegment = 3\nside = \"west\"\n"
                          "[segment.west]\ntype = \"fixed\"\nline = { from = [0, 0], to = [0, 1] }\n"
                          "[segment.north]\ntype = \"fixed\"\npoints = [[0, 1], [1, 1]]\n"
                          "[segment.south]\ntype = \"wall\"\n";
  const fs::path out_dir = dir / "out";
  std::ostringstream out, err;
  const int rc = app::run_segwave({"grid", input.string(), "--out", out_dir.string()}, out, err);
  EXPECT_EQ(rc, 1);
  EXPECT_FALSE(fs::exists(out_dir)) << "partial output written";
  const std::string e = err.str();
  EXPECT_NE(e.find("bad.toml:15: segment[1].south.type = \"wall\": must be one of \"fixed\", \"match\""),
            std::string::npos)
      << e;
  // the first problem stops the TOML reading of that side only; the rest of the file is still checked
  EXPECT_NE(e.find("bad.toml:"), std::string::npos) << e;
}

TEST(GridCommand, TopologyProblemsAreAllReportedBeforeAnythingIsWritten) {
  const fs::path dir = fresh_dir("topology");
  fs::create_directories(dir);
  const fs::path input = dir / "bad.toml";
  std::ofstream(input)
      << "[[segment]]\nil = 5\njl = 4\n"
         "[segment.east]\ntype = \"match\"\nsegment = 2\nside = \"west\"\n"
         "[segment.west]\ntype = \"fixed\"\ninit = true\nline = { from = [0, 0], to = [0, 1] }\n"
         "[segment.north]\ntype = \"fixed\"\nline = { from = [0, 1], to = [1, 1] }\n"
         "[segment.south]\ntype = \"fixed\"\nline = { from = [0, 0], to = [1, 0] }\n"
         "[[segment]]\nil = 5\njl = 6\n"
         "[segment.west]\ntype = \"match\"\nsegment = 1\nside = \"north\"\n"
         "[segment.east]\ntype = \"fixed\"\ninit = true\nline = { from = [2, 0], to = [2, 1] }\n"
         "[segment.north]\ntype = \"fixed\"\nline = { from = [1, 1], to = [2, 1] }\n"
         "[segment.south]\ntype = \"fixed\"\nline = { from = [1, 0], to = [2, 0] }\n";
  const fs::path out_dir = dir / "out";
  std::ostringstream out, err;
  EXPECT_EQ(app::run_segwave({"grid", input.string(), "--out", out_dir.string()}, out, err), 1);
  EXPECT_FALSE(fs::exists(out_dir));
  const std::string e = err.str();
  EXPECT_NE(e.find("segment 1, side 1 (East): 4 points, but its match segment 2, side 3 (West) has 6"), std::string::npos) << e;
  EXPECT_NE(e.find("segment 2, side 3 (West): matched to segment 1, side 2 (North)"), std::string::npos) << e;
}

TEST(GridCommand, WritesPlot3dVtkQualityAndRestart) {
  const fs::path out_dir = fresh_dir("quarter_annulus");
  const std::string input = std::string(SEGWAVE_SOURCE_DIR) + "/cases/quarter_annulus/quarter_annulus.toml";
  std::ostringstream out, err;
  ASSERT_EQ(app::run_segwave({"grid", input, "--out", out_dir.string()}, out, err), 0) << err.str();
  for (const char* f : {"grid.xyz", "grid.vtm", "grid_1.vts", "grid_2.vts", "quality.json", "restart.sgw"})
    EXPECT_TRUE(fs::exists(out_dir / f)) << f;
  std::ifstream qf(out_dir / "quality.json");
  const auto q = nlohmann::json::parse(qf);
  EXPECT_TRUE(q["converged"].get<bool>());
  EXPECT_EQ(q["overall"]["folded_cells"].get<int>(), 0);
  EXPECT_GT(q["overall"]["min_jacobian"].get<double>(), 0.0);
  EXPECT_EQ(q["segments"].size(), 2u);
  // The Plot3D file reads back with the segments' sizes, fixed points exactly as given.
  const auto blocks = read_plot3d(out_dir / "grid.xyz");
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0].ni, 13);
  EXPECT_EQ(blocks[1].ni, 8);
  EXPECT_DOUBLE_EQ(blocks[0].x[0], 1.0);
  // Restart without modifications: already converged, one iteration.
  const fs::path again = fresh_dir("quarter_annulus_restart");
  std::ostringstream out2, err2;
  ASSERT_EQ(app::run_segwave({"grid", "--restart", (out_dir / "restart.sgw").string(), "--out", again.string()}, out2,
                             err2),
            0)
      << err2.str();
  std::ifstream qf2(again / "quality.json");
  EXPECT_EQ(nlohmann::json::parse(qf2)["iterations"].get<int>(), 1);
}

TEST(GridCommand, HelpOnTheSubcommandExitsZero) {
  std::ostringstream out, err;
  EXPECT_EQ(app::run_segwave({"grid", "--help"}, out, err), 0);
  EXPECT_NE(out.str().find("--solver"), std::string::npos);
}

TEST(Validation, ASegmentWithMirroredBoundaryDataIsReported) {
  // Two unconnected unit squares; the second is given as its mirror image in x, so its
  // grid would run clockwise while the first runs counter-clockwise.
  GridSpec spec;
  for (int s = 0; s < 2; ++s) {
    auto one = test::partition(5, 5, unit, {{0, 4, 0, 4, 0}}).spec.segments[0];
    one.number = s + 1;
    if (s == 1)
      for (Side side : all_sides)
        for (Point& p : one.side(side).points) p.x = 2.0 - p.x;
    spec.segments.push_back(one);
  }
  const Linking L = Linking::build(spec);
  const auto problems = orientation_problems(spec, L, initial_coordinates(spec, L));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("segment 2: its boundary data make it clockwise"), std::string::npos) << problems[0];
}
