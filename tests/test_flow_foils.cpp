// Flow solver: Joukowski and Karman-Trefftz sections in an unbounded stream, with the
// Kutta condition, against the exact conformal-map solution (lift and surface cp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "segwave/grid/o_grid.hpp"
#include "segwave/grid/section.hpp"
#include "segwave/flow/steady.hpp"
#include "segwave/grid/curve.hpp"

namespace {

using namespace segwave;
using grid::Point;
using grid::Side;
using cplx = std::complex<double>;
constexpr double pi = std::numbers::pi;

struct FoilResult {
  double cl = 0, cl_exact = 0, cd = 0, cp_error = 0, gamma = 0, gamma_exact = 0, kj = 0;
  int unknowns = 0;
};

// The section turned nose-up by alpha in a stream U = 1 along +x; the exact flow is the
// circle theorem in the zeta plane with the Kutta circulation
// Gamma = -4 pi a U sin(alpha + beta), beta = -arg(c - centre), so (lift = -rho U Gamma)
// C_L = 8 pi (a / chord) sin(alpha + beta) for any map with dz/dzeta -> 1 at infinity
// (Joukowski and Karman-Trefftz both), chord = largest distance from the trailing edge.
FoilResult foil(const grid::ConformalSection& sec, double alpha_deg, int n, double far_chords = 50.0,
               bool clockwise = false) {
  const double alpha = alpha_deg * pi / 180.0;
  const cplx rot = std::polar(1.0, -alpha);
  std::vector<Point> body;
  std::vector<cplx> zeta;
  for (int k = 0; k < n; ++k) {
    zeta.push_back(sec.circle_point(static_cast<double>(k) / n));
    const cplx z = rot * sec.map(zeta.back());
    body.push_back({z.real(), z.imag()});
  }
  if (clockwise) {  // same points from the trailing edge along the lower surface first
    std::reverse(body.begin() + 1, body.end());
    std::reverse(zeta.begin() + 1, zeta.end());
  }
  const double chord = grid::conformal_chord(sec);
  const cplx mid = rot * 0.5 * (sec.map(cplx(sec.c, 0.0)) + sec.map(sec.circle_point(0.5)));
  const grid::GeneratedGrid og = grid::make_o_grid(body, {mid.real(), mid.imag()}, far_chords * chord,
                                                   static_cast<int>(std::lround(0.8 * n)) + 1).grid;
  flow::SteadyCase sc;
  sc.U = 1.0;
  sc.conditions = flow::BoundaryConditions(1);
  sc.conditions[{0, Side::South}].kind = flow::SideCondition::Kind::Body;
  sc.conditions[{0, Side::North}].kind = flow::SideCondition::Kind::Vortex;
  sc.body.sides = {grid::SideRef{0, Side::South}};
  sc.body.cut = {grid::SideRef{0, Side::East}};
  sc.vortex_centre = {mid.real(), mid.imag()};
  sc.chord = chord;
  flow::SteadySolver solver(og.linking, sc);
  const flow::SteadyResult r = solver.solve(og.xy);
  FoilResult out;
  const double a = sec.radius(), beta = -sec.trailing_edge_theta();
  out.cl = r.lift_coefficient;
  out.cd = r.drag_coefficient;
  out.kj = r.kutta_joukowski_lift;
  out.cl_exact = 8 * pi * a / chord * std::sin(alpha + beta);
  out.gamma = r.circulation;
  out.gamma_exact = -4 * pi * a * std::sin(alpha + beta);
  out.unknowns = r.unknowns;
  // Exact surface speed |dF/dzeta| / |dz/dzeta|; the trailing edge itself (0/0) is skipped.
  for (int k = 1; k < n; ++k) {
    const cplx zr = zeta[k] - sec.centre;
    const cplx dF = std::polar(1.0, -alpha) - a * a * std::polar(1.0, alpha) / (zr * zr) +
                    out.gamma_exact / (cplx(0, 2 * pi) * zr);
    const double q = std::abs(dF) / std::abs(sec.derivative(zeta[k]));
    out.cp_error = std::max(out.cp_error, std::abs(r.surface.cp[k] - (1 - q * q)));
  }
  return out;
}

struct FoilCase {
  const char* name;
  grid::ConformalSection section;
  double alpha_deg;
};

grid::ConformalSection karman_trefftz(double eps, double delta, double tau_deg) {
  return {{-eps, delta}, 1.0, tau_deg * pi / 180.0};
}

}  // namespace

