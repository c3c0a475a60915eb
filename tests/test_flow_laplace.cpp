// Flow solver: manufactured solutions on curved, stretched, multi-segment grids and at
// irregular junctions (second-order phi and gradient), and the circular cylinder with and
// without circulation (surface velocity against 2U sin(theta) + Gamma / (2 pi a)); on moving grids, the kept
// factorisation as the preconditioner of conjugate gradients against the direct solve.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "grid_fixtures.hpp"
#include "segwave/flow/derived.hpp"
#include "segwave/flow/laplace.hpp"
#include "segwave/grid/o_grid.hpp"
#include "segwave/flow/steady.hpp"
#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/elliptic.hpp"

namespace {

using namespace segwave;
using grid::Point;
using grid::Side;
constexpr double pi = std::numbers::pi;

// phi = sin(2x) cosh(y) + x^2 y, -Laplacian = 3 sin(2x) cosh(y) - 2y.
double mms_phi(double x, double y) { return std::sin(2 * x) * std::cosh(y) + x * x * y; }
double mms_source(double x, double y) { return 3 * std::sin(2 * x) * std::cosh(y) - 2 * y; }
double mms_px(double x, double y) { return 2 * std::cos(2 * x) * std::cosh(y) + 2 * x * y; }
double mms_py(double x, double y) { return std::sin(2 * x) * std::sinh(y) + x * x; }

// The manufactured problem's source, exact flux and exact values (for Dirichlet sides).
flow::LaplaceData mms_data(const grid::Linking& L, const grid::Coordinates& xy) {
  flow::LaplaceData d;
  d.source = mms_source;
  d.flux = [](const flow::BoundaryEdge& e, double x, double y) { return mms_px(x, y) * e.nx + mms_py(x, y) * e.ny; };
  d.dirichlet.resize(static_cast<std::size_t>(L.n_points()));
  for (int g = 0; g < L.n_points(); ++g) d.dirichlet[g] = mms_phi(xy.x[g], xy.y[g]);
  return d;
}

struct Errors {
  double phi = 0, grad = 0;
  int unknowns = 0;
};

// Solves the manufactured problem with Dirichlet data on the sides marked so and the
// exact flux on the others; max errors of phi and of the point gradient.
Errors mms_errors(const grid::Linking& L, const grid::Coordinates& xy, const flow::BoundaryConditions& sides,
                  bool skip_irregular_gradient = false) {
  flow::LaplaceSolver solver(L, sides);
  solver.assemble(xy);
  const auto phi = solver.solve(mms_data(L, xy));
  const auto grad = flow::point_gradient(solver, xy, {phi, {}});
  Errors e;
  e.unknowns = solver.n_unknowns();
  for (int g = 0; g < L.n_points(); ++g) {
    e.phi = std::max(e.phi, std::abs(phi[g] - mms_phi(xy.x[g], xy.y[g])));
    if (skip_irregular_gradient && L.kind(g) == grid::PointKind::Irregular) continue;
    e.grad = std::max(e.grad, std::hypot(grad.x[g] - mms_px(xy.x[g], xy.y[g]), grad.y[g] - mms_py(xy.x[g], xy.y[g])));
  }
  return e;
}

// Quarter annulus 1 < r < 2 with stretched radial lines (ratio ~e^2 between the end
// spacings), n x n points cut into four segments in four rotations; the radius scaled by
// 1 + wobble sin(3 theta) t (t the radial parameter, 0 on the inner circle) to move the
// grid without moving its inner boundary.
struct Annulus {
  grid::Linking linking;
  grid::Coordinates xy;
};
Annulus annulus(int n, double wobble = 0.0) {
  auto F = [n, wobble](int I, int J) {
    const double th = 0.5 * pi * I / (n - 1), t = static_cast<double>(J) / (n - 1);
    const double r = (1.0 + (std::exp(2.0 * t) - 1.0) / (std::exp(2.0) - 1.0)) * (1.0 + wobble * std::sin(3 * th) * t);
    return Point{r * std::cos(th), r * std::sin(th)};
  };
  const int h = (n - 1) / 2;
  const auto P = test::partition(n, n, F,
                                 {{0, h + 1, 0, h + 1, 0}, {h, n - 1, 0, h + 1, 1}, {h, n - 1, h, n - 1, 2},
                                  {0, h + 1, h, n - 1, 3}});
  Annulus a{grid::Linking::build(P.spec), {}};
  const grid::Linking& L = a.linking;
  a.xy.x.resize(static_cast<std::size_t>(L.n_points()));
  a.xy.y.resize(static_cast<std::size_t>(L.n_points()));
  for (int s = 0; s < L.n_segments(); ++s)
    for (int j = 0; j < L.jl(s); ++j)
      for (int i = 0; i < L.il(s); ++i) {
        const auto [I, J] = P.map[s][j * L.il(s) + i];
        const Point p = F(I, J);
        const int g = L.global(s, i, j);
        a.xy.x[g] = p.x, a.xy.y[g] = p.y;
      }
  return a;
}

// Dirichlet on the fixed sides of segments 1 and 3, Neumann on those of 2 and 4.
flow::BoundaryConditions annulus_conditions(const grid::Linking& L) {
  flow::BoundaryConditions sides(L.n_segments());
  for (int s : {0, 2})
    for (Side side : grid::all_sides) sides[{s, side}].kind = flow::SideCondition::Kind::Potential;
  return sides;
}

Errors annulus_mms(int n) {
  const Annulus a = annulus(n);
  return mms_errors(a.linking, a.xy, annulus_conditions(a.linking));
}

Errors polygon_mms(int N, int n) {
  const grid::GridSpec spec = test::polygon_segments(N, n);
  const grid::Linking L = grid::Linking::build(spec);
  grid::Coordinates xy = grid::initial_coordinates(spec, L);
  grid::EllipticGenerator gen(L);
  grid::GenerationOptions go;
  go.tolerance = 1e-12;
  EXPECT_TRUE(gen.generate(grid::laplace_control(L), xy, go).converged);
  flow::BoundaryConditions sides(L.n_segments());
  for (int s = 0; s < L.n_segments(); ++s) sides[{s, Side::North}].kind = flow::SideCondition::Kind::Potential;  // East stays Neumann
  return mms_errors(L, xy, sides, true);
}

double order(double coarse, double fine) { return std::log2(coarse / fine); }

// The moving-grid comparisons' settings: `direct` factorises every matrix, `iterative`
// uses `method` to 1e-10 (returned).
flow::LaplaceSolveOptions reference_and(flow::LaplaceSolver& direct, flow::LaplaceSolver& iterative,
                                        flow::LaplaceMethod method) {
  flow::LaplaceSolveOptions o;
  o.method = flow::LaplaceMethod::Factorise;
  direct.set_solve_options(o);
  o.method = method;
  o.tolerance = 1e-10;
  iterative.set_solve_options(o);
  return o;
}

}  // namespace

