#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "segwave/grid/algebraic.hpp"
#include "segwave/grid/error.hpp"

using segwave::grid::Point;
using segwave::grid::StructuredPoints;
using segwave::grid::transfinite_interpolation;

namespace {

// Bilinear map of the unit square onto the quadrilateral a b c d (counter-clockwise).
Point bilinear(double s, double t) {
  const Point a{0.0, 0.0}, b{3.0, 0.5}, c{2.5, 2.0}, d{-0.5, 1.5};
  return {(1 - s) * (1 - t) * a.x + s * (1 - t) * b.x + s * t * c.x + (1 - s) * t * d.x,
          (1 - s) * (1 - t) * a.y + s * (1 - t) * b.y + s * t * c.y + (1 - s) * t * d.y};
}

struct Sides {
  std::vector<Point> south, north, west, east;
};

template <class F>
Sides sides_of(F map, int ni, int nj) {
  Sides s;
  for (int i = 0; i < ni; ++i) {
    const double u = i / double(ni - 1);
    s.south.push_back(map(u, 0.0));
    s.north.push_back(map(u, 1.0));
  }
  for (int j = 0; j < nj; ++j) {
    const double v = j / double(nj - 1);
    s.west.push_back(map(0.0, v));
    s.east.push_back(map(1.0, v));
  }
  return s;
}

}  // namespace

TEST(Tfi, ReproducesBilinearMapExactly) {
  const int ni = 7, nj = 5;
  const Sides s = sides_of(bilinear, ni, nj);
  for (bool arc : {false, true}) {
    const StructuredPoints g = transfinite_interpolation(s.south, s.north, s.west, s.east, arc);
    ASSERT_EQ(g.ni, ni);
    ASSERT_EQ(g.nj, nj);
    double err = 0.0;
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) {
        const Point p = bilinear(i / double(ni - 1), j / double(nj - 1));
        err = std::max(err, std::hypot(g.at(i, j).x - p.x, g.at(i, j).y - p.y));
      }
    // Uniform sides of a bilinear map: edges are straight and uniformly spaced, so both
    // parametrisations coincide and TFI is exact.
    EXPECT_LT(err, 1e-13) << "arc-length blending " << arc;
  }
}

TEST(Tfi, ReproducesStretchedCartesianGrid) {
  // A Cartesian tensor grid with non-uniform spacing: arc-length TFI reproduces it exactly.
  const std::vector<double> xs{0.0, 0.1, 0.3, 0.7, 1.5, 3.0};
  const std::vector<double> ys{-1.0, -0.9, -0.5, 0.5};
  Sides s;
  for (double x : xs) s.south.push_back({x, ys.front()}), s.north.push_back({x, ys.back()});
  for (double y : ys) s.west.push_back({xs.front(), y}), s.east.push_back({xs.back(), y});
  const StructuredPoints g = transfinite_interpolation(s.south, s.north, s.west, s.east, true);
  double err = 0.0;
  for (int j = 0; j < g.nj; ++j)
    for (int i = 0; i < g.ni; ++i)
      err = std::max({err, std::abs(g.at(i, j).x - xs[std::size_t(i)]), std::abs(g.at(i, j).y - ys[std::size_t(j)])});
  EXPECT_LT(err, 1e-14);
  // On a rectangle the index blending reproduces the tensor grid as well (the blending
  // weights cancel because opposite sides carry the same coordinate).
  const StructuredPoints u = transfinite_interpolation(s.south, s.north, s.west, s.east, false);
  double err_u = 0.0;
  for (int j = 0; j < u.nj; ++j)
    for (int i = 0; i < u.ni; ++i)
      err_u = std::max({err_u, std::abs(u.at(i, j).x - xs[std::size_t(i)]), std::abs(u.at(i, j).y - ys[std::size_t(j)])});
  EXPECT_LT(err_u, 1e-14);
}

TEST(Tfi, MismatchedCornerNamesIt) {
  Sides s = sides_of(bilinear, 4, 3);
  s.east.back().x += 0.25;
  try {
    (void)transfinite_interpolation(s.south, s.north, s.west, s.east);
    FAIL() << "expected an error";
  } catch (const segwave::Error& e) {
    EXPECT_NE(std::string(e.what()).find("north-east"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("2.75"), std::string::npos) << e.what();
  }
}
