#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "segwave/grid/algebraic.hpp"
#include "segwave/core/error.hpp"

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

// ------------------------------------------------------------------ multi-surface transformation

using segwave::grid::cartesian_polar_example;
using segwave::grid::cartesian_polar_surfaces;
using segwave::grid::local_linear_blending;
using segwave::grid::multi_surface_point;
using segwave::grid::polynomial_blending;

TEST(MultiSurface, Table1BlendingValues) {
  // The algebraic mesh generation report, Table 1: mesh index, r, interval k, G_k, G_{k+1} (two decimals; the OCR's
  // garbled entries restored by the printed pattern).
  struct Row {
    int index;
    double r;
    int k;
    double gk, gk1;
  };
  const Row table[] = {{1, 1.00, 1, .00, .00},  {2, 1.25, 1, .44, .03},  {3, 1.50, 1, .75, .13},
                       {4, 1.75, 1, .94, .28},  {5, 2.00, 2, .50, .00},  {6, 2.25, 2, .72, .03},
                       {7, 2.50, 2, .88, .13},  {8, 2.75, 2, .97, .28},  {9, 3.00, 3, .50, .00},
                       {10, 3.25, 3, .72, .03}, {11, 3.50, 3, .88, .13}, {12, 3.75, 3, .97, .28},
                       {13, 4.00, 4, .50, .00}, {14, 4.25, 4, .72, .03}, {15, 4.50, 4, .88, .13},
                       {16, 4.75, 4, .97, .28}, {17, 5.00, 5, .50, .00}, {18, 5.25, 5, .72, .06},
                       {19, 5.50, 5, .88, .25}, {20, 5.75, 5, .97, .56}, {21, 6.00, 5, 1.00, 1.00}};
  for (const Row& row : table) {
    const double r = 1.0 + 0.25 * (row.index - 1);
    ASSERT_DOUBLE_EQ(r, row.r);
    const int k = std::min(static_cast<int>(std::floor(r)), 5);
    EXPECT_EQ(k, row.k) << "index " << row.index;
    const auto g = local_linear_blending(7, r);
    ASSERT_EQ(g.size(), 6u);
    const double gk = g[std::size_t(k - 1)], gk1 = g[std::size_t(k)];
    // Rounded to two decimals (half up) they are the table's values.
    EXPECT_NEAR(std::floor(gk * 100 + 0.5) / 100, row.gk, 1e-12) << "index " << row.index << " G_k = " << gk;
    EXPECT_NEAR(std::floor(gk1 * 100 + 0.5) / 100, row.gk1, 1e-12) << "index " << row.index << " G_k+1 = " << gk1;
    // Eq 25: the integrals before k are 1, after k+1 are 0.
    for (int i = 1; i < k; ++i) EXPECT_EQ(g[std::size_t(i - 1)], 1.0);
    for (int i = k + 2; i <= 6; ++i) EXPECT_EQ(g[std::size_t(i - 1)], 0.0);
  }
  // Exact values behind the table: G_4(4.5) = 7/8, G_5(4.5) = 1/8, G_6(5.75) = 9/16.
  EXPECT_DOUBLE_EQ(local_linear_blending(7, 4.5)[3], 0.875);
  EXPECT_DOUBLE_EQ(local_linear_blending(7, 4.5)[4], 0.125);
  EXPECT_DOUBLE_EQ(local_linear_blending(7, 5.75)[5], 0.5625);
}