TEST(FlowLaplace, ManufacturedSolutionOnCurvedStretchedFourSegmentGridIsSecondOrder) {
  const Errors e1 = annulus_mms(17), e2 = annulus_mms(33), e3 = annulus_mms(65);
  const double p1 = order(e1.phi, e2.phi), p2 = order(e2.phi, e3.phi);
  const double g1 = order(e1.grad, e2.grad), g2 = order(e2.grad, e3.grad);
  RecordProperty("phi_errors", std::to_string(e1.phi) + " " + std::to_string(e2.phi) + " " + std::to_string(e3.phi));
  RecordProperty("grad_errors", std::to_string(e1.grad) + " " + std::to_string(e2.grad) + " " + std::to_string(e3.grad));
  std::printf("annulus MMS: phi %.3e %.3e %.3e (orders %.3f %.3f); grad %.3e %.3e %.3e (orders %.3f %.3f)\n", e1.phi,
              e2.phi, e3.phi, p1, p2, e1.grad, e2.grad, e3.grad, g1, g2);
  EXPECT_NEAR(p2, 2.0, 0.15);
  EXPECT_NEAR(g2, 2.0, 0.25);
  EXPECT_GT(p1, 1.8);
  EXPECT_GT(g1, 1.6);
}

class FlowJunction : public ::testing::TestWithParam<int> {};

