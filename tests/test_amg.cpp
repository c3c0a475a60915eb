// The algebraic multigrid's V-cycle as a preconditioner of conjugate gradients: applied
// from zero, forward Gauss-Seidel before and backward Gauss-Seidel after the coarse
// correction, R = P^T and Galerkin coarse operators make it a symmetric positive definite
// operator for a symmetric positive definite matrix, through setup and update_values.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "segwave/grid/amg.hpp"

namespace {

using segwave::grid::AmgHierarchy;
using segwave::grid::SparseMatrix;

// Five-point operator on an n x n grid of unknowns, Dirichlet around: edge conductivities
// varying smoothly by a factor 19, the x edges `anisotropy` times the y edges (a stretched
// grid's), `shift` moving the variation (a new geometry on the same pattern).
SparseMatrix conductivity_matrix(int n, double anisotropy, double shift) {
  SparseMatrix a;
  a.n = n * n;
  a.row_ptr.assign(1, 0);
  auto k = [&](double x, double y) { return 1.0 + 0.9 * std::sin(3.0 * x + shift) * std::cos(2.0 * y); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) / n, y = (j + 0.5) / n;
      const double w = anisotropy * k(x - 0.5 / n, y), e = anisotropy * k(x + 0.5 / n, y);
      const double s = k(x, y - 0.5 / n), nn = k(x, y + 0.5 / n);
      auto add = [&](int c, double v) {
        a.col.push_back(c);
        a.value.push_back(v);
      };
      add(j * n + i, w + e + s + nn);
      if (i > 0) add(j * n + i - 1, -w);
      if (i + 1 < n) add(j * n + i + 1, -e);
      if (j > 0) add((j - 1) * n + i, -s);
      if (j + 1 < n) add((j + 1) * n + i, -nn);
      a.row_ptr.push_back(static_cast<int>(a.col.size()));
    }
  return a;
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

// B v: one V-cycle from zero.
std::vector<double> one_cycle(AmgHierarchy& amg, const std::vector<double>& v) {
  std::vector<double> z(v.size(), 0.0);
  amg.vcycle(v.data(), z.data());
  return z;
}

TEST(Amg, VCycleFromZeroIsASymmetricPositivePreconditioner) {
  constexpr int n = 60;
  AmgHierarchy amg;
  amg.setup(conductivity_matrix(n, 50.0, 0.0));
  ASSERT_GE(amg.n_levels(), 3);
  std::vector<double> u(n * n), v(n * n);
  for (int m = 0; m < n * n; ++m) u[m] = std::sin(0.37 * m) + 0.2, v[m] = std::cos(1.3 * m * m + 0.1);
  for (const double shift : {0.0, 0.05}) {
    if (shift != 0.0) amg.update_values(conductivity_matrix(n, 50.0, shift).value);
    const std::vector<double> bu = one_cycle(amg, u), bv = one_cycle(amg, v);
    const double uv = dot(u, bv), vu = dot(v, bu);
    const double scale = std::sqrt(dot(u, bu) * dot(v, bv));  // Cauchy-Schwarz in the B inner product
    EXPECT_GT(dot(u, bu), 0.0);
    EXPECT_GT(dot(v, bv), 0.0);
    EXPECT_LE(std::abs(uv), scale * (1 + 1e-12));
    EXPECT_LE(std::abs(uv - vu), 1e-12 * scale) << "shift " << shift << ": u.Bv = " << uv << ", v.Bu = " << vu;
    // The two-column cycle is the same operator.
    std::vector<double> zu(u.size(), 0.0), zv(v.size(), 0.0);
    amg.vcycle(u.data(), v.data(), zu.data(), zv.data());
    for (std::size_t m = 0; m < u.size(); ++m) {
      EXPECT_EQ(zu[m], bu[m]);
      EXPECT_EQ(zv[m], bv[m]);
    }
  }
}

}  // namespace
