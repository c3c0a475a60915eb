// Regenerating the INMESH report's Example-4 grid (foil in a rectangle) as its upper side moves:
// the topology of the free-surface hydrofoil case.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "segwave/coupling/moving_grid.hpp"
#include "segwave/grid/deck.hpp"
#include "segwave/core/error.hpp"

using namespace segwave;
using namespace segwave::coupling;

namespace {
grid::GridSpec example4() {
  return grid::read_deck(std::string(SEGWAVE_SOURCE_DIR) + "/cases/foil_in_rectangle/foil_in_rectangle.inp").spec;
}
const std::vector<grid::SideRef> top{{10, grid::Side::North}, {9, grid::Side::North}, {8, grid::Side::North}};
}  // namespace

TEST(MovingGrid, SurfaceMovesAndTheGridFollowsWithoutFolds) {
  grid::GenerationOptions o;
  o.tolerance = 1e-10;
  MovingGrid mg(example4(), top, o);
  const auto& x = mg.stations();
  ASSERT_GE(x.size(), 20u);
  EXPECT_DOUBLE_EQ(x.front(), -1.0);
  EXPECT_DOUBLE_EQ(x.back(), 2.0);
  const grid::Coordinates still = mg.coordinates();
  std::vector<double> eta(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) eta[k] = 1.0 + 0.1 * std::sin(2 * std::numbers::pi * x[k] / 1.5);
  const auto r = mg.regenerate(eta);
  EXPECT_TRUE(r.converged);
  for (std::size_t k = 0; k < x.size(); ++k) {
    EXPECT_EQ(mg.coordinates().x[mg.station_points()[k]], x[k]);  // stations keep their x exactly
    EXPECT_EQ(mg.coordinates().y[mg.station_points()[k]], eta[k]);
  }
  // Moving back to the still level recovers the first grid (same discrete equations).
  const auto back = mg.regenerate(mg.still_level());
  EXPECT_TRUE(back.converged);
  double d = 0;
  for (std::size_t g = 0; g < still.x.size(); ++g)
    d = std::max(d, std::hypot(mg.coordinates().x[g] - still.x[g], mg.coordinates().y[g] - still.y[g]));
  EXPECT_LT(d, 1e-8);
}

TEST(MovingGrid, ASmallMoveReusesTheFactorisation) {
  grid::GenerationOptions o;
  o.tolerance = 1e-9;
  MovingGrid mg(example4(), top, o);
  std::vector<double> eta = mg.still_level();
  for (double& e : eta) e += 1e-3;
  const auto r = mg.regenerate(eta);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.n_factorisations, 0);
  EXPECT_LE(r.iterations, 15);  // measured 14 (chord steps with the kept factorisation); the cold start takes 24
}

// A wave growing and travelling over 40 regenerations: the chord iteration keeps its
// factorisation, and every grid is the converged grid: a fresh generator (factorising at
// its first step) from the same start lands on it to a few tolerances.
TEST(MovingGrid, ATravellingWaveKeepsTheFactorisationAndConverges) {
  grid::GenerationOptions o;
  o.tolerance = 1e-9;
  MovingGrid mg(example4(), top, o);
  const auto& x = mg.stations();
  int factorisations = 0, iterations = 0;
  for (int stage = 1; stage <= 40; ++stage) {
    std::vector<double> eta(x.size());
    for (std::size_t k = 0; k < x.size(); ++k)
      eta[k] = 1.0 + 0.004 * stage * std::sin(2 * std::numbers::pi * (x[k] - 0.05 * stage) / 1.5);
    const auto r = mg.regenerate(eta);
    ASSERT_TRUE(r.converged) << "stage " << stage;
    factorisations += r.n_factorisations;
    iterations += r.iterations;
    if (stage % 10 != 0) continue;
    MovingGrid fresh(example4(), top, o);
    fresh.regenerate(eta);
    double d = 0;
    for (std::size_t g = 0; g < fresh.coordinates().x.size(); ++g)
      d = std::max(d, std::hypot(mg.coordinates().x[g] - fresh.coordinates().x[g],
                                 mg.coordinates().y[g] - fresh.coordinates().y[g]));
    EXPECT_LT(d, 5e-9) << "stage " << stage;
  }
  // Measured: no renewal in 40 regenerations (461 chord steps): the chord never stalls
  // here; a generator without a kept factorisation makes 40.
  EXPECT_LE(factorisations, 4);
  EXPECT_LE(iterations, 470);
}

TEST(MovingGrid, AFoldingSurfaceStopsAndKeepsTheLastGoodGrid) {
  grid::GenerationOptions o;
  MovingGrid mg(example4(), top, o);
  const grid::Coordinates before = mg.coordinates();
  std::vector<double> eta = mg.still_level();
  for (std::size_t k = 0; k < eta.size(); ++k) eta[k] = -1.5;  // below the floor: the grid must fold
  EXPECT_THROW(mg.regenerate(eta), segwave::NumericalError);
  EXPECT_EQ(mg.coordinates().y, before.y);
}

TEST(MovingGrid, RejectsAMatchedSideAsSurface) {
  EXPECT_THROW(MovingGrid(example4(), {{0, grid::Side::North}}, {}), segwave::InputError);
}
