// Regression tests of the INMESH report's example meshes under cases/: each case runs
// through the `segwave grid` command in-process; the quality figures it asserts are the
// ones recorded in the case README (tolerances stated there and here).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "case_harness.hpp"
#include "commands.hpp"
#include "segwave/grid/deck.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/grid/plot3d.hpp"
#include "segwave/grid/spec.hpp"

namespace {

namespace fs = std::filesystem;
using segwave::grid::Plot3dBlock;
using segwave::grid::Side;

using namespace case_harness;

/// Point k along a side of a block, in normal order.
std::pair<double, double> side_point(const Plot3dBlock& b, Side side, int k) {
  int i = 0, j = 0;
  switch (side) {
    case Side::East: i = b.ni - 1; j = k; break;
    case Side::North: i = k; j = b.nj - 1; break;
    case Side::West: i = 0; j = k; break;
    case Side::South: i = k; j = 0; break;
  }
  const auto at = static_cast<std::size_t>(j * b.ni + i);
  return {b.x[at], b.y[at]};
}

double max_displacement(const std::vector<Plot3dBlock>& a, const std::vector<Plot3dBlock>& b) {
  double m = 0.0;
  for (std::size_t s = 0; s < a.size(); ++s)
    for (std::size_t k = 0; k < a[s].x.size(); ++k)
      m = std::max(m, std::hypot(a[s].x[k] - b[s].x[k], a[s].y[k] - b[s].y[k]));
  return m;
}

// ---- Mesh 1 / Mesh 2 (INMESH report, Appendix A, rebuilt) -------------------------------------

TEST(Mesh1Mesh2, InitialRunThenRestartWithControlModifications) {
  const fs::path d1 = fresh_dir("mesh1"), d2 = fresh_dir("mesh2");
  const CaseRun m1 = run_grid({"grid", case_file("mesh1/mesh1.inp").string()}, d1);
  // README: min J 1.2532e-3, max skew 58.40 deg, max growth 2.364 (+-1 %); converges within 23 iterations.
  expect_case(m1, 1.2532e-3, 58.40, 2.364, 0.01);
  EXPECT_LE(m1.quality["iterations"].get<int>(), 23);  // 23 with the Anderson-accelerated solver
  ASSERT_EQ(m1.blocks.size(), 8u);

  const CaseRun m2 = run_grid({"grid", "--restart", (d1 / "restart.sgw").string(),
                           case_file("mesh1/mesh2_mods.inp").string()},
                          d2);
  // README: min J 1.2543e-3, max skew 48.27 deg, max growth 2.415, 26 iterations.
  expect_case(m2, 1.2543e-3, 48.27, 2.415, 0.01);
  EXPECT_NE(m2.out.find("16 control modification card(s)"), std::string::npos) << m2.out;
  // The control cards change the interior grid (README: max point displacement 0.2238).
  const double moved = max_displacement(m1.blocks, m2.blocks);
  EXPECT_NEAR(moved, 0.2238, 0.005);
  // ... but every fixed side is bit-identical to the deck's data in both runs.
  const auto deck = segwave::grid::read_deck(case_file("mesh1/mesh1.inp"));
  int n_fixed = 0;
  for (const auto& seg : deck.spec.segments)
    for (Side side : segwave::grid::all_sides) {
      const auto& sd = seg.side(side);
      if (!sd.fixed()) continue;
      for (int k = 0; k < static_cast<int>(sd.points.size()); ++k) {
        const auto& blk1 = m1.blocks[static_cast<std::size_t>(seg.number - 1)];
        const auto& blk2 = m2.blocks[static_cast<std::size_t>(seg.number - 1)];
        const auto p1 = side_point(blk1, side, k), p2 = side_point(blk2, side, k);
        ASSERT_EQ(p1.first, sd.points[static_cast<std::size_t>(k)].x);
        ASSERT_EQ(p1.second, sd.points[static_cast<std::size_t>(k)].y);
        ASSERT_EQ(p2.first, p1.first);
        ASSERT_EQ(p2.second, p1.second);
        ++n_fixed;
      }
    }
  EXPECT_EQ(n_fixed, 8 * 2 * 10);
  // The restart file of Mesh 2 carries the modified controls.
  std::ifstream rs(d2 / "restart.sgw");
  std::stringstream text;
  text << rs.rdbuf();
  EXPECT_NE(text.str().find("\n4 1 0 0 1 4\n"), std::string::npos);
}

// ---- Example 1: 4-segment C-grid, with and without boundary-spacing control -----------

/// First-cell height normal to the foil at point k of segment 2's South side (the foil):
/// |t x (p(k,1) - p(k,0))| / |t| with t the central-difference surface tangent.
double first_cell_height(const Plot3dBlock& b, int k) {
  const auto at = [&](int i, int j) { return static_cast<std::size_t>(j * b.ni + i); };
  const double tx = b.x[at(k + 1, 0)] - b.x[at(k - 1, 0)], ty = b.y[at(k + 1, 0)] - b.y[at(k - 1, 0)];
  const double dx = b.x[at(k, 1)] - b.x[at(k, 0)], dy = b.y[at(k, 1)] - b.y[at(k, 0)];
  return std::abs(tx * dy - ty * dx) / std::hypot(tx, ty);
}

TEST(CGridFoil, SpacingControlKeepsTheNearBodySpacing) {
  const std::string deck = case_file("c_grid_foil/c_grid_foil.inp").string();
  const CaseRun with = run_grid({"grid", deck}, fresh_dir("c_grid_control"));
  const CaseRun without = run_grid({"grid", deck, "--no-control"}, fresh_dir("c_grid_no_control"));
  // README: control: 33 iterations, min J 8.782e-6, max skew 79.86 deg, max growth 23.05;
  // no control: 36 iterations, min J 2.847e-5, max skew 87.43 deg, max growth 72.20 (+-1 %).
  expect_case(with, 8.782e-6, 79.86, 23.05, 0.01);
  expect_case(without, 2.847e-5, 87.43, 72.20, 0.01);
  ASSERT_EQ(with.blocks.size(), 4u);
  const Plot3dBlock& c = with.blocks[1];
  const Plot3dBlock& n = without.blocks[1];
  ASSERT_EQ(c.ni, 43);
  // Points 11 and 31 (0-based) of segment 2's South side are the lower and upper
  // surface at mid-chord, x = 0.5.
  EXPECT_NEAR(c.x[11], 0.5, 1e-12);
  EXPECT_NEAR(c.x[31], 0.5, 1e-12);
  const double hc = first_cell_height(c, 11), hn = first_cell_height(n, 11);
  // README: 0.005424 with control, 0.07734 without (+-2 %): control holds the lines at
  // the body, Laplace generation spreads them out (INMESH report, Figures 1 and 2).
  EXPECT_NEAR(hc, 0.005424, 0.02 * 0.005424);
  EXPECT_NEAR(hn, 0.07734, 0.02 * 0.07734);
  EXPECT_GT(hn / hc, 10.0);
  // The deck is symmetric about the chord line: so is the grid.
  EXPECT_NEAR(first_cell_height(c, 31), hc, 1e-9);
  EXPECT_NEAR(first_cell_height(n, 31), hn, 1e-9);
}

// ---- Example 4: foil in a rectangular region, five-sided cells ------------------------

TEST(FoilInRectangle, ConvergesWithFourPentagonJunctions) {
  const fs::path deck = case_file("foil_in_rectangle/foil_in_rectangle.inp");
  // The topology: 12 segments, four junctions of five segment corners -> pentagon cells.
  const auto spec = segwave::grid::read_deck(deck).spec;
  ASSERT_EQ(spec.n_segments(), 12);
  const auto linking = segwave::grid::Linking::build(spec);
  ASSERT_EQ(linking.junction_polygons().size(), 4u);
  for (const auto& poly : linking.junction_polygons()) EXPECT_EQ(poly.size(), 5u);
  EXPECT_EQ(linking.ghosts().size(), 20u);

  const CaseRun r = run_grid({"grid", deck.string()}, fresh_dir("foil_in_rectangle"));
  // README: within 24 iterations, 600 cells, min J 6.294e-6 (the cell at the closed trailing
  // edge), max skew 82.76 deg, max growth 5.642 (+-1 %).
  expect_case(r, 6.294e-6, 82.76, 5.642, 0.01);
  EXPECT_LE(r.quality["iterations"].get<int>(), 24);  // 24 with the Anderson-accelerated solver
  EXPECT_EQ(r.quality["irregular_junctions"].get<int>(), 4);
  EXPECT_EQ(r.quality["overall"]["cells"].get<int>(), 600);
  // The ring segments (1-4) wrap the foil with near-orthogonal cells away from the TE:
  // segment 2 (upper surface) max skew 17.75 deg (README).
  EXPECT_NEAR(r.quality["segments"][1]["max_skew_deg"].get<double>(), 17.75, 0.2);
}

}  // namespace