class FlowFoil : public ::testing::TestWithParam<FoilCase> {};

TEST_P(FlowFoil, LiftAndPressureMatchTheConformalMap) {
  const FoilCase& c = GetParam();
  const FoilResult coarse = foil(c.section, c.alpha_deg, 96), fine = foil(c.section, c.alpha_deg, 192);
  const double e_coarse = std::abs(coarse.cl / coarse.cl_exact - 1), e_fine = std::abs(fine.cl / fine.cl_exact - 1);
  std::printf("%s alpha %.1f: CL exact %.5f; n=96: %.5f (err %.3e, KJ %.5f, CD %.2e, cp err %.3e); n=192: %.5f (err "
              "%.3e, KJ %.5f, CD %.2e, cp err %.3e), unknowns %d\n",
              c.name, c.alpha_deg, fine.cl_exact, coarse.cl, e_coarse, coarse.kj, coarse.cd, coarse.cp_error, fine.cl,
              e_fine, fine.kj, fine.cd, fine.cp_error, fine.unknowns);
  EXPECT_LT(e_fine, 0.005);                                  // within 0.5% at the default n = 192
  EXPECT_GT(std::log2(e_coarse / e_fine), 1.6);              // converging at about second order
  EXPECT_GT(std::log2(coarse.cp_error / fine.cp_error), 1.6);  // max surface cp error
  EXPECT_LT(fine.cp_error, 0.1);
  EXPECT_LT(std::abs(fine.cd), 2e-3);                          // d'Alembert
  EXPECT_NEAR(fine.kj, fine.cl, 2e-3 * std::abs(fine.cl_exact) + 1e-4);  // Kutta-Joukowski vs pressure
}

INSTANTIATE_TEST_SUITE_P(
    Sections, FlowFoil,
    ::testing::Values(FoilCase{"Joukowski 0.1/0", grid::joukowski(0.1, 0.0), 2.0},
                      FoilCase{"Joukowski 0.1/0", grid::joukowski(0.1, 0.0), 5.0},
                      FoilCase{"Joukowski 0.1/0", grid::joukowski(0.1, 0.0), 10.0},
                      FoilCase{"Joukowski 0.1/0.1", grid::joukowski(0.1, 0.1), 0.0},
                      FoilCase{"Joukowski 0.1/0.1", grid::joukowski(0.1, 0.1), 5.0},
                      FoilCase{"Karman-Trefftz 0.1/0.05/10deg", karman_trefftz(0.1, 0.05, 10.0), 0.0},
                      FoilCase{"Karman-Trefftz 0.1/0.05/10deg", karman_trefftz(0.1, 0.05, 10.0), 5.0},
                      FoilCase{"Karman-Trefftz 0.1/0.05/10deg", karman_trefftz(0.1, 0.05, 10.0), 10.0}));

TEST(FlowFoilOrientation, ClockwiseBodyGivesTheSameLift) {
  const auto sec = grid::joukowski(0.1, 0.1);
  const FoilResult ccw = foil(sec, 5.0, 128), cw = foil(sec, 5.0, 128, 50.0, true);
  std::printf("Joukowski 0.1/0.1 at 5 deg, n = 128: CL %.6f (counter-clockwise body), %.6f (clockwise); "
              "Gamma %.6f, %.6f\n", ccw.cl, cw.cl, ccw.gamma, cw.gamma);
  EXPECT_NEAR(cw.cl, ccw.cl, 1e-9 + 1e-6 * std::abs(ccw.cl));
  EXPECT_NEAR(cw.gamma, ccw.gamma, 1e-6 * std::abs(ccw.gamma));
  EXPECT_LT(cw.cp_error, 0.1);
}

