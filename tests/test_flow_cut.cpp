// Flow solver: wake cuts. A jump varying along the cut (the interface the unsteady wake
// uses), a cut on a connection between two different segments, and re-assembly after
// the grid moves (one symbolic analysis, new numeric factorisations).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "segwave/flow/derived.hpp"
#include "segwave/flow/laplace.hpp"
#include "segwave/grid/o_grid.hpp"
#include "segwave/flow/steady.hpp"
#include "segwave/grid/coordinates.hpp"

namespace {

using namespace segwave;
using grid::Point;
using grid::Side;
constexpr double pi = std::numbers::pi;

double theta_of(double x, double y) {
  double t = std::atan2(y, x);
  if (t < 0) t += 2 * pi;
  return t;
}

// phi = sin(x) e^(y/2) + (a + b ln r) theta / (2 pi), theta in [0, 2 pi) from the cut
// along the positive x axis: the jump a + b ln r varies along the cut, the normal
// derivative is continuous across it, and (a + b ln r) theta is harmonic, so
// -Laplacian(phi) = (3/4) sin(x) e^(y/2).
constexpr double ja = 0.3, jb = 0.5;
double vphi(double x, double y, double th) {
  return std::sin(x) * std::exp(0.5 * y) + (ja + jb * 0.5 * std::log(x * x + y * y)) * th / (2 * pi);
}
void vgrad(double x, double y, double th, double& px, double& py) {
  const double r2 = x * x + y * y, g = ja + jb * 0.5 * std::log(r2);
  // grad(theta) = (-y, x) / r^2, grad(ln r) = (x, y) / r^2
  px = std::cos(x) * std::exp(0.5 * y) + (jb * x / r2 * th + g * (-y / r2)) / (2 * pi);
  py = 0.5 * std::sin(x) * std::exp(0.5 * y) + (jb * y / r2 * th + g * (x / r2)) / (2 * pi);
}

double varying_jump_error(int n) {
  std::vector<Point> body;
  for (int k = 0; k < n; ++k) body.push_back({std::cos(2 * pi * k / n), std::sin(2 * pi * k / n)});
  const grid::GeneratedGrid og = grid::make_o_grid(body, {0, 0}, 4.0, n / 4 + 1).grid;
  const grid::Linking& L = og.linking;
  flow::BoundaryConditions sides(L.n_segments());
  sides[{0, Side::North}].kind = flow::SideCondition::Kind::Potential;
  flow::LaplaceSolver solver(L, sides, {grid::SideRef{0, Side::East}});
  solver.assemble(og.xy);
  const auto& cut = solver.cut_points(0);
  auto th_point = [&](int g) {
    const double t = theta_of(og.xy.x[g], og.xy.y[g]);
    return (std::find(cut.begin(), cut.end(), g) != cut.end() || t > 2 * pi - 1e-9) ? 0.0 : t;
  };
  flow::LaplaceData d;
  d.source = [](double x, double y) { return 0.75 * std::sin(x) * std::exp(0.5 * y); };
  d.flux = [](const flow::BoundaryEdge& e, double x, double y) {  // Gauss points lie inside edges: theta's branch is right
    double px, py;
    vgrad(x, y, theta_of(x, y), px, py);
    return px * e.nx + py * e.ny;
  };
  d.dirichlet.assign(static_cast<std::size_t>(L.n_points()), 0.0);
  for (int g = 0; g < L.n_points(); ++g) d.dirichlet[g] = vphi(og.xy.x[g], og.xy.y[g], th_point(g));
  std::vector<double> jump;
  for (int g : cut) jump.push_back(ja + jb * 0.5 * std::log(og.xy.x[g] * og.xy.x[g] + og.xy.y[g] * og.xy.y[g]));
  d.jumps = {jump};
  const auto phi = solver.solve(d);
  double e = 0;
  for (int g = 0; g < L.n_points(); ++g) e = std::max(e, std::abs(phi[g] - vphi(og.xy.x[g], og.xy.y[g], th_point(g))));
  return e;
}

// Annulus 1 < r < R in two segments (upper and lower half), log-polar, n points around:
// segment 1 East matched to segment 2 West at theta = pi, segment 2 East matched to
// segment 1 West at theta = 0, where the cut lies (B side: segment 2).
struct TwoSegment {
  grid::Linking linking;
  grid::Coordinates xy;
};
TwoSegment two_segment_annulus(int n) {
  const int h = n / 2, m = n / 4 + 1;
  auto r_of = [&](int j) { return std::exp(2 * pi * j / n); };
  auto pt = [&](int I, int j) { return Point{r_of(j) * std::cos(2 * pi * I / n), r_of(j) * std::sin(2 * pi * I / n)}; };
  grid::GridSpec spec;
  for (int s = 0; s < 2; ++s) {
    grid::SegmentSpec seg;
    seg.number = s + 1;
    seg.il = h + 2;
    seg.jl = m;
    for (int i = 0; i < seg.il; ++i) {
      seg.side(Side::South).points.push_back(pt(s * h + i, 0));
      seg.side(Side::North).points.push_back(pt(s * h + i, m - 1));
    }
    seg.side(Side::South).ntyp = seg.side(Side::North).ntyp = 1;
    seg.side(Side::East) = {0, 2 - s, static_cast<int>(Side::West), 0, 0, {}};
    seg.side(Side::West) = {0, 2 - s, static_cast<int>(Side::East), 0, 0, {}};
    spec.segments.push_back(seg);
  }
  TwoSegment t{grid::Linking::build(spec), {}};
  t.xy.x.resize(static_cast<std::size_t>(t.linking.n_points()));
  t.xy.y.resize(t.xy.x.size());
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < h + 2; ++i) {
        const Point p = pt(s * h + i, j);
        const int g = t.linking.global(s, i, j);
        t.xy.x[g] = p.x, t.xy.y[g] = p.y;
      }
  return t;
}

