// Regression tests of the seed's Examples 2 and 3 under cases/ (issue 4): each case runs
// through the `segwave grid` command in-process; the figures asserted are the ones recorded
// in the case README (tolerances stated there and here).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "segwave/grid/deck.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/grid/plot3d.hpp"
#include "segwave/grid/spec.hpp"

namespace {

namespace fs = std::filesystem;
using segwave::grid::Plot3dBlock;

fs::path case_file(const std::string& rel) { return fs::path(SEGWAVE_SOURCE_DIR) / "cases" / rel; }

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("segwave_test_cases_more_" + name);
  fs::remove_all(d);
  return d;
}

struct CaseRun {
  int status = -1;
  std::string out, err;
  nlohmann::json quality;
  std::vector<Plot3dBlock> blocks;
};

CaseRun run_grid(const std::vector<std::string>& args, const fs::path& out_dir) {
  CaseRun r;
  std::ostringstream out, err;
  std::vector<std::string> a = args;
  a.push_back("--out");
  a.push_back(out_dir.string());
  r.status = segwave::app::run_segwave(a, out, err);
  r.out = out.str();
  r.err = err.str();
  if (r.status == 0) {
    std::ifstream q(out_dir / "quality.json");
    r.quality = nlohmann::json::parse(q);
    r.blocks = segwave::grid::read_plot3d(out_dir / "grid.xyz");
  }
  return r;
}

/// Exit 0, converged, no folded cell, the overall figures within rel_tol of the README.
void expect_case(const CaseRun& r, double min_jacobian, double max_skew_deg, double max_growth, double rel_tol) {
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_TRUE(r.quality["converged"].get<bool>());
  const auto& o = r.quality["overall"];
  EXPECT_EQ(o["folded_cells"].get<int>(), 0);
  EXPECT_NEAR(o["min_jacobian"].get<double>(), min_jacobian, rel_tol * min_jacobian);
  EXPECT_NEAR(o["max_skew_deg"].get<double>(), max_skew_deg, rel_tol * max_skew_deg);
  EXPECT_NEAR(o["max_growth_ratio"].get<double>(), max_growth, rel_tol * max_growth);
}

double y_at(const Plot3dBlock& b, int i, int j) { return b.y[static_cast<std::size_t>(j * b.ni + i)]; }
double x_at(const Plot3dBlock& b, int i, int j) { return b.x[static_cast<std::size_t>(j * b.ni + i)]; }

// ---- Example 2: C-grid about a foil with a slot in its upper surface ------------------

TEST(SlottedFoil, ControlAttractsTheLinesIntoTheSlot) {
  const std::string deck = case_file("slotted_foil/slotted_foil.inp").string();
  const CaseRun with = run_grid({"grid", deck}, fresh_dir("slotted_control"));
  const CaseRun without = run_grid({"grid", deck, "--no-control"}, fresh_dir("slotted_no_control"));
  // README: control: 29 iterations, min J 9.165e-6, max skew 79.46 deg, max growth 24.36;
  // no control: 30 iterations, min J 1.248e-5, max skew 88.85 deg, max growth 83.11 (+-1 %).
  expect_case(with, 9.165e-6, 79.46, 24.36, 0.01);
  expect_case(without, 1.248e-5, 88.85, 83.11, 0.01);
  EXPECT_LE(with.quality["iterations"].get<int>(), 29);
  EXPECT_LE(without.quality["iterations"].get<int>(), 30);
  EXPECT_EQ(with.quality["overall"]["cells"].get<int>(), 1640);
  ASSERT_EQ(with.blocks.size(), 4u);
  const Plot3dBlock& c = with.blocks[1];
  const Plot3dBlock& n = without.blocks[1];
  ASSERT_EQ(c.ni, 61);
  // Segment 2's South side: W1, TE, 20 lower-surface intervals (LE at 21), 14 to the
  // front lip (35), 3 down the wall, 8 along the floor: its middle is point 42.
  const int lip = 35, floor_mid = 42;
  ASSERT_NEAR(x_at(c, lip, 0), 0.55, 1e-12);
  ASSERT_NEAR(x_at(c, floor_mid, 0), 0.625, 1e-12);
  ASSERT_NEAR(y_at(c, floor_mid, 0), y_at(c, lip, 0) - 0.03, 1e-9);  // the floor, 0.03 below the lip
  const double lip_y = y_at(c, lip, 0);  // README: 0.04941
  EXPECT_NEAR(lip_y, 0.04941, 1e-5);
  // README: with control the lines j = 1, 2 cross the slot at y = 0.02790, 0.03828, inside
  // it (below the lip); without control the first line passes at 0.1200, above it.
  EXPECT_NEAR(y_at(c, floor_mid, 1), 0.02790, 0.01 * 0.02790);
  EXPECT_NEAR(y_at(c, floor_mid, 2), 0.03828, 0.01 * 0.03828);
  EXPECT_LT(y_at(c, floor_mid, 2), lip_y);
  EXPECT_NEAR(y_at(n, floor_mid, 1), 0.1200, 0.01 * 0.1200);
  EXPECT_GT(y_at(n, floor_mid, 1), lip_y);
}

}  // namespace
