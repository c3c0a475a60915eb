#include "segwave/linear/exp_integral.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "segwave/core/error.hpp"

namespace segwave::linear {
namespace {

using Complex = std::complex<double>;
constexpr double pi = std::numbers::pi;
constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr Complex i_unit{0.0, 1.0};

// Where the power series is accurate: its terms reach exp(|s|) / |s| while E1 is of the order
// exp(-Re s) / |s|, so the digits lost are (|s| + Re s) / ln 10.
bool series_region(Complex s) {
  const double r = std::abs(s);
  return r <= 1.0 || (s.real() <= 0.0 && r <= 5.0) || (s.real() < -2.0 * std::abs(s.imag()) && r < 40.0);
}

// sum_{n >= 1} (-s)^n / (n n!): E1(s) = -gamma - log(s) - this.
Complex series_sum(Complex s) {
  Complex term = -s, sum = term;
  for (int n = 2; n < 400; ++n) {
    term *= -s * static_cast<double>(n - 1) / static_cast<double>(n * n);
    sum += term;
    if (std::abs(term) <= 0.25 * eps * std::abs(sum)) return sum;
  }
  throw NumericalError("expint_e1: power series did not converge at s = (" + std::to_string(s.real()) + ", " +
                       std::to_string(s.imag()) + ")");
}

// exp(s) E1(s) by the continued fraction (the even contraction of the S-fraction), for
// |arg s| < pi; modified Lentz.
Complex scaled_continued_fraction(Complex s) {
  const double tiny = 1e-300;
  Complex b = s + 1.0, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 5000; ++i) {
    const double an = -static_cast<double>(i) * static_cast<double>(i);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const Complex del = c * d;
    h *= del;
    if (std::abs(del - 1.0) <= eps) return h;
  }
  throw NumericalError("expint_e1: continued fraction did not converge at s = (" + std::to_string(s.real()) + ", " +
                       std::to_string(s.imag()) + ")");
}

// exp(s) E1(s) ~ sum_n (-1)^n n! / s^(n+1), to the smallest term (|s| >= 40: error ~ exp(-|s|)).
Complex scaled_asymptotic(Complex s) {
  Complex term = 1.0 / s, sum = term;
  for (int n = 1; n < 200; ++n) {
    const Complex next = term * (-static_cast<double>(n)) / s;
    if (std::abs(next) >= std::abs(term) || std::abs(next) <= 0.25 * eps * std::abs(sum)) break;
    term = next;
    sum += term;
  }
  return sum;
}

void require_finite(Complex s, const char* what) {
  SEGWAVE_REQUIRE(std::isfinite(s.real()) && std::isfinite(s.imag()),
                  what << ": non-finite argument (" << s.real() << ", " << s.imag() << ")");
}

}  // namespace

Complex expint_e1(Complex s) {
  require_finite(s, "expint_e1");
  SEGWAVE_REQUIRE(s != 0.0, "expint_e1: E1 is singular at s = 0");
  // On the negative real axis the value from above: take the argument as +pi even for Im s = -0.
  const double arg = (s.imag() == 0.0 && s.real() < 0.0) ? pi : std::arg(s);
  if (series_region(s))
    return -std::numbers::egamma - Complex(std::log(std::abs(s)), arg) - series_sum(s);
  if (s.real() < -2.0 * std::abs(s.imag())) {
    // Near the negative real axis, |s| >= 40: E1 = exp(-s) (asymptotic series) -/+ i pi above /
    // below the axis (on it, E1(-x) = -Ei(x) - i pi); the switching of the subdominant term
    // across the axis changes E1 by a few exp(Re s) < 3e-16 relative to exp(-s) / s here.
    const double half_jump = (s.imag() < 0.0) ? pi : -pi;
    return std::exp(-s) * scaled_asymptotic(s) + i_unit * half_jump;
  }
  return std::exp(-s) * scaled_continued_fraction(s);
}

Complex kelvin_wave_function(Complex s) {
  require_finite(s, "kelvin_wave_function");
  SEGWAVE_REQUIRE(s.real() < 0.0, "kelvin_wave_function: needs Re s < 0, got s = (" << s.real() << ", " << s.imag()
                                                                                    << ")");
  const double r = std::abs(s);
  if (series_region(s)) {
    // The continued branch: log s with arg s in (pi/2, 3pi/2).
    double arg = std::atan2(s.imag(), s.real());
    if (arg < 0.0) arg += 2.0 * pi;
    return std::exp(s) * (-std::numbers::egamma - Complex(std::log(r), arg) - series_sum(s));
  }
  if (s.real() < -2.0 * std::abs(s.imag()))
    // |s| >= 40 near the negative axis: the continued F is the series minus i pi exp(s) on
    // the axis, and |exp(s)| < 3e-16 / |s| relative to F here.
    return scaled_asymptotic(s) - i_unit * pi * std::exp(s);
  const Complex principal = scaled_continued_fraction(s);
  return s.imag() < 0.0 ? principal - 2.0 * pi * i_unit * std::exp(s) : principal;
}

}  // namespace segwave::linear
