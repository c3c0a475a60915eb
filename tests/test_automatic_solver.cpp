// The default grid solver (`--solver auto`: Newton-Krylov, Picard-LU from the starting grid
// where Newton stalls) against the Picard-LU reference (`--solver fast`), through the
// `segwave grid` command: the bump channel of the benchmark and the 8-segment ring of Mesh 1
// (Laplace, Newton converges), and the C-grid foil with boundary-spacing control (Newton
// stalls, the fall back converges). test_elliptic compares Newton with Picard-LU on a
// spacing-controlled grid where Newton converges.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "case_harness.hpp"
#include "segwave/grid/plot3d.hpp"

namespace {

using namespace case_harness;
using segwave::grid::Plot3dBlock;

double largest_coordinate_difference(const std::vector<Plot3dBlock>& a, const std::vector<Plot3dBlock>& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0.0;
  for (std::size_t s = 0; s < std::min(a.size(), b.size()); ++s) {
    EXPECT_EQ(a[s].x.size(), b[s].x.size());
    for (std::size_t k = 0; k < std::min(a[s].x.size(), b[s].x.size()); ++k)
      d = std::max({d, std::abs(a[s].x[k] - b[s].x[k]), std::abs(a[s].y[k] - b[s].y[k])});
  }
  return d;
}

// Both runs stop at a max point change below tol. Picard-LU contracts the change by at
// most 0.5 per iteration on these grids (0.4 on the channel, docs/benchmarks.md), so its
// distance to the discrete solution is at most the last change, tol; Newton's, converging
// quadratically, is far below its last change. Hence the grids differ by less than 2 tol.
constexpr double kTolerance = 1e-9;
constexpr double kBound = 2 * kTolerance;

TEST(AutomaticSolver, BumpChannelNewtonMatchesPicardLu) {
  const std::string deck = (fs::path(SEGWAVE_SOURCE_DIR) / "bench" / "data" / "bump_channel.toml").string();
  const CaseRun automatic = run_grid({"grid", deck, "--tolerance", "1e-9"}, fresh_dir("auto_bump"));
  const CaseRun picard = run_grid({"grid", deck, "--tolerance", "1e-9", "--solver", "fast"}, fresh_dir("fast_bump"));
  ASSERT_EQ(automatic.status, 0) << automatic.out << automatic.err;
  ASSERT_EQ(picard.status, 0) << picard.out << picard.err;
  EXPECT_EQ(automatic.quality["solver"], "auto");
  EXPECT_EQ(automatic.quality["solver_used"], "newton");  // no fall back on the smooth channel
  EXPECT_EQ(automatic.quality["discarded_newton_iterations"].get<int>(), 0);
  EXPECT_TRUE(automatic.quality["converged"].get<bool>());
  EXPECT_EQ(picard.quality["solver_used"], "fast");
  EXPECT_LT(automatic.quality["final_max_change"].get<double>(), kTolerance);
  EXPECT_LT(picard.quality["final_max_change"].get<double>(), kTolerance);
  EXPECT_LT(largest_coordinate_difference(automatic.blocks, picard.blocks), kBound);
}

TEST(AutomaticSolver, CGridFoilWithSpacingControlFallsBackToPicardLu) {
  const std::string deck = case_file("c_grid_foil/c_grid_foil.inp").string();
  const CaseRun automatic = run_grid({"grid", deck}, fresh_dir("auto_c_grid"));
  const CaseRun picard = run_grid({"grid", deck, "--solver", "fast"}, fresh_dir("fast_c_grid"));
  ASSERT_EQ(automatic.status, 0) << automatic.out << automatic.err;
  ASSERT_EQ(picard.status, 0) << picard.out << picard.err;
  // Newton-Krylov stalls near a max change of 1e-4 on this grid: the stall test ends it.
  EXPECT_EQ(automatic.quality["solver_used"], "fast");
  EXPECT_GT(automatic.quality["discarded_newton_iterations"].get<int>(), 0);
  EXPECT_NE(automatic.out.find("Picard-LU from the starting grid"), std::string::npos);
  EXPECT_TRUE(automatic.quality["converged"].get<bool>());
  // Picard-LU from the same starting grid: the same iterations, the same grid.
  EXPECT_EQ(automatic.quality["iterations"], picard.quality["iterations"]);
  EXPECT_LT(largest_coordinate_difference(automatic.blocks, picard.blocks), kBound);
}

TEST(AutomaticSolver, EightSegmentRingNewtonMatchesPicardLu) {
  // Mesh 1 of the INMESH report's Appendix A (8 linked segments about a body): Newton-Krylov
  // converges.
  const std::string deck = case_file("mesh1/mesh1.inp").string();
  const CaseRun automatic = run_grid({"grid", deck}, fresh_dir("auto_mesh1"));
  const CaseRun picard = run_grid({"grid", deck, "--solver", "fast"}, fresh_dir("fast_mesh1"));
  ASSERT_EQ(automatic.status, 0) << automatic.out << automatic.err;
  ASSERT_EQ(picard.status, 0) << picard.out << picard.err;
  EXPECT_EQ(automatic.quality["solver_used"], "newton");
  EXPECT_LT(largest_coordinate_difference(automatic.blocks, picard.blocks), kBound);
}

}  // namespace
