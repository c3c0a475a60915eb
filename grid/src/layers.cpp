#include "segwave/grid/layers.hpp"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "segwave/core/error.hpp"

namespace segwave::grid {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;
constexpr int kSW = 0, kS = 1, kSE = 2, kW = 3, kP = 4, kE = 5, kNW = 6, kN = 7, kNE = 8;

// Integral of the triangular kernel (1 - |u| / w) / w from -w to u, u clamped to [-w, w].
double kernel_cdf(double u, double w) {
  u = std::clamp(u, -w, w);
  if (u <= 0) return 0.5 * (w + u) * (w + u) / (w * w);
  return 1.0 - 0.5 * (w - u) * (w - u) / (w * w);
}

}  // namespace

NormalField::NormalField(std::vector<Point> loop) : p_(std::move(loop)) {
  const std::size_t n = p_.size();
  SEGWAVE_REQUIRE(n >= 3, "normal field: " << n << " points (need a closed loop of at least 3)");
  double area = 0.0;
  cumulative_.assign(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const Point a = p_[k], b = p_[(k + 1) % n];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    SEGWAVE_REQUIRE(len > 0.0, "normal field: points " << k << " and " << (k + 1) % n << " coincide (" << a.x << ", "
                                                       << a.y << ")");
    cumulative_[k + 1] = cumulative_[k] + len;
    area += a.x * b.y - b.x * a.y;
  }
  SEGWAVE_REQUIRE(area != 0.0, "normal field: the loop encloses no area");
  sense_ = area > 0 ? 1 : -1;
  // Outward normal: the tangent turned clockwise for a counter-clockwise loop, and back.
  phi_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Point a = p_[k], b = p_[(k + 1) % n];
    const double raw = std::atan2(b.y - a.y, b.x - a.x) - sense_ * 0.5 * std::numbers::pi;
    phi_[k] = k == 0 ? raw : phi_[k - 1] + std::remainder(raw - phi_[k - 1], two_pi);
  }
  turn_ = phi_[n - 1] + std::remainder(phi_[0] - phi_[n - 1], two_pi) - phi_[0];
  SEGWAVE_REQUIRE(std::abs(turn_ - sense_ * two_pi) < 1e-6,
                  "normal field: the normal turns by " << turn_ << " rad once round (a simple loop turns by 2 pi)");
}

double NormalField::unwrapped(double s) const {
  const double L = length();
  const double period = std::floor(s / L);
  const double s0 = s - period * L;
  const std::size_t n = phi_.size();
  std::size_t e = static_cast<std::size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), s0) -
                                           cumulative_.begin());
  e = std::clamp<std::size_t>(e, 1, n) - 1;
  return phi_[e] + period * turn_;
}

double NormalField::angle(double s, double w) const {
  const double L = length();
  const std::size_t n = phi_.size();
  w = std::min(w, 0.5 * L);
  if (!(w > 1e-14 * L)) {
    // At a vertex: the mean of the two edges' normals.
    double period = std::floor(s / L);
    const double s0 = s - period * L;
    auto v = static_cast<std::size_t>(std::lower_bound(cumulative_.begin(), cumulative_.end(), s0 - 1e-12 * L) -
                                      cumulative_.begin());
    if (v <= n && std::abs(cumulative_[v] - s0) <= 1e-12 * L) {
      if (v == n) v = 0, period += 1.0;
      const double after = phi_[v] + period * turn_;
      const double before = v == 0 ? phi_[n - 1] + (period - 1.0) * turn_ : phi_[v - 1] + period * turn_;
      return 0.5 * (after + before);
    }
    return unwrapped(s);
  }
  // Walk the edges overlapping [s - w, s + w], each weighted by its share of the kernel.
  double t = s - w;
  double period = std::floor(t / L);
  std::size_t e = static_cast<std::size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), t - period * L) -
                                           cumulative_.begin());
  e = std::clamp<std::size_t>(e, 1, n) - 1;
  double sum = 0.0;
  while (t < s + w) {
    const double b = std::min(s + w, period * L + cumulative_[e + 1]);
    sum += (phi_[e] + period * turn_) * (kernel_cdf(b - s, w) - kernel_cdf(t - s, w));
    t = b;
    if (++e == n) e = 0, period += 1.0;
  }
  return sum;
}

Point NormalField::direction(double s, double w) const {
  const double a = angle(s, w);
  return {std::cos(a), std::sin(a)};
}

std::vector<std::vector<Point>> march_layers(const NormalField& field, std::span<const Point> body,
                                             std::span<const double> body_arclength,
                                             const std::vector<std::vector<double>>& heights, double beta) {
  SEGWAVE_REQUIRE(body.size() == body_arclength.size(),
                  "near-body layers: " << body.size() << " body points, " << body_arclength.size() << " arc lengths");
  std::vector<std::vector<Point>> rows(heights.size(), std::vector<Point>(body.size()));
  for (std::size_t j = 0; j < heights.size(); ++j) {
    const bool per_point = heights[j].size() == body.size();
    SEGWAVE_REQUIRE(per_point || heights[j].size() == 1,
                    "near-body layers: row " << j << " has " << heights[j].size() << " heights for " << body.size()
                                             << " body points");
    for (std::size_t i = 0; i < body.size(); ++i) {
      const double d = heights[j][per_point ? i : 0];
      if (d == 0.0) {
        rows[j][i] = body[i];
        continue;
      }
      const Point nu = field.direction(body_arclength[i], beta * d);
      rows[j][i] = {body[i].x + d * nu.x, body[i].y + d * nu.y};
    }
  }
  return rows;
}

