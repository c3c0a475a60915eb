// O-grid about a closed body (single self-matched segment).
#include "segwave/flow/ogrid.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "segwave/core/error.hpp"

namespace segwave::flow {

using grid::Point;
using grid::Side;

namespace {

grid::GridSpec o_grid_spec(const std::vector<Point>& body, const std::vector<Point>& far, int n_radial) {
  grid::GridSpec spec;
  grid::SegmentSpec seg;
  seg.number = 1;
  seg.il = static_cast<int>(body.size()) + 2;  // two-line overlap of the East-West self-match
  seg.jl = n_radial;
  auto ring = [&](const std::vector<Point>& p) {
    std::vector<Point> out(p);
    out.push_back(p[0]);
    out.push_back(p[1]);
    return out;
  };
  seg.side(Side::South) = {1, 0, 0, 0, 0, ring(body)};
  seg.side(Side::North) = {1, 0, 0, 0, 0, ring(far)};
  seg.side(Side::East) = {0, 1, static_cast<int>(Side::West), 0, 0, {}};
  seg.side(Side::West) = {0, 1, static_cast<int>(Side::East), 0, 0, {}};
  spec.segments.push_back(seg);
  spec.source = "O-grid";
  return spec;
}

}  // namespace

OGrid make_o_grid(const std::vector<Point>& body, Point centre, double radius, int n_radial, bool generate,
                  double generated_ratio) {
  const int n = static_cast<int>(body.size());
  SEGWAVE_REQUIRE(n >= 8 && n_radial >= 3, "O-grid: need >= 8 body points and >= 3 radial points (got " << n << ", "
                                                                                                       << n_radial << ")");
  double area = 0, perimeter = 0;
  for (int k = 0; k < n; ++k) {
    const Point a = body[k], b = body[(k + 1) % n];
    area += a.x * b.y - b.x * a.y;
    perimeter += std::hypot(b.x - a.x, b.y - a.y);
  }
  const double sense = area >= 0 ? 1.0 : -1.0;
  const double th0 = std::atan2(body[0].y - centre.y, body[0].x - centre.x);
  auto circle = [&](double r) {
    std::vector<Point> c(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      const double th = th0 + sense * 2 * std::numbers::pi * k / n;
      c[k] = {centre.x + r * std::cos(th), centre.y + r * std::sin(th)};
    }
    return c;
  };
  const std::vector<Point> far = circle(radius);
  OGrid og;
  og.spec = o_grid_spec(body, far, n_radial);
  og.linking = grid::Linking::build(og.spec);
  const grid::Linking& L = og.linking;
  og.xy = grid::initial_coordinates(og.spec, L);
  // Split: generated inner annulus up to r_in = generated_ratio * r_body, then log-polar
  // rings (the conformal continuation) with the same geometric growth.
  const double r_body = perimeter / (2 * std::numbers::pi);
  const double r_in = std::min(radius, generated_ratio * r_body);
  int m_in = n_radial - 1;
  if (r_in < radius) {
    const double f = std::log(r_in / r_body) / std::log(radius / r_body);
    m_in = std::clamp(static_cast<int>(std::lround(f * (n_radial - 1))), 2, n_radial - 2);
  }
  const std::vector<Point> inner_far = circle(r_in);
  const grid::GridSpec inner_spec = o_grid_spec(body, inner_far, m_in + 1);
  const grid::Linking inner = grid::Linking::build(inner_spec);
  grid::Coordinates ixy = grid::initial_coordinates(inner_spec, inner);
  // Initial guess of the inner part: geometrically stretched straight lines.
  double q = std::pow(r_in / r_body, 1.0 / m_in);
  q = std::max(q, 1.0 + 1e-6);
  const double total = (std::pow(q, m_in) - 1) / (q - 1);
  for (int j = 1; j < m_in; ++j) {
    const double t = (std::pow(q, j) - 1) / (q - 1) / total;
    for (int i = 0; i < n; ++i) {
      const int g = inner.global(0, i, j);
      if (inner.kind(g) != grid::PointKind::Interior) continue;
      ixy.x[g] = (1 - t) * body[i].x + t * inner_far[i].x;
      ixy.y[g] = (1 - t) * body[i].y + t * inner_far[i].y;
    }
  }
  if (generate) {
    grid::EllipticGenerator gen(inner);
    grid::GenerationOptions go;
    go.tolerance = 1e-10 * r_in;
    go.max_iterations = 400;
    og.generation = gen.generate(grid::laplace_control(inner), ixy, go);
    SEGWAVE_REQUIRE(og.generation.converged, "O-grid: the elliptic generator did not converge in "
                                                 << og.generation.iterations << " iterations");
  }
  for (int j = 1; j < n_radial - 1; ++j)
    for (int i = 0; i < n; ++i) {
      const int g = L.global(0, i, j);
      if (L.kind(g) != grid::PointKind::Interior) continue;
      if (j <= m_in) {
        const int gi = inner.global(0, i, j);
        og.xy.x[g] = ixy.x[gi], og.xy.y[g] = ixy.y[gi];
      } else {
        const double r = r_in * std::pow(radius / r_in, static_cast<double>(j - m_in) / (n_radial - 1 - m_in));
        const double th = th0 + sense * 2 * std::numbers::pi * i / n;
        og.xy.x[g] = centre.x + r * std::cos(th), og.xy.y[g] = centre.y + r * std::sin(th);
      }
    }
  og.generated_rings = m_in + 1;
  return og;
}

double conformal_chord(const grid::ConformalSection& sec) {
  const std::complex<double> te = sec.map(std::complex<double>(sec.c, 0.0));
  auto dist = [&](double u) { return std::abs(sec.map(sec.circle_point(u)) - te); };
  const int m = 20000;
  int best = 1;
  for (int k = 1; k < m; ++k)
    if (dist(static_cast<double>(k) / m) > dist(static_cast<double>(best) / m)) best = k;
  double lo = (best - 1.0) / m, hi = (best + 1.0) / m;
  for (int it = 0; it < 100; ++it) {
    const double m1 = lo + (hi - lo) * 0.381966, m2 = hi - (hi - lo) * 0.381966;
    if (dist(m1) < dist(m2))
      lo = m1;
    else
      hi = m2;
  }
  return dist(0.5 * (lo + hi));
}

}  // namespace segwave::flow
