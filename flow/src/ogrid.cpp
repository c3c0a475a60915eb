// O-grid about a closed body (single self-matched segment).
#include "segwave/flow/ogrid.hpp"

#include <cmath>
#include <numbers>

#include "segwave/grid/error.hpp"

namespace segwave::flow {

using grid::Point;
using grid::Side;

OGrid make_o_grid(const std::vector<Point>& body, Point centre, double radius, int n_radial, bool generate) {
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
  std::vector<Point> far(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double th = th0 + sense * 2 * std::numbers::pi * k / n;
    far[k] = {centre.x + radius * std::cos(th), centre.y + radius * std::sin(th)};
  }
  OGrid og;
  grid::SegmentSpec seg;
  seg.number = 1;
  seg.il = n + 2;  // two-line overlap of the East-West self-match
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
  og.spec.segments.push_back(seg);
  og.spec.source = "O-grid";
  og.linking = grid::Linking::build(og.spec);
  const grid::Linking& L = og.linking;
  og.xy = grid::initial_coordinates(og.spec, L);
  // Initial guess: geometric stretching, first step ~ the mean body spacing.
  const double r_body = perimeter / (2 * std::numbers::pi);
  double q = std::pow(radius / r_body, 1.0 / (n_radial - 1));
  q = std::max(q, 1.0 + 1e-6);
  const double total = (std::pow(q, n_radial - 1) - 1) / (q - 1);
  for (int j = 1; j < n_radial - 1; ++j) {
    const double t = (std::pow(q, j) - 1) / (q - 1) / total;
    for (int i = 0; i < n; ++i) {
      const int g = L.global(0, i, j);
      if (L.kind(g) != grid::PointKind::Interior) continue;
      og.xy.x[g] = (1 - t) * body[i].x + t * far[i].x;
      og.xy.y[g] = (1 - t) * body[i].y + t * far[i].y;
    }
  }
  if (generate) {
    grid::EllipticGenerator gen(L);
    grid::GenerationOptions go;
    go.tolerance = 1e-10 * radius;
    go.max_iterations = 400;
    og.generation = gen.generate(grid::laplace_control(L), og.xy, go);
    SEGWAVE_REQUIRE(og.generation.converged, "O-grid: the elliptic generator did not converge in "
                                                 << og.generation.iterations << " iterations");
  }
  return og;
}

}  // namespace segwave::flow
