// The free-surface integration with the real Dirichlet-to-Neumann step: grid regenerated
// at every Runge-Kutta stage, conservative Laplace solved with phi = phi_s on the surface.
// A standing wave in a closed tank: period against omega^2 = g k tanh(k D) under
// refinement, and energy over the run.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "grid_fixtures.hpp"
#include "segwave/coupling/flow_surface.hpp"

using namespace segwave;
using namespace segwave::coupling;

namespace {

constexpr double g = 9.81, L = 2.0, D = 0.5;

struct TankRun {
  double period_error = 0.0;  // relative to linear theory
  double energy_drift = 0.0;  // relative, over the run
  long stages = 0;
};

// Two segments side by side (a matched side in the middle of the tank); ni x nj points.
TankRun tank(int ni, int nj, int periods, int steps_per_period) {
  auto f = [&](int I, int J) {
    return grid::Point{L * I / (ni - 1.0), -D + D * J / (nj - 1.0)};
  };
  const int a = ni / 2;
  auto spec = test::partition(ni, nj, f, {{0, a + 1, 0, nj - 1, 0}, {a, ni - 1, 0, nj - 1, 0}}).spec;
  FlowSurfaceOptions o;
  o.surface = {{0, grid::Side::North}, {1, grid::Side::North}};
  o.generation.tolerance = 1e-11;
  FlowSurfaceSolver solver(spec, o);
  const double k = 2 * std::numbers::pi / L, omega = std::sqrt(g * k * std::tanh(k * D));
  const double T = 2 * std::numbers::pi / omega;
  FreeSurfaceState s;
  s.x = solver.stations();
  for (double x : s.x) {
    s.eta.push_back(0.002 * std::cos(k * x));
    s.phi_s.push_back(0.0);
  }
  FreeSurfaceParameters p;
  p.gravity = g;
  FreeSurfaceIntegrator rk(solver, p);
  const double dt = T / steps_per_period;
  const double e0 = wave_energy(s, solver.solve(s, state_stage(s, 0.0)).w, g);
  std::vector<double> crossings;
  double prev = s.eta[0];
  for (int n = 0; n < periods * steps_per_period + steps_per_period / 4; ++n) {
    rk.step(s, dt);
    if (prev > 0 && s.eta[0] <= 0) crossings.push_back(s.time - dt * s.eta[0] / (s.eta[0] - prev));
    prev = s.eta[0];
  }
  TankRun r;
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  r.period_error = period / T - 1.0;
  r.energy_drift = wave_energy(s, solver.solve(s, state_stage(s, 0.0)).w, g) / e0 - 1.0;
  r.stages = solver.timing().stages;
  return r;
}

}  // namespace

TEST(FlowSurface, StandingWavePeriodConvergesToLinearDispersion) {
  const TankRun coarse = tank(21, 7, 3, 60), fine = tank(41, 13, 3, 60);
  RecordProperty("period_errors", std::to_string(coarse.period_error) + " " + std::to_string(fine.period_error));
  RecordProperty("energy_drift", std::to_string(fine.energy_drift));
  EXPECT_LT(std::abs(fine.period_error), std::abs(coarse.period_error));
  // second order in space: halving the spacing divides the period error by about 4
  EXPECT_NEAR(std::log2(coarse.period_error / fine.period_error), 2.0, 0.4)
      << coarse.period_error << " " << fine.period_error;
  EXPECT_LT(std::abs(fine.period_error), 5e-3);
  EXPECT_LT(std::abs(fine.energy_drift), 1e-2);
}
