#include "segwave/grid/algebraic.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "segwave/core/error.hpp"

namespace segwave::grid {
namespace {

double distance(const Point& a, const Point& b) { return std::hypot(a.x - b.x, a.y - b.y); }

/// Normalised cumulative chord length of a polyline (0 .. 1); uniform if the length is zero.
std::vector<double> normalised_chord(std::span<const Point> p) {
  std::vector<double> s(p.size(), 0.0);
  for (std::size_t k = 1; k < p.size(); ++k) s[k] = s[k - 1] + distance(p[k - 1], p[k]);
  const double total = s.back();
  for (std::size_t k = 0; k < p.size(); ++k)
    s[k] = total > 0.0 ? s[k] / total : static_cast<double>(k) / static_cast<double>(p.size() - 1);
  s.back() = 1.0;
  return s;
}

std::vector<double> uniform(std::size_t n) {
  std::vector<double> s(n);
  for (std::size_t k = 0; k < n; ++k) s[k] = static_cast<double>(k) / static_cast<double>(n - 1);
  return s;
}

double box_size(std::span<const Point> a, std::span<const Point> b, std::span<const Point> c,
                std::span<const Point> d) {
  double lo_x = a[0].x, hi_x = a[0].x, lo_y = a[0].y, hi_y = a[0].y;
  for (auto side : {a, b, c, d})
    for (const Point& p : side) {
      lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x);
      lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
    }
  return std::max({hi_x - lo_x, hi_y - lo_y, 1.0e-300});
}

void require_corner(const Point& a, const Point& b, double tol, const char* name) {
  SEGWAVE_REQUIRE(distance(a, b) <= tol, "transfinite_interpolation: the " << name << " corner does not match: ("
                                                                            << a.x << ", " << a.y << ") vs ("
                                                                            << b.x << ", " << b.y << ")");
}

}  // namespace

StructuredPoints transfinite_interpolation(std::span<const Point> south, std::span<const Point> north,
                                           std::span<const Point> west, std::span<const Point> east,
                                           bool arclength_blending) {
  SEGWAVE_REQUIRE(south.size() >= 2 && south.size() == north.size(),
                  "transfinite_interpolation: south has " << south.size() << " points, north " << north.size()
                                                          << " (need equal counts >= 2)");
  SEGWAVE_REQUIRE(west.size() >= 2 && west.size() == east.size(),
                  "transfinite_interpolation: west has " << west.size() << " points, east " << east.size()
                                                         << " (need equal counts >= 2)");
  const std::size_t ni = south.size();
  const std::size_t nj = west.size();
  const double tol = 1.0e-9 * box_size(south, north, west, east);
  require_corner(south.front(), west.front(), tol, "south-west");
  require_corner(south.back(), east.front(), tol, "south-east");
  require_corner(north.front(), west.back(), tol, "north-west");
  require_corner(north.back(), east.back(), tol, "north-east");

  const auto s_south = arclength_blending ? normalised_chord(south) : uniform(ni);
  const auto s_north = arclength_blending ? normalised_chord(north) : uniform(ni);
  const auto t_west = arclength_blending ? normalised_chord(west) : uniform(nj);
  const auto t_east = arclength_blending ? normalised_chord(east) : uniform(nj);

  const Point sw = south.front(), se = south.back(), nw = north.front(), ne = north.back();
  StructuredPoints g;
  g.ni = static_cast<int>(ni);
  g.nj = static_cast<int>(nj);
  g.x.resize(ni * nj);
  g.y.resize(ni * nj);
  for (std::size_t j = 0; j < nj; ++j) {
    for (std::size_t i = 0; i < ni; ++i) {
      // Blending parameters: intersection of the lines s = (1-t) s_S(i) + t s_N(i) and
      // t = (1-s) t_W(j) + s t_E(j) (Soni's arc-length weighting); reduces to i/(ni-1), j/(nj-1).
      const double ds = s_north[i] - s_south[i];
      const double dt = t_east[j] - t_west[j];
      const double s = (s_south[i] + t_west[j] * ds) / (1.0 - ds * dt);
      const double t = t_west[j] + s * dt;
      const auto blend = [&](auto coord) {
        return (1.0 - s) * coord(west[j]) + s * coord(east[j]) + (1.0 - t) * coord(south[i]) + t * coord(north[i]) -
               ((1.0 - s) * (1.0 - t) * coord(sw) + s * (1.0 - t) * coord(se) + (1.0 - s) * t * coord(nw) +
                s * t * coord(ne));
      };
      const std::size_t k = i + ni * j;
      g.x[k] = blend([](const Point& p) { return p.x; });
      g.y[k] = blend([](const Point& p) { return p.y; });
    }
  }
  // Boundaries exactly as given (removes round-off of the blending).
  for (std::size_t i = 0; i < ni; ++i) {
    g.x[i] = south[i].x, g.y[i] = south[i].y;
    g.x[i + ni * (nj - 1)] = north[i].x, g.y[i + ni * (nj - 1)] = north[i].y;
  }
  for (std::size_t j = 0; j < nj; ++j) {
    g.x[ni * j] = west[j].x, g.y[ni * j] = west[j].y;
    g.x[ni - 1 + ni * j] = east[j].x, g.y[ni - 1 + ni * j] = east[j].y;
  }
  return g;
}

}  // namespace segwave::grid