TEST(FlowCylinderSteady, ImposedCirculationWithVortexFarField) {
  // Cylinder a = 0.5 (chord 1), U = 1, Gamma = -pi/2 imposed (no Kutta condition), far
  // field phi = Gamma theta / 2 pi at R = 50: C_L = -2 Gamma / (U c) = pi, C_D = 0.
  const int n = 128;
  const double a = 0.5, gamma = -0.5 * pi;
  std::vector<Point> body;
  for (int k = 0; k < n; ++k) body.push_back({a * std::cos(2 * pi * k / n), a * std::sin(2 * pi * k / n)});
  const grid::GeneratedGrid og = grid::make_o_grid(body, {0, 0}, 50.0, 105).grid;
  flow::SteadyCase sc;
  sc.conditions = flow::BoundaryConditions(1);
  sc.conditions[{0, Side::South}].kind = flow::SideCondition::Kind::Body;
  sc.conditions[{0, Side::North}].kind = flow::SideCondition::Kind::Vortex;
  sc.body.sides = {grid::SideRef{0, Side::South}};
  sc.body.cut = {grid::SideRef{0, Side::East}};
  sc.body.kutta = false;
  sc.circulation = gamma;
  sc.chord = 2 * a;
  sc.body.sharp_trailing_edge = false;
  flow::SteadySolver solver(og.linking, sc);
  const flow::SteadyResult r = solver.solve(og.xy);
  double vt_error = 0;
  for (std::size_t k = 0; k < r.surface.points.size(); ++k) {
    const double th = 2 * pi * static_cast<double>(k) / n;
    vt_error = std::max(vt_error, std::abs(r.surface.vt[k] - (-2 * std::sin(th) + gamma / (2 * pi * a))));
  }
  std::printf("cylinder, imposed Gamma = -pi/2: CL %.6f (exact pi), KJ %.6f, CD %.2e, surface circulation %.6f, max vt "
              "error %.3e\n", r.lift_coefficient, r.kutta_joukowski_lift, r.drag_coefficient, r.surface_circulation,
              vt_error);
  EXPECT_NEAR(r.circulation, gamma, 1e-12);
  EXPECT_NEAR(r.kutta_joukowski_lift, pi, 1e-12);
  EXPECT_NEAR(r.lift_coefficient, pi, 2e-3 * pi);
  EXPECT_NEAR(r.surface_circulation, gamma, 1e-3);
  EXPECT_LT(std::abs(r.drag_coefficient), 1e-3);
  EXPECT_LT(vt_error, 5e-3);
}

