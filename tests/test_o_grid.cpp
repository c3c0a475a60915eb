// The steady O-grid builder (grid/o_grid.hpp) and its near-body layers (grid/layers.hpp):
// the smoothed normals, the control that reproduces a grid, and O-grids of a Joukowski
// section at any resolution and generated_ratio.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "segwave/core/error.hpp"
#include "segwave/grid/curve.hpp"
#include "segwave/grid/layers.hpp"
#include "segwave/grid/o_grid.hpp"
#include "segwave/grid/quality.hpp"
#include "segwave/grid/section.hpp"

namespace {

using namespace segwave;
using grid::Point;
constexpr double pi = std::numbers::pi;

std::vector<Point> joukowski_points(int n, double alpha_deg) {
  const auto sec = grid::joukowski(0.1, 0.0);
  const std::complex<double> rot = std::polar(1.0, -alpha_deg * pi / 180.0);
  std::vector<Point> body;
  for (int k = 0; k < n; ++k) {
    const std::complex<double> z = rot * sec.map(sec.circle_point(static_cast<double>(k) / n));
    body.push_back({z.real(), z.imag()});
  }
  return body;
}

// Largest move of one generator iteration from the grid with its own control.
double regeneration_move(const grid::GeneratedGrid& g) {
  grid::Coordinates xy = g.xy;
  grid::EllipticGenerator gen(g.linking);
  grid::GenerationOptions o;
  o.max_iterations = 1;
  const auto r = gen.generate(g.control, xy, o);
  return r.history.front().max_change;
}

}  // namespace

// A regular polygon: the smoothed normal at a vertex is the radial direction for any width
// (the two sides are symmetric), and the angle turns by 2 pi once round in the loop's sense.
TEST(NormalField, RegularPolygonNormalsAreRadialAtTheVertices) {
  for (int sense : {1, -1}) {
    std::vector<Point> p;
    for (int k = 0; k < 40; ++k) p.push_back({std::cos(sense * 2 * pi * k / 40), std::sin(sense * 2 * pi * k / 40)});
    const grid::NormalField f(p);
    EXPECT_EQ(f.sense(), sense);
    const double edge = f.length() / 40;
    for (int k = 0; k < 40; k += 7)
      for (double w : {0.0, 0.3 * edge, 2.0 * edge, 10.0 * edge}) {
        const Point d = f.direction(k * edge, w);
        EXPECT_NEAR(d.x, p[k].x, 1e-12) << k << " " << w;
        EXPECT_NEAR(d.y, p[k].y, 1e-12) << k << " " << w;
      }
    EXPECT_NEAR(f.angle(f.length(), 0.0) - f.angle(0.0, 0.0), sense * 2 * pi, 1e-12);
  }
}

// A square's corner: the mean of the two sides' normals at w = 0; a wider kernel turns the
// normal gradually along the side (at a distance w from the corner it is the side's own).
TEST(NormalField, SquareCornerFansTheNormal) {
  const grid::NormalField f({{0, 0}, {1, 0}, {1, 1}, {0, 1}});  // counter-clockwise
  const Point c = f.direction(1.0, 0.0);                          // corner (1, 0)
  EXPECT_NEAR(c.x, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(c.y, -std::sqrt(0.5), 1e-12);
  const Point side = f.direction(0.7, 0.3);  // the kernel reaches the corner
  EXPECT_NEAR(side.x, 0.0, 1e-12);
  EXPECT_NEAR(side.y, -1.0, 1e-12);
  const Point fan = f.direction(0.9, 0.3);  // a sixth of the kernel's weight beyond the corner
  EXPECT_NEAR(std::atan2(fan.y, fan.x), -0.5 * pi + (pi / 2) * (0.2 * 0.2 / (2 * 0.09)), 1e-12);
}

// A polar grid (an annulus with geometric radii) is a solution of the generation equations
// with the control reproducing_control gives it: the generator does not move it.
TEST(ReproducingControl, MakesAnyValidGridAFixedPoint) {
  const int n = 48, m = 12;
  std::vector<Point> inner, outer;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * pi * k / n;
    inner.push_back({std::cos(t), 0.5 * std::sin(t)});  // an ellipse, not a conformal grid
    outer.push_back({4 * std::cos(t), 4 * std::sin(t)});
  }
  const grid::GeneratedGrid g = grid::make_o_grid(inner, {0, 0}, 4.0, m, false).grid;
  EXPECT_LT(regeneration_move(g), 1e-10);
}

// Joukowski (eps 0.1) at 5 degrees with 384 body points: every generated_ratio that clears
// the body, with far fields at 50 and 200 chords, gives a grid that folds nowhere and is a
// fixed point of the generator with its control; a ratio whose circle cuts the body is
// refused, naming the ratio needed.
TEST(OGrid, JoukowskiAt384PointsGeneratesAtEveryRatioAndFarField) {
  const auto body = joukowski_points(384, 5.0);
  const double chord = grid::conformal_chord(grid::joukowski(0.1, 0.0));
  for (double ratio : {2.0, 3.5})
    for (double far : {50.0, 200.0}) {
      SCOPED_TRACE("generated_ratio " + std::to_string(ratio) + ", far field " + std::to_string(far));
      const grid::OGrid og = grid::make_o_grid(body, {0, 0}, far * chord, 308, true, ratio);
      const grid::GridQuality q = grid::grid_quality(og.grid.spec, og.grid.linking, og.grid.xy);
      std::printf("ratio %.1f, far field %3.0f chords: %d layer rings, %d generated, %d iterations, min scaled J %.3g\n",
                  ratio, far, og.layer_rings, og.generated_rings, og.grid.generation.iterations,
                  q.overall.min_scaled_jacobian);
      EXPECT_TRUE(og.grid.generation.converged);
      EXPECT_FALSE(q.folded());
      EXPECT_LT(regeneration_move(og.grid), 1e-8);
    }
  try {
    grid::make_o_grid(body, {0, 0}, 50 * chord, 308, true, 1.5);
    FAIL() << "generated_ratio 1.5 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("generated_ratio = 1.500000"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("need generated_ratio >= 1.78"), std::string::npos) << e.what();
  }
}

// The same section from 96 to 384 body points generates at generated_ratio 2.5 (768 in the
// study of docs/grid.md).
TEST(OGrid, JoukowskiFrom96To384BodyPoints) {
  for (int n : {96, 192, 384}) {
    const grid::OGrid og = grid::make_o_grid(joukowski_points(n, 5.0), {0, 0}, 50.0 * 4.0, n * 4 / 5 + 1, true, 2.5);
    const grid::GridQuality q = grid::grid_quality(og.grid.spec, og.grid.linking, og.grid.xy);
    EXPECT_FALSE(q.folded()) << n;
    EXPECT_TRUE(og.grid.generation.converged) << n;
  }
}
