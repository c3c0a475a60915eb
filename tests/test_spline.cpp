#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "segwave/core/error.hpp"
#include "segwave/grid/spline.hpp"

using namespace segwave::grid;
constexpr double pi = std::numbers::pi;

namespace {

// Independent natural cubic spline of y(s) (textbook second-derivative form).
struct NaturalCubic {
  std::vector<double> s, y, m;
  NaturalCubic(std::vector<double> s_in, std::vector<double> y_in) : s(std::move(s_in)), y(std::move(y_in)), m(s.size(), 0.0) {
    const std::size_t n = s.size();
    std::vector<double> c(n, 0.0), d(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double h0 = s[i] - s[i - 1], h1 = s[i + 1] - s[i];
      const double diag = (h0 + h1) / 3 - (i > 1 ? h0 / 6 * c[i - 1] : 0.0);
      c[i] = h1 / 6 / diag;
      const double r = (y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0;
      d[i] = (r - (i > 1 ? h0 / 6 * d[i - 1] : 0.0)) / diag;
    }
    for (std::size_t i = n - 2; i >= 1; --i) m[i] = d[i] - c[i] * m[i + 1];
  }
  double at(double x) const {
    std::size_t l = 0;
    while (l + 2 < s.size() && x > s[l + 1]) ++l;
    const double h = s[l + 1] - s[l], a = (s[l + 1] - x) / h, b = (x - s[l]) / h;
    return a * y[l] + b * y[l + 1] + ((a * a * a - a) * m[l] + (b * b * b - b) * m[l + 1]) * h * h / 6;
  }
};

std::vector<Point> data() {
  return {{0, 0}, {1, 0.8}, {2.2, 0.9}, {3, -0.4}, {4.1, -0.2}, {5, 1.0}, {6.3, 0.3}};
}

}  // namespace

TEST(TensionSpline, TendsToCubicSplineAsSigmaVanishes) {
  const auto pts = data();
  std::vector<double> xs, ys;
  const TensionSpline probe(pts, 0.0, Closure::Open);
  for (std::size_t k = 0; k < pts.size(); ++k) xs.push_back(pts[k].x), ys.push_back(pts[k].y);
  const NaturalCubic cx(probe.knots(), xs), cy(probe.knots(), ys);
  std::vector<double> diffs;
  for (const double sigma : {3.0, 1.0, 0.3, 0.1, 0.03, 0.0}) {
    const TensionSpline sp(pts, sigma, Closure::Open);
    double d = 0.0;
    for (int q = 0; q <= 600; ++q) {
      const double s = sp.parameter_length() * q / 600;
      const Point p = sp.at(s);
      d = std::max(d, std::hypot(p.x - cx.at(s), p.y - cy.at(s)));
    }
    diffs.push_back(d);
    std::printf("sigma %.2f: max |tension - cubic| = %.3e\n", sigma, d);
  }
  for (std::size_t k = 1; k < diffs.size(); ++k) EXPECT_LT(diffs[k], diffs[k - 1]);
  EXPECT_LT(diffs.back(), 1e-13);  // sigma = 0 is the cubic spline
  // O(sigma^2): a factor ~10 between sigma = 0.1 and 0.03 (ratio 11.1 expected)
  EXPECT_GT(diffs[3] / diffs[4], 8.0);
  EXPECT_LT(diffs[3] / diffs[4], 14.0);
}

TEST(TensionSpline, TendsToPolylineAsSigmaGrows) {
  const auto pts = data();
  std::vector<double> diffs;
  for (const double sigma : {1.0, 10.0, 100.0, 1000.0, 1e5}) {
    const TensionSpline sp(pts, sigma, Closure::Open);
    double d = 0.0;
    for (std::size_t l = 0; l + 1 < pts.size(); ++l)
      for (int q = 1; q < 20; ++q) {
        const double f = q / 20.0;
        const double s = sp.knots()[l] + f * (sp.knots()[l + 1] - sp.knots()[l]);
        const Point p = sp.at(s);
        d = std::max(d, std::hypot(p.x - (pts[l].x + f * (pts[l + 1].x - pts[l].x)),
                                   p.y - (pts[l].y + f * (pts[l + 1].y - pts[l].y))));
      }
    diffs.push_back(d);
    std::printf("sigma %.0f: max |tension - polyline| = %.3e\n", sigma, d);
  }
  for (std::size_t k = 1; k < diffs.size(); ++k) EXPECT_LT(diffs[k], diffs[k - 1]);
  EXPECT_LT(diffs.back(), 1e-4);
  EXPECT_GT(diffs.front(), 1e-2);
  // Interpolates the data for every sigma.
  const TensionSpline sp(pts, 50.0, Closure::Open);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    EXPECT_NEAR(sp.at(sp.knots()[k]).x, pts[k].x, 1e-13);
    EXPECT_NEAR(sp.at(sp.knots()[k]).y, pts[k].y, 1e-13);
  }
}