TEST_P(FlowJunction, ManufacturedSolutionAtIrregularJunctionIsSecondOrder) {
  const int N = GetParam();
  const Errors e1 = polygon_mms(N, 9), e2 = polygon_mms(N, 17), e3 = polygon_mms(N, 33);
  // Edge intervals 15, 31, 63: h ratio 31/15 and 63/31.
  const double r1 = std::log(31.0 / 15.0), r2 = std::log(63.0 / 31.0);
  const double p1 = std::log(e1.phi / e2.phi) / r1, p2 = std::log(e2.phi / e3.phi) / r2;
  const double g1 = std::log(e1.grad / e2.grad) / r1, g2 = std::log(e2.grad / e3.grad) / r2;
  std::printf("polygon N=%d MMS: phi %.3e %.3e %.3e (orders %.3f %.3f); grad %.3e %.3e %.3e (orders %.3f %.3f)\n", N,
              e1.phi, e2.phi, e3.phi, p1, p2, e1.grad, e2.grad, e3.grad, g1, g2);
  EXPECT_NEAR(p2, 2.0, 0.25);
  EXPECT_GT(g2, 1.75);
}

INSTANTIATE_TEST_SUITE_P(ThreeAndFiveSegments, FlowJunction, ::testing::Values(3, 5));

namespace {

struct CylinderErrors {
  double vt = 0, phi = 0;
};

// Cylinder a = 1, U = 1, annulus to R = 4 with the exact unbounded solution on the outer
// circle: phi = U a^2 cos(theta) / r + Gamma theta / (2 pi), the cut along theta = 0.
CylinderErrors cylinder(int n, double gamma) {
  std::vector<Point> body;
  for (int k = 0; k < n; ++k) body.push_back({std::cos(2 * pi * k / n), std::sin(2 * pi * k / n)});
  const grid::GeneratedGrid og = grid::make_o_grid(body, {0, 0}, 4.0, n / 4 + 1).grid;
  const grid::Linking& L = og.linking;
  flow::BoundaryConditions sides(L.n_segments());
  sides[{0, Side::North}].kind = flow::SideCondition::Kind::Potential;
  flow::LaplaceSolver solver(L, sides, {grid::SideRef{0, Side::East}});
  solver.assemble(og.xy);
  auto theta = [](double x, double y) {
    double t = std::atan2(y, x);
    if (t < 0) t += 2 * pi;
    return t;
  };
  auto exact = [&](double x, double y, double th) { return x / (x * x + y * y) + gamma * th / (2 * pi); };
  flow::LaplaceData d;
  d.flux = [](const flow::BoundaryEdge& e, double, double) { return e.side.side == Side::South ? -e.nx : 0.0; };
  d.dirichlet.assign(static_cast<std::size_t>(L.n_points()), 0.0);
  const auto cut = solver.cut_points(0);
  for (int g : L.side_points(0, Side::North, 0)) {
    double th = theta(og.xy.x[g], og.xy.y[g]);
    if (g == cut.back() || th > 2 * pi - 1e-12) th = 0.0;
    d.dirichlet[g] = exact(og.xy.x[g], og.xy.y[g], th);
  }
  d.jumps = {std::vector<double>(cut.size(), gamma)};
  const auto phi = solver.solve(d);
  const auto b =
      flow::body_surface(solver, og.xy, {phi, d.jumps}, flow::body_loop(og.linking, {{0, Side::South}}), 1.0,
                         flow::LoopEnds::Smooth);
  CylinderErrors e;
  for (std::size_t k = 0; k < b.points.size(); ++k) {
    const double th = k + 1 == b.points.size() ? 2 * pi : theta(b.x[k], b.y[k]);
    e.vt = std::max(e.vt, std::abs(b.vt[k] - (-2 * std::sin(th) + gamma / (2 * pi))));
  }
  for (int g = 0; g < L.n_points(); ++g) {
    double th = theta(og.xy.x[g], og.xy.y[g]);
    if (std::find(cut.begin(), cut.end(), g) != cut.end() || th > 2 * pi - 1e-12) th = 0.0;
    e.phi = std::max(e.phi, std::abs(phi[g] - exact(og.xy.x[g], og.xy.y[g], th)));
  }
  return e;
}

}  // namespace

class FlowCylinder : public ::testing::TestWithParam<double> {};

TEST_P(FlowCylinder, SurfaceVelocityConvergesAtSecondOrder) {
  const double gamma = GetParam();
  const CylinderErrors e1 = cylinder(32, gamma), e2 = cylinder(64, gamma), e3 = cylinder(128, gamma);
  const double p1 = order(e1.vt, e2.vt), p2 = order(e2.vt, e3.vt);
  std::printf("cylinder Gamma=%.3f: vt errors %.3e %.3e %.3e (orders %.3f %.3f); phi errors %.3e %.3e %.3e\n", gamma,
              e1.vt, e2.vt, e3.vt, p1, p2, e1.phi, e2.phi, e3.phi);
  EXPECT_NEAR(p2, 2.0, 0.2);
  EXPECT_NEAR(order(e2.phi, e3.phi), 2.0, 0.2);
  EXPECT_LT(e3.vt, 2e-3);
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutCirculation, FlowCylinder, ::testing::Values(0.0, -2 * pi));

