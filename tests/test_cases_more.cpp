// Regression tests of the INMESH report's Examples 2 and 3 under cases/: each case runs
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

#include "case_harness.hpp"
#include "commands.hpp"
#include "segwave/grid/deck.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/grid/plot3d.hpp"
#include "segwave/grid/spec.hpp"

namespace {

namespace fs = std::filesystem;
using segwave::grid::Plot3dBlock;

using namespace case_harness;

double y_at(const Plot3dBlock& b, int i, int j) { return b.y[static_cast<std::size_t>(j * b.ni + i)]; }
double x_at(const Plot3dBlock& b, int i, int j) { return b.x[static_cast<std::size_t>(j * b.ni + i)]; }

// ---- Example 2: C-grid about a foil with a slot in its upper surface ------------------

TEST(SlottedFoil, ControlAttractsTheLinesIntoTheSlot) {
  const std::string deck = case_file("slotted_foil/slotted_foil.inp").string();
  const CaseRun with = run_grid({"grid", deck}, fresh_dir("more_slotted_control"));
  const CaseRun without = run_grid({"grid", deck, "--no-control"}, fresh_dir("more_slotted_no_control"));
  // README: control: 34 iterations, min J 9.165e-6, max skew 79.46 deg, max growth 24.36;
  // no control: 29 iterations, min J 1.248e-5, max skew 88.85 deg, max growth 83.11 (+-1 %).
  expect_case(with, 9.165e-6, 79.46, 24.36, 0.01);
  expect_case(without, 1.248e-5, 88.85, 83.11, 0.01);
  EXPECT_LE(with.quality["iterations"].get<int>(), 34);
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

// ---- Example 3: multibody grid about a tri-element foil -------------------------------

namespace {

/// The middle body point of the TE ring segment of an element (chord c, LE (x0, y0),
/// deflection d degrees TE down, TE half thickness hte): the middle of its round TE cap.
std::pair<double, double> te_cap_middle(double c, double x0, double y0, double d, double hte) {
  const double r = c * (1.0 + hte), a = d * std::acos(-1.0) / 180.0;
  return {x0 + r * std::cos(a), y0 - r * std::sin(a)};
}

}  // namespace

TEST(TriElement, MultibodyGridWithRoundTrailingEdges) {
  const fs::path deck = case_file("tri_element/tri_element.inp");
  // Topology: 3 O-rings of 4 segments in a 5 x 5 block layout with 3 holes (22 blocks):
  // 34 segments, a five-sided junction at each of the 12 ring corners.
  const auto spec = segwave::grid::read_deck(deck).spec;
  ASSERT_EQ(spec.n_segments(), 34);
  const auto linking = segwave::grid::Linking::build(spec);
  ASSERT_EQ(linking.junction_polygons().size(), 12u);
  for (const auto& poly : linking.junction_polygons()) EXPECT_EQ(poly.size(), 5u);
  EXPECT_EQ(linking.ghosts().size(), 60u);

  const CaseRun r = run_grid({"grid", deck.string()}, fresh_dir("more_tri_element"));
  // README: 1664 cells, 28 iterations, min J 3.293e-5 (lower flap LE), max skew 79.68 deg,
  // max growth 5.592 (+-1 %).
  expect_case(r, 3.293e-5, 79.68, 5.592, 0.01);
  EXPECT_LE(r.quality["iterations"].get<int>(), 28);
  EXPECT_EQ(r.quality["irregular_junctions"].get<int>(), 12);
  EXPECT_EQ(r.quality["overall"]["cells"].get<int>(), 1664);
  // The three TE ring segments (3: main, 7: lower flap, 11: shroud) wrap round trailing
  // edges without folding: README min J 5.280e-5, 1.019e-4, 3.993e-5 (+-1 %).
  const auto& segs = r.quality["segments"];
  const std::vector<std::pair<int, double>> te_min_j{{3, 5.280e-5}, {7, 1.019e-4}, {11, 3.993e-5}};
  for (const auto& [s, j] : te_min_j)
    EXPECT_NEAR(segs[static_cast<std::size_t>(s - 1)]["min_jacobian"].get<double>(), j, 0.01 * j) << "segment " << s;
  // The main element's ring stays near-orthogonal (README: segments 1-4 within 44.2 deg).
  for (int s = 0; s < 4; ++s) EXPECT_LT(segs[static_cast<std::size_t>(s)]["max_skew_deg"].get<double>(), 44.3);
  // The middle body point of each TE segment (South side, point (H - 1) / 2 = 4) is the
  // middle of the element's round TE cap: main (1.015, 0).
  ASSERT_EQ(r.blocks.size(), 34u);
  const std::vector<std::pair<int, std::pair<double, double>>> caps{
      {3, te_cap_middle(1.0, 0.0, 0.0, 0.0, 0.015)},
      {7, te_cap_middle(0.5, 1.15, -0.20, 20.0, 0.03)},
      {11, te_cap_middle(0.4, 1.15, 0.20, 10.0, 0.03)}};
  for (const auto& [s, p] : caps) {
    const Plot3dBlock& b = r.blocks[static_cast<std::size_t>(s - 1)];
    ASSERT_EQ(b.ni, 9);
    EXPECT_NEAR(x_at(b, 4, 0), p.first, 1e-9) << "segment " << s;
    EXPECT_NEAR(y_at(b, 4, 0), p.second, 1e-9) << "segment " << s;
  }
  EXPECT_NEAR(x_at(r.blocks[2], 4, 0), 1.015, 1e-9);
}
