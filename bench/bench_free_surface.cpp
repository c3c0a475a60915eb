// Wall time per time step of the free-surface integration, broken into grid
// regeneration, assembly + factorisation and solve, against grid size.
// A standing wave in a tank 2 m x 0.5 m, two segments, ni x nj points with nj ~ ni / 3;
// 20 RK4 steps of T/100 (80 stages), after one warm-up step. Release build:
//   build/release/bench/bench_free_surface --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "segwave/coupling/flow_surface.hpp"

using namespace segwave;
using namespace segwave::coupling;

namespace {

grid::GridSpec tank(int ni, int nj) {
  const double L = 2.0, D = 0.5;
  auto P = [&](int I, int J) { return grid::Point{L * I / (ni - 1.0), -D + D * J / (nj - 1.0)}; };
  grid::GridSpec spec;
  const int a = ni / 2;
  const int i0[2] = {0, a}, i1[2] = {a + 1, ni - 1};
  for (int s = 0; s < 2; ++s) {
    grid::SegmentSpec seg;
    seg.number = s + 1;
    seg.il = i1[s] - i0[s] + 1;
    seg.jl = nj;
    for (int i = i0[s]; i <= i1[s]; ++i) {
      seg.side(grid::Side::South).points.push_back(P(i, 0));
      seg.side(grid::Side::North).points.push_back(P(i, nj - 1));
    }
    seg.side(grid::Side::South).ntyp = seg.side(grid::Side::North).ntyp = 1;
    auto& outer = seg.side(s == 0 ? grid::Side::West : grid::Side::East);
    outer.ntyp = 2;
    for (int j = 0; j < nj; ++j) outer.points.push_back(P(s == 0 ? 0 : ni - 1, j));
    auto& inner = seg.side(s == 0 ? grid::Side::East : grid::Side::West);
    inner.mseg = s == 0 ? 2 : 1;
    inner.msid = static_cast<int>(s == 0 ? grid::Side::West : grid::Side::East);
    spec.segments.push_back(seg);
  }
  return spec;
}

void step_cost(benchmark::State& state) {
  const int ni = static_cast<int>(state.range(0)), nj = ni / 3 + 1;
  FlowSurfaceOptions o;
  o.surface = {{0, grid::Side::North}, {1, grid::Side::North}};
  o.generation.tolerance = 1e-7;
  FlowSurfaceSolver solver(tank(ni, nj), o);
  FreeSurfaceParameters p;
  FreeSurfaceIntegrator rk(solver, p);
  const double k = std::numbers::pi, T = 2 * std::numbers::pi / std::sqrt(9.81 * k * std::tanh(k * 0.5));
  FreeSurfaceState s;
  s.x = solver.stations();
  for (double x : s.x) {
    s.eta.push_back(0.002 * std::cos(k * x));
    s.phi_s.push_back(0.0);
  }
  rk.step(s, T / 100);  // warm-up: first factorisations
  const auto t0 = solver.timing();
  long steps = 0;
  for (auto _ : state) {
    for (int n = 0; n < 20; ++n) rk.step(s, T / 100);
    steps += 20;
  }
  const auto t1 = solver.timing();
  const double stages = static_cast<double>(t1.stages - t0.stages);
  state.counters["points"] = solver.grid().linking().n_points();
  state.counters["regen_ms_per_stage"] = 1e3 * (t1.regenerate_seconds - t0.regenerate_seconds) / stages;
  state.counters["assemble_ms_per_stage"] = 1e3 * (t1.assemble_seconds - t0.assemble_seconds) / stages;
  state.counters["solve_ms_per_stage"] = 1e3 * (t1.solve_seconds - t0.solve_seconds) / stages;
  state.counters["grid_iterations_per_stage"] = static_cast<double>(t1.grid_iterations - t0.grid_iterations) / stages;
}

}  // namespace

BENCHMARK(step_cost)->Arg(61)->Arg(121)->Arg(241)->Arg(481)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK_MAIN();
