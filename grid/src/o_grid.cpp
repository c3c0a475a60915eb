// O-grid about a closed body (single self-matched segment) with held near-body layers.
#include "segwave/grid/o_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "segwave/core/error.hpp"
#include "segwave/grid/distribution.hpp"
#include "segwave/grid/layers.hpp"

namespace segwave::grid {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

GridSpec o_grid_spec(const std::vector<Point>& body, const std::vector<Point>& far, int n_radial) {
  GridSpec spec;
  SegmentSpec seg;
  seg.number = 1;
  seg.il = static_cast<int>(body.size()) + 2;  // two-line overlap of the East-West self-match
  seg.jl = n_radial;
  auto ring = [](const std::vector<Point>& p) {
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
  std::vector<std::string> problems;
  if (n < 8) problems.push_back("need >= 8 body points (got " + std::to_string(n) + ")");
  if (n_radial < 5) problems.push_back("need >= 5 radial points (got " + std::to_string(n_radial) + ")");
  if (!problems.empty()) throw InputError("O-grid", std::move(problems));
  double area = 0, perimeter = 0, reach = 0;
  std::vector<double> arclength(static_cast<std::size_t>(n), 0.0);
  for (int k = 0; k < n; ++k) {
    const Point a = body[k], b = body[(k + 1) % n];
    area += a.x * b.y - b.x * a.y;
    perimeter += std::hypot(b.x - a.x, b.y - a.y);
    if (k + 1 < n) arclength[k + 1] = perimeter;
    reach = std::max(reach, std::hypot(a.x - centre.x, a.y - centre.y));
  }
  const double sense = area >= 0 ? 1.0 : -1.0;
  const double r_body = perimeter / two_pi;
  const double r_in = std::min(radius, generated_ratio * r_body);
  // The layers and a few elliptic rows must fit inside the generated annulus's circle.
  if (!(radius > 1.2 * reach))
    problems.push_back("far-field radius " + std::to_string(radius) + " does not clear the body: its farthest point is " +
                       std::to_string(reach) + " from the centre (need a radius > " + std::to_string(1.2 * reach) + ")");
  else if (!(r_in >= 1.15 * reach))
    problems.push_back("generated_ratio = " + std::to_string(generated_ratio) + " puts the generated annulus's circle (radius " +
                       std::to_string(r_in) + ") too close to the body, whose farthest point is " + std::to_string(reach) +
                       " from the centre: need generated_ratio >= " + std::to_string(1.15 * reach / r_body));
  if (!problems.empty()) throw InputError("O-grid", std::move(problems));

  const double th0 = std::atan2(body[0].y - centre.y, body[0].x - centre.x);
  auto circle = [&](double r) {
    std::vector<Point> c(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      const double th = th0 + sense * two_pi * k / n;
      c[k] = {centre.x + r * std::cos(th), centre.y + r * std::sin(th)};
    }
    return c;
  };
  OGrid og;
  GeneratedGrid& G = og.grid;
  G.spec = o_grid_spec(body, circle(radius), n_radial);
  G.linking = Linking::build(G.spec);
  const Linking& L = G.linking;
  G.xy = initial_coordinates(G.spec, L);
  int m_in = n_radial - 1;
  if (r_in < radius) {
    const double f = std::log(r_in / r_body) / std::log(radius / r_body);
    m_in = std::clamp(static_cast<int>(std::lround(f * (n_radial - 1))), 4, n_radial - 2);
  }
  // Near-body layers: the log-polar growth of the whole grid sets the largest first height;
  // where the body points are closer, the first height is their spacing (square cells).
  const double q = std::pow(radius / r_body, 1.0 / (n_radial - 1));
  const double h_far = r_body * (q - 1.0);
  const double thickness = std::min(0.5 * r_body, 0.4 * (r_in - reach));
  int n_layers = static_cast<int>(std::ceil(std::log(1.0 + thickness * (q - 1.0) / h_far) / std::log(q)));
  n_layers = std::clamp(n_layers, 2, m_in - 2);
  std::vector<std::vector<double>> heights(static_cast<std::size_t>(n_layers) + 1, std::vector<double>(body.size()));
  for (int i = 0; i < n; ++i) {
    const double ds = 0.5 * (std::hypot(body[(i + 1) % n].x - body[i].x, body[(i + 1) % n].y - body[i].y) +
                             std::hypot(body[i].x - body[(i + n - 1) % n].x, body[i].y - body[(i + n - 1) % n].y));
    const double first = std::min({h_far, ds, 0.5 * thickness / n_layers});
    const double ratio = geometric_ratio_for_first(n_layers + 1, first / thickness);
    double d = 0.0, step = first;
    for (int j = 0; j <= n_layers; ++j) {
      heights[j][i] = j == n_layers ? thickness : d;
      d += step;
      step *= ratio;
    }
  }
  const NormalField field(body);
  const auto rows = march_layers(field, body, arclength, heights, 1.0);

  // The elliptic annulus: from the layers' top row (fixed: the layers are its Dirichlet data)
  // to the circle r_in.
  const int m_gen = m_in - n_layers;
  const GridSpec inner_spec = o_grid_spec(rows[n_layers], circle(r_in), m_gen + 1);
  const Linking inner = Linking::build(inner_spec);
  Coordinates ixy;
  set_fixed_points(inner_spec, inner, ixy);
  std::vector<char> known(static_cast<std::size_t>(inner.n_points()), 0);
  for (int g = 0; g < inner.n_points(); ++g) known[g] = inner.kind(g) == PointKind::Fixed;
  barycentric_fill(inner, known, ixy);
  if (generate) {
    EllipticGenerator gen(inner);
    GenerationOptions go;
    go.tolerance = 1e-10 * r_in;
    go.max_iterations = 400;
    G.generation = gen.generate(laplace_control(inner), ixy, go);
    if (!G.generation.converged) {
      std::ostringstream m;
      m << "O-grid: the elliptic generator did not converge outside the near-body layers in "
        << G.generation.iterations << " iterations (last change "
        << (G.generation.history.empty() ? 0.0 : G.generation.history.back().max_change) << ")";
      throw NumericalError(m.str());
    }
  }
  for (int j = 1; j < n_radial - 1; ++j)
    for (int i = 0; i < n; ++i) {
      const int g = L.global(0, i, j);
      if (L.kind(g) != PointKind::Interior) continue;
      if (j <= n_layers) {
        G.xy.x[g] = rows[j][i].x, G.xy.y[g] = rows[j][i].y;
      } else if (j <= m_in) {
        const int gi = inner.global(0, i, j - n_layers);
        G.xy.x[g] = ixy.x[gi], G.xy.y[g] = ixy.y[gi];
      } else {
        const double r = r_in * std::pow(radius / r_in, static_cast<double>(j - m_in) / (n_radial - 1 - m_in));
        const double th = th0 + sense * two_pi * i / n;
        G.xy.x[g] = centre.x + r * std::cos(th), G.xy.y[g] = centre.y + r * std::sin(th);
      }
    }
  // The control that makes the whole grid (layers, generated annulus, log-polar rings) a
  // fixed point of the generator.
  G.control = laplace_control(L);
  std::vector<int> all;
  for (int g = 0; g < L.n_points(); ++g)
    if (L.kind(g) == PointKind::Interior) all.push_back(g);
  reproducing_control(L, G.xy, all, G.control);
  og.layer_rings = n_layers + 1;
  og.generated_rings = m_in + 1;
  return og;
}

}  // namespace segwave::grid
