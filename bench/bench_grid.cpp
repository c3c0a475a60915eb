// Grid-generation benchmark: a 350 x 100 single-segment channel with a
// bump in the floor (y = 0.1 sin^2(pi (x - 1)) for 1 < x < 2 on [0, 3] x [0, 1]),
// 350 points along floor and top, 100 up the sides with a geometric progression of
// 1.05 from the floor; Laplace; converged to a maximum point change of 1e-9, from the
// transfinite-interpolation initial grid. Run in Release:
//   build/release/bench/bench_grid --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/elliptic.hpp"
#include "segwave/grid/linking.hpp"

using namespace segwave::grid;

namespace {

GridSpec bump_channel(int ni, int nj, double ratio) {
  GridSpec spec;
  SegmentSpec seg;
  seg.number = 1;
  seg.il = ni;
  seg.jl = nj;
  std::vector<double> t(static_cast<std::size_t>(nj), 0.0);
  double d = 1.0;
  for (int k = 1; k < nj; ++k) {
    t[k] = t[k - 1] + d;
    d *= ratio;
  }
  for (double& v : t) v /= t[nj - 1];
  auto floor = [](double x) {
    return (x > 1 && x < 2) ? 0.1 * std::pow(std::sin(std::numbers::pi * (x - 1)), 2) : 0.0;
  };
  for (int i = 0; i < ni; ++i) {
    const double x = 3.0 * i / (ni - 1);
    seg.side(Side::South).points.push_back({x, floor(x)});
    seg.side(Side::North).points.push_back({x, 1.0});
  }
  for (int j = 0; j < nj; ++j) {
    seg.side(Side::West).points.push_back({0.0, t[j]});
    seg.side(Side::East).points.push_back({3.0, t[j]});
  }
  for (auto& s : seg.sides) s.ntyp = 2;
  spec.segments.push_back(seg);
  return spec;
}

void run(benchmark::State& state, SolverKind solver) {
  const GridSpec spec = bump_channel(350, 100, 1.05);
  const Linking linking = Linking::build(spec);
  const Coordinates start = initial_coordinates(spec, linking);
  const ControlSet control = laplace_control(linking);
  GenerationOptions o;
  o.solver = solver;
  o.tolerance = 1e-9;
  o.max_iterations = 500;
  o.sor_absolute_test = true;
  o.sor.max_iterations = 2000000;
  o.sor.relaxation = static_cast<double>(state.range(0)) / 100.0;
  if (const char* e = std::getenv("SEGWAVE_REFACTOR")) o.refactor_ratio = std::atof(e);
  if (const char* e = std::getenv("SEGWAVE_ANDERSON")) o.anderson_depth = std::atoi(e);
  GenerationResult r;
  for (auto _ : state) {
    state.PauseTiming();
    Coordinates xy = start;
    EllipticGenerator gen(linking);  // includes the symbolic analysis: a cold start
    state.ResumeTiming();
    r = gen.generate(control, xy, o);
    benchmark::DoNotOptimize(xy.x.data());
  }
  if (!r.converged) state.SkipWithError("not converged");
  state.counters["iterations"] = r.iterations;
  state.counters["factorisations"] = r.n_factorisations;
  state.counters["unknowns"] = linking.n_free();
}

void warm_restart(benchmark::State& state) {
  // A time-step-like regeneration: the floor moves by 1e-3 and the generator, with
  // its symbolic (and numeric) factorisation kept, restarts from the previous grid.
  GridSpec spec = bump_channel(350, 100, 1.05);
  const Linking linking = Linking::build(spec);
  Coordinates xy = initial_coordinates(spec, linking);
  EllipticGenerator gen(linking);
  GenerationOptions o;
  o.tolerance = 1e-9;
  gen.generate(laplace_control(linking), xy, o);
  const auto floor_ids = linking.side_points(0, Side::South);
  const Coordinates converged = xy;
  GenerationResult r;
  double amplitude = 1e-3;
  for (auto _ : state) {
    state.PauseTiming();
    xy = converged;
    for (std::size_t k = 1; k + 1 < floor_ids.size(); ++k)
      xy.y[floor_ids[k]] += amplitude * std::sin(std::numbers::pi * xy.x[floor_ids[k]]);
    state.ResumeTiming();
    r = gen.generate(laplace_control(linking), xy, o);
  }
  state.counters["iterations"] = r.iterations;
  state.counters["factorisations"] = r.n_factorisations;
}

}  // namespace

BENCHMARK_CAPTURE(run, fast, SolverKind::PicardLu)->Arg(150)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(run, sor, SolverKind::Sor)->Arg(150)->Arg(190)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(warm_restart)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
