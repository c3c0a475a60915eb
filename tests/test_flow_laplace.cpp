// Flow solver: manufactured solutions on curved, stretched, multi-segment grids and at
// irregular junctions (second-order phi and gradient), and the circular cylinder with and
// without circulation (surface velocity against 2U sin(theta) + Gamma / (2 pi a)).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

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
  flow::LaplaceData d;
  d.source = mms_source;
  d.flux = [](const flow::BoundaryEdge& e, double x, double y) { return mms_px(x, y) * e.nx + mms_py(x, y) * e.ny; };
  d.dirichlet.resize(static_cast<std::size_t>(L.n_points()));
  for (int g = 0; g < L.n_points(); ++g) d.dirichlet[g] = mms_phi(xy.x[g], xy.y[g]);
  const auto phi = solver.solve(d);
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
// spacings), n x n points cut into four segments in four rotations; Dirichlet on the
// fixed sides of segments 1 and 3, Neumann on those of 2 and 4.
Errors annulus_mms(int n) {
  auto F = [n](int I, int J) {
    const double th = 0.5 * pi * I / (n - 1), t = static_cast<double>(J) / (n - 1);
    const double r = 1.0 + (std::exp(2.0 * t) - 1.0) / (std::exp(2.0) - 1.0);
    return Point{r * std::cos(th), r * std::sin(th)};
  };
  const int h = (n - 1) / 2;
  const auto P = test::partition(n, n, F,
                                 {{0, h + 1, 0, h + 1, 0}, {h, n - 1, 0, h + 1, 1}, {h, n - 1, h, n - 1, 2},
                                  {0, h + 1, h, n - 1, 3}});
  const grid::Linking L = grid::Linking::build(P.spec);
  grid::Coordinates xy;
  xy.x.resize(static_cast<std::size_t>(L.n_points()));
  xy.y.resize(static_cast<std::size_t>(L.n_points()));
  for (int s = 0; s < L.n_segments(); ++s)
    for (int j = 0; j < L.jl(s); ++j)
      for (int i = 0; i < L.il(s); ++i) {
        const auto [I, J] = P.map[s][j * L.il(s) + i];
        const Point p = F(I, J);
        const int g = L.global(s, i, j);
        xy.x[g] = p.x, xy.y[g] = p.y;
      }
  flow::BoundaryConditions sides(L.n_segments());
  for (int s : {0, 2})
    for (Side side : grid::all_sides) sides[{s, side}].kind = flow::SideCondition::Kind::Potential;
  return mms_errors(L, xy, sides);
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
