#pragma once
/// Three-point finite differences on non-uniform abscissae: the one second-order
/// derivative formula of the free-surface stations (coupling) and of the body surface's
/// arc length (flow). Both are d/dt of the parabola through the three points.
namespace segwave {

/// f'(t1) from (t0, f0), (t1, f1), (t2, f2), with h0 = t1 - t0 > 0 and h1 = t2 - t1 > 0.
inline double derivative_middle(double h0, double h1, double f0, double f1, double f2) {
  return (-h1 * h1 * f0 + (h1 * h1 - h0 * h0) * f1 + h0 * h0 * f2) / (h0 * h1 * (h0 + h1));
}

/// f'(ta) at an end point from (ta, fa), (tb, fb), (tc, fc), with h1 = tb - ta and
/// h2 = tc - ta, both of the same sign (negative at the last point of a row).
inline double derivative_end(double h1, double h2, double fa, double fb, double fc) {
  return (-(h1 + h2) / (h1 * h2)) * fa + (h2 / (h1 * (h2 - h1))) * fb - (h1 / (h2 * (h2 - h1))) * fc;
}

}  // namespace segwave