// A sequence of slightly moved grids (as the stages of a free-surface run): conjugate
// gradients preconditioned by a kept factorisation give the direct solution of every
// grid to their tolerance, and factorise fewer times than the grids are assembled.
TEST(FlowLaplace, KeptFactorisationCgMatchesTheDirectSolveOnMovingGrids) {
  constexpr int grids = 8;
  const Annulus start = annulus(65);
  const grid::Linking& L = start.linking;
  flow::LaplaceSolver direct(L, annulus_conditions(L)), kept(L, annulus_conditions(L));
  const flow::LaplaceSolveOptions o = reference_and(direct, kept, flow::LaplaceMethod::KeptFactorCg);
  double worst = 0.0;
  for (int k = 0; k < grids; ++k) {
    const grid::Coordinates xy = annulus(65, 2e-3 * k).xy;
    direct.assemble(xy);
    kept.assemble(xy);
    // Two right-hand sides, as a stage's two problems: the manufactured one and its
    // values doubled on the Dirichlet sides.
    flow::LaplaceData d2 = mms_data(L, xy);
    for (double& v : d2.dirichlet) v *= 2.0;
    const std::vector<flow::LaplaceData> data{mms_data(L, xy), d2};
    const auto a = direct.solve(data), b = kept.solve(data);
    for (std::size_t r = 0; r < data.size(); ++r) {
      double diff = 0.0, scale = 0.0;
      for (int g = 0; g < L.n_points(); ++g) {
        diff = std::max(diff, std::abs(a[r][g] - b[r][g]));
        scale = std::max(scale, std::abs(a[r][g]));
      }
      worst = std::max(worst, diff / scale);
      EXPECT_LE(diff, o.tolerance * scale) << "grid " << k << ", right-hand side " << r;
    }
  }
  const flow::LaplaceSolveCounts c = kept.solve_counts();
  std::printf("kept factorisation: %ld factorisations, %ld CG iterations for %d grids; worst difference %.2e\n",
              c.factorisations, c.iterations, grids, worst);
  EXPECT_EQ(direct.solve_counts().factorisations, grids);
  EXPECT_LT(c.factorisations, grids);
  EXPECT_GT(c.iterations, 0);
}

