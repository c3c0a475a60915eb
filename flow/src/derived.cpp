// Velocities, surface pressure, forces and circulation from a potential solution.
#include "segwave/flow/derived.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "segwave/core/differences.hpp"
#include "segwave/core/error.hpp"

namespace segwave::flow {

using grid::Coordinates;
using grid::Linking;
using grid::Side;

double local_value(const LaplaceSolver& solver, const Potential& potential, const grid::LocalPoint& p) {
  const Linking& L = solver.linking();
  const auto& jumps = potential.jumps;
  const int s = p.segment, i = p.i, j = p.j;
  double v = potential.phi[L.global(s, i, j)];
  for (std::size_t c = 0; c < solver.cuts().size() && c < jumps.size(); ++c) {
    const grid::SideRef& cut = solver.cuts()[c];
    if (cut.segment != s || jumps[c].empty()) continue;
    const grid::SidePosition at = grid::side_position(L.il(s), L.jl(s), cut.side, i, j);
    if (at.depth <= 1) {
      v += jumps[c][at.k];
      break;  // a local point is shifted once (chained cuts share end points, with equal jumps)
    }
  }
  return v;
}

PointField point_gradient(const LaplaceSolver& solver, const Coordinates& xy, const Potential& potential) {
  const Linking& L = solver.linking();
  const std::vector<double>& phi = potential.phi;
  const int np = L.n_points();
  PointField out;
  out.x.assign(static_cast<std::size_t>(np), 0.0);
  out.y.assign(static_cast<std::size_t>(np), 0.0);
  for (int g = 0; g < np; ++g) {
    if (L.kind(g) == grid::PointKind::Irregular) {
      // Least-squares plane through the point and its edge neighbours.
      double a11 = 0, a12 = 0, a22 = 0, r1 = 0, r2 = 0;
      for (int n : L.irregular_neighbours(g)) {
        const double dx = xy.x[n] - xy.x[g], dy = xy.y[n] - xy.y[g], df = phi[n] - phi[g];
        a11 += dx * dx, a12 += dx * dy, a22 += dy * dy, r1 += dx * df, r2 += dy * df;
      }
      const double det = a11 * a22 - a12 * a12;
      out.x[g] = (a22 * r1 - a12 * r2) / det;
      out.y[g] = (-a12 * r1 + a11 * r2) / det;
      continue;
    }
    const grid::LocalPoint p = L.kind(g) == grid::PointKind::Interior ? L.host(g) : L.copies(g).front();
    const int s = p.segment, il = L.il(s), jl = L.jl(s);
    enum class Along { Xi, Eta };
    auto derivative = [&](Along along, auto value) {
      const bool along_i = along == Along::Xi;
      const int n = along_i ? il : jl, m = along_i ? p.i : p.j;
      auto at = [&](int k) { return along_i ? value(k, p.j) : value(p.i, k); };
      if (m > 0 && m < n - 1) return 0.5 * (at(m + 1) - at(m - 1));
      if (m == 0) return 0.5 * (-3 * at(0) + 4 * at(1) - at(2));
      return 0.5 * (3 * at(m) - 4 * at(m - 1) + at(m - 2));
    };
    auto fx = [&](int i, int j) { return xy.x[L.global(s, i, j)]; };
    auto fy = [&](int i, int j) { return xy.y[L.global(s, i, j)]; };
    auto fp = [&](int i, int j) { return local_value(solver, potential, {s, i, j}); };
    const double xi_x = derivative(Along::Xi, fx), xi_y = derivative(Along::Xi, fy), xi_p = derivative(Along::Xi, fp);
    const double et_x = derivative(Along::Eta, fx), et_y = derivative(Along::Eta, fy), et_p = derivative(Along::Eta, fp);
    const double det = xi_x * et_y - et_x * xi_y;
    out.x[g] = (et_y * xi_p - xi_y * et_p) / det;
    out.y[g] = (-et_x * xi_p + xi_x * et_p) / det;
  }
  return out;
}

namespace {

// The chord of the line x = x0 through a quadrilateral cell (corners in order, straight
// edges): its lowest and highest y; false if the line misses the cell or only touches it.
bool cell_chord(const std::array<double, 4>& cx, const std::array<double, 4>& cy, double x0, double& lo, double& hi) {
  lo = INFINITY, hi = -INFINITY;
  for (int e = 0; e < 4; ++e) {
    const double xa = cx[e], ya = cy[e], xb = cx[(e + 1) % 4], yb = cy[(e + 1) % 4];
    if (x0 < std::min(xa, xb) || x0 > std::max(xa, xb)) continue;
    if (xa == xb) {
      lo = std::min({lo, ya, yb}), hi = std::max({hi, ya, yb});
      continue;
    }
    const double y = ya + (x0 - xa) / (xb - xa) * (yb - ya);
    lo = std::min(lo, y), hi = std::max(hi, y);
  }
  return hi > lo;
}

// (xi, eta) in [0, 1]^2 of the point (x, y) under the cell's bilinear map, by Newton from
// the centre.
std::array<double, 2> bilinear_inverse(const std::array<double, 4>& cx, const std::array<double, 4>& cy, double x,
                                       double y) {
  double a = 0.5, b = 0.5;
  for (int it = 0; it < 50; ++it) {
    const std::array<double, 4> w{(1 - a) * (1 - b), a * (1 - b), a * b, (1 - a) * b};
    const std::array<double, 4> wa{-(1 - b), 1 - b, b, -b}, wb{-(1 - a), -a, a, 1 - a};
    double fx = -x, fy = -y, xa = 0, xb = 0, ya = 0, yb = 0;
    for (int k = 0; k < 4; ++k) {
      fx += w[k] * cx[k], fy += w[k] * cy[k];
      xa += wa[k] * cx[k], xb += wb[k] * cx[k], ya += wa[k] * cy[k], yb += wb[k] * cy[k];
    }
    const double det = xa * yb - xb * ya;
    const double da = (yb * fx - xb * fy) / det, db = (-ya * fx + xa * fy) / det;
    a -= da, b -= db;
    if (std::abs(da) + std::abs(db) < 1e-14) break;
  }
  return {std::clamp(a, 0.0, 1.0), std::clamp(b, 0.0, 1.0)};
}

}  // namespace

std::vector<SectionFlux> section_fluxes(const Linking& L, const Coordinates& xy, const PointField& gradient,
                                        const std::vector<double>& x0, double U, double gravity) {
  struct Chord {
    double lo, hi;
    std::size_t cell;
  };
  const auto& cells = L.cells();
  std::vector<SectionFlux> out;
  static constexpr std::array<double, 4> gauss_t{-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                                 0.8611363115940526};
  static constexpr std::array<double, 4> gauss_w{0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                                 0.3478548451374538};
  for (const double x : x0) {
    std::vector<Chord> chords;
    std::array<double, 4> cx{}, cy{};
    for (std::size_t c = 0; c < cells.size(); ++c) {
      for (int k = 0; k < 4; ++k) cx[k] = xy.x[cells[c].points[k]], cy[k] = xy.y[cells[c].points[k]];
      if (x < *std::min_element(cx.begin(), cx.end()) || x > *std::max_element(cx.begin(), cx.end())) continue;
      double lo = 0, hi = 0;
      if (cell_chord(cx, cy, x, lo, hi)) chords.push_back({lo, hi, c});
    }
    SEGWAVE_REQUIRE(!chords.empty(), "flow: the section x = " << x << " misses the grid");
    std::sort(chords.begin(), chords.end(), [](const Chord& a, const Chord& b) { return a.lo < b.lo; });
    SectionFlux f;
    f.x = x;
    f.bottom = chords.front().lo;
    double covered = f.bottom;
    const double gap = 1e-9 * std::max(1.0, std::abs(f.bottom));
    for (const Chord& ch : chords) {
      if (ch.hi <= covered) continue;
      SEGWAVE_REQUIRE(ch.lo <= covered + gap, "flow: the section x = " << x << " crosses a gap in the grid between y = "
                                                                       << covered << " and " << ch.lo);
      const auto& pts = cells[ch.cell].points;
      for (int k = 0; k < 4; ++k) cx[k] = xy.x[pts[k]], cy[k] = xy.y[pts[k]];
      const double lo = covered, half = 0.5 * (ch.hi - lo), mid = 0.5 * (ch.hi + lo);
      for (int q = 0; q < 4; ++q) {
        const double y = mid + half * gauss_t[q];
        const auto [a, b] = bilinear_inverse(cx, cy, x, y);
        const std::array<double, 4> w{(1 - a) * (1 - b), a * (1 - b), a * b, (1 - a) * b};
        double gx = 0, gy = 0;
        for (int k = 0; k < 4; ++k) gx += w[k] * gradient.x[pts[k]], gy += w[k] * gradient.y[pts[k]];
        const double u = U + gx, v = gy, dy = half * gauss_w[q];
        f.mass += u * dy;
        f.flow_force += (0.5 * U * U + 0.5 * (u * u - v * v) - gravity * y) * dy;
      }
      covered = ch.hi;
    }
    f.top = covered;
    out.push_back(f);
  }
  return out;
}

double momentum_flux_drag(const SectionFlux& a, const SectionFlux& b, double U) {
  return a.flow_force - b.flow_force - U * (a.mass - b.mass);
}

BodyLoop body_loop(const Linking& L, const std::vector<grid::SideRef>& pieces) {
  BodyLoop b;
  SEGWAVE_REQUIRE(!pieces.empty(), "flow: a body needs at least one side");
  for (std::size_t piece = 0; piece < pieces.size() && !b.closed; ++piece) {
    const int segment = pieces[piece].segment;
    const Side side = pieces[piece].side;
    SEGWAVE_REQUIRE(segment >= 0 && segment < L.n_segments(), "flow: body on segment " << segment + 1 << " of "
                                                                                       << L.n_segments());
    const int il = L.il(segment), jl = L.jl(segment);
    const int n = (side == Side::East || side == Side::West) ? jl : il;
    for (int k = 0; k < n; ++k) {
      const grid::LocalPoint p = grid::side_local(segment, il, jl, side, k, 0);
      const int g = L.global(p.segment, p.i, p.j);
      if (piece > 0 && k == 0) {
        // The next piece starts where it overlaps the previous one: drop the overlap.
        const auto it = std::find(b.points.begin() + 1, b.points.end(), g);
        SEGWAVE_REQUIRE(it != b.points.end(), "flow: body side " << piece + 1 << " (" << grid::side_label(pieces[piece])
                                                                 << ") does not continue the previous one");
        const auto keep = static_cast<std::size_t>(it - b.points.begin());
        b.points.resize(keep);
        b.local.resize(keep);
      }
      b.local.push_back(p);
      b.points.push_back(g);
      if (b.points.size() > 1 && g == b.points.front()) {
        b.closed = true;
        break;
      }
    }
  }
  SEGWAVE_REQUIRE(b.points.size() >= 4, "flow: the body on " << grid::side_label(pieces[0]) << " has fewer than 4 points");
  return b;
}

BodySurface body_surface(const LaplaceSolver& solver, const Coordinates& xy, const Potential& potential,
                         const BodyLoop& loop, double U, LoopEnds ends) {
  BodySurface b;
  b.points = loop.points;
  b.closed = loop.closed;
  const int N = static_cast<int>(b.points.size()) - 1;
  for (int k = 0; k <= N; ++k) {
    b.x.push_back(xy.x[b.points[k]]);
    b.y.push_back(xy.y[b.points[k]]);
    b.phi.push_back(local_value(solver, potential, loop.local[k]));
  }
  b.s.assign(static_cast<std::size_t>(N + 1), 0.0);
  for (int k = 1; k <= N; ++k) b.s[k] = b.s[k - 1] + std::hypot(b.x[k] - b.x[k - 1], b.y[k] - b.y[k - 1]);
  double area = 0;
  for (int k = 0; k < N; ++k) area += b.x[k] * b.y[k + 1] - b.x[k + 1] * b.y[k];
  b.orientation = area >= 0 ? 1.0 : -1.0;
  const bool periodic = b.closed && ends == LoopEnds::Smooth;
  const double jump_end = b.phi[N] - b.phi[0];  // the cut's jump at point 0 (0 without a cut)
  auto deriv = [&](const std::vector<double>& f, int k, double f_jump) {
    if (k > 0 && k < N)
      return derivative_middle(b.s[k] - b.s[k - 1], b.s[k + 1] - b.s[k], f[k - 1], f[k], f[k + 1]);
    if (periodic) {  // neighbours across the closing point
      const double h1 = b.s[N] - b.s[N - 1], h2 = b.s[1] - b.s[0];
      return derivative_middle(h1, h2, f[N - 1] - f_jump, f[0], f[1]);
    }
    if (k == 0) return derivative_end(b.s[1] - b.s[0], b.s[2] - b.s[0], f[0], f[1], f[2]);
    return derivative_end(b.s[N - 1] - b.s[N], b.s[N - 2] - b.s[N], f[N], f[N - 1], f[N - 2]);
  };
  for (int k = 0; k <= N; ++k) {
    double tx = deriv(b.x, k, 0.0), ty = deriv(b.y, k, 0.0);
    const double t = std::hypot(tx, ty);
    tx /= t, ty /= t;
    b.tx.push_back(tx);
    b.ty.push_back(ty);
    const double v = U * tx + deriv(b.phi, k, jump_end);
    b.vt.push_back(v);
    b.cp.push_back(U != 0.0 ? 1.0 - v * v / (U * U) : 0.0);
  }
  return b;
}

Forces pressure_forces(const BodySurface& b, double chord) {
  Forces f;
  const int N = static_cast<int>(b.points.size()) - 1;
  for (int k = 0; k < N; ++k) {
    const double dx = b.x[k + 1] - b.x[k], dy = b.y[k + 1] - b.y[k];
    // Normal out of the body: to the right of the direction for a counter-clockwise loop.
    const double nx = b.orientation * dy, ny = -b.orientation * dx;  // already scaled by the edge length
    const double cp = 0.5 * (b.cp[k] + b.cp[k + 1]);
    f.cx -= cp * nx / chord;
    f.cy -= cp * ny / chord;
    f.circulation += 0.5 * (b.vt[k] + b.vt[k + 1]) * (b.s[k + 1] - b.s[k]);
  }
  f.circulation *= b.orientation;
  return f;
}

}  // namespace segwave::flow