struct PhiGradErrors {
  double phi = 0, grad = 0;
};

// Cylinder with circulation Gamma on the two-segment annulus, exact far field.
PhiGradErrors two_segment_cylinder(int n, double gamma) {
  const TwoSegment t = two_segment_annulus(n);
  const grid::Linking& L = t.linking;
  flow::BoundaryConditions sides(L.n_segments());
  for (int s = 0; s < L.n_segments(); ++s) sides[{s, Side::North}].kind = flow::SideCondition::Kind::Potential;
  flow::LaplaceSolver solver(L, sides, {grid::SideRef{1, Side::East}});
  solver.assemble(t.xy);
  const auto& cut = solver.cut_points(0);
  auto th_point = [&](int g) {
    const double th = theta_of(t.xy.x[g], t.xy.y[g]);
    return (std::find(cut.begin(), cut.end(), g) != cut.end() || th > 2 * pi - 1e-9) ? 0.0 : th;
  };
  auto exact = [&](double x, double y, double th) { return x / (x * x + y * y) + gamma * th / (2 * pi); };
  flow::LaplaceData d;
  d.flux = [](const flow::BoundaryEdge& e, double, double) { return e.side.side == Side::South ? -e.nx : 0.0; };
  d.dirichlet.assign(static_cast<std::size_t>(L.n_points()), 0.0);
  for (int g = 0; g < L.n_points(); ++g) d.dirichlet[g] = exact(t.xy.x[g], t.xy.y[g], th_point(g));
  d.jumps = {std::vector<double>(cut.size(), gamma)};
  const auto phi = solver.solve(d);
  const auto grad = flow::point_gradient(solver, t.xy, {phi, d.jumps});
  PhiGradErrors e;
  for (int g = 0; g < L.n_points(); ++g) {
    const double x = t.xy.x[g], y = t.xy.y[g], r2 = x * x + y * y;
    e.phi = std::max(e.phi, std::abs(phi[g] - exact(x, y, th_point(g))));
    const double ex = (y * y - x * x) / (r2 * r2) - gamma * y / (2 * pi * r2);
    const double ey = -2 * x * y / (r2 * r2) + gamma * x / (2 * pi * r2);
    e.grad = std::max(e.grad, std::hypot(grad.x[g] - ex, grad.y[g] - ey));
  }
  return e;
}

}  // namespace

TEST(FlowCut, JumpVaryingAlongTheCutIsSecondOrder) {
  const double e1 = varying_jump_error(32), e2 = varying_jump_error(64), e3 = varying_jump_error(128);
  const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
  std::printf("varying jump: phi errors %.3e %.3e %.3e (orders %.3f %.3f)\n", e1, e2, e3, p1, p2);
  EXPECT_NEAR(p2, 2.0, 0.2);
  EXPECT_GT(p1, 1.7);
}