// The same sequence of moved grids with the multigrid-preconditioned conjugate gradients,
// for phi = 1 + 2x - 3y, which the bilinear cells represent exactly on any grid (so the direct solution is exact to round-off): Dirichlet on segments 1 and 3
// and Neumann on 2 and 4, and Neumann everywhere (the constant fixed by phi = 0 at the
// pinned point). Every grid's solution equals the direct one and the exact one to the
// solver's tolerance; one hierarchy serves several grids (its coarse operators
// recomputed), and no solve falls back to a factorisation.
TEST(FlowLaplace, MultigridCgMatchesTheDirectAndTheExactSolveOnMovingGrids) {
  constexpr int grids = 8;
  const Annulus start = annulus(65);
  const grid::Linking& L = start.linking;
  auto linear = [](double x, double y) { return 1.0 + 2.0 * x - 3.0 * y; };
  for (const bool pinned : {false, true}) {
    const flow::BoundaryConditions sides = pinned ? flow::BoundaryConditions(L.n_segments()) : annulus_conditions(L);
    flow::LaplaceSolver direct(L, sides), amg(L, sides);
    ASSERT_EQ(amg.pinned_point() >= 0, pinned);
    const flow::LaplaceSolveOptions o = reference_and(direct, amg, flow::LaplaceMethod::AmgCg);
    double worst = 0.0;
    for (int k = 0; k < grids; ++k) {
      const grid::Coordinates xy = annulus(65, 2e-3 * k).xy;
      direct.assemble(xy);
      amg.assemble(xy);
      const double shift = pinned ? linear(xy.x[0], xy.y[0]) : 0.0;
      // Two right-hand sides: the linear potential and twice it.
      std::vector<flow::LaplaceData> data(2);
      for (int r = 0; r < 2; ++r) {
        const double f = r + 1.0;
        data[r].flux = [f](const flow::BoundaryEdge& e, double, double) { return f * (2.0 * e.nx - 3.0 * e.ny); };
        data[r].dirichlet.resize(static_cast<std::size_t>(L.n_points()));
        for (int g = 0; g < L.n_points(); ++g) data[r].dirichlet[g] = f * linear(xy.x[g], xy.y[g]);
      }
      const auto a = direct.solve(data), b = amg.solve(data);
      for (int r = 0; r < 2; ++r) {
        double diff = 0.0, exact_diff = 0.0, direct_exact = 0.0, scale = 0.0;
        for (int g = 0; g < L.n_points(); ++g) {
          const double exact = (r + 1.0) * (linear(xy.x[g], xy.y[g]) - shift);
          diff = std::max(diff, std::abs(a[r][g] - b[r][g]));
          exact_diff = std::max(exact_diff, std::abs(b[r][g] - exact));
          direct_exact = std::max(direct_exact, std::abs(a[r][g] - exact));
          scale = std::max(scale, std::abs(a[r][g]));
        }
        worst = std::max(worst, diff / scale);
        EXPECT_LE(direct_exact, 1e-12 * scale) << "grid " << k << ", right-hand side " << r;
        EXPECT_LE(diff, o.tolerance * scale) << "grid " << k << ", right-hand side " << r;
        EXPECT_LE(exact_diff, o.tolerance * scale) << "grid " << k << ", right-hand side " << r;
      }
    }
    const flow::LaplaceSolveCounts c = amg.solve_counts();
    std::printf("multigrid CG (%s): %ld setups, %ld V-cycles, %ld CG iterations for %d grids; worst difference %.2e\n",
                pinned ? "pinned point" : "Dirichlet sides", c.multigrid_setups, c.cycles, c.iterations, grids, worst);
    EXPECT_GE(c.multigrid_setups, 1);
    EXPECT_LT(c.multigrid_setups, grids);
    EXPECT_EQ(c.factorisations, 0);
    EXPECT_EQ(c.back_substitutions, 0);
    EXPECT_EQ(c.solves, grids);
    // A V-cycle per iteration and one per right-hand side for its first correction.
    EXPECT_EQ(c.cycles, c.iterations + 2L * grids);
    EXPECT_LT(c.iterations, 2L * grids * o.max_iterations);
  }
}

TEST(FlowLaplace, CartesianCellsGiveTheNinePointStencil) {
  // 3 x 3 unit-spacing grid, Dirichlet on all sides, no source: the Q1 flux form is the
  // stencil (8 u_c - sum of the 8 neighbours) / 3 = 0, so u_c is the mean of all eight
  // boundary values (the 5-point stencil would give the mean of the four edge ones).
  const double v[3][3] = {{1.0, 2.0, 4.0}, {8.0, 0.0, 16.0}, {32.0, 64.0, 128.0}};  // v[j][i]
  grid::GridSpec spec;
  grid::SegmentSpec seg;
  seg.number = 1;
  seg.il = seg.jl = 3;
  for (int k = 0; k < 3; ++k) {
    seg.side(Side::South).points.push_back({double(k), 0.0});
    seg.side(Side::North).points.push_back({double(k), 2.0});
    seg.side(Side::West).points.push_back({0.0, double(k)});
    seg.side(Side::East).points.push_back({2.0, double(k)});
  }
  for (auto& s : seg.sides) s.ntyp = 2;
  spec.segments.push_back(seg);
  const grid::Linking L = grid::Linking::build(spec);
  grid::Coordinates xy = grid::initial_coordinates(spec, L);
  flow::BoundaryConditions sides(L.n_segments());
  for (Side side : grid::all_sides) sides[{0, side}].kind = flow::SideCondition::Kind::Potential;
  flow::LaplaceSolver solver(L, sides);
  solver.assemble(xy);
  ASSERT_EQ(solver.n_unknowns(), 1);
  flow::LaplaceData d;
  d.dirichlet.assign(static_cast<std::size_t>(L.n_points()), 0.0);
  double sum = 0;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      if (i != 1 || j != 1) d.dirichlet[L.global(0, i, j)] = v[j][i], sum += v[j][i];
  const auto phi = solver.solve(d);
  EXPECT_NEAR(phi[L.global(0, 1, 1)], sum / 8, 1e-13);
}
