#include "segwave/grid/spline.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "segwave/core/error.hpp"

namespace segwave::grid {
namespace {

double dist(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Tridiagonal coefficients a (off-diagonal) and b (diagonal share) of an interval, h * series
// for small x = sigma h (cancellation), exponentials for large x (no overflow).
void tension_coefficients(double sigma, double h, double& a, double& b) {
  const double x = sigma * h;
  if (x < 1e-2) {
    const double x2 = x * x;
    a = h * (1.0 / 6.0 - 7.0 * x2 / 360.0 + 31.0 * x2 * x2 / 15120.0);
    b = h * (1.0 / 3.0 - x2 / 45.0 + 2.0 * x2 * x2 / 945.0);
    return;
  }
  const double e = std::exp(-x), e2 = e * e;
  const double inv_sinh = 2.0 * e / (1.0 - e2), coth = (1.0 + e2) / (1.0 - e2);
  a = 1.0 / (sigma * sigma * h) - inv_sinh / sigma;
  b = coth / sigma - 1.0 / (sigma * sigma * h);
}

// sinh(sigma u)/sinh(sigma h), cosh(sigma u)/sinh(sigma h) for 0 <= u <= h (stable).
double sinh_ratio(double sigma, double u, double h) {
  const double e = std::exp(sigma * (u - h));
  return e * (1.0 - std::exp(-2.0 * sigma * u)) / (1.0 - std::exp(-2.0 * sigma * h));
}
double cosh_ratio(double sigma, double u, double h) {
  const double e = std::exp(sigma * (u - h));
  return e * (1.0 + std::exp(-2.0 * sigma * u)) / (1.0 - std::exp(-2.0 * sigma * h));
}

// phi(u) = (sinh(sigma u)/sinh(sigma h) - u/h) / sigma^2 and its derivatives.
double phi(double sigma, double u, double h) {
  if (sigma * h < 1e-2) {
    const double s2 = sigma * sigma;
    return (u / h) * ((u * u - h * h) / 6.0 + s2 * ((u * u * u * u - h * h * h * h) / 120.0 - h * h * (u * u - h * h) / 36.0));
  }
  return (sinh_ratio(sigma, u, h) - u / h) / (sigma * sigma);
}
double dphi(double sigma, double u, double h) {
  if (sigma * h < 1e-2) {
    const double s2 = sigma * sigma;
    return (3 * u * u - h * h) / (6 * h) + s2 * ((5 * u * u * u * u - h * h * h * h) / 120.0 - h * h * (3 * u * u - h * h) / 36.0) / h;
  }
  return (sigma * cosh_ratio(sigma, u, h) - 1.0 / h) / (sigma * sigma);
}
double ddphi(double sigma, double u, double h) {
  if (sigma * h < 1e-2) return (u / h) * (1.0 + sigma * sigma * (u * u - h * h) / 6.0);
  return sinh_ratio(sigma, u, h);
}

// Thomas algorithm: sub[k] A(k, k-1), diag[k], sup[k] A(k, k+1).
std::vector<double> solve_tridiagonal(std::vector<double> sub, std::vector<double> diag, std::vector<double> sup,
                                      std::vector<double> rhs) {
  const std::size_t n = diag.size();
  for (std::size_t k = 1; k < n; ++k) {
    const double w = sub[k] / diag[k - 1];
    diag[k] -= w * sup[k - 1];
    rhs[k] -= w * rhs[k - 1];
  }
  std::vector<double> x(n);
  x[n - 1] = rhs[n - 1] / diag[n - 1];
  for (std::size_t k = n - 1; k-- > 0;) x[k] = (rhs[k] - sup[k] * x[k + 1]) / diag[k];
  return x;
}

// Cyclic tridiagonal (corners A(0, n-1) = beta, A(n-1, 0) = alpha) by Sherman-Morrison.
std::vector<double> solve_cyclic(const std::vector<double>& sub, const std::vector<double>& diag,
                                 const std::vector<double>& sup, double alpha, double beta,
                                 const std::vector<double>& rhs) {
  const std::size_t n = diag.size();
  const double gamma = -diag[0];
  std::vector<double> bb = diag;
  bb[0] -= gamma;
  bb[n - 1] -= alpha * beta / gamma;
  const auto x = solve_tridiagonal(sub, bb, sup, rhs);
  std::vector<double> u(n, 0.0);
  u[0] = gamma;
  u[n - 1] = alpha;
  const auto z = solve_tridiagonal(sub, bb, sup, u);
  const double fact = (x[0] + beta * x[n - 1] / gamma) / (1.0 + z[0] + beta * z[n - 1] / gamma);
  std::vector<double> out(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = x[k] - fact * z[k];
  return out;
}

}  // namespace

TensionSpline::TensionSpline(std::vector<Point> points, double sigma, Closure closure)
    : p_(std::move(points)), sigma_(sigma), periodic_(closure == Closure::Closed) {
  const bool periodic = periodic_;
  SEGWAVE_REQUIRE(std::isfinite(sigma) && sigma >= 0.0, "tension spline: sigma = " << sigma << " (need >= 0)");
  if (periodic && p_.size() >= 2 && dist(p_.front(), p_.back()) == 0.0) p_.pop_back();
  SEGWAVE_REQUIRE(p_.size() >= (periodic ? 3u : 2u), "tension spline: " << p_.size() << " points (need at least "
                                                                         << (periodic ? 3 : 2) << ")");
  for (std::size_t k = 1; k < p_.size(); ++k)
    SEGWAVE_REQUIRE(dist(p_[k - 1], p_[k]) > 0.0, "tension spline: points " << k - 1 << " and " << k
                                                                           << " are repeated (" << p_[k].x << ", "
                                                                           << p_[k].y << ")");
  const std::size_t n = p_.size();
  if (periodic) p_.push_back(p_.front());
  s_.assign(p_.size(), 0.0);
  for (std::size_t k = 1; k < p_.size(); ++k) s_[k] = s_[k - 1] + dist(p_[k - 1], p_[k]);
  const std::size_t m = p_.size() - 1;  // intervals
  std::vector<double> a(m), b(m);
  for (std::size_t l = 0; l < m; ++l) tension_coefficients(sigma, s_[l + 1] - s_[l], a[l], b[l]);
  const auto delta = [&](std::size_t l, bool x) {
    const double h = s_[l + 1] - s_[l];
    return x ? (p_[l + 1].x - p_[l].x) / h : (p_[l + 1].y - p_[l].y) / h;
  };
  m_.assign(p_.size(), Point{});
  if (!periodic) {
    if (n <= 2) return;  // a straight segment: g'' = 0
    const std::size_t ni = n - 2;  // unknowns at nodes 1..n-2
    std::vector<double> sub(ni), diag(ni), sup(ni), rx(ni), ry(ni);
    for (std::size_t q = 0; q < ni; ++q) {
      const std::size_t l = q + 1;
      sub[q] = a[l - 1];
      diag[q] = b[l - 1] + b[l];
      sup[q] = a[l];
      rx[q] = delta(l, true) - delta(l - 1, true);
      ry[q] = delta(l, false) - delta(l - 1, false);
    }
    const auto mx = solve_tridiagonal(sub, diag, sup, rx), my = solve_tridiagonal(sub, diag, sup, ry);
    for (std::size_t q = 0; q < ni; ++q) m_[q + 1] = {mx[q], my[q]};
  } else {
    std::vector<double> sub(n), diag(n), sup(n), rx(n), ry(n);
    for (std::size_t l = 0; l < n; ++l) {
      const std::size_t prev = (l + n - 1) % n;  // interval ending at node l
      sub[l] = a[prev];
      diag[l] = b[prev] + b[l];
      sup[l] = a[l];
      rx[l] = delta(l, true) - delta(prev, true);
      ry[l] = delta(l, false) - delta(prev, false);
    }
    const double corner = a[n - 1];  // A(0, n-1) = A(n-1, 0)
    const auto mx = solve_cyclic(sub, diag, sup, corner, corner, rx);
    const auto my = solve_cyclic(sub, diag, sup, corner, corner, ry);
    for (std::size_t l = 0; l < n; ++l) m_[l] = {mx[l], my[l]};
    m_[n] = m_[0];
  }
}

std::size_t TensionSpline::interval(double& s) const {
  const double total = s_.back();
  if (periodic_) {
    s = std::fmod(s, total);
    if (s < 0) s += total;
  } else {
    s = std::clamp(s, 0.0, total);
  }
  const auto it = std::upper_bound(s_.begin(), s_.end(), s);
  std::size_t l = static_cast<std::size_t>(std::distance(s_.begin(), it));
  return std::min(l == 0 ? 0 : l - 1, s_.size() - 2);
}

Point TensionSpline::at(double s) const {
  const std::size_t l = interval(s);
  const double h = s_[l + 1] - s_[l], u = s - s_[l], v = h - u;
  const double w0 = v / h, w1 = u / h, f0 = phi(sigma_, v, h), f1 = phi(sigma_, u, h);
  return {w0 * p_[l].x + w1 * p_[l + 1].x + f0 * m_[l].x + f1 * m_[l + 1].x,
          w0 * p_[l].y + w1 * p_[l + 1].y + f0 * m_[l].y + f1 * m_[l + 1].y};
}

Point TensionSpline::derivative(double s) const {
  const std::size_t l = interval(s);
  const double h = s_[l + 1] - s_[l], u = s - s_[l], v = h - u;
  const double d0 = -dphi(sigma_, v, h), d1 = dphi(sigma_, u, h);
  return {(p_[l + 1].x - p_[l].x) / h + d0 * m_[l].x + d1 * m_[l + 1].x,
          (p_[l + 1].y - p_[l].y) / h + d0 * m_[l].y + d1 * m_[l + 1].y};
}

Point TensionSpline::second_derivative(double s) const {
  const std::size_t l = interval(s);
  const double h = s_[l + 1] - s_[l], u = s - s_[l], v = h - u;
  const double c0 = ddphi(sigma_, v, h), c1 = ddphi(sigma_, u, h);
  return {c0 * m_[l].x + c1 * m_[l + 1].x, c0 * m_[l].y + c1 * m_[l + 1].y};
}

Curve make_tension_spline_curve(std::vector<Point> points, double sigma, Closure closure) {
  const TensionSpline spline(std::move(points), sigma, closure);
  const bool periodic = spline.periodic();
  const double total = spline.parameter_length();
  const int panels = std::max(64, 8 * static_cast<int>(spline.knots().size()));
  return Curve::analytic(
      periodic ? "tension spline (periodic)" : "tension spline",
      [spline, total](double u) { return spline.at(u * total); },
      [spline, total](double u) {
        const Point d = spline.derivative(u * total);
        return Point{d.x * total, d.y * total};
      },
      closure, panels);
}

// ------------------------------------------------------------------ B-splines

namespace {

std::vector<double> clamped_knots(int nb) {
  std::vector<double> t;
  for (int k = 0; k < 4; ++k) t.push_back(0.0);
  const int interior = nb - 4;
  for (int k = 1; k <= interior; ++k) t.push_back(static_cast<double>(k) / (interior + 1));
  for (int k = 0; k < 4; ++k) t.push_back(1.0);
  return t;
}

// All basis functions of degree p on the knot vector (Cox-de Boor), nb = t.size() - p - 1.
std::vector<double> basis(const std::vector<double>& t, int p, double u) {
  const std::size_t nk = t.size();
  u = std::clamp(u, t.front(), t.back());
  // degree 0: the span containing u (the last non-empty span for u = end).
  std::vector<double> n(nk - 1, 0.0);
  std::size_t span = 0;
  for (std::size_t k = 0; k + 1 < nk; ++k)
    if (t[k] <= u && u < t[k + 1]) span = k;
  if (u >= t.back())
    for (std::size_t k = 0; k + 1 < nk; ++k)
      if (t[k] < t[k + 1]) span = k;
  n[span] = 1.0;
  for (int d = 1; d <= p; ++d) {
    std::vector<double> next(nk - 1 - static_cast<std::size_t>(d), 0.0);
    for (std::size_t k = 0; k < next.size(); ++k) {
      const auto dd = static_cast<std::size_t>(d);
      double v = 0.0;
      if (t[k + dd] > t[k]) v += (u - t[k]) / (t[k + dd] - t[k]) * n[k];
      if (t[k + dd + 1] > t[k + 1]) v += (t[k + dd + 1] - u) / (t[k + dd + 1] - t[k + 1]) * n[k + 1];
      next[k] = v;
    }
    n = std::move(next);
  }
  return n;
}

}  // namespace

std::vector<double> bspline_basis(int nb, double u) {
  SEGWAVE_REQUIRE(nb >= 4, "B-spline: nb = " << nb << " (need >= 4 for cubics)");
  return basis(clamped_knots(nb), 3, u);
}

BSplineFit::BSplineFit(std::span<const Point> points, int nb) {
  const auto n = static_cast<int>(points.size());
  SEGWAVE_REQUIRE(nb >= 4, "B-spline fit: nb = " << nb << " basis functions (need >= 4 for cubics)");
  SEGWAVE_REQUIRE(n >= nb, "B-spline fit: nb = " << nb << " basis functions for " << n
                                                 << " points (need nb <= number of points)");
  std::vector<double> u(points.size(), 0.0);
  for (std::size_t k = 1; k < points.size(); ++k) {
    const double d = dist(points[k - 1], points[k]);
    SEGWAVE_REQUIRE(d > 0.0, "B-spline fit: points " << k - 1 << " and " << k << " are repeated (" << points[k].x
                                                     << ", " << points[k].y << ")");
    u[k] = u[k - 1] + d;
  }
  for (double& v : u) v /= u.back();
  knots_ = clamped_knots(nb);
  const auto nbu = static_cast<std::size_t>(nb);
  Eigen::MatrixXd a(n, nb - 2);
  Eigen::MatrixXd rhs(n, 2);
  for (int k = 0; k < n; ++k) {
    const auto b = basis(knots_, 3, u[static_cast<std::size_t>(k)]);
    for (std::size_t c = 1; c + 1 < nbu; ++c) a(k, static_cast<Eigen::Index>(c - 1)) = b[c];
    const Point& p = points[static_cast<std::size_t>(k)];
    rhs(k, 0) = p.x - b[0] * points.front().x - b[nbu - 1] * points.back().x;
    rhs(k, 1) = p.y - b[0] * points.front().y - b[nbu - 1] * points.back().y;
  }
  const Eigen::MatrixXd c = a.colPivHouseholderQr().solve(rhs);
  control_.resize(nbu);
  control_.front() = points.front();
  control_.back() = points.back();
  for (std::size_t k = 1; k + 1 < nbu; ++k)
    control_[k] = {c(static_cast<Eigen::Index>(k - 1), 0), c(static_cast<Eigen::Index>(k - 1), 1)};
  double sum = 0.0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double e = dist(at(u[k]), points[k]);
    sum += e * e;
    max_ = std::max(max_, e);
  }
  rms_ = std::sqrt(sum / static_cast<double>(points.size()));
}

Point BSplineFit::at(double u) const {
  const auto b = basis(knots_, 3, u);
  Point p;
  for (std::size_t k = 0; k < control_.size(); ++k) p.x += b[k] * control_[k].x, p.y += b[k] * control_[k].y;
  return p;
}

Point BSplineFit::derivative(double u) const {
  // d/du sum c_k N_{k,3} = sum 3 (c_{k+1} - c_k) / (t_{k+4} - t_{k+1}) N_{k+1,2}.
  const std::vector<double> inner(knots_.begin() + 1, knots_.end() - 1);
  const auto b = basis(inner, 2, u);
  Point d;
  for (std::size_t k = 0; k + 1 < control_.size(); ++k) {
    const double span = knots_[k + 4] - knots_[k + 1];
    if (span <= 0) continue;
    const double f = 3.0 / span * b[k];
    d.x += f * (control_[k + 1].x - control_[k].x);
    d.y += f * (control_[k + 1].y - control_[k].y);
  }
  return d;
}

Curve make_bspline_curve(std::span<const Point> points, int nb) {
  const BSplineFit fit(points, nb);
  return Curve::analytic(
      "B-spline fit (nb = " + std::to_string(nb) + ")", [fit](double u) { return fit.at(u); },
      [fit](double u) { return fit.derivative(u); },
      dist(points.front(), points.back()) == 0.0 ? Closure::Closed : Closure::Open, std::max(64, 16 * nb));
}

}  // namespace segwave::grid
