// Flow-solver benchmark: the Laplace operator on a single-segment O-grid about
// a circle (self-matched East/West connection with a wake cut, body Neumann, far circle
// Dirichlet), n points around and n/4 + 1 rings (log-polar, square cells), from 10^4 to
// 10^6 unknowns. Phases timed separately: topology + symbolic analysis (constructor),
// assembly of the matrix, numeric factorisation, and one solve (two right-hand sides,
// phi_0 and phi_1 as in a Kutta solve). Run in Release:
//   build/release/bench/bench_flow --benchmark_counters_tabular=true
// (SEGWAVE_BENCH_MAX=n limits the largest grid, default 2000 = 1.0e6 unknowns.)
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>

#include "segwave/flow/laplace.hpp"
#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/linking.hpp"

using namespace segwave;
using grid::Point;
using grid::Side;

namespace {

struct Problem {
  grid::Linking linking;
  grid::Coordinates xy;
  flow::BoundaryConditions sides;
};

Problem o_grid(int n) {
  const int m = n / 4 + 1;
  const double pi = std::numbers::pi;
  auto ring = [&](double r) {
    std::vector<Point> p;
    for (int i = 0; i < n + 2; ++i) p.push_back({r * std::cos(2 * pi * i / n), r * std::sin(2 * pi * i / n)});
    return p;
  };
  auto radius = [&](int j) { return std::exp(2 * pi * j / n); };
  grid::GridSpec spec;
  grid::SegmentSpec seg;
  seg.number = 1;
  seg.il = n + 2;
  seg.jl = m;
  seg.side(Side::South) = {1, 0, 0, 0, 0, ring(1.0)};
  seg.side(Side::North) = {1, 0, 0, 0, 0, ring(radius(m - 1))};
  seg.side(Side::East) = {0, 1, static_cast<int>(Side::West), 0, 0, {}};
  seg.side(Side::West) = {0, 1, static_cast<int>(Side::East), 0, 0, {}};
  spec.segments.push_back(seg);
  Problem p{grid::Linking::build(spec), {}, {}};
  p.xy.x.resize(static_cast<std::size_t>(p.linking.n_points()));
  p.xy.y.resize(p.xy.x.size());
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const int g = p.linking.global(0, i, j);
      p.xy.x[g] = radius(j) * std::cos(2 * pi * i / n);
      p.xy.y[g] = radius(j) * std::sin(2 * pi * i / n);
    }
  p.sides = flow::BoundaryConditions(p.linking.n_segments());
  p.sides[{0, Side::North}].kind = flow::SideCondition::Kind::Potential;
  return p;
}

const Problem& cached(int n) {
  static std::map<int, Problem> cache;
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, o_grid(n)).first;
  return it->second;
}

void counters(benchmark::State& state, const flow::LaplaceSolver& s) {
  state.counters["unknowns"] = s.n_unknowns();
  state.counters["nnz_lower"] = static_cast<double>(s.n_nonzeros());
}

void symbolic(benchmark::State& state) {
  const Problem& p = cached(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    flow::LaplaceSolver s(p.linking, p.sides, {grid::SideRef{0, Side::East}});
    benchmark::DoNotOptimize(&s);
    state.PauseTiming();
    counters(state, s);
    state.ResumeTiming();
  }
}

void assemble(benchmark::State& state) {
  const Problem& p = cached(static_cast<int>(state.range(0)));
  flow::LaplaceSolver s(p.linking, p.sides, {grid::SideRef{0, Side::East}});
  for (auto _ : state) s.assemble_matrix(p.xy);
  counters(state, s);
}

void factorise(benchmark::State& state) {
  const Problem& p = cached(static_cast<int>(state.range(0)));
  flow::LaplaceSolver s(p.linking, p.sides, {grid::SideRef{0, Side::East}});
  s.assemble_matrix(p.xy);
  for (auto _ : state) s.factorise();
  counters(state, s);
}

void solve(benchmark::State& state) {
  const Problem& p = cached(static_cast<int>(state.range(0)));
  flow::LaplaceSolver s(p.linking, p.sides, {grid::SideRef{0, Side::East}});
  s.assemble(p.xy);
  flow::LaplaceData d0, d1;
  d0.flux = [](const flow::BoundaryEdge& e, double, double) { return e.side.side == Side::South ? -e.nx : 0.0; };
  d1.jumps = {std::vector<double>(s.cut_points(0).size(), 1.0)};
  const std::vector<flow::LaplaceData> data{d0, d1};
  for (auto _ : state) {
    auto phi = s.solve(data);
    benchmark::DoNotOptimize(phi.data());
  }
  counters(state, s);
}

void sizes(benchmark::internal::Benchmark* b) {
  int max_n = 2000;
  if (const char* e = std::getenv("SEGWAVE_BENCH_MAX")) max_n = std::atoi(e);
  for (int n : {200, 400, 632, 1264, 2000})  // 1.0e4, 4.0e4, 1.0e5, 4.0e5, 1.0e6 unknowns
    if (n <= max_n) b->Arg(n);
  b->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK(symbolic)->Apply(sizes);
BENCHMARK(assemble)->Apply(sizes);
BENCHMARK(factorise)->Apply(sizes);
BENCHMARK(solve)->Apply(sizes);
BENCHMARK_MAIN();
