// Lifting bodies under a free surface (coupling::FlowSurfaceSolver with a wake cut):
// the circulation after an impulsive start against Wagner's function, and the wake's
// bookkeeping (Kelvin: the jump far downstream stays 0 until the starting vortex arrives).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "segwave/coupling/flow_surface.hpp"
#include "segwave/coupling/free_surface.hpp"
#include "segwave/grid/deck.hpp"

namespace segwave {
namespace {

using coupling::FlowSurfaceOptions;
using coupling::FlowSurfaceSolver;
using coupling::FreeSurfaceState;
using grid::Side;

// tests/data/wagner_deep.inp: cases/translating_hydrofoil/make_deck.py with
//   depth=1.0 y0=-2.5 x0=-2 x1=5 dx=0.04 q=12 p=12 ymid=0.3
// NACA 0012, c = 0.203 m, 5 deg, mid-chord 1 m (4.9 chords) deep, 48 points on the foil.
constexpr double chord = 0.203, U = 0.8;

FlowSurfaceOptions hydrofoil_options() {
  FlowSurfaceOptions o;
  o.surface = {{12, Side::North}, {11, Side::North}, {10, Side::North}};
  o.body.sides = {{3, Side::South}, {4, Side::South}, {0, Side::South}, {1, Side::South}, {2, Side::South}};
  o.body.cut = {{2, Side::East}, {9, Side::South}};
  o.generation.tolerance = 1e-9;
  return o;
}

FlowSurfaceSolver deep_solver() {
  return FlowSurfaceSolver(grid::read_deck(std::string(SEGWAVE_SOURCE_DIR) + "/tests/data/wagner_deep.inp").spec,
                           hydrofoil_options());
}

FreeSurfaceState still(const FlowSurfaceSolver& solver) {
  FreeSurfaceState s;
  s.x = solver.stations();
  s.eta.assign(s.x.size(), 0.0);
  s.phi_s.assign(s.x.size(), 0.0);
  return s;
}

// The stage at s.time of a step that started at step_start, in a stream U (the last stage
// of a one-stage step: the wake carried over U (s.time - step_start)).
coupling::Stage stage_after(const FreeSurfaceState& s, double step_start) {
  coupling::Stage st = coupling::state_stage(s, U);
  st.step_start = step_start;
  st.index = 3;
  st.travel = U * (s.time - step_start);
  return st;
}

// R. T. Jones's approximation of Wagner's function, s = 2 U t / c semichords travelled.
double wagner(double s) { return 1.0 - 0.165 * std::exp(-0.0455 * s) - 0.335 * std::exp(-0.3 * s); }

TEST(LiftingSurface, LiftAfterAnImpulsiveStartFollowsWagner) {
  FlowSurfaceSolver solver = deep_solver();
  ASSERT_TRUE(solver.lifting());
  // The steady circulation on the same grid and surface: one stage lasting 1e6 s carries
  // the shed circulation over the whole cut (a uniform jump) and the pressure Kutta
  // condition tends to the steady one.
  FreeSurfaceState s = still(solver);
  s.time = 1e6;
  const double gamma_steady = solver.solve(s, stage_after(s, 0.0)).circulation;
  // Thin-aerofoil sign: the stream in +x, nose up: clockwise circulation, lift up.
  EXPECT_LT(gamma_steady, 0.0);
  const double cl_kj = -2.0 * gamma_steady / (U * chord);
  std::printf("steady: Gamma %.6f m^2/s, Kutta-Joukowski C_L %.4f\n", gamma_steady, cl_kj);
  EXPECT_NEAR(cl_kj, 0.60, 0.05);  // NACA 0012 at 5 deg, unbounded: 0.603 (docs/flow.md)
  double lift_steady = 0.0;
  {
    // The steady state as the start of a step: the pressure forces (phi_t = 0 at the first
    // sample) against Kutta-Joukowski, and no drag in a steady flow without waves.
    FreeSurfaceState steady = still(solver);
    steady.wake_jump.assign(static_cast<std::size_t>(solver.n_wake_points()),
                            solver.solve(s, stage_after(s, 0.0)).wake_jump[0]);
    steady.time = 0.0;
    const auto f = solver.solve(steady, coupling::state_stage(steady, U));
    const auto forces = coupling::PressureForces().evaluate(steady.time, f);
    ASSERT_TRUE(forces.has_value());
    const double cl = forces->lift / (0.5 * U * U * chord), cd = forces->drag / (0.5 * U * U * chord);
    std::printf("steady: pressure C_L %.4f, C_D %.2e, Gamma %.6f\n", cl, cd, f.circulation);
    EXPECT_NEAR(f.circulation, gamma_steady, 1e-4 * std::abs(gamma_steady));
    EXPECT_NEAR(cl, cl_kj, 0.03 * cl_kj);
    // d'Alembert: 0. The pressure integration over the 48-point polygon leaves 0.0100
    // (measured; the leading-edge suction is under-resolved): the wave resistance of the
    // hydrofoil cases carries this error (docs/validation.md).
    EXPECT_LT(std::abs(cd), 0.012);
    lift_steady = forces->lift;
  }

  // Impulsive start: per step one stage from the step's start to its end (the wake
  // carried, the circulation from the Kutta condition), then the step's end solved as
  // the next step's start, where the forces are evaluated (phi_t by BDF2 from the
  // earlier step starts).
  s = still(solver);
  const int per = 40;                   // steps per chord travelled: 0.05 semichords per step
  const double dt = chord / (per * U);  // (160 changes the ratios below by < 0.01)
  std::vector<double> t_out, lift_ratio, gamma_ratio;
  coupling::PressureForces pressure;
  for (int n = 0; n < 10 * per; ++n) {
    s.time = (n + 1) * dt;
    s.wake_jump = solver.solve(s, stage_after(s, n * dt)).wake_jump;
    const auto f = solver.solve(s, coupling::state_stage(s, U));
    const auto forces = pressure.evaluate(s.time, f);
    ASSERT_TRUE(forces.has_value());
    // Kelvin: nothing has reached the downstream end yet (the start is 0.1 m from the
    // trailing edge at most 2 m in 400 steps; the cut is 4.9 m long; the interpolation
    // smears the front, so not exactly 0)
    ASSERT_LT(std::abs(f.wake_jump.back()), 1e-12 * std::abs(gamma_steady));
    t_out.push_back(s.time);
    lift_ratio.push_back(forces->lift / lift_steady);
    gamma_ratio.push_back(f.circulation / gamma_steady);
  }
  // Wagner's function is the circulatory LIFT after the start (the bound circulation
  // itself starts from 0: the starting vortex sits at the trailing edge). Measured
  // (converged in time: 160 steps per chord change these by < 0.006): the lift leads
  // Wagner early (0.69 against 0.53 at s = 0.25, 0.67 against 0.59 at 1, 0.71 against
  // 0.67 at 2) and agrees within 0.02 from s = 5; the circulation lags (0.34, 0.50,
  // 0.61). Asserted: the agreement from s = 5, the lead before.
  for (const double sc : {0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0}) {
    const auto k = static_cast<std::size_t>(std::lround(sc * chord / (2 * U) / dt)) - 1;
    const double s_k = 2 * U * t_out[k] / chord;
    std::printf("s = %5.2f: L / L_steady %.4f, Wagner %.4f, difference %+.4f (Gamma / Gamma_steady %.4f)\n", s_k,
                lift_ratio[k], wagner(s_k), lift_ratio[k] - wagner(s_k), gamma_ratio[k]);
    if (sc >= 5.0) {
      EXPECT_NEAR(lift_ratio[k], wagner(s_k), 0.02) << "at s = " << s_k;
    } else {
      EXPECT_GT(lift_ratio[k], wagner(s_k)) << "at s = " << s_k;
      EXPECT_LT(lift_ratio[k], wagner(s_k) + 0.2) << "at s = " << s_k;
    }
  }
  // The circulation grows monotonically towards the steady value (no overshoot at depth).
  for (std::size_t k = 1; k < gamma_ratio.size(); ++k)
    EXPECT_GE(gamma_ratio[k], gamma_ratio[k - 1] - 1e-9) << "step " << k;
  EXPECT_LT(gamma_ratio.back(), 1.0);
}

// The regeneration started from the grid predicted from the last converged grids
// (MovingGrid::set_prediction) against the start from the last grid, on the coarse Duncan
// grid after an impulsive start (waves, circulation, the cases' regeneration tolerance
// 1e-5 m): both grids pass the same convergence test, so both runs give the flow of a run
// regenerated to 1e-7 m to the same accuracy, while the predicted start needs fewer chord
// iterations.
TEST(LiftingSurface, PredictedGridStartAgreesWithinTheToleranceInFewerIterations) {
  struct Run {
    FreeSurfaceState s;
    double iterations_per_stage = 0.0;
  };
  auto run = [](int prediction, double tolerance) {
    FlowSurfaceOptions o = hydrofoil_options();
    o.generation.tolerance = tolerance;
    o.grid_prediction = prediction;
    FlowSurfaceSolver solver(
        grid::read_deck(std::string(SEGWAVE_SOURCE_DIR) + "/cases/duncan1983/resolution/coarse.inp").spec, o);
    coupling::FreeSurfaceParameters p;
    p.speed = coupling::speed_history(U, 0.0);
    p.beaches = {{2.5, 4.0, 4.0}, {-1.0, -2.0, 3.0}};
    coupling::FreeSurfaceIntegrator rk(solver, p);
    Run r{still(solver)};
    const double dt = coupling::stable_time_step(r.s.x, p.gravity, U, 0.5);
    for (int n = 0; n < 40; ++n) rk.step(r.s, dt);
    r.iterations_per_stage =
        static_cast<double>(solver.timing().grid_iterations) / static_cast<double>(solver.timing().stages);
    return r;
  };
  const Run plain = run(0, 1e-5), predicted = run(4, 1e-5), reference = run(0, 1e-7);
  auto difference = [](const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
    return d;
  };
  // Each run's difference from the one regenerated to 1e-7 m.
  const double eta_plain = difference(plain.s.eta, reference.s.eta);
  const double eta_predicted = difference(predicted.s.eta, reference.s.eta);
  const double phi_plain = difference(plain.s.phi_s, reference.s.phi_s);
  const double phi_predicted = difference(predicted.s.phi_s, reference.s.phi_s);
  const double gamma_plain = std::abs(plain.s.circulation - reference.s.circulation);
  const double gamma_predicted = std::abs(predicted.s.circulation - reference.s.circulation);
  std::printf("differences from the run regenerated to 1e-7 m, from the last grid / predicted:\n"
              "  eta %.3e / %.3e m, phi_s %.3e / %.3e m^2/s, Gamma %.3e / %.3e m^2/s (Gamma %.4e)\n"
              "chord iterations per stage: %.3f from the last grid, %.3f predicted\n",
              eta_plain, eta_predicted, phi_plain, phi_predicted, gamma_plain, gamma_predicted,
              reference.s.circulation, plain.iterations_per_stage, predicted.iterations_per_stage);
  EXPECT_GT(*std::max_element(plain.s.eta.begin(), plain.s.eta.end()), 1e-3);  // waves were made
  // Both starts give the better converged run's surface and circulation to 1e-6 relative
  // (the agreement asked of a case's figures).
  const double eta_max = difference(reference.s.eta, std::vector<double>(reference.s.eta.size(), 0.0));
  const double phi_max = difference(reference.s.phi_s, std::vector<double>(reference.s.phi_s.size(), 0.0));
  for (const double d : {eta_plain, eta_predicted}) EXPECT_LT(d, 1e-6 * eta_max);
  for (const double d : {phi_plain, phi_predicted}) EXPECT_LT(d, 1e-6 * phi_max);
  for (const double d : {gamma_plain, gamma_predicted}) EXPECT_LT(d, 1e-6 * std::abs(reference.s.circulation));
  EXPECT_LT(predicted.iterations_per_stage, 0.75 * plain.iterations_per_stage);
}

// The multigrid-preconditioned conjugate gradients against the direct solve on the coarse
// Duncan grid after an impulsive start (waves, circulation, the wake cut's jumps, the
// cases' regeneration tolerance): both solvers get the same state and stage at every
// stage of a run (so the same grids). A stage's potential is phi_0 + J phi_1 (the flow at
// J = 0 and the unit-jump flow, each solved to tolerance * its own max |phi|; |phi_1| <= 1
// by the maximum principle, |phi_0| <= max |phi| + |J|), so the two potentials agree to
// tolerance * (max |phi| + 2 |J|) + |dJ|, and the circulations to the tolerance.
TEST(LiftingSurface, MultigridCgAgreesWithTheDirectSolveAtEveryStage) {
  struct Lockstep : coupling::SurfaceSolver {
    std::unique_ptr<FlowSurfaceSolver> direct, amg;
    double tolerance = 0.0;
    double phi = 0.0, phi_bound = 0.0, circulation = 0.0;  // worst difference over its bound; worst relative
    coupling::SurfaceFlow solve(const FreeSurfaceState& state, const coupling::Stage& stage) override {
      coupling::SurfaceFlow a = direct->solve(state, stage);
      const coupling::SurfaceFlow b = amg->solve(state, stage);
      const std::vector<double>&pa = direct->potential().phi, &pb = amg->potential().phi;
      double d = 0.0, scale = 0.0;
      for (std::size_t k = 0; k < pa.size(); ++k) d = std::max(d, std::abs(pa[k] - pb[k])), scale = std::max(scale, std::abs(pa[k]));
      const double jump = std::abs(a.circulation), d_jump = std::abs(a.circulation - b.circulation);
      phi = std::max(phi, d / scale);
      phi_bound = std::max(phi_bound, d / (tolerance * (scale + 2.0 * jump) + d_jump));
      if (a.circulation != 0.0) circulation = std::max(circulation, d_jump / jump);
      return a;
    }
  };
  const grid::GridSpec spec =
      grid::read_deck(std::string(SEGWAVE_SOURCE_DIR) + "/cases/duncan1983/resolution/coarse.inp").spec;
  Lockstep both;
  FlowSurfaceOptions o = hydrofoil_options();
  o.generation.tolerance = 1e-5;
  o.laplace.method = flow::LaplaceMethod::Factorise;
  both.direct = std::make_unique<FlowSurfaceSolver>(spec, o);
  o.laplace.method = flow::LaplaceMethod::AmgCg;
  both.amg = std::make_unique<FlowSurfaceSolver>(spec, o);
  both.tolerance = o.laplace.tolerance;
  coupling::FreeSurfaceParameters p;
  p.speed = coupling::speed_history(U, 0.0);
  p.beaches = {{2.5, 4.0, 4.0}, {-1.0, -2.0, 3.0}};
  coupling::FreeSurfaceIntegrator rk(both, p);
  FreeSurfaceState s = still(*both.direct);
  const double dt = coupling::stable_time_step(s.x, p.gravity, U, 0.5);
  for (int n = 0; n < 20; ++n) rk.step(s, dt);
  const flow::LaplaceSolveCounts c = both.amg->laplace().solve_counts();
  const long stages = both.amg->timing().stages;
  std::printf("multigrid CG against direct over %ld stages: phi %.2e of max |phi| (%.2f of its bound), circulation "
              "%.2e relative; %ld setups, %.2f CG iterations per stage\n",
              stages, both.phi, both.phi_bound, both.circulation, c.multigrid_setups,
              static_cast<double>(c.iterations) / static_cast<double>(stages));
  EXPECT_EQ(stages, 80);
  EXPECT_GT(*std::max_element(s.eta.begin(), s.eta.end()), 1e-3);  // waves were made
  EXPECT_GT(std::abs(s.circulation), 0.0);
  EXPECT_LE(both.phi_bound, 1.0);
  EXPECT_LE(both.circulation, o.laplace.tolerance);
  EXPECT_GE(c.multigrid_setups, 1);
  EXPECT_LT(c.multigrid_setups, stages / 4);
  EXPECT_EQ(c.factorisations, 0);  // no solve fell back to the direct one
  EXPECT_EQ(c.solves, stages);
}

}  // namespace
}  // namespace segwave