TEST(MultiSurface, WorkedExamplePointAt4_5) {
  const auto surfaces = cartesian_polar_surfaces(0.0);
  const Point p = multi_surface_point(surfaces, local_linear_blending(7, 4.5));
  // Exact: (-1, 0) + 7/8 (0, 1) + 1/8 (-1/sqrt2, 1/sqrt2).
  EXPECT_NEAR(p.x, -1.0 - 0.125 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(p.y, 0.875 + 0.125 / std::sqrt(2.0), 1e-15);
  // The report substitutes the table's rounded G_4 = .88 and G_5 = .13 (eq 42) and prints
  // (-1.09, .97); the exact value rounds to (-1.09, .96).
  const std::vector<double> rounded{1, 1, 1, 0.88, 0.13, 0};
  const Point q = multi_surface_point(surfaces, rounded);
  EXPECT_NEAR(q.x, -1.09, 0.005);
  EXPECT_NEAR(q.y, 0.97, 0.005);
  EXPECT_NEAR(p.x, -1.09, 0.005);
  EXPECT_NEAR(p.y, 0.96, 0.005);
  std::printf("P(4.5, 0): exact (%.4f, %.4f); with Table 1's rounded G: (%.4f, %.4f)\n", p.x, p.y, q.x, q.y);
}

TEST(MultiSurface, WorkedExampleGridIsCartesianThenPolar) {
  const StructuredPoints g = cartesian_polar_example(9, 21);
  ASSERT_EQ(g.ni, 9);
  ASSERT_EQ(g.nj, 21);
  double cart = 0.0, polar = 0.0;
  for (int i = 0; i < 9; ++i) {
    const double t = i / 8.0;
    const double theta = (2 * t + 1) * std::numbers::pi / 4;
    for (int j = 0; j < 21; ++j) {
      const double r = 1.0 + 0.25 * j;
      const Point p = g.at(i, j);
      if (r <= 3.0) cart = std::max({cart, std::abs(p.x - (2 * t - 1)), std::abs(p.y - (r - 3.5))});
      if (r >= 5.0) {
        const double radius = std::sqrt(2.0) + r - 4.5;
        polar = std::max({polar, std::abs(p.x + radius * std::cos(theta)), std::abs(p.y - radius * std::sin(theta))});
      }
    }
  }
  EXPECT_LT(cart, 1e-14);   // uniform Cartesian for 1 <= r <= 3 (mesh indices 1-9)
  EXPECT_LT(polar, 1e-14);  // uniform polar for 5 <= r <= 6 (mesh indices 17-21)
  // Boundaries: r = 1 is P_1 and r = 6 is P_7.
  EXPECT_NEAR(g.at(4, 20).y, 1.5 + std::sqrt(2.0), 1e-14);
}

TEST(MultiSurface, PolynomialFormsMatchTheGeneralForm) {
  const Point p1{0, 0}, p2{0.3, 1.1}, p3{1.2, 1.9}, p4{2.0, 3.5};
  const std::vector<double> part3{0.0, 1.0}, part4{0.0, 0.5, 1.0}, part2{0.0};
  double e2 = 0, e3 = 0, e4 = 0;
  for (double r = 0.0; r <= 1.0; r += 0.125) {
    const std::vector<Point> s2{p1, p2}, s3{p1, p2, p3}, s4{p1, p2, p3, p4};
    const Point a2 = multi_surface_point(s2, polynomial_blending(part2, r)), b2 = segwave::grid::two_surface(p1, p2, r);
    const Point a3 = multi_surface_point(s3, polynomial_blending(part3, r)), b3 = segwave::grid::three_surface(p1, p2, p3, r);
    const Point a4 = multi_surface_point(s4, polynomial_blending(part4, r)),
                b4 = segwave::grid::four_surface(p1, p2, p3, p4, r);
    e2 = std::max(e2, std::hypot(a2.x - b2.x, a2.y - b2.y));
    e3 = std::max(e3, std::hypot(a3.x - b3.x, a3.y - b3.y));
    e4 = std::max(e4, std::hypot(a4.x - b4.x, a4.y - b4.y));
  }
  EXPECT_LT(e2, 1e-15);
  EXPECT_LT(e3, 1e-15);
  EXPECT_LT(e4, 1e-14);
  // Eq 15: P_r(0) = 6 (P_2 - P_1), P_r(1) = 6 (P_4 - P_3) for the 4-surface form.
  const double h = 1e-6;
  const Point d0 = segwave::grid::four_surface(p1, p2, p3, p4, h);
  EXPECT_NEAR((d0.x - p1.x) / h, 6 * (p2.x - p1.x), 1e-4);
  // Eq 16-17: Hermite form equals the 4-surface form with P_2 = P(0) + P_r(0)/6, P_3 = P(1) - P_r(1)/6.
  const Point dp0{1.0, 2.0}, dp1{-0.5, 3.0};
  double eh = 0;
  for (double r = 0.0; r <= 1.0; r += 0.1) {
    const Point a = segwave::grid::hermite_cubic(p1, p4, dp0, dp1, r);
    const Point b = segwave::grid::four_surface(p1, {p1.x + dp0.x / 6, p1.y + dp0.y / 6},
                                                {p4.x - dp1.x / 6, p4.y - dp1.y / 6}, p4, r);
    eh = std::max(eh, std::hypot(a.x - b.x, a.y - b.y));
  }
  EXPECT_LT(eh, 1e-14);
}

TEST(MultiSurface, HermiteOrthogonalAtBothBoundaries) {
  // Concentric arcs with radial derivative 1: the Hermite form reproduces the polar grid.
  std::vector<Point> inner, outer, wavy;
  for (int i = 0; i <= 16; ++i) {
    const double th = std::numbers::pi * i / 16;
    inner.push_back({std::cos(th), std::sin(th)});
    outer.push_back({2 * std::cos(th), 2 * std::sin(th)});
  }
  const std::vector<double> r{0.0, 0.25, 0.5, 0.75, 1.0};
  const StructuredPoints g = segwave::grid::hermite_orthogonal_grid(inner, outer, r, 1.0, 1.0);
  double err = 0;
  for (int i = 1; i < 16; ++i)  // interior normals: central differences of a circle are exact in direction
    for (int j = 0; j < 5; ++j) {
      const double th = std::numbers::pi * i / 16, rad = 1 + r[std::size_t(j)];
      err = std::max(err, std::hypot(g.at(i, j).x - rad * std::cos(th), g.at(i, j).y - rad * std::sin(th)));
    }
  EXPECT_LT(err, 1e-14);
  // A flat inner line and a wavy outer curve: the first r-step leaves both orthogonally.
  std::vector<Point> line;
  for (int i = 0; i <= 20; ++i) {
    const double x = i / 10.0;
    line.push_back({x, 0.0});
    wavy.push_back({x, 1.0 + 0.2 * std::sin(3 * x)});
  }
  const std::vector<double> rr{0.0, 1e-7, 1 - 1e-7, 1.0};
  const StructuredPoints w = segwave::grid::hermite_orthogonal_grid(line, wavy, rr, 0.8, 0.5);
  double worst0 = 0, worst1 = 0;
  for (int i = 1; i < 20; ++i) {
    const Point a = w.at(i, 0), b = w.at(i, 1);
    worst0 = std::max(worst0, std::abs(b.x - a.x) / std::hypot(b.x - a.x, b.y - a.y));  // inner tangent is (1, 0)
    const Point c = w.at(i, 2), d = w.at(i, 3);
    const Point tan{wavy[std::size_t(i + 1)].x - wavy[std::size_t(i - 1)].x, wavy[std::size_t(i + 1)].y - wavy[std::size_t(i - 1)].y};
    worst1 = std::max(worst1, std::abs((d.x - c.x) * tan.x + (d.y - c.y) * tan.y) /
                                  (std::hypot(d.x - c.x, d.y - c.y) * std::hypot(tan.x, tan.y)));
  }
  EXPECT_LT(worst0, 1e-6);
  EXPECT_LT(worst1, 1e-6);
  std::printf("Hermite/Smith-Weigel: max |cos| of angle with the boundary tangent: inner %.2e, outer %.2e\n", worst0, worst1);
}

// ------------------------------------------------------------------ 3D

#include <filesystem>
#include <fstream>
#include <sstream>

#include "segwave/grid/algebraic3d.hpp"
#include "segwave/postprocess/vtk3d.hpp"

using segwave::grid::FrustumMapping;
using segwave::grid::Point3;
using segwave::grid::StructuredPoints3D;

TEST(Algebraic3D, FrustumMappingAndItsInverse) {
  FrustumMapping m;
  m.k1 = 1.5, m.k2 = -2.0, m.k3 = 0.0;
  m.theta1 = 0.2, m.theta2 = -0.1;
  m.x_l = 3.0, m.y_l = 0.8, m.z_l = 0.5, m.xi0 = 0.25;
  double worst = 0;
  for (double xi : {0.25, 0.4, 0.77, 1.0})
    for (double r : {0.0, 0.3, 1.0})
      for (double zeta : {0.0, 0.5, 0.9}) {
        const Point3 p = m.map(xi, r, zeta);
        const Point3 back = m.inverse(p);
        worst = std::max({worst, std::abs(back.x - xi), std::abs(back.y - r), std::abs(back.z - zeta)});
      }
  EXPECT_LT(worst, 1e-14);
  const StructuredPoints3D g = segwave::grid::frustum_grid(m, 6, 5, 4);
  ASSERT_EQ(g.x.size(), 120u);
  // Faces are planes through the apex: r = 0 gives y = x tan(theta1); zeta = 1 gives z = x (tan theta2 + Z_L).
  for (int i = 0; i < 6; ++i) {
    const Point3 a = g.at(i, 0, 2), b = g.at(i, 3, 3);
    EXPECT_NEAR(a.y, a.x * std::tan(0.2), 1e-14);
    EXPECT_NEAR(b.z, b.x * (std::tan(-0.1) + 0.5), 1e-14);
  }
  EXPECT_NEAR(g.at(5, 0, 0).x, 3.0, 1e-14);  // xi = 1 -> x = X_L
  // k1 > 0 concentrates points at small x: first spacing smaller than the last.
  EXPECT_LT(g.at(1, 0, 0).x - g.at(0, 0, 0).x, g.at(5, 0, 0).x - g.at(4, 0, 0).x);
}

TEST(Algebraic3D, RotatedGridAndWriters) {
  // 2D grid of a "spike-nosed" meridian: TFI of a region above the axis.
  std::vector<Point> south, north, west, east;
  for (int i = 0; i < 9; ++i) {
    const double x = i / 8.0;
    south.push_back({x, 0.05 + 0.3 * x * x});
    north.push_back({x, 1.5});
  }
  for (int j = 0; j < 5; ++j) {
    const double f = j / 4.0;
    west.push_back({0.0, 0.05 + f * 1.45});
    east.push_back({1.0, 0.35 + f * 1.15});
  }
  const StructuredPoints plane = transfinite_interpolation(south, north, west, east);
  const StructuredPoints3D body = segwave::grid::rotate_about_axis(plane, 13, 2 * std::numbers::pi);
  ASSERT_EQ(body.nk, 13);
  double worst = 0;
  for (int k = 0; k < 13; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 9; ++i) {
        const Point3 p = body.at(i, j, k);
        worst = std::max({worst, std::abs(std::hypot(p.y, p.z) - plane.at(i, j).y), std::abs(p.x - plane.at(i, j).x)});
      }
  EXPECT_LT(worst, 1e-15);
  EXPECT_NEAR(body.at(3, 2, 12).y, plane.at(3, 2).y, 1e-14);  // the last plane closes the body
  EXPECT_NEAR(body.at(3, 2, 3).z, plane.at(3, 2).y, 1e-14);   // 90 degrees
  StructuredPoints bad = plane;
  bad.y[7] = -0.5;
  try {
    (void)segwave::grid::rotate_about_axis(bad, 5, 1.0);
    FAIL();
  } catch (const segwave::Error& e) {
    EXPECT_NE(std::string(e.what()).find("-0.5"), std::string::npos) << e.what();
  }

  const auto dir = std::filesystem::temp_directory_path() / "segwave_test_3d";
  std::filesystem::create_directories(dir);
  const FrustumMapping m;
  const std::vector<StructuredPoints3D> blocks{body, segwave::grid::frustum_grid(m, 3, 2, 2)};
  segwave::grid::write_plot3d_3d(dir / "grid.xyz", blocks);
  std::ifstream in(dir / "grid.xyz");
  int nb = 0, ni = 0, nj = 0, nk = 0, ni2 = 0, nj2 = 0, nk2 = 0;
  in >> nb >> ni >> nj >> nk >> ni2 >> nj2 >> nk2;
  EXPECT_EQ(nb, 2);
  EXPECT_EQ(ni * nj * nk, 9 * 5 * 13);
  EXPECT_EQ(ni2 * nj2 * nk2, 12);
  std::vector<double> values;
  double v;
  while (in >> v) values.push_back(v);
  ASSERT_EQ(values.size(), 3u * (585 + 12));
  EXPECT_DOUBLE_EQ(values[585 + 7], body.y[7]);      // block 1: x then y
  EXPECT_DOUBLE_EQ(values[3 * 585 + 12 + 5], blocks[1].y[5]);  // block 2 y
  segwave::postprocess::write_vts_3d(dir / "body.vts", body, {{"radius", std::vector<double>(585, 1.0)}});
  std::ifstream vts(dir / "body.vts");
  std::stringstream text;
  text << vts.rdbuf();
  EXPECT_NE(text.str().find("WholeExtent=\"0 8 0 4 0 12\""), std::string::npos);
  EXPECT_NE(text.str().find("Name=\"radius\""), std::string::npos);
}

// ------------------------------------------------------------------ the runnable case

#include "algebraic_command.hpp"

TEST(AlgebraicTransitionCase, InputReproducesTheReportsExample) {
  CLI::App app{"test"};
  const auto sub = segwave::app::add_algebraic_command(app);
  const auto dir = std::filesystem::path(SEGWAVE_BINARY_DIR) / "cases" / "algebraic_transition";
  const std::string input = std::string(SEGWAVE_SOURCE_DIR) + "/cases/algebraic_transition/input.toml";
  std::vector<std::string> args{"--no-png", dir.string(), "--out", input, "--input", "algebraic"};  // reversed
  app.parse(args);
  std::ostringstream out, err;
  ASSERT_EQ(sub.run(out, err), 0) << err.str();
  EXPECT_NE(out.str().find("P(r = 4.5, t = 0) = (-1.0884, 0.9634)"), std::string::npos) << out.str();
  // The case grid equals the library's example grid (the input is the report's surfaces).
  const StructuredPoints ref = cartesian_polar_example(9, 21);
  std::ifstream csv(dir / "grid.csv");
  std::string line;
  std::getline(csv, line);
  double worst = 0;
  int rows = 0;
  while (std::getline(csv, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream f(line);
    int i, j;
    double r, x, y;
    f >> i >> j >> r >> x >> y;
    worst = std::max({worst, std::abs(x - ref.at(i, j).x), std::abs(y - ref.at(i, j).y)});
    ++rows;
  }
  EXPECT_EQ(rows, 189);
  EXPECT_LT(worst, 1e-13);
  // Table 1 as written by the case: mesh index 18 (r = 5.25): k = 5, G_5 = .72, G_6 = .06.
  std::ifstream table(dir / "blending.txt");
  std::string row18;
  for (int k = 0; k <= 18; ++k) std::getline(table, row18);
  std::istringstream f(row18);
  int index, k;
  double r, gk, gk1;
  f >> index >> r >> k >> gk >> gk1;
  EXPECT_EQ(index, 18);
  EXPECT_EQ(k, 5);
  EXPECT_DOUBLE_EQ(gk, 0.72);
  EXPECT_DOUBLE_EQ(gk1, 0.06);
}