void reproducing_control(const Linking& L, const Coordinates& xy, std::span<const int> points, ControlSet& control) {
  for (int g : points) {
    if (L.kind(g) != PointKind::Interior) continue;
    const auto& st = L.stencil(g);
    double X[9], Y[9];
    for (int k = 0; k < 9; ++k) X[k] = xy.x[st[k]], Y[k] = xy.y[st[k]];
    const double xxi = 0.5 * (X[kE] - X[kW]), yxi = 0.5 * (Y[kE] - Y[kW]);
    const double xeta = 0.5 * (X[kN] - X[kS]), yeta = 0.5 * (Y[kN] - Y[kS]);
    const double a = xeta * xeta + yeta * yeta, b = xxi * xeta + yxi * yeta, c = xxi * xxi + yxi * yxi;
    const double rx = a * (X[kE] - 2 * X[kP] + X[kW]) - 0.5 * b * (X[kNE] - X[kNW] - X[kSE] + X[kSW]) +
                      c * (X[kN] - 2 * X[kP] + X[kS]);
    const double ry = a * (Y[kE] - 2 * Y[kP] + Y[kW]) - 0.5 * b * (Y[kNE] - Y[kNW] - Y[kSE] + Y[kSW]) +
                      c * (Y[kN] - 2 * Y[kP] + Y[kS]);
    const double jac = xxi * yeta - xeta * yxi;
    const LocalPoint h = L.host(g);
    if (!(std::abs(jac) > 1e-14 * (a + c)) || !(a > 0) || !(c > 0))
      throw NumericalError("near-body layers: degenerate cell at segment " + std::to_string(h.segment + 1) +
                           ", point (" + std::to_string(h.i + 1) + ", " + std::to_string(h.j + 1) +
                           ") (zero Jacobian): the layer's control cannot be set");
    // a phi x_xi + c psi x_eta = -rx, same for y.
    const double A = (-rx * yeta + xeta * ry) / jac, B = (-xxi * ry + yxi * rx) / jac;
    const std::size_t li = static_cast<std::size_t>(h.j * L.il(h.segment) + h.i);
    control[h.segment].phi[li] = A / a;
    control[h.segment].psi[li] = B / c;
  }
}

void barycentric_fill(const Linking& L, std::span<const char> known, Coordinates& xy) {
  const int n = L.n_points();
  SEGWAVE_REQUIRE(static_cast<int>(known.size()) == n, "barycentric fill: " << known.size() << " flags for " << n
                                                                            << " points");
  xy.x.resize(static_cast<std::size_t>(n), 0.0);
  xy.y.resize(static_cast<std::size_t>(n), 0.0);
  std::vector<std::pair<int, int>> edges;
  auto add = [&](int a, int b) {
    if (a != b) edges.push_back({std::min(a, b), std::max(a, b)});
  };
  for (const Cell& c : L.cells())
    for (int k = 0; k < 4; ++k) add(c.points[k], c.points[(k + 1) % 4]);
  for (const auto& poly : L.junction_polygons())
    for (std::size_t k = 0; k < poly.size(); ++k) add(poly[k], poly[(k + 1) % poly.size()]);
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<int> index(static_cast<std::size_t>(n), -1);
  int m = 0;
  for (int g = 0; g < n; ++g)
    if (!known[g]) index[g] = m++;
  if (m == 0) return;
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd bx = Eigen::VectorXd::Zero(m), by = Eigen::VectorXd::Zero(m);
  std::vector<double> degree(static_cast<std::size_t>(m), 0.0);
  auto couple = [&](int a, int b) {  // row of unknown a, neighbour b
    const int u = index[a];
    degree[u] += 1.0;
    if (index[b] >= 0) t.emplace_back(u, index[b], -1.0);
    else bx[u] += xy.x[b], by[u] += xy.y[b];
  };
  for (const auto& [a, b] : edges) {
    if (index[a] >= 0) couple(a, b);
    if (index[b] >= 0) couple(b, a);
  }
  for (int u = 0; u < m; ++u) {
    SEGWAVE_REQUIRE(degree[u] > 0, "barycentric fill: a point has no neighbours");
    t.emplace_back(u, u, degree[u]);
  }
  Eigen::SparseMatrix<double> A(m, m);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  SEGWAVE_REQUIRE(solver.info() == Eigen::Success,
                  "barycentric fill: some free points are not connected to a known point");
  const Eigen::VectorXd x = solver.solve(bx), y = solver.solve(by);
  for (int g = 0; g < n; ++g)
    if (index[g] >= 0) xy.x[g] = x[index[g]], xy.y[g] = y[index[g]];
}

}  // namespace segwave::grid
