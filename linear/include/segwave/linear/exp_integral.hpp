#pragma once
/// The exponential integral of complex argument and the wave function of the
/// two-dimensional Kelvin source built on it.
///
///   E1(s) = integral from s to infinity of exp(-t) / t dt      (principal branch, |arg s| <= pi)
///
/// Evaluation: the power series E1 = -gamma - log s - sum (-s)^n / (n n!) for |s| <= 1, for
/// Re s <= 0 with |s| <= 5 and near the negative real axis (Re s < -2 |Im s|) up to |s| = 40;
/// there, beyond |s| = 40, the asymptotic series exp(-s) / s sum (-1)^n n! / s^n to its smallest
/// term; elsewhere the continued fraction exp(-s) / (s + 1 - 1 / (s + 3 - 4 / (s + 5 - ...)))
/// (modified Lentz). Relative accuracy about 1e-14 over the plane (tests/test_linear_reference.cpp
/// checks it against quadrature of the defining integral).
#include <complex>

namespace segwave::linear {

/// Principal E1(s), s != 0; on the negative real axis the value from above (Im s = +0:
/// E1(-x) = -Ei(x) - i pi). Throws segwave::Error for s = 0 or a non-finite s.
std::complex<double> expint_e1(std::complex<double> s);

/// The wave function of the Kelvin source, F(s) = exp(s) E1(s) continued analytically across
/// the negative real axis from above: exp(s) E1(s) for Im s >= 0, exp(s) (E1(s) - 2 pi i) for
/// Im s < 0. Defined for Re s < 0 (the whole fluid side of the free surface maps there); it
/// behaves as 1 / s for large |s| upstream (Im s > 0) and carries the wave -2 pi i exp(s)
/// downstream. F' = F - 1 / s. Throws segwave::Error unless Re s < 0 and s is finite.
std::complex<double> kelvin_wave_function(std::complex<double> s);

}  // namespace segwave::linear
