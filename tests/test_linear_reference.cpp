// The linear free-surface reference (segwave::linear): the exponential integral against
// quadrature of its defining integral, the Kelvin Green function against the free-surface
// condition, the radiation condition and the closed-form trains of a point vortex and a
// source, the panel integrals against quadrature, and the panel solutions: the exact lift of
// a Karman-Trefftz section in an unbounded stream, the dipole train of a circular cylinder as
// its radius shrinks, the point-vortex train of a shrinking foil, convergence in the panel
// count with observed orders, the no-free-surface limits, and the wave resistance from the
// train against the pressure integration.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "gauss_legendre.hpp"
#include "segwave/core/error.hpp"
#include "segwave/grid/curve.hpp"
#include "segwave/linear/exp_integral.hpp"
#include "segwave/linear/kelvin_green.hpp"
#include "segwave/linear/panel_solver.hpp"
#include "segwave/postprocess/richardson.hpp"

namespace {

using namespace segwave;
using namespace segwave::linear;
using postprocess::richardson;
constexpr double pi = std::numbers::pi;
constexpr Complex I{0.0, 1.0};

const auto gauss10 = test_quadrature::gauss_legendre(10);

// exp(s) E1(s) = integral_0^inf exp(-t) / (t + s) dt along the ray t = tau exp(i phi): the
// principal value when the sector between the real axis and the ray does not hold -s.
Complex ray_integral(Complex s, double phi) {
  const Complex w = std::polar(1.0, phi);
  const double end = 90.0 / std::cos(phi);
  Complex sum = 0.0;
  double a = 0.0, b = 1e-4 * std::min(1.0, std::abs(s));
  while (a < end) {
    for (const auto& [x, wx] : gauss10) {
      const double tau = 0.5 * (a + b) + 0.5 * (b - a) * x;
      sum += 0.5 * (b - a) * wx * w * std::exp(-tau * w) / (tau * w + s);
    }
    a = b, b *= 1.15;
  }
  return sum;
}

Complex reference_scaled_e1(Complex s) { return ray_integral(s, s.imag() >= 0.0 ? pi / 4 : -pi / 4); }

TEST(ExpIntegral, PublishedValues) {
  // Abramowitz & Stegun, table 5.1: E1(1) = 0.219383934395520, Ei(1) = 1.895117816355937.
  EXPECT_NEAR(expint_e1({1.0, 0.0}).real(), 0.219383934395520, 1e-15);
  EXPECT_NEAR(expint_e1({1.0, 0.0}).imag(), 0.0, 1e-15);
  // On the negative real axis, from above: E1(-1) = -Ei(1) - i pi, for Im s = +0 and -0.
  for (const double zero : {0.0, -0.0}) {
    const Complex e = expint_e1({-1.0, zero});
    EXPECT_NEAR(e.real(), -1.895117816355937, 1e-14);
    EXPECT_NEAR(e.imag(), -pi, 1e-14);
  }
  EXPECT_THROW(expint_e1(0.0), Error);
  EXPECT_THROW(kelvin_wave_function({0.5, 1.0}), Error);
}

TEST(ExpIntegral, MatchesQuadratureOfTheDefiningIntegralOverThePlane) {
  // Every evaluation region (series, continued fraction, asymptotic series) and their borders.
  double worst_e1 = 0.0, worst_f = 0.0;
  int n_f = 0;
  for (const double r : {0.02, 0.5, 1.0, 3.0, 4.9, 5.1, 8.0, 20.0, 39.0, 41.0, 100.0, 400.0}) {
    std::vector<double> angles;
    for (int k = -12; k <= 12; ++k) angles.push_back(k * pi / 12.0);
    for (const double d : {1e-3, 0.3, 0.45})
      angles.push_back(pi - d), angles.push_back(-pi + d);
    for (const double th : angles) {
      const Complex s = std::polar(r, th);
      const Complex ref = reference_scaled_e1(s);
      worst_e1 = std::max(worst_e1, std::abs(std::exp(s) * expint_e1(s) - ref) / std::abs(ref));
      if (s.real() < 0.0) {
        // The continued wave function: the principal value, minus 2 pi i exp(s) below the axis.
        const Complex f_ref = s.imag() < 0.0 ? ref - 2.0 * pi * I * std::exp(s) : ref;
        worst_f = std::max(worst_f, std::abs(kelvin_wave_function(s) - f_ref) / std::abs(f_ref));
        ++n_f;
      }
    }
  }
  EXPECT_LT(worst_e1, 5e-14);  // measured 1.2e-14 (exp(s) E1 and F alike, 216 points for F)
  EXPECT_LT(worst_f, 5e-14);
  EXPECT_GT(n_f, 100);
  // The continuation itself: below the negative axis the ray above (pi/3) still gives F,
  // without the subtraction (its sector does not hold -s).
  for (const double r : {0.3, 3.0, 12.0, 45.0})
    for (const double d : {0.05, 0.5}) {
      const Complex s = std::polar(r, -pi + d);
      const Complex f_ref = ray_integral(s, pi / 3);
      EXPECT_LT(std::abs(kelvin_wave_function(s) - f_ref) / std::abs(f_ref), 5e-14) << "s = " << s;
    }
}

// Complex velocities of unit source and vortex.
Complex point_velocity(bool vortex, const Surface& sf, Complex c, Complex z) {
  return vortex ? vortex_velocity(sf, c, z) : source_velocity(sf, c, z);
}

TEST(KelvinGreen, SatisfiesTheFreeSurfaceConditionAndIsContinuousBelowTheImage) {
  // phi_xx + k0 phi_y = 0 on y = 0, i.e. Re f' - k0 Im f = 0 (f = u - i v), f' by a
  // fourth-order difference along x; the branch line of the principal E1 (x = x_c) is not a
  // line of the function.
  const Surface sf{SurfaceModel::Kelvin, 2.0};
  const Complex c{0.3, -0.5};
  for (const bool vortex : {false, true}) {
    for (const double x : {-4.0, -1.0, 0.3, 0.31, 2.0, 7.5, 40.0}) {
      const double h = 1e-3;
      auto f = [&](double xx) { return point_velocity(vortex, sf, c, {xx, 0.0}); };
      const Complex df = (8.0 * (f(x + h) - f(x - h)) - (f(x + 2 * h) - f(x - 2 * h))) / (12.0 * h);
      const Complex fx = f(x);
      EXPECT_LT(std::abs(df.real() - sf.k0 * fx.imag()), 1e-9 * sf.k0 * std::abs(fx) + 1e-11)
          << (vortex ? "vortex" : "source") << " x = " << x;
    }
    for (const double y : {-0.2, -2.0, -6.0}) {
      const Complex left = point_velocity(vortex, sf, c, {0.3 - 1e-9, y});
      const Complex right = point_velocity(vortex, sf, c, {0.3 + 1e-9, y});
      EXPECT_LT(std::abs(left - right), 1e-7 * std::abs(left)) << "y = " << y;
    }
  }
}

TEST(KelvinGreen, PointVortexAndSourceTrainsAreTheClosedForms) {
  // eta = -(U/g) u on y = 0. Downstream: a vortex Gamma at depth h gives the train
  // (2 Gamma / U) exp(-k0 h) sin(k0 (x - x_c)), a source m (2 m / U) exp(-k0 h) cos(...);
  // upstream there is no train. The local flow decays as 1 / x^2 for the vortex; the source's
  // net flux leaves the tail u = (m / pi) Re 1 / (x - conj c) + O(1 / x^2), subtracted here.
  const double U = 0.8, g = 9.81, k0 = g / (U * U), h = 0.2, xc = 0.1, lambda = 2 * pi / k0;
  const Surface sf{SurfaceModel::Kelvin, k0};
  const Complex c{xc, -h};
  const double A = 2.0 / U * std::exp(-k0 * h);  // per unit strength
  for (const bool vortex : {false, true}) {
    auto local_eta = [&](double x) {
      const double tail = vortex ? 0.0 : (1.0 / (pi * (Complex(x, 0.0) - std::conj(c)))).real();
      return -U / g * (point_velocity(vortex, sf, c, {x, 0.0}).real() - tail);
    };
    double worst = 0.0, upstream = 0.0;
    for (int j = 0; j < 16; ++j) {
      const double x = xc + 4000.0 * lambda + j * lambda / 16.0;
      const double exact = A * (vortex ? std::sin(k0 * (x - xc)) : std::cos(k0 * (x - xc)));
      worst = std::max(worst, std::abs(local_eta(x) - exact));
      upstream = std::max(upstream, std::abs(local_eta(2 * xc - x)));
    }
    EXPECT_LT(worst, 1e-7 * A) << (vortex ? "vortex" : "source");  // measured 1.1e-8 (vortex: the 1/x^2 part), 9e-13
    EXPECT_LT(upstream, 1e-7 * A) << (vortex ? "vortex" : "source");
  }
}

TEST(KelvinGreen, WavenumberLimitsAreTheZeroPotentialAndRigidLidImages) {
  const Complex c{0.0, -1.0}, z{0.5, -0.3};
  for (const bool vortex : {false, true}) {
    const Complex zp = point_velocity(vortex, {SurfaceModel::ZeroPotential, 0.0}, c, z);
    const Complex rl = point_velocity(vortex, {SurfaceModel::RigidLid, 0.0}, c, z);
    const double d_small_1 = std::abs(point_velocity(vortex, {SurfaceModel::Kelvin, 1e-3}, c, z) - zp);
    const double d_small_2 = std::abs(point_velocity(vortex, {SurfaceModel::Kelvin, 1e-5}, c, z) - zp);
    const double d_large_1 = std::abs(point_velocity(vortex, {SurfaceModel::Kelvin, 1e3}, c, z) - rl);
    const double d_large_2 = std::abs(point_velocity(vortex, {SurfaceModel::Kelvin, 1e5}, c, z) - rl);
    // k0 -> 0: the wave part is (k0 / pi) (-gamma - log s) ~ k0 log k0; k0 -> inf: F - 1/s ~ 1/s^2.
    EXPECT_LT(d_small_1, 1e-3 * std::log(1e3));
    EXPECT_GT(d_small_1 / d_small_2, 40.0);
    EXPECT_LT(d_large_1, 1e-3);
    EXPECT_GT(d_large_1 / d_large_2, 90.0);
  }
}

// Reference panel integrals by composite Gauss quadrature of the point functions.
PanelVelocity panel_by_quadrature(const Surface& sf, Complex a, Complex b, Complex z) {
  PanelVelocity v{0.0, 0.0, 0.0};
  const double length = std::abs(b - a);
  const int pieces = 64;
  for (int p = 0; p < pieces; ++p)
    for (const auto& [x, wx] : gauss10) {
      const double t = (p + 0.5 + 0.5 * x) / pieces, w = 0.5 * wx / pieces * length;
      const Complex zeta = a + t * (b - a);
      v.source += w * source_velocity(sf, zeta, z);
      const Complex fv = vortex_velocity(sf, zeta, z);
      v.vortex_a += w * (1.0 - t) * fv;
      v.vortex_b += w * t * fv;
    }
  return v;
}

TEST(PanelVelocity, MatchesQuadratureOfThePointFunctions) {
  struct Case {
    Complex a, b;
    double k0;
  };
  // Short panels (the wave part by the Taylor series), a long one near the surface (closed
  // form), a vertical one, a long one deep with a large k0 (Taylor on pieces).
  const std::vector<Case> panels{{{0.0, -0.5}, {0.1, -0.52}, 15.0},
                                 {{-0.5, -0.05}, {0.5, -0.1}, 15.0},
                                 {{0.2, -0.3}, {0.2, -0.1}, 4.0},
                                 {{0.0, -2.0}, {0.4, -2.1}, 60.0}};
  const std::vector<Complex> fields{{0.05, -0.3}, {1.0, 0.0}, {-2.0, -0.1}, {0.05, -0.75}, {0.0, 0.0}, {6.0, -0.02}};
  for (const Case& pc : panels)
    for (const Complex z : fields) {
      // Measured: within 1.8e-13 of the scale.
      for (const SurfaceModel m : {SurfaceModel::Kelvin, SurfaceModel::RigidLid, SurfaceModel::Unbounded}) {
        const Surface sf{m, pc.k0};
        const PanelVelocity got = panel_velocity(sf, pc.a, pc.b, z, false);
        const PanelVelocity ref = panel_by_quadrature(sf, pc.a, pc.b, z);
        const double scale = std::abs(ref.source) + std::abs(ref.vortex_a) + std::abs(ref.vortex_b);
        EXPECT_LT(std::abs(got.source - ref.source), 1e-12 * scale) << pc.a << pc.b << z;
        EXPECT_LT(std::abs(got.vortex_a - ref.vortex_a), 1e-12 * scale) << pc.a << pc.b << z;
        EXPECT_LT(std::abs(got.vortex_b - ref.vortex_b), 1e-12 * scale) << pc.a << pc.b << z;
      }
      // The train's amplitude factor: integral of (sigma + i gamma) exp(i k0 conj(zeta)).
      Complex kref = 0.0;
      for (int p = 0; p < 64; ++p)
        for (const auto& [x, wx] : gauss10) {
          const double t = (p + 0.5 + 0.5 * x) / 64, w = 0.5 * wx / 64 * std::abs(pc.b - pc.a);
          kref += w * Complex(0.7, 0.3 * (1.0 - t) - 1.1 * t) * std::exp(I * pc.k0 * std::conj(pc.a + t * (pc.b - pc.a)));
        }
      EXPECT_LT(std::abs(panel_kochin(pc.k0, pc.a, pc.b, 0.7, 0.3, -1.1) - kref), 1e-13 * std::abs(kref) + 1e-300);
    }
  // The own-midpoint value is the limit from the right of a -> b.
  for (const Case& pc : panels) {
    const Surface sf{SurfaceModel::Kelvin, pc.k0};
    const Complex mid = 0.5 * (pc.a + pc.b), right = -I * (pc.b - pc.a);
    const PanelVelocity own = panel_velocity(sf, pc.a, pc.b, mid, true);
    const PanelVelocity near = panel_velocity(sf, pc.a, pc.b, mid + 1e-9 * right, false);
    EXPECT_LT(std::abs(own.source - near.source), 1e-7);
    EXPECT_LT(std::abs(own.vortex_a - near.vortex_a), 1e-7);
    EXPECT_LT(std::abs(own.vortex_b - near.vortex_b), 1e-7);
    // The jumps: a source's outward normal velocity 1/2, a constant vortex density's tangential
    // velocity 1/2 (the direct part; the image and wave parts are smooth there).
    const Complex e = (pc.b - pc.a) / std::abs(pc.b - pc.a);
    const PanelVelocity direct = panel_velocity({SurfaceModel::Unbounded, 0.0}, pc.a, pc.b, mid, true);
    EXPECT_NEAR((direct.source * (-I * e)).real(), 0.5, 1e-15);
    EXPECT_NEAR(((direct.vortex_a + direct.vortex_b) * e).real(), 0.5, 1e-15);
  }
}

// Karman-Trefftz section (eps 0.1, camber delta 0.05, trailing-edge angle 10 deg) at 5 deg:
// the exact circulation Gamma = -4 pi a U sin(alpha + beta), C_L = 8 pi a sin(alpha + beta) / c
// with c the largest distance from the trailing edge.
struct KarmanTrefftz {
  grid::ConformalSection sec{{-0.1, 0.05}, 1.0, 10.0 * pi / 180.0};
  double alpha = 5.0 * pi / 180.0;
  double chord() const {
    const Complex te = sec.map({sec.c, 0.0});
    double best = 0.0, u_best = 0.0;
    for (int k = 1; k < 4000; ++k) {
      const double d = std::abs(sec.map(sec.circle_point(k / 4000.0)) - te);
      if (d > best) best = d, u_best = k / 4000.0;
    }
    double lo = u_best - 1.0 / 4000, hi = u_best + 1.0 / 4000;
    for (int it = 0; it < 200; ++it) {
      const double m1 = lo + 0.381966 * (hi - lo), m2 = hi - 0.381966 * (hi - lo);
      if (std::abs(sec.map(sec.circle_point(m1)) - te) < std::abs(sec.map(sec.circle_point(m2)) - te)) lo = m1;
      else hi = m2;
    }
    return std::abs(sec.map(sec.circle_point(0.5 * (lo + hi))) - te);
  }
  double exact_cl() const { return 8.0 * pi * sec.radius() * std::sin(alpha - sec.trailing_edge_theta()) / chord(); }
  Body body(int n) const {
    Body b;
    b.lifting = true;
    b.chord = chord();
    const Complex rot = std::polar(1.0, -alpha);
    for (int k = 0; k < n; ++k) {
      const Complex z = k == 0 ? sec.map({sec.c, 0.0}) : sec.map(sec.circle_point(static_cast<double>(k) / n));
      b.nodes.push_back({(rot * z).real(), (rot * z).imag() - 10.0});
    }
    return b;
  }
};

TEST(LinearPanels, KarmanTrefftzLiftInAnUnboundedStreamConvergesAtSecondOrder) {
  const KarmanTrefftz kt;
  const double exact = kt.exact_cl();
  const Stream stream{1.0, 9.81, SurfaceModel::Unbounded};
  std::vector<double> cl, clg, cd, cl_hs;
  for (const int n : {100, 200, 400}) {
    const LinearSolution s = solve_linear(kt.body(n), stream, PanelMethod::LinearVortex);
    cl.push_back(s.lift_coefficient), clg.push_back(s.circulation_lift_coefficient), cd.push_back(s.drag_coefficient);
    cl_hs.push_back(solve_linear(kt.body(n), stream, PanelMethod::SourceVortex).lift_coefficient);
  }
  // Exact C_L 0.932585. Measured errors at 100, 200, 400 panels: pressure C_L -8.60e-4,
  // -2.18e-4, -5.45e-5 (order 1.99); Kutta-Joukowski -6.10e-4, -1.57e-4, -3.97e-5 (1.97);
  // drag (d'Alembert: 0) 5.7e-4, 1.3e-4, 3.0e-5; extrapolated C_L within 1.4e-6.
  const auto r = richardson(cl[0], cl[1], cl[2]);
  const auto rg = richardson(clg[0], clg[1], clg[2]);
  EXPECT_NEAR(r.order, 2.0, 0.15);
  EXPECT_NEAR(rg.order, 2.0, 0.15);
  EXPECT_LT(std::abs(cl[2] - exact), 6e-5);
  EXPECT_LT(std::abs(clg[2] - exact), 4.5e-5);
  EXPECT_LT(std::abs(r.extrapolated - exact), 2e-6);
  EXPECT_LT(std::abs(rg.extrapolated - exact), 2e-6);
  EXPECT_LT(std::abs(cd[2]), 3.5e-5);
  EXPECT_LT(std::abs(cd[2]), 0.3 * std::abs(cd[0]));
  // Hess-Smith: first order to the same limit (errors -2.1e-2, -1.0e-2, -5.0e-3; extrapolated
  // +2.5e-4).
  const auto rh = richardson(cl_hs[0], cl_hs[1], cl_hs[2]);
  EXPECT_NEAR(rh.order, 1.0, 0.2);
  EXPECT_LT(std::abs(rh.extrapolated - exact), 3e-4);
}

double dipole_amplitude(double a, double h, double k0) { return 4.0 * pi * k0 * a * a * std::exp(-k0 * h); }

TEST(LinearPanels, CylinderTrainTendsToTheDipoleAsTheRadiusShrinks) {
  // The project's cylinder case speed and depth (U = 0.8 m/s, h = 0.4 m, k0 h = 6.13).
  const double U = 0.8, g = 9.81, h = 0.4, k0 = g / (U * U);
  const Stream stream{U, g, SurfaceModel::Kelvin};
  std::vector<double> deviation;  // extrapolated A / A_dipole - 1
  for (const double ah : {0.2, 0.1, 0.05}) {
    const double a = ah * h;
    std::vector<double> ratio, drag;
    for (const int n : {64, 128, 256}) {
      const LinearSolution s = solve_linear(circle_body(a, h, n), stream, PanelMethod::LinearVortex);
      ratio.push_back(s.amplitude / dipole_amplitude(a, h, k0));
      drag.push_back(s.force_x / s.wave_resistance);
      EXPECT_NEAR(s.circulation, 0.0, 1e-14);
    }
    const auto r = richardson(ratio[0], ratio[1], ratio[2]);
    EXPECT_NEAR(r.order, 2.0, 0.15) << "a/h = " << ah;
    EXPECT_LT(r.error_bar, 2.5e-4) << "a/h = " << ah;  // measured 1.6e-4
    deviation.push_back(r.extrapolated - 1.0);
    // Pressure drag / train's energy flux - 1: -3.3e-3, -8.1e-4, -2.0e-4 (order 2).
    const auto rd = richardson(drag[0], drag[1], drag[2]);
    EXPECT_NEAR(rd.order, 2.0, 0.15);
    EXPECT_NEAR(rd.extrapolated, 1.0, 1e-4);
    EXPECT_NEAR(drag[2], 1.0, 3e-4);
  }
  // Measured: 1.72e-2, 3.79e-3, 9.2e-4: the finite-radius correction falls as (a/h)^2.
  const double order = std::log(deviation[1] / deviation[2]) / std::log(2.0);
  EXPECT_NEAR(order, 2.0, 0.1);
  EXPECT_GT(deviation[2], 0.0);
  EXPECT_LT(deviation[2], 1.2e-3);
}

TEST(LinearPanels, ShrinkingFoilTendsToThePointVortexTrain) {
  // NACA 0004 at 5 deg, mid-chord 0.3 m deep, U = 0.8 m/s; the chord shrinks with k0 c.
  // A / (2 |Gamma| exp(-k0 h) / U) - 1: measured 0.0231, 0.0119, 0.0060 at k0 c = 0.2, 0.1, 0.05.
  const double U = 0.8, g = 9.81, k0 = g / (U * U), h = 0.3;
  std::vector<double> dev;
  for (const double k0c : {0.2, 0.1, 0.05}) {
    const LinearSolution s =
        solve_linear(naca_body("0004", k0c / k0, 5.0, h, 128), {U, g, SurfaceModel::Kelvin}, PanelMethod::LinearVortex);
    dev.push_back(s.amplitude / (2.0 * std::abs(s.circulation) * std::exp(-k0 * h) / U) - 1.0);
  }
  EXPECT_NEAR(std::log(dev[0] / dev[1]) / std::log(2.0), 1.0, 0.1);
  EXPECT_NEAR(std::log(dev[1] / dev[2]) / std::log(2.0), 1.0, 0.1);
  EXPECT_LT(std::abs(dev[2]), 7e-3);
}

TEST(LinearPanels, DuncanFoilConvergesAtSecondOrderAndItsResistanceMatchesTheTrain) {
  // NACA 0012 at 5 deg, chord 0.203 m, mid-chord 0.21 m deep (h/c = 1.034), U = 0.8 m/s.
  const double U = 0.8, g = 9.81, c = 0.203, h = 0.21;
  const Stream stream{U, g, SurfaceModel::Kelvin};
  std::vector<double> A, cl, fx, R, A_hs;
  for (const int n : {128, 256, 512}) {
    const LinearSolution s = solve_linear(naca_body("0012", c, 5.0, h, n), stream, PanelMethod::LinearVortex);
    A.push_back(s.amplitude), cl.push_back(s.lift_coefficient), fx.push_back(s.force_x), R.push_back(s.wave_resistance);
    EXPECT_NEAR(s.wavelength, 2 * pi * U * U / g, 1e-15);
    if (n < 512) A_hs.push_back(solve_linear(naca_body("0012", c, 5.0, h, n), stream, PanelMethod::SourceVortex).amplitude);
  }
  const auto ra = richardson(A[0], A[1], A[2]), rl = richardson(cl[0], cl[1], cl[2]);
  const auto rf = richardson(fx[0], fx[1], fx[2]), rr = richardson(R[0], R[1], R[2]);
  for (const auto& r : {ra, rl, rf, rr}) EXPECT_NEAR(r.order, 2.0, 0.3);
  // A = 8.3485 mm, C_L = 0.77356; error bars (GCI) measured 2.7e-5 and 5.0e-5 relative.
  EXPECT_LT(ra.error_bar, 4e-5 * ra.extrapolated);
  EXPECT_LT(rl.error_bar, 7e-5 * rl.extrapolated);
  // Pressure drag and g A^2 / 4: the extrapolated values agree within their error bars and
  // 1e-4 (measured 1.3e-4 relative, F_x's GCI 1.2 %); on the finest level within 1.5 % (0.97 %).
  EXPECT_LT(std::abs(rf.extrapolated - rr.extrapolated), rf.error_bar + rr.error_bar + 1e-4 * rr.extrapolated);
  EXPECT_LT(std::abs(fx[2] - R[2]), 1.5e-2 * R[2]);
  // Hess-Smith (Giesing & Smith's source-and-vortex form) approaches the same train.
  EXPECT_LT(std::abs(A_hs[1] - ra.extrapolated), 0.6 * std::abs(A_hs[0] - ra.extrapolated));
  EXPECT_LT(std::abs(A_hs[1] - ra.extrapolated), 3e-3 * ra.extrapolated);
}

TEST(LinearPanels, NoFreeSurfaceLimits) {
  const double U = 0.8, g = 9.81, c = 0.203;
  const int n = 128;
  auto cl = [&](double h, double speed, SurfaceModel m) {
    return solve_linear(naca_body("0012", c, 5.0, h, n), {speed, g, m}, PanelMethod::LinearVortex).lift_coefficient;
  };
  // Depth: the lift tends to the unbounded one as 1 / h (at large k0 h the surface acts as a
  // rigid lid, whose image vortex at 2 h changes the onset flow by Gamma / (4 pi h)).
  const double unbounded = cl(1.0, U, SurfaceModel::Unbounded);
  const double d8 = cl(8 * c, U, SurfaceModel::Kelvin) - unbounded, d16 = cl(16 * c, U, SurfaceModel::Kelvin) - unbounded,
               d32 = cl(32 * c, U, SurfaceModel::Kelvin) - unbounded;
  EXPECT_NEAR(std::log(d8 / d16) / std::log(2.0), 1.1, 0.2);
  EXPECT_NEAR(std::log(d16 / d32) / std::log(2.0), 1.05, 0.15);
  EXPECT_LT(std::abs(d32), 1e-3);
  // Speed at a fixed depth (h = c): k0 -> 0 is the zero-potential surface, k0 -> infinity the
  // rigid lid, with differences of order k0 and 1 / k0.
  const double zp = cl(c, U, SurfaceModel::ZeroPotential), rl = cl(c, U, SurfaceModel::RigidLid);
  auto at_k0c = [&](double k0c) { return cl(c, std::sqrt(g * c / k0c), SurfaceModel::Kelvin); };
  EXPECT_LT(std::abs(at_k0c(1e-4) - zp), 3e-4);
  EXPECT_GT(std::abs(at_k0c(1e-3) - zp) / std::abs(at_k0c(1e-4) - zp), 8.0);
  EXPECT_LT(std::abs(at_k0c(1e4) - rl), 2e-5);
  EXPECT_GT(std::abs(at_k0c(1e3) - rl) / std::abs(at_k0c(1e4) - rl), 8.0);
  EXPECT_GT(rl, unbounded);  // the rigid lid raises the lift, the zero-potential surface lowers it
  EXPECT_LT(zp, unbounded);
}

TEST(LinearPanels, ElevationSignRadiationAndFarTrain) {
  const double U = 0.8, g = 9.81, c = 0.203, h = 0.21, k0 = g / (U * U), lambda = 2 * pi / k0;
  const LinearSolution s =
      solve_linear(naca_body("0012", c, 5.0, h, 128), {U, g, SurfaceModel::Kelvin}, PanelMethod::LinearVortex);
  // Kinematic condition U eta_x = v on y = 0 with eta = -(U / g) u: the sign of the elevation.
  for (const double x : {-0.5, -0.1, 0.0, 0.05, 0.3, 1.0}) {
    const double dx = 1e-4;
    const std::vector<double> xs{x - 2 * dx, x - dx, x + dx, x + 2 * dx};
    const std::vector<double> e = surface_elevation(s, xs);
    const double eta_x = (8.0 * (e[2] - e[1]) - (e[3] - e[0])) / (12.0 * dx);
    const double v = -perturbation_velocity(s, {x, 0.0}).imag();
    EXPECT_NEAR(U * eta_x, v, 1e-8 * U) << "x = " << x;
  }
  // The lifting foil's first trough follows it: eta < 0 a quarter wavelength behind.
  const std::vector<double> behind{0.25 * lambda}, far{-40 * lambda}, down{40 * lambda, 40.25 * lambda};
  EXPECT_LT(surface_elevation(s, behind)[0], -0.5 * s.amplitude);
  EXPECT_LT(std::abs(surface_elevation(s, far)[0]), 1e-3 * s.amplitude);
  const std::vector<double> e_down = surface_elevation(s, down);
  for (std::size_t k = 0; k < down.size(); ++k) EXPECT_NEAR(e_down[k], train_elevation(s, down[k]), 1e-3 * s.amplitude);
  EXPECT_NEAR(std::hypot(e_down[0], e_down[1]), s.amplitude, 2e-3 * s.amplitude);
}

TEST(LinearPanels, RejectsBadBodies) {
  Body b = circle_body(0.1, 0.5, 16);
  std::vector<grid::Point> reversed(b.nodes.rbegin(), b.nodes.rend());
  Body cw = b;
  cw.nodes = reversed;
  EXPECT_THROW(solve_linear(cw, {0.8, 9.81, SurfaceModel::Kelvin}, PanelMethod::LinearVortex), Error);
  EXPECT_THROW(solve_linear(circle_body(0.1, 0.05, 16), {0.8, 9.81, SurfaceModel::Kelvin}, PanelMethod::LinearVortex),
               Error);  // pierces the surface
  EXPECT_NO_THROW(solve_linear(circle_body(0.1, 0.05, 16), {0.8, 9.81, SurfaceModel::Unbounded}, PanelMethod::LinearVortex));
  EXPECT_THROW(solve_linear(b, {0.0, 9.81, SurfaceModel::Kelvin}, PanelMethod::LinearVortex), Error);
  EXPECT_THROW(naca_body("0012", 0.2, 0.0, 0.3, 31), Error);
}

}  // namespace
