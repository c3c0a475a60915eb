#include "segwave/grid/algebraic3d.hpp"

#include <cmath>
#include <iomanip>

#include "segwave/core/atomic_file.hpp"
#include "segwave/core/error.hpp"

namespace segwave::grid {
namespace {

// E(k, s) = (e^{k s} - 1)/(e^k - 1) and its inverse s = ln(1 + (e^k - 1) E) / k.
double stretch(double k, double s) { return std::abs(k) < 1e-300 ? s : std::expm1(k * s) / std::expm1(k); }
double unstretch(double k, double e) { return std::abs(k) < 1e-300 ? e : std::log1p(std::expm1(k) * e) / k; }

}  // namespace

Point3 FrustumMapping::map(double xi, double r, double zeta) const {
  const double x = x_l * stretch(k1, xi);
  return {x, x * (std::tan(theta1) + y_l * stretch(k2, r)), x * (std::tan(theta2) + z_l * stretch(k3, zeta))};
}

Point3 FrustumMapping::inverse(Point3 p) const {
  SEGWAVE_REQUIRE(p.x > 0.0, "frustum mapping: x = " << p.x << " (the inverse needs x > 0)");
  return {unstretch(k1, p.x / x_l), unstretch(k2, (p.y / p.x - std::tan(theta1)) / y_l),
          unstretch(k3, (p.z / p.x - std::tan(theta2)) / z_l)};
}

StructuredPoints3D frustum_grid(const FrustumMapping& m, int ni, int nj, int nk) {
  SEGWAVE_REQUIRE(ni >= 2 && nj >= 2 && nk >= 2, "frustum grid: " << ni << " x " << nj << " x " << nk << " (need >= 2 each)");
  SEGWAVE_REQUIRE(m.xi0 > 0.0 && m.xi0 < 1.0, "frustum grid: xi0 = " << m.xi0 << " (need 0 < xi0 < 1)");
  SEGWAVE_REQUIRE(m.x_l > 0.0 && m.y_l > 0.0 && m.z_l > 0.0,
                  "frustum grid: X_L, Y_L, Z_L = " << m.x_l << ", " << m.y_l << ", " << m.z_l << " (need > 0)");
  StructuredPoints3D g;
  g.ni = ni, g.nj = nj, g.nk = nk;
  const std::size_t n = static_cast<std::size_t>(ni) * static_cast<std::size_t>(nj) * static_cast<std::size_t>(nk);
  g.x.resize(n), g.y.resize(n), g.z.resize(n);
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) {
        const double xi = m.xi0 + (1.0 - m.xi0) * i / (ni - 1);
        const Point3 p = m.map(xi, static_cast<double>(j) / (nj - 1), static_cast<double>(k) / (nk - 1));
        const std::size_t q = g.index(i, j, k);
        g.x[q] = p.x, g.y[q] = p.y, g.z[q] = p.z;
      }
  return g;
}

StructuredPoints3D rotate_about_axis(const StructuredPoints& plane, int n_phi, double phi_max) {
  SEGWAVE_REQUIRE(n_phi >= 2, "rotate_about_axis: n_phi = " << n_phi << " (need >= 2)");
  SEGWAVE_REQUIRE(phi_max > 0.0, "rotate_about_axis: phi_max = " << phi_max << " (need > 0)");
  for (std::size_t q = 0; q < plane.y.size(); ++q)
    SEGWAVE_REQUIRE(plane.y[q] >= 0.0, "rotate_about_axis: point " << q << " has y = " << plane.y[q]
                                                                   << " < 0 (below the axis)");
  StructuredPoints3D g;
  g.ni = plane.ni, g.nj = plane.nj, g.nk = n_phi;
  const std::size_t n2 = plane.x.size();
  g.x.resize(n2 * static_cast<std::size_t>(n_phi));
  g.y.resize(g.x.size());
  g.z.resize(g.x.size());
  for (int k = 0; k < n_phi; ++k) {
    const double phi = phi_max * k / (n_phi - 1);
    const double c = std::cos(phi), s = std::sin(phi);
    for (std::size_t q = 0; q < n2; ++q) {
      const std::size_t p = q + n2 * static_cast<std::size_t>(k);
      g.x[p] = plane.x[q];
      g.y[p] = plane.y[q] * c;
      g.z[p] = plane.y[q] * s;
    }
  }
  return g;
}

void write_plot3d_3d(const std::filesystem::path& file, std::span<const StructuredPoints3D> blocks) {
  AtomicFile f(file);
  std::ostream& out = f.stream();
  out << std::setprecision(15) << blocks.size() << '\n';
  for (const auto& b : blocks) {
    const std::size_t n = static_cast<std::size_t>(b.ni) * static_cast<std::size_t>(b.nj) * static_cast<std::size_t>(b.nk);
    SEGWAVE_REQUIRE(b.x.size() == n && b.y.size() == n && b.z.size() == n,
                    "Plot3D: block of " << b.ni << " x " << b.nj << " x " << b.nk << " has " << b.x.size() << " points");
    out << b.ni << ' ' << b.nj << ' ' << b.nk << '\n';
  }
  for (const auto& b : blocks)
    for (const auto* coord : {&b.x, &b.y, &b.z}) {
      std::size_t col = 0;
      for (double v : *coord) out << v << (++col % 4 == 0 ? '\n' : ' ');
      if (col % 4 != 0) out << '\n';
    }
  f.commit();
}

}  // namespace segwave::grid
