#pragma once
// Flexible GMRES (right-preconditioned, restarted, modified Gram-Schmidt with Givens
// rotations) for the Newton systems of the grid generator. Internal to segwave::grid.
#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

namespace segwave::grid::detail {

/// Vectors kept between solves (no allocation once sized).
struct FgmresWorkspace {
  std::vector<std::vector<double>> v, z;
  std::vector<double> r, w, h, cs, sn, g, y;
};

struct FgmresResult {
  int iterations = 0;          ///< applications of the operator
  double relative_residual = 0.0;
};

/// Solves A x = b from x = 0 until |b - A x| <= tolerance |b| or max_iterations
/// operator applications (restart after `restart`). apply(v, w): w = A v;
/// precondition(v, z): z ~ A^-1 v (may vary between calls: flexible).
template <class Apply, class Precondition>
FgmresResult fgmres(FgmresWorkspace& ws, std::span<const double> b, std::span<double> x, double tolerance,
                    int max_iterations, int restart, Apply&& apply, Precondition&& precondition) {
  const std::size_t n = b.size();
  auto norm = [n](const std::vector<double>& v) {
    double s = 0.0;
    for (std::size_t k = 0; k < n; ++k) s += v[k] * v[k];
    return std::sqrt(s);
  };
  restart = std::max(1, std::min(restart, max_iterations));
  const std::size_t m = static_cast<std::size_t>(restart);
  // Basis vectors are sized when first reached (a short solve touches few of them).
  if (ws.v.size() < m + 1) ws.v.resize(m + 1);
  if (ws.z.size() < m) ws.z.resize(m);
  ws.r.assign(b.begin(), b.end());
  ws.w.resize(n);
  ws.h.assign((m + 1) * m, 0.0);
  ws.cs.assign(m, 0.0), ws.sn.assign(m, 0.0), ws.g.assign(m + 1, 0.0), ws.y.assign(m, 0.0);
  auto& v = ws.v;
  auto& z = ws.z;
  auto& r = ws.r;
  auto& w = ws.w;
  auto& cs = ws.cs;
  auto& sn = ws.sn;
  auto& g = ws.g;
  auto& y = ws.y;
  auto& h = ws.h;
  for (std::size_t k = 0; k < n; ++k) x[k] = 0.0;
  const double bnorm = norm(r);
  FgmresResult result;
  if (!(bnorm > 0)) return result;
  auto H = [&](int i, int j) -> double& { return h[static_cast<std::size_t>(i * restart + j)]; };
  double rnorm = bnorm;
  while (result.iterations < max_iterations) {
    v[0].resize(n);
    for (std::size_t k = 0; k < n; ++k) v[0][k] = r[k] / rnorm;
    std::fill(g.begin(), g.end(), 0.0);
    g[0] = rnorm;
    int j = 0;
    for (; j < restart && result.iterations < max_iterations; ++j) {
      z[j].resize(n);
      v[j + 1].resize(n);
      precondition(std::span<const double>(v[j]), std::span<double>(z[j]));
      apply(std::span<const double>(z[j]), std::span<double>(w));
      ++result.iterations;
      for (int i = 0; i <= j; ++i) {
        double d = 0.0;
        for (std::size_t k = 0; k < n; ++k) d += w[k] * v[i][k];
        H(i, j) = d;
        for (std::size_t k = 0; k < n; ++k) w[k] -= d * v[i][k];
      }
      const double wn = norm(w);
      H(j + 1, j) = wn;
      if (wn > 0)
        for (std::size_t k = 0; k < n; ++k) v[j + 1][k] = w[k] / wn;
      for (int i = 0; i < j; ++i) {
        const double t = cs[i] * H(i, j) + sn[i] * H(i + 1, j);
        H(i + 1, j) = -sn[i] * H(i, j) + cs[i] * H(i + 1, j);
        H(i, j) = t;
      }
      const double d = std::hypot(H(j, j), H(j + 1, j));
      cs[j] = d > 0 ? H(j, j) / d : 1.0;
      sn[j] = d > 0 ? H(j + 1, j) / d : 0.0;
      H(j, j) = d;
      H(j + 1, j) = 0.0;
      g[j + 1] = -sn[j] * g[j];
      g[j] = cs[j] * g[j];
      result.relative_residual = std::abs(g[j + 1]) / bnorm;
      if (result.relative_residual <= tolerance || !(wn > 0)) {
        ++j;
        break;
      }
    }
    // x += Z y with H y = g (upper triangular, j columns).
    for (int i = j - 1; i >= 0; --i) {
      double s = g[i];
      for (int l = i + 1; l < j; ++l) s -= H(i, l) * y[l];
      y[i] = H(i, i) != 0 ? s / H(i, i) : 0.0;
    }
    for (int i = 0; i < j; ++i)
      for (std::size_t k = 0; k < n; ++k) x[k] += y[i] * z[i][k];
    if (result.relative_residual <= tolerance || result.iterations >= max_iterations) break;
    apply(std::span<const double>(x.data(), n), std::span<double>(w));
    for (std::size_t k = 0; k < n; ++k) r[k] = b[k] - w[k];
    rnorm = norm(r);
    result.relative_residual = rnorm / bnorm;
    if (result.relative_residual <= tolerance) break;
  }
  return result;
}

}  // namespace segwave::grid::detail
