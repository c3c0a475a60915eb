// Wall time per time step of the lifting free-surface case (the Duncan hydrofoil),
// broken per stage into grid regeneration, assembly + factorisation, solve (two
// right-hand sides, Kutta condition, W) and the rest (RK4 arithmetic, filter), against
// grid size: the coarse, medium and fine grids of cases/duncan1983 and a 95 000-point
// grid (bench/data/hydrofoil_95k.inp: cases/translating_hydrofoil/make_deck.py with
// dx=0.0035 q=25 h=9 m=41 p=28 r=9). Impulsive start at U = 0.8 m/s, 5 warm-up steps
// (the first factorisations, the first waves), then 10 timed steps, with the cases' settings
// (regeneration to 1e-5 m, the 7-point filter every 5 steps). The second argument is the
// Laplace method: 0 every stage factorised (LaplaceMethod::Factorise, the reference), 1
// conjugate gradients preconditioned by a kept factorisation (KeptFactorCg, the default),
// 2 conjugate gradients preconditioned by an algebraic multigrid V-cycle (AmgCg).
// SEGWAVE_GRID_PREDICTION=d sets FlowSurfaceOptions::grid_prediction (0: the regeneration starts
// from the last grid), SEGWAVE_PROJECTION=k the conjugate gradients' projection depth,
// SEGWAVE_GRID_SOLVER=newton the regeneration by Newton-Krylov (AMG-preconditioned FGMRES,
// grid::SolverKind::NewtonKrylov) instead of the chord iteration on a kept LU. Release build:
//   build/release/bench/bench_hydrofoil --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "segwave/coupling/flow_surface.hpp"
#include "segwave/grid/deck.hpp"

using namespace segwave;
using namespace segwave::coupling;

namespace {

const char* const decks[] = {"cases/duncan1983/resolution/coarse.inp", "cases/duncan1983/duncan1983.inp",
                             "cases/duncan1983/resolution/fine.inp", "bench/data/hydrofoil_95k.inp"};

void step_cost(benchmark::State& state) {
  const std::string deck = std::string(SEGWAVE_SOURCE_DIR) + "/" + decks[state.range(0)];
  FlowSurfaceOptions o;
  o.surface = {{12, grid::Side::North}, {11, grid::Side::North}, {10, grid::Side::North}};
  o.body.sides = {{3, grid::Side::South}, {4, grid::Side::South}, {0, grid::Side::South}, {1, grid::Side::South},
                  {2, grid::Side::South}};
  o.body.cut = {{2, grid::Side::East}, {9, grid::Side::South}};
  o.generation.tolerance = 1e-5;  // as the hydrofoil cases
  if (const char* e = std::getenv("SEGWAVE_GRID_PREDICTION")) o.grid_prediction = std::atoi(e);
  if (const char* e = std::getenv("SEGWAVE_PROJECTION")) o.laplace.projection_depth = std::atoi(e);
  if (const char* e = std::getenv("SEGWAVE_GRID_SOLVER"); e && std::string(e) == "newton")
    o.generation.solver = grid::SolverKind::NewtonKrylov;
  const flow::LaplaceMethod methods[] = {flow::LaplaceMethod::Factorise, flow::LaplaceMethod::KeptFactorCg,
                                         flow::LaplaceMethod::AmgCg};
  o.laplace.method = methods[state.range(1)];
  FreeSurfaceParameters p;
  p.speed = speed_history(0.8, 0.0);
  p.filter_every = 5;
  p.filter_points = 7;
  p.beaches = {{2.5, 4.0, 4.0}, {-1.0, -2.0, 3.0}};
  FlowSurfaceSolver solver(grid::read_deck(deck).spec, o);
  FreeSurfaceIntegrator rk(solver, p);
  FreeSurfaceState s;
  s.x = solver.stations();
  s.eta.assign(s.x.size(), 0.0);
  s.phi_s.assign(s.x.size(), 0.0);
  const double dt = stable_time_step(s.x, p.gravity, 0.8, 0.5);
  for (int n = 0; n < 5; ++n) rk.step(s, dt);
  const auto t0 = solver.timing();
  const auto c0 = solver.laplace().solve_counts();
  long steps = 0;
  for (auto _ : state) {
    for (int n = 0; n < 10; ++n) rk.step(s, dt);
    steps += 10;
  }
  const auto t1 = solver.timing();
  const auto c1 = solver.laplace().solve_counts();
  const double stages = static_cast<double>(t1.stages - t0.stages);
  state.counters["points"] = solver.grid().linking().n_points();
  state.counters["stations"] = static_cast<double>(s.x.size());
  state.counters["regen_ms_per_stage"] = 1e3 * (t1.regenerate_seconds - t0.regenerate_seconds) / stages;
  state.counters["assemble_ms_per_stage"] = 1e3 * (t1.assemble_seconds - t0.assemble_seconds) / stages;
  state.counters["solve_ms_per_stage"] = 1e3 * (t1.solve_seconds - t0.solve_seconds) / stages;
  state.counters["grid_iterations_per_stage"] = static_cast<double>(t1.grid_iterations - t0.grid_iterations) / stages;
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["solves_per_stage"] = static_cast<double>(c1.solves - c0.solves) / stages;
  state.counters["back_substitutions_per_stage"] =
      static_cast<double>(c1.back_substitutions - c0.back_substitutions) / stages;
  state.counters["factorisations_per_stage"] = static_cast<double>(c1.factorisations - c0.factorisations) / stages;
  state.counters["cg_iterations_per_stage"] = static_cast<double>(c1.iterations - c0.iterations) / stages;
  state.counters["factorise_ms_per_stage"] = 1e3 * (c1.factorise_seconds - c0.factorise_seconds) / stages;
  state.counters["multigrid_setups_per_stage"] = static_cast<double>(c1.multigrid_setups - c0.multigrid_setups) / stages;
  state.counters["cycles_per_stage"] = static_cast<double>(c1.cycles - c0.cycles) / stages;
  state.counters["multigrid_ms_per_stage"] = 1e3 * (c1.multigrid_seconds - c0.multigrid_seconds) / stages;
  state.counters["linear_solve_ms_per_stage"] = 1e3 * (c1.solve_seconds - c0.solve_seconds) / stages;
}

}  // namespace

BENCHMARK(step_cost)->ArgsProduct({{0, 1, 2, 3}, {0, 1, 2}})->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK_MAIN();
