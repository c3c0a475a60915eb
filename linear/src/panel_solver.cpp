#include "segwave/linear/panel_solver.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "segwave/core/error.hpp"
#include "segwave/grid/curve.hpp"

namespace segwave::linear {
namespace {

constexpr double pi = std::numbers::pi;

Complex to_complex(grid::Point p) { return {p.x, p.y}; }

struct Panels {
  std::vector<Complex> a, b, mid, tangent;  // tangent: unit, counter-clockwise
  std::vector<double> length;
  int size() const { return static_cast<int>(a.size()); }
};

Panels make_panels(const Body& body, const Stream& stream) {
  const int n = static_cast<int>(body.nodes.size());
  SEGWAVE_REQUIRE(n >= 8, "linear panel body: " << n << " nodes (need >= 8)");
  SEGWAVE_REQUIRE(body.chord > 0.0, "linear panel body: chord " << body.chord << " (need > 0)");
  Panels p;
  double area2 = 0.0;
  for (int j = 0; j < n; ++j) {
    const Complex a = to_complex(body.nodes[j]), b = to_complex(body.nodes[(j + 1) % n]);
    const double len = std::abs(b - a);
    SEGWAVE_REQUIRE(len > 0.0 && std::isfinite(len), "linear panel body: panel " << j << " from (" << a.real() << ", "
                                                                                << a.imag() << ") has length " << len);
    SEGWAVE_REQUIRE(stream.surface == SurfaceModel::Unbounded || a.imag() < 0.0,
                    "linear panel body: node " << j << " at y = " << a.imag() << " is not below the still surface");
    area2 += a.real() * b.imag() - b.real() * a.imag();
    p.a.push_back(a), p.b.push_back(b), p.mid.push_back(0.5 * (a + b));
    p.tangent.push_back((b - a) / len), p.length.push_back(len);
  }
  SEGWAVE_REQUIRE(area2 > 0.0, "linear panel body: the nodes run clockwise (signed area " << 0.5 * area2
                                                                                         << "); give them counter-clockwise");
  return p;
}

void check_stream(const Stream& s) {
  SEGWAVE_REQUIRE(s.speed > 0.0 && std::isfinite(s.speed), "linear stream: speed " << s.speed << " (need > 0)");
  SEGWAVE_REQUIRE(s.gravity > 0.0 && std::isfinite(s.gravity), "linear stream: gravity " << s.gravity << " (need > 0)");
}

Surface surface_of(const Stream& s) { return {s.surface, s.k0()}; }

// Velocity component of u - i v along the unit direction d: Re((u + i v) conj d) = Re(f d).
double along(Complex f, Complex d) { return (f * d).real(); }

}  // namespace

Body naca_body(const std::string& digits, double chord, double alpha_deg, double depth, int panels) {
  SEGWAVE_REQUIRE(panels >= 8 && panels % 2 == 0, "NACA " << digits << ": " << panels << " panels (need an even number >= 8)");
  SEGWAVE_REQUIRE(chord > 0.0, "NACA " << digits << ": chord " << chord << " (need > 0)");
  const double a = alpha_deg * pi / 180.0;
  // Mid-chord at (0, -depth): the leading edge half a chord ahead along the (nose-up) chord line.
  const grid::Point le{-0.5 * chord * std::cos(a), -depth + 0.5 * chord * std::sin(a)};
  const grid::Curve curve = grid::make_naca(digits, grid::TrailingEdge::Sharp, {chord, alpha_deg, le});
  Body body;
  body.lifting = true;
  body.chord = chord;
  for (int k = 0; k < panels; ++k) body.nodes.push_back(curve.point_at_parameter(static_cast<double>(k) / panels));
  return body;
}

Body circle_body(double radius, double depth, int panels) {
  SEGWAVE_REQUIRE(panels >= 8, "circle: " << panels << " panels (need >= 8)");
  SEGWAVE_REQUIRE(radius > 0.0, "circle: radius " << radius << " (need > 0)");
  Body body;
  body.chord = 2.0 * radius;
  for (int k = 0; k < panels; ++k) {
    const double t = -0.5 * pi + 2.0 * pi * k / panels;
    body.nodes.push_back({radius * std::cos(t), -depth + radius * std::sin(t)});
  }
  return body;
}

LinearSolution solve_linear(const Body& body, const Stream& stream, PanelMethod method) {
  check_stream(stream);
  const Panels p = make_panels(body, stream);
  const Surface surface = surface_of(stream);
  const double U = stream.speed;
  const int n = p.size();
  const bool vortex_nodes = method == PanelMethod::LinearVortex;
  // Unknowns: LinearVortex gamma at the nodes (lifting: 0..n, the trailing edge twice;
  // otherwise 0..n-1, closed); SourceVortex sigma_0..sigma_{n-1} (+ one gamma if lifting).
  const int m = vortex_nodes ? (body.lifting ? n + 1 : n) : n + (body.lifting ? 1 : 0);
  auto node_b = [&](int j) { return (j + 1 == n && !body.lifting) ? 0 : j + 1; };  // unknown at a panel's end
  Eigen::MatrixXd normal(n, m), tangential(n, m);  // velocity components at the midpoints per unknown
  normal.setZero(), tangential.setZero();
  for (int i = 0; i < n; ++i) {
    const Complex nrm = -Complex(0.0, 1.0) * p.tangent[i];  // outward (right of the ccw tangent)
    for (int j = 0; j < n; ++j) {
      const PanelVelocity v = panel_velocity(surface, p.a[j], p.b[j], p.mid[i], i == j);
      if (vortex_nodes) {
        normal(i, j) += along(v.vortex_a, nrm), normal(i, node_b(j)) += along(v.vortex_b, nrm);
        tangential(i, j) += along(v.vortex_a, p.tangent[i]);
        tangential(i, node_b(j)) += along(v.vortex_b, p.tangent[i]);
      } else {
        normal(i, j) = along(v.source, nrm), tangential(i, j) = along(v.source, p.tangent[i]);
        if (body.lifting) {
          normal(i, n) += along(v.vortex_a + v.vortex_b, nrm);
          tangential(i, n) += along(v.vortex_a + v.vortex_b, p.tangent[i]);
        }
      }
    }
  }
  // Rows: no normal flow at the midpoints, then the Kutta condition (lifting) or zero
  // circulation. LinearVortex on a closed body: the normal-flow rows alone leave the
  // circulation free (they are singular, with a consistent right-hand side), so the system
  // is bordered: N g + c lambda = r, c^T g = 0 with c the circulation weights; lambda is the
  // discrete inconsistency and comes out at rounding level.
  const bool bordered = vortex_nodes && !body.lifting;
  const int size = m + (bordered ? 1 : 0);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(size, size);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(size);
  A.block(0, 0, n, m) = normal;
  for (int i = 0; i < n; ++i) rhs(i) = -U * (-Complex(0.0, 1.0) * p.tangent[i]).real();
  if (bordered) {
    for (int j = 0; j < n; ++j) {
      const double w = 0.5 * p.length[j];
      A(n, j) += w, A(n, node_b(j)) += w;
      A(j, n) += w, A(node_b(j), n) += w;
    }
  } else if (body.lifting) {
    if (vortex_nodes) {
      A(n, 0) = 1.0, A(n, n) = 1.0;  // gamma_upper + gamma_lower = 0: equal speeds
    } else {
      // Equal speeds on the two trailing-edge panels (their tangents are opposed).
      A.row(n) = tangential.row(0) + tangential.row(n - 1);
      rhs(n) = -U * (p.tangent[0].real() + p.tangent[n - 1].real());
    }
  }
  const Eigen::VectorXd x = A.partialPivLu().solve(rhs);
  const double inconsistency = bordered ? std::abs(x(n)) * p.length[0] : 0.0;
  if (!x.allFinite() || !(inconsistency <= 1e-8 * U))
    throw NumericalError("linear panels: the panel equations have no accurate solution (" + std::to_string(n) +
                         " panels, inconsistency " + std::to_string(inconsistency) + ")");

  LinearSolution s;
  s.body = body, s.stream = stream, s.method = method;
  const Eigen::VectorXd vt = tangential * x.head(m);
  double arc = 0.0;
  for (int i = 0; i < n; ++i) {
    s.surface.midpoints.push_back({p.mid[i].real(), p.mid[i].imag()});
    s.surface.arclength.push_back(arc + 0.5 * p.length[i]);
    arc += p.length[i];
    // LinearVortex: the density is the surface speed (interior at rest); SourceVortex: the
    // induced velocity plus the stream.
    const double speed_t = vortex_nodes ? 0.5 * (x(i) + x(node_b(i))) : U * p.tangent[i].real() + vt(i);
    s.surface.tangential_velocity.push_back(speed_t);
    s.surface.cp.push_back(1.0 - speed_t * speed_t / (U * U));
  }
  if (vortex_nodes) {
    s.vortex.assign(x.data(), x.data() + m);  // drops lambda
    if (!body.lifting) s.vortex.push_back(x(0));  // node n is node 0: n + 1 values either way
    for (int j = 0; j < n; ++j) s.circulation += 0.5 * (s.vortex[j] + s.vortex[j + 1]) * p.length[j];
  } else {
    s.source.assign(x.data(), x.data() + n);
    s.uniform_vortex = body.lifting ? x(n) : 0.0;
    s.circulation = s.uniform_vortex * arc;
  }
  for (int i = 0; i < n; ++i) {
    const double pressure = 0.5 * U * U * s.surface.cp[i];  // p / rho
    const Complex nrm = -Complex(0.0, 1.0) * p.tangent[i];
    s.force_x -= pressure * nrm.real() * p.length[i];
    s.force_y -= pressure * nrm.imag() * p.length[i];
  }
  const double q = 0.5 * U * U * body.chord;
  s.lift_coefficient = s.force_y / q;
  s.drag_coefficient = s.force_x / q;
  s.circulation_lift_coefficient = -2.0 * s.circulation / (U * body.chord);
  if (stream.surface == SurfaceModel::Kelvin) {
    for (int j = 0; j < n; ++j) {
      const double sigma = vortex_nodes ? 0.0 : s.source[j];
      const double ga = vortex_nodes ? s.vortex[j] : s.uniform_vortex;
      const double gb = vortex_nodes ? s.vortex[j + 1] : s.uniform_vortex;
      s.kochin += panel_kochin(surface.k0, p.a[j], p.b[j], sigma, ga, gb);
    }
    s.amplitude = 2.0 * std::abs(s.kochin) / U;
    s.wavelength = 2.0 * pi / surface.k0;
    s.wave_resistance = stream.gravity * s.amplitude * s.amplitude / 4.0;
  }
  return s;
}

Complex perturbation_velocity(const LinearSolution& s, Complex z) {
  const Surface surface = surface_of(s.stream);
  const int n = static_cast<int>(s.body.nodes.size());
  const bool vortex_nodes = s.method == PanelMethod::LinearVortex;
  Complex f = 0.0;
  for (int j = 0; j < n; ++j) {
    const Complex a = to_complex(s.body.nodes[j]), b = to_complex(s.body.nodes[(j + 1) % n]);
    const PanelVelocity v = panel_velocity(surface, a, b, z, false);
    if (vortex_nodes) {
      f += s.vortex[j] * v.vortex_a + s.vortex[j + 1] * v.vortex_b;
    } else {
      f += s.source[j] * v.source + s.uniform_vortex * (v.vortex_a + v.vortex_b);
    }
  }
  return f;
}

std::vector<double> surface_elevation(const LinearSolution& s, std::span<const double> x) {
  SEGWAVE_REQUIRE(s.stream.surface != SurfaceModel::Unbounded, "surface_elevation: an unbounded stream has no surface");
  std::vector<double> eta;
  eta.reserve(x.size());
  for (const double xi : x) eta.push_back(-s.stream.speed / s.stream.gravity * perturbation_velocity(s, {xi, 0.0}).real());
  return eta;
}

double train_elevation(const LinearSolution& s, double x) {
  if (s.stream.surface != SurfaceModel::Kelvin) return 0.0;
  return 2.0 / s.stream.speed * (s.kochin * std::exp(Complex(0.0, -s.stream.k0() * x))).real();
}

}  // namespace segwave::linear
