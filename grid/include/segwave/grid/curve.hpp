#pragma once
/// Boundary curves with an arc-length parametrisation.
///
/// A Curve is a value type: either an analytic evaluator u -> P(u) on its native parameter
/// u in [0, 1] (optionally with its derivative), or a polyline. Arc length is tabulated once at
/// construction (analytic curves: composite 8-point Gauss-Legendre on `n_panels` panels of u,
/// relative accuracy ~1e-12 for smooth curves; polylines: exact). `point_at(t)` is the point at
/// the fraction t in [0, 1] of the length, so t is the normalised arc length (DPAC's [0, 1]).
/// Lengths are in the unit of the coordinates. Copies are cheap-ish (tables are shared by value).
#include <complex>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "segwave/grid/spec.hpp"

namespace segwave::grid {

/// Whether a curve closes on itself (P(1) == P(0)) or has two ends.
enum class Closure { Open, Closed };
/// The trailing edge of a NACA section: sharp (the thickness closes at x = 1: a closed
/// curve) or blunt (the original definition: an open curve from the upper to the lower
/// trailing-edge point).
enum class TrailingEdge { Sharp, Blunt };
/// The side of a section's camber line.
enum class FoilSurface { Upper, Lower };

class Curve {
 public:
  using Evaluator = std::function<Point(double u)>;

  /// Analytic curve P(u), u in [0, 1]. `derivative` (dP/du) may be empty: then a sixth-order
  /// central difference is used. Closure::Closed means P(1) == P(0) (checked to 1e-9 of the
  /// size). Corners of a piecewise-smooth curve must fall on panel boundaries k / n_panels.
  static Curve analytic(std::string name, Evaluator point, Evaluator derivative, Closure closure,
                        int n_panels = 512);
  /// Polyline through `points` (>= 2, no repeated consecutive points: throws naming the index).
  /// Closed: a segment from the last point back to the first is added (the first point is
  /// not repeated in `points`; if it is, it is dropped).
  static Curve polyline(std::string name, std::vector<Point> points, Closure closure);

  const std::string& name() const { return name_; }
  bool closed() const { return closed_; }
  double length() const { return cumulative_.back(); }

  /// Point at arc length s in [0, length()] from the start (clamped to the range).
  Point point_at_arclength(double s) const;
  /// Point at normalised arc length t in [0, 1].
  Point point_at(double t) const { return point_at_arclength(t * length()); }
  /// Unit tangent at normalised arc length t (one-sided at polyline vertices: the following edge).
  Point tangent_at(double t) const;
  /// Native parameter u at arc length s (identity-like map for polylines: u = vertex fraction).
  double parameter_at_arclength(double s) const;
  /// Point at native parameter u (analytic curves) or at vertex fraction (polylines).
  Point point_at_parameter(double u) const;
  /// n points at equal native-parameter steps (for an analytic curve, its defining sample:
  /// cosine clustering for NACA sections). For plotting.
  std::vector<Point> sample(int n) const;
  /// Vertices of a polyline (empty for analytic curves).
  const std::vector<Point>& vertices() const { return vertices_; }

 private:
  Curve() = default;
  double panel_length(std::size_t k, double u_end) const;  // arc length from u_k to u_end
  double speed(double u) const;