namespace {

// The conformal O-grid of a section (the image of a log-polar grid about the circle, square
// cells, ratio e^(2 pi / n) between rings) as one self-matched segment or as two segments
// (upper and lower half, joined at the leading-edge ray and, through the cut, at the
// trailing edge). Both describe the same grid points, cells and conditions.
struct SectionGrid {
  grid::Linking linking;
  grid::Coordinates xy;
};
SectionGrid conformal_o_grid(const grid::ConformalSection& sec, double alpha_deg, int n, int m, bool two_segments) {
  const cplx rot = std::polar(1.0, -alpha_deg * pi / 180.0);
  auto P = [&](int I, int J) {
    const cplx zeta = sec.centre + sec.radius() * std::exp(2 * pi * J / n) *
                                       std::polar(1.0, sec.trailing_edge_theta() + 2 * pi * I / n);
    const cplx z = rot * sec.map(zeta);
    return Point{z.real(), z.imag()};
  };
  grid::GridSpec spec;
  const int ns = two_segments ? 2 : 1, h = n / ns;
  for (int s = 0; s < ns; ++s) {
    grid::SegmentSpec seg;
    seg.number = s + 1;
    seg.il = h + 2;
    seg.jl = m;
    for (int i = 0; i < seg.il; ++i) {
      seg.side(Side::South).points.push_back(P(s * h + i, 0));
      seg.side(Side::North).points.push_back(P(s * h + i, m - 1));
    }
    seg.side(Side::South).ntyp = seg.side(Side::North).ntyp = 1;
    const int partner = two_segments ? 2 - s : 1;
    seg.side(Side::East) = {0, partner, static_cast<int>(Side::West), 0, 0, {}};
    seg.side(Side::West) = {0, partner, static_cast<int>(Side::East), 0, 0, {}};
    spec.segments.push_back(seg);
  }
  SectionGrid g{grid::Linking::build(spec), {}};
  g.xy.x.resize(static_cast<std::size_t>(g.linking.n_points()));
  g.xy.y.resize(g.xy.x.size());
  for (int s = 0; s < ns; ++s)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < h + 2; ++i) {
        const Point p = P(s * h + i, j);
        const int k = g.linking.global(s, i, j);
        g.xy.x[k] = p.x, g.xy.y[k] = p.y;
      }
  return g;
}

flow::SteadyResult section_flow(const SectionGrid& g, bool two_segments, double chord) {
  flow::SteadyCase sc;
  const int ns = two_segments ? 2 : 1;
  sc.conditions = flow::BoundaryConditions(ns);
  for (int s = 0; s < ns; ++s) {
    sc.conditions[{s, Side::South}].kind = flow::SideCondition::Kind::Body;
    sc.conditions[{s, Side::North}].kind = flow::SideCondition::Kind::Vortex;
  }
  sc.body.sides = {grid::SideRef{0, Side::South}};
  if (two_segments) sc.body.sides.push_back(grid::SideRef{1, Side::South});
  sc.body.cut = {grid::SideRef{ns - 1, Side::East}};  // the connection through the trailing edge
  sc.chord = chord;
  flow::SteadySolver solver(g.linking, sc);
  return solver.solve(g.xy);
}

}  // namespace

TEST(FlowFoilTopology, TwoSegmentRingGivesTheOneSegmentSolution) {
  // Cambered Joukowski section at 5 degrees on its conformal O-grid (n = 128 around, 100
  // rings: far field at e^(2 pi 99/128) a = 128 a, about 31 chords), described as one
  // segment and as two: a body loop over two sides, the cut on a connection between
  // different segments. The discrete problem is the same, so the answers agree to
  // round-off, and both match the exact lift.
  const auto sec = grid::joukowski(0.1, 0.1);
  const double chord = grid::conformal_chord(sec), alpha = 5.0;
  const SectionGrid g1 = conformal_o_grid(sec, alpha, 128, 100, false), g2 = conformal_o_grid(sec, alpha, 128, 100, true);
  const flow::SteadyResult r1 = section_flow(g1, false, chord), r2 = section_flow(g2, true, chord);
  const double exact = 8 * pi * sec.radius() / chord * std::sin(alpha * pi / 180 - sec.trailing_edge_theta());
  std::printf("conformal O-grid, Joukowski 0.1/0.1 at 5 deg: CL %.8f (1 segment), %.8f (2 segments), exact %.5f; "
              "Gamma %.8f, %.8f; body points %zu, %zu\n",
              r1.lift_coefficient, r2.lift_coefficient, exact, r1.circulation, r2.circulation, r1.surface.points.size(),
              r2.surface.points.size());
  EXPECT_EQ(r1.surface.points.size(), r2.surface.points.size());
  EXPECT_NEAR(r2.lift_coefficient, r1.lift_coefficient, 1e-9);
  EXPECT_NEAR(r2.circulation, r1.circulation, 1e-9);
  EXPECT_NEAR(r1.lift_coefficient, exact, 0.005 * exact);
}
