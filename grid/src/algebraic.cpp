#include "segwave/grid/algebraic.hpp"

#include <algorithm>
#include <cmath>

#include "segwave/grid/error.hpp"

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
