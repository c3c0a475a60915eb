#pragma once
// Gauss-Legendre nodes and weights on [-1, 1], computed independently of the library (Newton
// on the Legendre polynomial P_n): reference quadratures for the tests.
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace test_quadrature {

/// n (node, weight) pairs, nodes descending.
inline std::vector<std::pair<double, double>> gauss_legendre(int n) {
  std::vector<std::pair<double, double>> r;
  for (int i = 1; i <= n; ++i) {
    double x = std::cos(std::numbers::pi * (i - 0.25) / (n + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1, p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    r.push_back({x, 2 / ((1 - x * x) * dp * dp)});
  }
  return r;
}

}  // namespace test_quadrature