TEST(FlowCut, CutBetweenTwoSegmentsIsSecondOrder) {
  const double gamma = -2 * pi;
  const PhiGradErrors e1 = two_segment_cylinder(32, gamma), e2 = two_segment_cylinder(64, gamma),
                      e3 = two_segment_cylinder(128, gamma);
  const double p = std::log2(e2.phi / e3.phi), g = std::log2(e2.grad / e3.grad);
  std::printf("two-segment cylinder: phi errors %.3e %.3e %.3e (order %.3f); grad %.3e %.3e %.3e (order %.3f)\n", e1.phi,
              e2.phi, e3.phi, p, e1.grad, e2.grad, e3.grad, g);
  EXPECT_NEAR(p, 2.0, 0.2);
  EXPECT_NEAR(g, 2.0, 0.3);
}

TEST(FlowCut, ReassemblyOnAMovedGridMatchesAFreshSolver) {
  TwoSegment t = two_segment_annulus(64);
  const grid::Linking& L = t.linking;
  flow::BoundaryConditions sides(L.n_segments());
  for (int s = 0; s < L.n_segments(); ++s) sides[{s, Side::North}].kind = flow::SideCondition::Kind::Potential;
  flow::LaplaceSolver reused(L, sides, {grid::SideRef{1, Side::East}});
  reused.assemble(t.xy);
  for (int g = 0; g < L.n_points(); ++g)  // move the free points
    if (L.kind(g) != grid::PointKind::Fixed) {
      const double r = std::hypot(t.xy.x[g], t.xy.y[g]), f = 1.0 + 0.02 * std::sin(3 * r) * t.xy.y[g] / r;
      t.xy.x[g] *= f, t.xy.y[g] *= f;
    }
  reused.assemble(t.xy);
  flow::LaplaceSolver fresh(L, sides, {grid::SideRef{1, Side::East}});
  fresh.assemble(t.xy);
  flow::LaplaceData d;
  d.source = [](double x, double y) { return x * y; };
  d.flux = [](const flow::BoundaryEdge& e, double, double) { return -e.nx; };
  d.jumps = {std::vector<double>(reused.cut_points(0).size(), 0.7)};
  const auto a = reused.solve(d), b = fresh.solve(d);
  double diff = 0, scale = 0;
  for (std::size_t k = 0; k < a.size(); ++k) diff = std::max(diff, std::abs(a[k] - b[k])), scale = std::max(scale, std::abs(b[k]));
  EXPECT_LT(diff, 1e-12 * scale);
  EXPECT_GT(scale, 0.1);
}

namespace {

// Annulus 1 < r < R as two rings (inner segment 1, outer segment 2, each self-matched
// East/West; inner North matched to outer South), log-polar with n points around and the
// radial index J = j (inner), J = j + m1 - 2 (outer). The cut runs along theta = 0 through
// both rings: two cut pieces, one per ring's East/West connection.
TwoSegment two_ring_annulus(int n, int m1, int m2) {
  auto pt = [&](int I, int J) {
    const double r = std::exp(2 * pi * J / n);
    return Point{r * std::cos(2 * pi * I / n), r * std::sin(2 * pi * I / n)};
  };
  grid::GridSpec spec;
  for (int s = 0; s < 2; ++s) {
    grid::SegmentSpec seg;
    seg.number = s + 1;
    seg.il = n + 2;
    seg.jl = s == 0 ? m1 : m2;
    seg.side(Side::East) = {0, s + 1, static_cast<int>(Side::West), 0, 0, {}};
    seg.side(Side::West) = {0, s + 1, static_cast<int>(Side::East), 0, 0, {}};
    spec.segments.push_back(seg);
  }
  for (int i = 0; i < n + 2; ++i) {
    spec.segments[0].side(Side::South).points.push_back(pt(i, 0));
    spec.segments[1].side(Side::North).points.push_back(pt(i, m1 - 2 + m2 - 1));
  }
  spec.segments[0].side(Side::South).ntyp = spec.segments[1].side(Side::North).ntyp = 1;
  spec.segments[0].side(Side::North) = {0, 2, static_cast<int>(Side::South), 0, 0, {}};
  spec.segments[1].side(Side::South) = {0, 1, static_cast<int>(Side::North), 0, 0, {}};
  TwoSegment t{grid::Linking::build(spec), {}};
  t.xy.x.resize(static_cast<std::size_t>(t.linking.n_points()));
  t.xy.y.resize(t.xy.x.size());
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < t.linking.jl(s); ++j)
      for (int i = 0; i < n + 2; ++i) {
        const Point p = pt(i, s == 0 ? j : j + m1 - 2);
        const int g = t.linking.global(s, i, j);
        t.xy.x[g] = p.x, t.xy.y[g] = p.y;
      }
  return t;
}

}  // namespace