// ============================================================ multi-surface transformation
namespace segwave::grid {
namespace {

Point operator+(Point a, Point b) { return {a.x + b.x, a.y + b.y}; }
Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
Point operator*(double s, Point a) { return {s * a.x, s * a.y}; }

// Coefficients (ascending powers) of prod_{i != k} (r - r_i).
std::vector<double> product_polynomial(std::span<const double> partition, std::size_t k) {
  std::vector<double> c{1.0};
  for (std::size_t i = 0; i < partition.size(); ++i) {
    if (i == k) continue;
    std::vector<double> next(c.size() + 1, 0.0);
    for (std::size_t p = 0; p < c.size(); ++p) {
      next[p + 1] += c[p];
      next[p] -= partition[i] * c[p];
    }
    c = std::move(next);
  }
  return c;
}

double integral_from_zero(const std::vector<double>& c, double r) {
  double sum = 0.0, power = r;
  for (std::size_t p = 0; p < c.size(); ++p, power *= r) sum += c[p] * power / static_cast<double>(p + 1);
  return sum;
}

}  // namespace

Point multi_surface_point(std::span<const Point> surfaces_at_t, std::span<const double> g) {
  SEGWAVE_REQUIRE(surfaces_at_t.size() == g.size() + 1 && !g.empty(),
                  "multi-surface transformation: " << surfaces_at_t.size() << " surfaces for " << g.size()
                                                   << " blending values (need N surfaces, N-1 values, N >= 2)");
  Point p = surfaces_at_t[0];
  for (std::size_t k = 0; k < g.size(); ++k) p = p + g[k] * (surfaces_at_t[k + 1] - surfaces_at_t[k]);
  return p;
}

std::vector<double> polynomial_blending(std::span<const double> partition, double r) {
  SEGWAVE_REQUIRE(!partition.empty(), "polynomial blending: empty partition");
  for (std::size_t k = 1; k < partition.size(); ++k)
    SEGWAVE_REQUIRE(partition[k] > partition[k - 1], "polynomial blending: partition point " << k << " = "
                                                                                          << partition[k]
                                                                                          << " is not increasing");
  std::vector<double> g(partition.size());
  for (std::size_t k = 0; k < partition.size(); ++k) {
    const auto c = product_polynomial(partition, k);
    const double total = integral_from_zero(c, 1.0);
    SEGWAVE_REQUIRE(std::abs(total) > 1e-14, "polynomial blending: interpolant " << k + 1
                                                                                << " integrates to zero over [0, 1]");
    g[k] = integral_from_zero(c, r) / total;
  }
  return g;
}

std::vector<double> local_linear_blending(int n_surfaces, double r) {
  SEGWAVE_REQUIRE(n_surfaces >= 3, "local linear blending: " << n_surfaces << " surfaces (need >= 3)");
  const int last = n_surfaces - 1;  // r in [1, N-1]
  SEGWAVE_REQUIRE(r >= 1.0 - 1e-14 && r <= last + 1e-14,
                  "local linear blending: r = " << r << " outside [1, " << last << "]");
  r = std::clamp(r, 1.0, static_cast<double>(last));
  std::vector<double> g(static_cast<std::size_t>(last));
  for (int k = 1; k <= last; ++k) {
    double v = 0.0;
    if (k == 1) {
      v = r <= 2.0 ? 1.0 - (2.0 - r) * (2.0 - r) : 1.0;  // eq 22
    } else if (k == last) {
      v = r >= last - 1 ? (r - last + 1) * (r - last + 1) : 0.0;  // eq 24
    } else {  // eq 23
      if (r <= k - 1) v = 0.0;
      else if (r <= k) v = 0.5 * (r - k) * (r - k) + (r - k) + 0.5;
      else if (r <= k + 1) v = -0.5 * (k - r) * (k - r) - (k - r) + 0.5;
      else v = 1.0;
    }
    g[static_cast<std::size_t>(k - 1)] = v;
  }
  return g;
}

StructuredPoints multi_surface_grid(std::span<const std::vector<Point>> surfaces, std::span<const double> r_values,
                                    const std::function<std::vector<double>(double)>& blending) {
  SEGWAVE_REQUIRE(surfaces.size() >= 2, "multi-surface grid: " << surfaces.size() << " surfaces (need >= 2)");
  SEGWAVE_REQUIRE(r_values.size() >= 2, "multi-surface grid: " << r_values.size() << " r values (need >= 2)");
  const std::size_t ni = surfaces[0].size();
  for (std::size_t k = 0; k < surfaces.size(); ++k)
    SEGWAVE_REQUIRE(surfaces[k].size() == ni && ni >= 2, "multi-surface grid: surface " << k + 1 << " has "
                                                                                       << surfaces[k].size()
                                                                                       << " points, surface 1 has " << ni);
  StructuredPoints g;
  g.ni = static_cast<int>(ni);
  g.nj = static_cast<int>(r_values.size());
  g.x.resize(ni * r_values.size());
  g.y.resize(ni * r_values.size());
  std::vector<Point> at_t(surfaces.size());
  for (std::size_t j = 0; j < r_values.size(); ++j) {
    const auto b = blending(r_values[j]);
    for (std::size_t i = 0; i < ni; ++i) {
      for (std::size_t k = 0; k < surfaces.size(); ++k) at_t[k] = surfaces[k][i];
      const Point p = multi_surface_point(at_t, b);
      g.x[i + ni * j] = p.x;
      g.y[i + ni * j] = p.y;
    }
  }
  return g;
}

Point two_surface(Point p1, Point p2, double r) { return p1 + r * (p2 - p1); }

Point three_surface(Point p1, Point p2, Point p3, double r) {
  return p1 + (r * (2.0 - r)) * (p2 - p1) + (r * r) * (p3 - p2);
}

Point four_surface(Point p1, Point p2, Point p3, Point p4, double r) {
  return p1 + (r * (6.0 - 9.0 * r + 4.0 * r * r)) * (p2 - p1) + (r * r * (3.0 - 2.0 * r)) * (p3 - p2) +
         (r * r * (4.0 * r - 3.0)) * (p4 - p3);
}

Point hermite_cubic(Point p0, Point p1, Point dp0, Point dp1, double r) {
  return (1.0 - 3.0 * r * r + 2.0 * r * r * r) * p0 + (r * r * (3.0 - 2.0 * r)) * p1 + (r * (1.0 - r) * (1.0 - r)) * dp0 -
         (r * r * (1.0 - r)) * dp1;
}

namespace {

std::vector<Point> unit_normals(std::span<const Point> c, std::span<const Point> other, const char* name) {
  const std::size_t n = c.size();
  std::vector<Point> normals(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point a = c[i == 0 ? 0 : i - 1], b = c[i + 1 == n ? n - 1 : i + 1];
    const Point tangent = b - a;
    const double len = std::hypot(tangent.x, tangent.y);
    SEGWAVE_REQUIRE(len > 0.0, "hermite_orthogonal_grid: " << name << " boundary has repeated points near index " << i);
    Point nrm{-tangent.y / len, tangent.x / len};
    const Point towards = other[i] - c[i];
    if (nrm.x * towards.x + nrm.y * towards.y < 0.0) nrm = -1.0 * nrm;
    normals[i] = nrm;
  }
  return normals;
}

}  // namespace

StructuredPoints hermite_orthogonal_grid(std::span<const Point> inner, std::span<const Point> outer,
                                         std::span<const double> r_values, double m0, double m1) {
  SEGWAVE_REQUIRE(inner.size() == outer.size() && inner.size() >= 2,
                  "hermite_orthogonal_grid: inner has " << inner.size() << " points, outer " << outer.size());
  SEGWAVE_REQUIRE(m0 > 0.0 && m1 > 0.0, "hermite_orthogonal_grid: normal-derivative magnitudes " << m0 << ", " << m1
                                                                                                << " (need > 0)");
  SEGWAVE_REQUIRE(r_values.size() >= 2, "hermite_orthogonal_grid: " << r_values.size() << " r values (need >= 2)");
  const auto n0 = unit_normals(inner, outer, "inner");
  const auto n1 = unit_normals(outer, inner, "outer");  // points from outer towards inner
  StructuredPoints g;
  g.ni = static_cast<int>(inner.size());
  g.nj = static_cast<int>(r_values.size());
  g.x.resize(inner.size() * r_values.size());
  g.y.resize(inner.size() * r_values.size());
  for (std::size_t j = 0; j < r_values.size(); ++j)
    for (std::size_t i = 0; i < inner.size(); ++i) {
      // P_r(1) points from inner to outer, i.e. against the outer normal that faces inwards.
      const Point p = hermite_cubic(inner[i], outer[i], m0 * n0[i], -m1 * n1[i], r_values[j]);
      g.x[i + inner.size() * j] = p.x;
      g.y[i + inner.size() * j] = p.y;
    }
  return g;
}

std::vector<Point> cartesian_polar_surfaces(double t) {
  const double sqrt2 = std::sqrt(2.0);
  const Point line{2.0 * t - 1.0, 0.0};
  const double theta = (2.0 * t + 1.0) * std::numbers::pi / 4.0;
  const Point u{-std::cos(theta), std::sin(theta)};
  return {line - Point{0.0, 2.5}, line - Point{0.0, 2.0}, line - Point{0.0, 1.0}, line,
          sqrt2 * u,              (1.0 + sqrt2) * u,      (1.5 + sqrt2) * u};
}

StructuredPoints cartesian_polar_example(int ni, int nj) {
  SEGWAVE_REQUIRE(ni >= 2 && nj >= 2, "cartesian_polar_example: " << ni << " x " << nj << " points (need >= 2 x 2)");
  std::vector<std::vector<Point>> surfaces(7);
  for (int i = 0; i < ni; ++i) {
    const auto s = cartesian_polar_surfaces(static_cast<double>(i) / (ni - 1));
    for (std::size_t k = 0; k < 7; ++k) surfaces[k].push_back(s[k]);
  }
  std::vector<double> r(static_cast<std::size_t>(nj));
  for (int j = 0; j < nj; ++j) r[static_cast<std::size_t>(j)] = 1.0 + 5.0 * j / (nj - 1);
  return multi_surface_grid(surfaces, r, [](double rr) { return local_linear_blending(7, rr); });
}

}  // namespace segwave::grid
