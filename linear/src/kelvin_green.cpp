#include "segwave/linear/kelvin_green.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "segwave/core/error.hpp"
#include "segwave/linear/exp_integral.hpp"

namespace segwave::linear {
namespace {

constexpr double pi = std::numbers::pi;
constexpr Complex i_unit{0.0, 1.0};

// Sign of the image source (+1: rigid lid; -1: zero potential, and the Kelvin surface whose
// image part is that of zero potential plus the wave term); the image vortex has the other sign.
double source_image_sign(SurfaceModel m) { return m == SurfaceModel::RigidLid ? 1.0 : -1.0; }

void check_surface(const Surface& surface) {
  SEGWAVE_REQUIRE(surface.model != SurfaceModel::Kelvin || (surface.k0 > 0.0 && std::isfinite(surface.k0)),
                  "Kelvin surface: needs a wavenumber k0 = g / U^2 > 0, got " << surface.k0);
}

void check_singularity(const Surface& surface, Complex c, Complex z, const char* what) {
  check_surface(surface);
  SEGWAVE_REQUIRE(z != c, what << ": field point on the singularity (" << c.real() << ", " << c.imag() << ")");
  SEGWAVE_REQUIRE(surface.model == SurfaceModel::Unbounded || c.imag() < 0.0,
                  what << ": the singularity must be below the surface, y = " << c.imag());
}

// log s on the branch continuous across the negative real axis (arg in [0, 2 pi)), the one
// F (kelvin_wave_function) is continued on.
Complex log_continued(Complex s) {
  double arg = std::atan2(s.imag(), s.real());
  if (arg < 0.0) arg += 2.0 * pi;
  return {std::log(std::abs(s)), arg};
}

// Antiderivatives: d/ds G = F, d/ds H = s F (F' = F - 1/s).
Complex antiderivative_f(Complex s, Complex f) { return f + log_continued(s); }
Complex antiderivative_sf(Complex s, Complex f) { return (s - 1.0) * f - log_continued(s) + s; }

struct WaveMoments {
  Complex w0;  // integral of F over the panel
  Complex w1;  // integral of (l / L) F
};

// Moments of F over s = s_m + t, t in [-half, half], by the Taylor series about s_m:
// F^(n) = F^(n-1) - c_n, c_n = (-1)^(n-1) (n-1)! / s^n, and per unit length of the piece
// W0 = sum_{n even} F^(n) half^n / (n+1)!, W1 = W0 / 2 + 1/2 sum_{n odd} F^(n) half^n / (n! (n+2)).
// Needs |half| <= 0.2 |s_m| (convergence) and |half| <= 1 (rounding in F^(n), amplified by
// up to exp|half|).
WaveMoments taylor_moments(Complex s_m, Complex half) {
  Complex d = kelvin_wave_function(s_m), c = 1.0 / s_m, p = 1.0;
  Complex even = d, odd = 0.0;
  for (int n = 1; n < 80; ++n) {
    d -= c;
    c *= -static_cast<double>(n) / s_m;
    p *= half / static_cast<double>(n);
    const Complex term = d * p;
    if (n % 2 == 0) even += term / static_cast<double>(n + 1);
    else odd += term / static_cast<double>(n + 2);
    if (n > 3 && std::abs(term) <= 1e-17 * (std::abs(even) + std::abs(odd))) break;
  }
  return {even, 0.5 * even + 0.5 * odd};
}

// s(l) = s_a + delta l, l in [0, L].
WaveMoments wave_moments(Complex s_a, Complex delta, double length) {
  const Complex half = 0.5 * delta * length;
  if (std::abs(half) <= 0.2 * std::abs(s_a + half)) {
    // Far from the image: Taylor series on pieces short enough for rounding (|half| <= 1),
    // W1 = sum over pieces of (l_p / L) W0_p + (L_p / L) W1_p.
    const int pieces = std::max(1, static_cast<int>(std::ceil(std::abs(half))));
    const double piece = length / pieces;
    WaveMoments m{0.0, 0.0};
    for (int k = 0; k < pieces; ++k) {
      const WaveMoments q = taylor_moments(s_a + delta * piece * (k + 0.5), 0.5 * delta * piece);
      m.w0 += piece * q.w0;
      m.w1 += piece / pieces * (static_cast<double>(k) * q.w0 + q.w1);
    }
    return m;
  }
  // Closed form: the panel is long against its distance from the image, so the differences
  // lose few digits.
  const Complex s_b = s_a + delta * length;
  const Complex f_a = kelvin_wave_function(s_a), f_b = kelvin_wave_function(s_b);
  const Complex dg = antiderivative_f(s_b, f_b) - antiderivative_f(s_a, f_a);
  const Complex dh = antiderivative_sf(s_b, f_b) - antiderivative_sf(s_a, f_a);
  return {dg / delta, (dh - s_a * dg) / (delta * delta * length)};
}

// (exp(x) - 1) / x = sum x^n / (n+1)! and (exp(x) (x - 1) + 1) / x^2 = sum x^n (n+1) / (n+2)!,
// by the series near 0.
void phi_functions(Complex x, Complex& phi1, Complex& phi2) {
  if (std::abs(x) < 0.5) {
    Complex p = 1.0;  // x^n / n!
    phi1 = 0.0, phi2 = 0.0;
    for (int n = 0; n < 30; ++n) {
      phi1 += p / static_cast<double>(n + 1);
      phi2 += p / static_cast<double>(n + 2);  // x^n (n+1) / (n+2)! = (x^n / n!) / (n+2)
      p *= x / static_cast<double>(n + 1);
    }
    return;
  }
  const Complex e = std::exp(x);
  phi1 = (e - 1.0) / x;
  phi2 = (e * (x - 1.0) + 1.0) / (x * x);
}

}  // namespace

Complex source_velocity(const Surface& surface, Complex c, Complex z) {
  check_singularity(surface, c, z, "source_velocity");
  const Complex direct = 1.0 / (2.0 * pi * (z - c));
  if (surface.model == SurfaceModel::Unbounded) return direct;
  const Complex image = source_image_sign(surface.model) / (2.0 * pi * (z - std::conj(c)));
  if (surface.model != SurfaceModel::Kelvin) return direct + image;
  const Complex s = -i_unit * surface.k0 * (z - std::conj(c));
  return direct + image - i_unit * surface.k0 / pi * kelvin_wave_function(s);
}

Complex vortex_velocity(const Surface& surface, Complex c, Complex z) {
  check_singularity(surface, c, z, "vortex_velocity");
  const Complex direct = -i_unit / (2.0 * pi * (z - c));
  if (surface.model == SurfaceModel::Unbounded) return direct;
  const Complex image = i_unit * source_image_sign(surface.model) / (2.0 * pi * (z - std::conj(c)));
  if (surface.model != SurfaceModel::Kelvin) return direct + image;
  const Complex s = -i_unit * surface.k0 * (z - std::conj(c));
  return direct + image + surface.k0 / pi * kelvin_wave_function(s);
}

PanelVelocity panel_velocity(const Surface& surface, Complex a, Complex b, Complex z, bool own_midpoint) {
  check_surface(surface);
  const double length = std::abs(b - a);
  SEGWAVE_REQUIRE(length > 0.0, "panel_velocity: zero-length panel at (" << a.real() << ", " << a.imag() << ")");
  SEGWAVE_REQUIRE(surface.model == SurfaceModel::Unbounded || (a.imag() < 0.0 && b.imag() < 0.0),
                  "panel_velocity: the panel must be below the surface (y = " << a.imag() << ", " << b.imag() << ")");
  const Complex e = (b - a) / length, e_bar = std::conj(e);
  PanelVelocity v;
  // Direct part: I0 = int dl / (z - zeta) = -conj(e) log r, I1 = int (l/L) dl / (z - zeta)
  // = -conj(e) (1 + (Z/L) log r), Z = (z - a) / e, r = (Z - L) / Z (the cut is the panel).
  const Complex local = own_midpoint ? Complex(0.5 * length, 0.0) : (z - a) / e;
  const Complex log_r = own_midpoint ? Complex(0.0, -pi) : std::log((local - length) / local);
  SEGWAVE_REQUIRE(std::isfinite(log_r.real()), "panel_velocity: field point on a panel end (" << z.real() << ", "
                                                                                             << z.imag() << ")");
  const Complex i0 = -e_bar * log_r, i1 = -e_bar * (1.0 + local / length * log_r);
  v.source = i0 / (2.0 * pi);
  v.vortex_a = -i_unit / (2.0 * pi) * (i0 - i1);
  v.vortex_b = -i_unit / (2.0 * pi) * i1;
  if (surface.model == SurfaceModel::Unbounded) return v;
  // Image part, the panel mirrored in y = 0: zeta' = conj(a) + conj(e) l.
  const double sign = source_image_sign(surface.model);
  const Complex local_i = (z - std::conj(a)) / e_bar;
  const Complex log_ri = std::log((local_i - length) / local_i);
  const Complex j0 = -e * log_ri, j1 = -e * (1.0 + local_i / length * log_ri);
  v.source += sign * j0 / (2.0 * pi);
  v.vortex_a += i_unit * sign / (2.0 * pi) * (j0 - j1);
  v.vortex_b += i_unit * sign / (2.0 * pi) * j1;
  if (surface.model != SurfaceModel::Kelvin) return v;
  // Wave part: s(l) = -i k0 (z - conj(zeta(l))) = s_a + i k0 conj(e) l.
  const Complex s_a = -i_unit * surface.k0 * (z - std::conj(a));
  const WaveMoments m = wave_moments(s_a, i_unit * surface.k0 * e_bar, length);
  v.source += -i_unit * surface.k0 / pi * m.w0;
  v.vortex_a += surface.k0 / pi * (m.w0 - m.w1);
  v.vortex_b += surface.k0 / pi * m.w1;
  return v;
}

Complex panel_kochin(double k0, Complex a, Complex b, double sigma, double gamma_a, double gamma_b) {
  const double length = std::abs(b - a);
  const Complex e_bar = std::conj((b - a) / length);
  Complex phi1, phi2;
  phi_functions(i_unit * k0 * e_bar * length, phi1, phi2);
  return length * std::exp(i_unit * k0 * std::conj(a)) *
         (Complex(sigma, gamma_a) * phi1 + i_unit * (gamma_b - gamma_a) * phi2);
}

}  // namespace segwave::linear