TEST(FlowCut, CutCrossingTwoSegmentsIsSecondOrderAndDrivesTheSteadySolver) {
  const double gamma = -2 * pi;
  auto errors = [&](int n) {
    const TwoSegment t = two_ring_annulus(n, n / 8 + 1, n / 8 + 2);
    const grid::Linking& L = t.linking;
    flow::BoundaryConditions sides(L.n_segments());
    sides[{1, Side::North}].kind = flow::SideCondition::Kind::Potential;
    flow::LaplaceSolver solver(L, sides, {grid::SideRef{0, Side::East}, grid::SideRef{1, Side::East}});
    solver.assemble(t.xy);
    std::vector<int> cut(solver.cut_points(0));
    cut.insert(cut.end(), solver.cut_points(1).begin(), solver.cut_points(1).end());
    auto th_point = [&](int g) {
      const double th = theta_of(t.xy.x[g], t.xy.y[g]);
      return (std::find(cut.begin(), cut.end(), g) != cut.end() || th > 2 * pi - 1e-9) ? 0.0 : th;
    };
    auto exact = [&](double x, double y, double th) { return x / (x * x + y * y) + gamma * th / (2 * pi); };
    flow::LaplaceData d;
    d.flux = [](const flow::BoundaryEdge& e, double, double) { return e.side.side == Side::South ? -e.nx : 0.0; };
    d.dirichlet.assign(static_cast<std::size_t>(L.n_points()), 0.0);
    for (int g = 0; g < L.n_points(); ++g) d.dirichlet[g] = exact(t.xy.x[g], t.xy.y[g], th_point(g));
    d.jumps = {std::vector<double>(solver.cut_points(0).size(), gamma),
               std::vector<double>(solver.cut_points(1).size(), gamma)};
    const auto phi = solver.solve(d);
    const auto grad = flow::point_gradient(solver, t.xy, {phi, d.jumps});
    PhiGradErrors e;
    for (int g = 0; g < L.n_points(); ++g) {
      const double x = t.xy.x[g], y = t.xy.y[g], r2 = x * x + y * y;
      e.phi = std::max(e.phi, std::abs(phi[g] - exact(x, y, th_point(g))));
      const double ex = (y * y - x * x) / (r2 * r2) - gamma * y / (2 * pi * r2);
      const double ey = -2 * x * y / (r2 * r2) + gamma * x / (2 * pi * r2);
      e.grad = std::max(e.grad, std::hypot(grad.x[g] - ex, grad.y[g] - ey));
    }
    return e;
  };
  const PhiGradErrors e1 = errors(32), e2 = errors(64), e3 = errors(128);
  const double p = std::log2(e2.phi / e3.phi), g = std::log2(e2.grad / e3.grad);
  std::printf("cut across two rings: phi errors %.3e %.3e %.3e (order %.3f); grad %.3e %.3e %.3e (order %.3f)\n", e1.phi,
              e2.phi, e3.phi, p, e1.grad, e2.grad, e3.grad, g);
  EXPECT_NEAR(p, 2.0, 0.2);
  EXPECT_NEAR(g, 2.0, 0.3);

  // The steady solver with the cut continued through the outer ring: imposed circulation,
  // vortex far field; C_L = -2 Gamma / (U chord) = 2 pi with chord = 2 a = 2.
  const TwoSegment t = two_ring_annulus(128, 17, 18);
  flow::SteadyCase sc;
  sc.conditions = flow::BoundaryConditions(2);
  sc.conditions[{0, Side::South}].kind = flow::SideCondition::Kind::Body;
  sc.conditions[{1, Side::North}].kind = flow::SideCondition::Kind::Vortex;
  sc.body.sides = {grid::SideRef{0, Side::South}};
  sc.body.cut = {grid::SideRef{0, Side::East}};
  sc.body.cut.push_back(grid::SideRef{1, Side::East});
  sc.body.kutta = false;
  sc.circulation = gamma;
  sc.chord = 2.0;
  sc.body.sharp_trailing_edge = false;
  flow::SteadySolver steady(t.linking, sc);
  const flow::SteadyResult r = steady.solve(t.xy);
  std::printf("two-ring steady: CL %.6f (Kutta-Joukowski %.6f), surface circulation %.6f\n", r.lift_coefficient,
              r.kutta_joukowski_lift, r.surface_circulation);
  EXPECT_NEAR(r.kutta_joukowski_lift, 2 * pi, 1e-12);
  // Far field at R = e^(2 pi 33/128) = 5.06 a: the doublet missing from phi = Gamma theta / 2 pi
  // lowers the surface speed's uniform-stream part by about (a/R)^2 = 3.9 %, and the lift with it.
  EXPECT_NEAR(r.lift_coefficient, 2 * pi * (1 - 1 / (5.06 * 5.06)), 0.01 * 2 * pi);
  EXPECT_NEAR(r.surface_circulation, gamma, 1e-2);
}

