#pragma once
/// Interpolants of discrete boundary data: tension splines (the algebraic mesh generation report, equations 56-59) and the
/// least-squares cubic B-spline fit of DPAC's DEF command.
#include <span>
#include <vector>

#include "segwave/grid/curve.hpp"
#include "segwave/grid/spec.hpp"

namespace segwave::grid {

/// Parametric tension spline x(s), y(s) through points, s = cumulative chord length (eq 56).
/// On [s_l, s_{l+1}], h = s_{l+1} - s_l (Schweikert 1966 / Cline 1974 form of eq 59):
///   g(s) = g''_l sinh(sigma (s_{l+1} - s)) / (sigma^2 sinh(sigma h)) + g''_{l+1} sinh(sigma (s - s_l)) / (sigma^2 sinh(sigma h))
///        + (g_l - g''_l / sigma^2) (s_{l+1} - s) / h + (g_{l+1} - g''_{l+1} / sigma^2) (s - s_l) / h.
/// Continuity of g' gives the tridiagonal system (cyclic for periodic ends)
///   a_{l-1} g''_{l-1} + (b_{l-1} + b_l) g''_l + a_l g''_{l+1} = (g_{l+1} - g_l)/h_l - (g_l - g_{l-1})/h_{l-1},
///   a = 1/(sigma^2 h) - 1/(sigma sinh(sigma h)),  b = coth(sigma h)/sigma - 1/(sigma^2 h).
/// Open ends: g'' = 0 at both ends (the report's "two end conditions"; natural spline).
/// Periodic: the data are a closed loop (the first point is not repeated; a repeated last point
/// is dropped), and x, y are C2 across the seam.
/// sigma >= 0 has units 1 / length (it multiplies s): sigma h -> 0 gives the cubic spline,
/// sigma h -> infinity the polyline. Evaluation is stable for any sigma (series for small
/// sigma h, exponentials for large).
class TensionSpline {
 public:
  /// Closure::Closed: periodic ends (the data are a loop).
  TensionSpline(std::vector<Point> points, double sigma, Closure closure);

  double sigma() const { return sigma_; }
  bool periodic() const { return periodic_; }
  /// Total chord length s_max (the parameter range is [0, s_max]).
  double parameter_length() const { return s_.back(); }
  /// Parameter values of the data points (size n + 1 for periodic: the closing point).
  const std::vector<double>& knots() const { return s_; }
  /// Position, first and second derivative with respect to s (periodic: s taken modulo s_max).
  Point at(double s) const;
  Point derivative(double s) const;
  Point second_derivative(double s) const;
  /// The second derivatives g''(s_l) at the knots (x and y), as solved.
  const std::vector<Point>& knot_second_derivatives() const { return m_; }

 private:
  std::size_t interval(double& s) const;
  std::vector<Point> p_;  // data (periodic: first point appended)
  std::vector<double> s_;
  std::vector<Point> m_;  // second derivatives at knots (periodic: first appended)
  double sigma_ = 0.0;
  bool periodic_ = false;
};

/// The tension spline as a Curve (u = s / s_max).
Curve make_tension_spline_curve(std::vector<Point> points, double sigma, Closure closure);

/// Least-squares cubic B-spline fit with nb basis functions (DPAC DEF: nb sets the stiffness;
/// few basis functions smooth the data, nb = number of points interpolates).
/// Knots: clamped (open) uniform on [0, 1]; data parameters: normalised chord length. The
/// end control points are the first and last data points (the fit passes through both ends);
/// the nb - 2 interior control points minimise the sum of squared distances.
/// Requires 4 <= nb <= number of points (>= 4); throws segwave::Error naming the values.
class BSplineFit {
 public:
  BSplineFit(std::span<const Point> points, int nb);
  int n_basis() const { return static_cast<int>(control_.size()); }
  const std::vector<Point>& control_points() const { return control_; }
  /// Point and derivative at u in [0, 1].
  Point at(double u) const;
  Point derivative(double u) const;
  /// Root-mean-square and maximum distance from the data points to the fit at their parameters.
  double rms_residual() const { return rms_; }
  double max_residual() const { return max_; }

 private:
  std::vector<double> knots_;
  std::vector<Point> control_;
  double rms_ = 0.0, max_ = 0.0;
};

/// The fit as a Curve (u in [0, 1]).
Curve make_bspline_curve(std::span<const Point> points, int nb);

/// Cubic B-spline basis values N_{k,3}(u), k = 0..nb-1, on the clamped uniform knots of nb functions.
std::vector<double> bspline_basis(int nb, double u);

}  // namespace segwave::grid