  std::string name_;
  bool closed_ = false;
  Evaluator point_;
  Evaluator derivative_;
  std::vector<Point> vertices_;    // polyline (closed: first point appended at the end)
  std::vector<double> knots_;      // native parameter of table entries
  std::vector<double> cumulative_; // arc length at knots_
};

/// Straight line from a to b (a != b).
Curve make_line(Point a, Point b);
/// Circular arc, centre, radius > 0, from angle theta0 to theta1 (radians; counter-clockwise
/// if theta1 > theta0).
Curve make_arc(Point centre, double radius, double theta0, double theta1);
/// Full circle, counter-clockwise, starting at angle theta0.
Curve make_circle(Point centre, double radius, double theta0 = 0.0);

/// Reads a point file: two columns x y per line, '#' starts a comment, blank lines ignored.
/// Errors name the file and line; repeated consecutive points name their indices.
std::vector<Point> read_point_file(const std::filesystem::path& file);
/// Polyline from a point file (see read_point_file).
Curve make_polyline_from_file(const std::filesystem::path& file, Closure closure);

/// Placement of a section: chord, angle of attack (degrees, positive nose up: the trailing edge
/// goes down), position of the leading edge.
struct SectionPlacement {
  double chord = 1.0;
  double alpha_deg = 0.0;
  Point leading_edge{0.0, 0.0};
};

/// NACA 4-digit (e.g. "0012", "2412") or 5-digit (e.g. "23012"; the standard non-reflexed
/// 2P0XX table, P = 1..5) section. Standard formulas (Abbott & von Doenhoff): thickness
/// y_t = 5 t (0.2969 sqrt x - 0.1260 x - 0.3516 x^2 + 0.2843 x^3 - a4 x^4), a4 = 0.1015 (blunt
/// trailing edge, the original definition) or 0.1036 (sharp, closes at x = 1); the thickness
/// is laid perpendicular to the camber line. Parameter: x = (1 - cos beta) / 2 (cosine
/// clustering), the curve runs from the trailing edge over the upper surface to the leading
/// edge and back along the lower surface (counter-clockwise at zero incidence).
/// Sharp: closed curve. Blunt: open curve from upper to lower trailing-edge point.
/// Throws segwave::Error naming the designation if it is not supported.
Curve make_naca(const std::string& digits, TrailingEdge edge, SectionPlacement placement = {});

/// Upper or lower surface point of a NACA section at chord fraction x in [0, 1], unplaced
/// (chord 1, leading edge at the origin, zero incidence). For tests and tables.
Point naca_surface_point(const std::string& digits, TrailingEdge edge, double x, FoilSurface surface);

/// Karman-Trefftz (and, for tau = 0, Joukowski) section as an exact conformal map of a circle.
/// zeta plane: circle of centre `centre` through the trailing-edge singular point zeta = c
/// (c > 0 real), radius a = |c - centre|. Map:
///   z = n c [(zeta + c)^n + (zeta - c)^n] / [(zeta + c)^n - (zeta - c)^n],  n = 2 - tau/pi,
/// computed as z = n c (1 + w) / (1 - w), w = ((zeta - c)/(zeta + c))^n (principal branch,
/// continuous on and outside the circle). n = 2 gives Joukowski z = zeta + c^2 / zeta.
struct ConformalSection {
  std::complex<double> centre{-0.1, 0.0};  ///< circle centre in the zeta plane
  double c = 1.0;                          ///< singular point on the circle (trailing edge)
  double trailing_edge_angle = 0.0;        ///< tau (radians), 0 for Joukowski (cusp)

  double radius() const { return std::abs(c - centre); }
  double exponent() const;  ///< n = 2 - tau / pi
  /// z(zeta).
  std::complex<double> map(std::complex<double> zeta) const;
  /// dz/dzeta = 4 n^2 c^2 (zeta - c)^(n-1) (zeta + c)^(n-1) / [(zeta + c)^n - (zeta - c)^n]^2,
  /// evaluated through w as 4 n^2 c^2 w / ((zeta^2 - c^2)(1 - w)^2).
  std::complex<double> derivative(std::complex<double> zeta) const;
  /// Angle of the trailing-edge point on the circle, arg(c - centre).
  double trailing_edge_theta() const { return std::arg(c - centre); }
  /// zeta on the circle at angle theta_te + 2 pi u.
  std::complex<double> circle_point(double u) const;
};

/// The closed section, from the trailing edge counter-clockwise (u = 0 and 1 at the TE),
/// with the exact derivative. Throws if the centre does not give a valid section
/// (radius <= 0, or -c not strictly inside the circle).
Curve make_conformal_section(const ConformalSection& section);
/// Joukowski section: centre (-eps, delta), c = 1.
inline ConformalSection joukowski(double eps, double delta) { return {{-eps, delta}, 1.0, 0.0}; }

}  // namespace segwave::grid