// The consistent boundary flux (LaplaceSolver::reaction) across a wake cut: phi = ln r +
// J theta / (2 pi) on an O-grid with the cut at theta = 0, body flux from ln r, outer ring
// Dirichlet. With the jumps passed, the reaction vanishes at every free point (the
// discrete equations, cut points included) and its sum over the outer ring equals the
// flux through the body (discrete conservation), 2 pi; without them it does not vanish.
TEST(FlowCut, ReactionWithJumpsIsTheConsistentFlux) {
  const int n = 64;
  std::vector<Point> body;
  for (int k = 0; k < n; ++k) body.push_back({std::cos(2 * pi * k / n), std::sin(2 * pi * k / n)});
  const grid::GeneratedGrid og = grid::make_o_grid(body, {0, 0}, 4.0, n / 4 + 1).grid;
  const grid::Linking& L = og.linking;
  flow::BoundaryConditions sides(L.n_segments());
  sides[{0, Side::North}].kind = flow::SideCondition::Kind::Potential;
  flow::LaplaceSolver solver(L, sides, {grid::SideRef{0, Side::East}});
  solver.assemble(og.xy);
  const double J = 0.7;
  const auto& cut = solver.cut_points(0);
  flow::LaplaceData d;
  d.flux = [](const flow::BoundaryEdge& e, double x, double y) {  // grad ln r . n
    const double r2 = x * x + y * y;
    return (x * e.nx + y * e.ny) / r2;
  };
  d.dirichlet.assign(static_cast<std::size_t>(L.n_points()), 0.0);
  for (int g = 0; g < L.n_points(); ++g) {
    const double t = theta_of(og.xy.x[g], og.xy.y[g]);
    const bool on_cut = std::find(cut.begin(), cut.end(), g) != cut.end() || t > 2 * pi - 1e-9;
    d.dirichlet[g] = 0.5 * std::log(og.xy.x[g] * og.xy.x[g] + og.xy.y[g] * og.xy.y[g]) + J * (on_cut ? 0.0 : t) / (2 * pi);
  }
  d.jumps = {std::vector<double>(cut.size(), J)};
  const auto phi = solver.solve(d);
  const auto with = solver.reaction({phi, d.jumps}), without = solver.reaction({phi, {}});
  const auto outer = L.side_points(0, Side::North);
  double free_max = 0, free_max_without = 0, outer_sum = 0;
  for (int g = 0; g < L.n_points(); ++g) {
    const bool is_outer = std::find(outer.begin(), outer.end(), g) != outer.end();
    if (is_outer) continue;
    // body points carry their Neumann load: subtract it by comparing with the load-free interior only
    const auto copies = L.copies(g);
    bool on_body = false;
    for (const auto& c : copies) on_body = on_body || c.j == 0;
    if (on_body) continue;
    free_max = std::max(free_max, std::abs(with[g]));
    free_max_without = std::max(free_max_without, std::abs(without[g]));
  }
  auto side_sum = [&](const std::vector<int>& ids) {
    double sum = 0;
    for (std::size_t k = 0; k < ids.size(); ++k)
      if (std::find(ids.begin(), ids.begin() + static_cast<long>(k), ids[k]) == ids.begin() + static_cast<long>(k))
        sum += with[ids[k]];
    return sum;
  };
  outer_sum = side_sum(outer);
  const double body_sum = side_sum(L.side_points(0, Side::South));
  EXPECT_LT(free_max, 1e-10);
  EXPECT_GT(free_max_without, 1e-2);
  // Discrete conservation: what leaves through the outer ring enters through the body.
  EXPECT_NEAR(outer_sum + body_sum, 0.0, 1e-10);
  // ... and it is the source's flux 2 pi up to the edge quadrature of the body load.
  EXPECT_NEAR(outer_sum, 2 * pi, 1e-5);
}