TEST(TensionSpline, PeriodicIsC2AcrossTheSeam) {
  // An irregular closed loop (not a circle, so the derivatives are non-trivial).
  std::vector<Point> loop;
  for (int k = 0; k < 11; ++k) {
    const double th = 2 * pi * k / 11 + 0.1 * std::sin(3.0 * k);
    const double rad = 1.0 + 0.3 * std::cos(2 * th);
    loop.push_back({rad * std::cos(th), 0.6 * rad * std::sin(th)});
  }
  for (const double sigma : {0.0, 2.0, 20.0}) {
    const TensionSpline sp(loop, sigma, Closure::Closed);
    const double total = sp.parameter_length(), e = 1e-9;
    const Point p0 = sp.at(e), p1 = sp.at(total - e);
    const Point d0 = sp.derivative(e), d1 = sp.derivative(total - e);
    const Point s0 = sp.second_derivative(e), s1 = sp.second_derivative(total - e);
    EXPECT_LT(std::hypot(p0.x - p1.x, p0.y - p1.y), 1e-8);
    EXPECT_LT(std::hypot(d0.x - d1.x, d0.y - d1.y), 1e-7) << sigma;
    EXPECT_LT(std::hypot(s0.x - s1.x, s0.y - s1.y), 1e-6 * (1 + sigma * sigma)) << sigma;
    EXPECT_GT(std::hypot(s0.x, s0.y), 0.1);  // non-trivial curvature at the seam
    // and at an interior knot
    const double sk = sp.knots()[5];
    const Point a = sp.derivative(sk - e), b = sp.derivative(sk + e);
    EXPECT_LT(std::hypot(a.x - b.x, a.y - b.y), 1e-7);
    std::printf("periodic sigma %.0f: seam jumps |dP| %.1e |d2P| %.1e (|d2P| = %.3f)\n", sigma,
                std::hypot(d0.x - d1.x, d0.y - d1.y), std::hypot(s0.x - s1.x, s0.y - s1.y), std::hypot(s0.x, s0.y));
  }
  const Curve c = make_tension_spline_curve(loop, 1.0, Closure::Closed);
  EXPECT_TRUE(c.closed());
}

TEST(BSpline, FitStiffnessAndExactness) {
  // A straight line sampled unevenly: chord-length parameter is affine, the fit is exact.
  std::vector<Point> line;
  for (double u : {0.0, 0.05, 0.2, 0.21, 0.5, 0.7, 0.9, 1.0}) line.push_back({1 + 2 * u, 3 - u});
  const BSplineFit lf(line, 5);
  EXPECT_LT(lf.max_residual(), 1e-14);
  // A half circle of 60 points: more basis functions, smaller residual (nb sets the stiffness).
  std::vector<Point> arc;
  for (int k = 0; k < 60; ++k) arc.push_back({std::cos(pi * k / 59), std::sin(pi * k / 59)});
  double previous = 1e300;
  for (int nb : {4, 6, 10, 20}) {
    const BSplineFit f(arc, nb);
    std::printf("B-spline nb %d: rms %.3e max %.3e\n", nb, f.rms_residual(), f.max_residual());
    EXPECT_LT(f.rms_residual(), previous);
    previous = f.rms_residual();
    EXPECT_EQ(f.at(0.0).x, 1.0);  // passes through both ends
    EXPECT_NEAR(f.at(1.0).x, -1.0, 1e-15);
  }
  EXPECT_LT(previous, 1e-5);
  // Partition of unity of the basis.
  double sum = 0;
  for (double b : bspline_basis(9, 0.37)) sum += b;
  EXPECT_NEAR(sum, 1.0, 1e-15);
  // Derivative against a finite difference.
  const BSplineFit f(arc, 10);
  const Point d = f.derivative(0.4), a = f.at(0.4 - 1e-6), b = f.at(0.4 + 1e-6);
  EXPECT_NEAR(d.x, (b.x - a.x) / 2e-6, 1e-6);
  try {
    (void)BSplineFit(line, 12);
    FAIL();
  } catch (const segwave::Error& e) {
    EXPECT_NE(std::string(e.what()).find("nb = 12"), std::string::npos) << e.what();
  }
}
