// The mass and momentum fluxes through a vertical section of a grid (flow::section_fluxes)
// against closed forms: a uniform stream, the exact integrals of an exponential field on a
// curvilinear grid with a wavy top (second order in the spacing), and the steady linear
// Airy train behind a body, whose momentum-flux drag is g a^2 / 4 at every section.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "grid_fixtures.hpp"
#include "segwave/flow/derived.hpp"
#include "segwave/grid/coordinates.hpp"

using namespace segwave;

namespace {

constexpr double g = 9.81, U = 0.8, D = 1.5, pi = std::numbers::pi;

struct Field {
  double amplitude = 0.0;  // of the top, y = amplitude cos(k x)
  double A = 0.0;          // phi = A exp(k y) sin(k x)
  double k = 1.0;
};

struct SectionGrid {
  grid::Linking linking;
  grid::Coordinates xy;
  flow::PointField gradient;
};

// x in [0, 2] on ni x nj points in two overlapping segments; the lines lean (x shifted by
// a sine of the row) and the top follows the field's surface.
SectionGrid section_grid(int ni, int nj, const Field& f) {
  auto at = [&](int I, int J) {
    const double s = J / (nj - 1.0);
    const double x = 2.0 * I / (ni - 1.0) + 0.03 * std::sin(pi * s) * std::sin(3.0 * I / (ni - 1.0));
    const double top = f.amplitude * std::cos(f.k * x);
    return grid::Point{x, -D + (top + D) * (1.0 - std::pow(1.0 - s, 1.5))};
  };
  const int a = ni / 2;
  const auto P = test::partition(ni, nj, at, {{0, a + 1, 0, nj - 1, 0}, {a, ni - 1, 0, nj - 1, 0}});
  SectionGrid G{grid::Linking::build(P.spec), {}, {}};
  const int n = G.linking.n_points();
  G.xy.x.assign(n, 0.0), G.xy.y.assign(n, 0.0);
  G.gradient.x.assign(n, 0.0), G.gradient.y.assign(n, 0.0);
  for (int s = 0; s < G.linking.n_segments(); ++s)
    for (int j = 0; j < G.linking.jl(s); ++j)
      for (int i = 0; i < G.linking.il(s); ++i) {
        const int gl = G.linking.global(s, i, j);
        const auto [I, J] = P.map[s][j * G.linking.il(s) + i];
        const grid::Point p = at(I, J);
        G.xy.x[gl] = p.x, G.xy.y[gl] = p.y;
        G.gradient.x[gl] = f.A * f.k * std::exp(f.k * p.y) * std::cos(f.k * p.x);
        G.gradient.y[gl] = f.A * f.k * std::exp(f.k * p.y) * std::sin(f.k * p.x);
      }
  return G;
}

// The exact integrals from y = -D to the field's top at x0.
flow::SectionFlux exact(const Field& f, double x0) {
  const double top = f.amplitude * std::cos(f.k * x0), k = f.k;
  const double e1 = std::exp(k * top) - std::exp(-k * D), e2 = std::exp(2 * k * top) - std::exp(-2 * k * D);
  flow::SectionFlux s;
  s.x = x0, s.bottom = -D, s.top = top;
  s.mass = U * (top + D) + f.A * std::cos(k * x0) * e1;
  s.flow_force = U * U * (top + D) + U * f.A * std::cos(k * x0) * e1 +
                 f.A * f.A * k * std::cos(2 * k * x0) * e2 / 4 + g * (D * D - top * top) / 2;
  return s;
}

}  // namespace

TEST(SectionFlux, UniformStreamUnderAFlatTopIsExactAndHasNoDrag) {
  const SectionGrid G = section_grid(41, 13, {});
  const auto f = flow::section_fluxes(G.linking, G.xy, G.gradient, {0.137, 0.5, 1.013, 1.9}, U, g);
  for (const auto& s : f) {
    EXPECT_NEAR(s.bottom, -D, 1e-12);
    EXPECT_NEAR(s.top, 0.0, 1e-12);
    EXPECT_NEAR(s.mass, U * D, 1e-12);
    EXPECT_NEAR(s.flow_force, U * U * D + g * D * D / 2, 1e-11);
    EXPECT_NEAR(flow::momentum_flux_drag(f.front(), s, U), 0.0, 1e-11);
  }
}

TEST(SectionFlux, ExponentialFieldOnACurvilinearGridConvergesAtSecondOrder) {
  const Field f{0.03, 0.02, 2 * pi / 0.8};
  // The error measure: the rms over 23 sections of the three integrals' errors (a single
  // section's error depends on where it falls in its cells).
  std::vector<double> x0;
  for (int q = 0; q < 23; ++q) x0.push_back(0.05 + 0.0817 * q);
  double previous = 0.0;
  for (int level = 0; level < 4; ++level) {
    const int m = 1 << level;
    const SectionGrid G = section_grid(40 * m + 1, 16 * m + 1, f);
    const auto s = flow::section_fluxes(G.linking, G.xy, G.gradient, x0, U, g);
    double error = 0.0;
    for (std::size_t q = 0; q < x0.size(); ++q) {
      const flow::SectionFlux e = exact(f, x0[q]);
      error += (std::pow(s[q].mass - e.mass, 2) + std::pow(s[q].flow_force - e.flow_force, 2) +
                std::pow(s[q].top - e.top, 2)) / (3.0 * static_cast<double>(x0.size()));
      EXPECT_NEAR(s[q].bottom, -D, 1e-12);
    }
    error = std::sqrt(error);
    std::printf("level %d: rms error %.3e\n", level, error);
    if (level > 0) {
      const double order = std::log2(previous / error);
      EXPECT_GT(order, 1.8) << "level " << level << ", error " << error;
      EXPECT_LT(order, 2.3) << "level " << level << ", error " << error;
    }
    previous = error;
  }
  EXPECT_LT(previous, 1e-5);
}

TEST(SectionFlux, SteadyLinearTrainHasTheMomentumFluxDragOfLinearTheory) {
  // Behind a body in the stream U: eta = a cos(k x), phi = -U a exp(k y) sin(k x), k = g / U^2
  // (U eta_x = phi_y and U phi_x + g eta = 0 at y = 0). The drag from a section far upstream
  // (uniform stream, still surface) to any section in the train is g a^2 / 4, the linear
  // energy flux, up to O(k a) from the integrals' upper limit at the surface.
  const double k = g / (U * U), a = 2e-4;
  const Field f{a, -U * a, k};
  const SectionGrid G = section_grid(321, 129, f);
  flow::SectionFlux upstream;
  upstream.mass = U * D, upstream.flow_force = U * U * D + g * D * D / 2;
  for (const double x0 : {0.21, 0.52, 0.77, 1.3, 1.61}) {
    const auto s = flow::section_fluxes(G.linking, G.xy, G.gradient, {x0}, U, g);
    EXPECT_NEAR(flow::momentum_flux_drag(upstream, s[0], U) / (g * a * a / 4), 1.0, 3 * k * a) << "x0 " << x0;
  }
}
