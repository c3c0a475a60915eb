#include "segwave/grid/curve.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "segwave/core/error.hpp"
#include "segwave/core/input_file.hpp"

namespace segwave::grid {
namespace {

constexpr double pi = std::numbers::pi;

// 8-point Gauss-Legendre on [-1, 1].
constexpr std::array<double, 8> gauss_x{-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                        -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                        0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> gauss_w{0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                        0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                        0.2223810344533745, 0.1012285362903763};

double dist(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace

// ---------------------------------------------------------------- Curve

Curve Curve::analytic(std::string name, Evaluator point, Evaluator derivative, Closure closure, int n_panels) {
  const bool closed = closure == Closure::Closed;
  SEGWAVE_REQUIRE(point, "curve " << name << ": no evaluator");
  SEGWAVE_REQUIRE(n_panels >= 1, "curve " << name << ": n_panels = " << n_panels << " (need >= 1)");
  Curve c;
  c.name_ = std::move(name);
  c.closed_ = closed;
  c.point_ = std::move(point);
  c.derivative_ = std::move(derivative);
  const auto n = static_cast<std::size_t>(n_panels);
  c.knots_.resize(n + 1);
  c.cumulative_.assign(n + 1, 0.0);
  for (std::size_t k = 0; k <= n; ++k) c.knots_[k] = static_cast<double>(k) / static_cast<double>(n);
  for (std::size_t k = 0; k < n; ++k) c.cumulative_[k + 1] = c.cumulative_[k] + c.panel_length(k, c.knots_[k + 1]);
  SEGWAVE_REQUIRE(c.length() > 0.0 && std::isfinite(c.length()),
                  "curve " << c.name_ << ": length is " << c.length() << " (need a finite positive length)");
  if (closed) {
    const Point a = c.point_(0.0), b = c.point_(1.0);
    SEGWAVE_REQUIRE(dist(a, b) <= 1e-9 * c.length(), "curve " << c.name_ << " is declared closed but P(0) = (" << a.x
                                                              << ", " << a.y << ") != P(1) = (" << b.x << ", "
                                                              << b.y << ")");
  }
  return c;
}

Curve Curve::polyline(std::string name, std::vector<Point> points, Closure closure) {
  const bool closed = closure == Closure::Closed;
  if (closed && points.size() >= 2 && dist(points.front(), points.back()) == 0.0) points.pop_back();
  SEGWAVE_REQUIRE(points.size() >= 2, "polyline " << name << ": " << points.size() << " points (need >= 2)");
  for (std::size_t k = 1; k < points.size(); ++k)
    SEGWAVE_REQUIRE(dist(points[k - 1], points[k]) > 0.0, "polyline " << name << ": points " << k - 1 << " and " << k
                                                                      << " (0-based) are repeated: (" << points[k].x
                                                                      << ", " << points[k].y << ")");
  Curve c;
  c.name_ = std::move(name);
  c.closed_ = closed;
  c.vertices_ = std::move(points);
  if (closed) c.vertices_.push_back(c.vertices_.front());
  const std::size_t n = c.vertices_.size();
  c.knots_.resize(n);
  c.cumulative_.assign(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    c.knots_[k] = static_cast<double>(k) / static_cast<double>(n - 1);
    if (k > 0) c.cumulative_[k] = c.cumulative_[k - 1] + dist(c.vertices_[k - 1], c.vertices_[k]);
  }
  return c;
}

double Curve::speed(double u) const {
  if (derivative_) {
    const Point d = derivative_(u);
    return std::hypot(d.x, d.y);
  }
  // Sixth-order central difference, step relative to the panel width (the stencil, 3 h wide,
  // stays inside a panel for the Gauss nodes, which are 0.0199 panel widths from the ends).
  const double h = 5e-3 / static_cast<double>(knots_.size() - 1);
  const Point m3 = point_(u - 3 * h), m2 = point_(u - 2 * h), m1 = point_(u - h);
  const Point p1 = point_(u + h), p2 = point_(u + 2 * h), p3 = point_(u + 3 * h);
  const double dx = (-m3.x + 9 * m2.x - 45 * m1.x + 45 * p1.x - 9 * p2.x + p3.x) / (60 * h);
  const double dy = (-m3.y + 9 * m2.y - 45 * m1.y + 45 * p1.y - 9 * p2.y + p3.y) / (60 * h);
  return std::hypot(dx, dy);
}

double Curve::panel_length(std::size_t k, double u_end) const {
  const double a = knots_[k], half = 0.5 * (u_end - a), mid = a + half;
  double sum = 0.0;
  for (std::size_t q = 0; q < gauss_x.size(); ++q) sum += gauss_w[q] * speed(mid + half * gauss_x[q]);
  return sum * half;
}

double Curve::parameter_at_arclength(double s) const {
  s = std::clamp(s, 0.0, length());
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  std::size_t k = static_cast<std::size_t>(std::distance(cumulative_.begin(), it));
  k = std::min(k == 0 ? 0 : k - 1, cumulative_.size() - 2);
  const double s0 = cumulative_[k], s1 = cumulative_[k + 1];
  const double u0 = knots_[k], u1 = knots_[k + 1];
  if (s1 <= s0) return u0;
  double u = u0 + (u1 - u0) * (s - s0) / (s1 - s0);
  if (!point_) return u;  // polyline: linear in each edge
  // Newton with bisection safeguard on F(u) = s0 + int_{u0}^{u} |P'| - s.
  double lo = u0, hi = u1;
  for (int iter = 0; iter < 50; ++iter) {
    const double f = s0 + panel_length(k, u) - s;
    if (std::abs(f) <= 1e-15 * length()) return u;
    if (f > 0) hi = u; else lo = u;
    const double sp = speed(u);
    double next = sp > 0 ? u - f / sp : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - u) <= 1e-15 * (1.0 + std::abs(u)) || std::abs(f) <= 1e-14 * length()) return next;
    u = next;
  }
  return u;
}

Point Curve::point_at_parameter(double u) const {
  u = std::clamp(u, 0.0, 1.0);
  if (point_) return point_(u);
  const double pos = u * static_cast<double>(vertices_.size() - 1);
  const auto k = std::min(static_cast<std::size_t>(pos), vertices_.size() - 2);
  const double f = pos - static_cast<double>(k);
  const Point a = vertices_[k], b = vertices_[k + 1];
  return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
}

Point Curve::point_at_arclength(double s) const {
  if (s <= 0.0) return point_at_parameter(0.0);
  if (s >= length()) return point_at_parameter(1.0);
  return point_at_parameter(parameter_at_arclength(s));
}

Point Curve::tangent_at(double t) const {
  const double u = parameter_at_arclength(std::clamp(t, 0.0, 1.0) * length());
  Point d;
  if (point_) {
    if (derivative_) {
      d = derivative_(u);
    } else {
      const double h = 1e-2 / static_cast<double>(knots_.size() - 1);
      const Point a = point_(u - h), b = point_(u + h);
      d = {(b.x - a.x) / (2 * h), (b.y - a.y) / (2 * h)};
    }
  } else {
    const double pos = u * static_cast<double>(vertices_.size() - 1);
    const auto k = std::min(static_cast<std::size_t>(pos), vertices_.size() - 2);
    d = {vertices_[k + 1].x - vertices_[k].x, vertices_[k + 1].y - vertices_[k].y};
  }
  const double n = std::hypot(d.x, d.y);
  return n > 0 ? Point{d.x / n, d.y / n} : Point{0.0, 0.0};
}

std::vector<Point> Curve::sample(int n) const {
  SEGWAVE_REQUIRE(n >= 2, "curve " << name_ << ": sample of " << n << " points (need >= 2)");
  if (!point_) return vertices_;
  std::vector<Point> out;
  out.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) out.push_back(point_(static_cast<double>(k) / (n - 1)));
  return out;
}

// ---------------------------------------------------------------- simple shapes

Curve make_line(Point a, Point b) {
  SEGWAVE_REQUIRE(dist(a, b) > 0.0, "line: end points coincide at (" << a.x << ", " << a.y << ")");
  return Curve::analytic(
      "line", [a, b](double u) { return Point{a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)}; },
      [a, b](double) { return Point{b.x - a.x, b.y - a.y}; }, Closure::Open, 1);
}

Curve make_arc(Point centre, double radius, double theta0, double theta1) {
  SEGWAVE_REQUIRE(radius > 0.0, "arc: radius = " << radius << " (need > 0)");
  SEGWAVE_REQUIRE(theta1 != theta0, "arc: zero opening angle (theta0 = theta1 = " << theta0 << ")");
  const double span = theta1 - theta0;
  const bool full = std::abs(std::abs(span) - 2 * pi) < 1e-14;
  return Curve::analytic(
      full ? "circle" : "arc",
      [=](double u) {
        const double th = theta0 + u * span;
        return Point{centre.x + radius * std::cos(th), centre.y + radius * std::sin(th)};
      },
      [=](double u) {
        const double th = theta0 + u * span;
        return Point{-radius * span * std::sin(th), radius * span * std::cos(th)};
      },
      full ? Closure::Closed : Closure::Open, 64);
}

Curve make_circle(Point centre, double radius, double theta0) {
  return make_arc(centre, radius, theta0, theta0 + 2 * pi);
}

// ---------------------------------------------------------------- point files

std::vector<Point> read_point_file(const std::filesystem::path& file) {
  std::ifstream in = open_input_file(file, "point file");
  std::vector<Point> points;
  std::vector<int> lines;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    std::string first;
    if (!(fields >> first)) continue;
    std::istringstream all(line);
    double x = 0, y = 0;
    std::string extra;
    SEGWAVE_REQUIRE((all >> x >> y) && !(all >> extra) && std::isfinite(x) && std::isfinite(y),
                    file.string() << ":" << number << ": expected two numbers 'x y', got '" << line << "'");
    if (!points.empty()) {
      SEGWAVE_REQUIRE(points.back().x != x || points.back().y != y,
                      file.string() << ":" << number << ": point " << points.size() << " (0-based) repeats point "
                                    << points.size() - 1 << " (line " << lines.back() << "): (" << x << ", " << y
                                    << ")");
    }
    points.push_back({x, y});
    lines.push_back(number);
  }
  SEGWAVE_REQUIRE(points.size() >= 2, file.string() << ": " << points.size() << " points (need >= 2)");
  return points;
}

Curve make_polyline_from_file(const std::filesystem::path& file, Closure closure) {
  return Curve::polyline(file.filename().string(), read_point_file(file), closure);
}

// ---------------------------------------------------------------- NACA sections

namespace {

struct NacaShape {
  double thickness = 0.12;
  // camber line y_c(x) and slope
  std::function<double(double)> camber;
  std::function<double(double)> slope;
};

NacaShape naca_shape(const std::string& digits) {
  const bool all_digits = !digits.empty() && std::all_of(digits.begin(), digits.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
  SEGWAVE_REQUIRE(all_digits && (digits.size() == 4 || digits.size() == 5),
                  "NACA designation '" << digits << "' is not a 4- or 5-digit number");
  NacaShape s;
  const auto d = [&](std::size_t k) { return digits[k] - '0'; };
  if (digits.size() == 4) {
    const double m = d(0) / 100.0, p = d(1) / 10.0;
    s.thickness = (d(2) * 10 + d(3)) / 100.0;
    SEGWAVE_REQUIRE((m == 0.0) == (p == 0.0), "NACA " << digits << ": camber " << m << " with camber position " << p
                                                      << " (both must be zero or both non-zero)");
    if (m == 0.0) {
      s.camber = [](double) { return 0.0; };
      s.slope = [](double) { return 0.0; };
    } else {
      s.camber = [m, p](double x) {
        return x < p ? m / (p * p) * (2 * p * x - x * x) : m / ((1 - p) * (1 - p)) * ((1 - 2 * p) + 2 * p * x - x * x);
      };
      s.slope = [m, p](double x) { return x < p ? 2 * m / (p * p) * (p - x) : 2 * m / ((1 - p) * (1 - p)) * (p - x); };
    }
  } else {
    // 5-digit LPQXX: design lift coefficient 0.15 L, max camber at 0.05 P, Q = 0 (no reflex).
    const int L = d(0), P = d(1), Q = d(2);
    s.thickness = (d(3) * 10 + d(4)) / 100.0;
    SEGWAVE_REQUIRE(Q == 0, "NACA " << digits << ": reflexed camber lines (third digit " << Q << ") are not supported");
    SEGWAVE_REQUIRE(P >= 1 && P <= 5, "NACA " << digits << ": camber position digit " << P << " (need 1..5)");
    SEGWAVE_REQUIRE(L >= 1, "NACA " << digits << ": design lift digit " << L << " (need >= 1)");
    // Abbott & von Doenhoff: p = 0.05 P; m, k1 for the design lift coefficient 0.3.
    constexpr std::array<double, 5> m_table{0.0580, 0.1260, 0.2025, 0.2900, 0.3910};
    constexpr std::array<double, 5> k1_table{361.400, 51.640, 15.957, 6.643, 3.230};
    const double m = m_table[static_cast<std::size_t>(P - 1)];
    const double k1 = k1_table[static_cast<std::size_t>(P - 1)] * (0.15 * L) / 0.3;
    s.camber = [m, k1](double x) {
      return x < m ? k1 / 6 * (x * x * x - 3 * m * x * x + m * m * (3 - m) * x) : k1 * m * m * m / 6 * (1 - x);
    };
    s.slope = [m, k1](double x) { return x < m ? k1 / 6 * (3 * x * x - 6 * m * x + m * m * (3 - m)) : -k1 * m * m * m / 6; };
  }
  SEGWAVE_REQUIRE(s.thickness > 0.0, "NACA " << digits << ": zero thickness");
  return s;
}

// Half thickness at x with sqrt(x) given (keeps the parametrisation smooth at the leading edge).
double half_thickness(double t, double x, double sqrt_x, bool sharp) {
  const double a4 = sharp ? 0.1036 : 0.1015;
  return 5 * t * (0.2969 * sqrt_x - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - a4 * x * x * x * x);
}

Point naca_point(const NacaShape& s, bool sharp, double x, double sqrt_x, bool upper) {
  const double yt = half_thickness(s.thickness, x, sqrt_x, sharp);
  const double th = std::atan(s.slope(x));
  const double sign = upper ? 1.0 : -1.0;
  return {x - sign * yt * std::sin(th), s.camber(x) + sign * yt * std::cos(th)};
}

Point place(Point p, const SectionPlacement& pl) {
  const double a = pl.alpha_deg * pi / 180.0, ca = std::cos(a), sa = std::sin(a);
  const double x = pl.chord * p.x, y = pl.chord * p.y;
  return {pl.leading_edge.x + ca * x + sa * y, pl.leading_edge.y - sa * x + ca * y};
}

}  // namespace

Point naca_surface_point(const std::string& digits, TrailingEdge edge, double x, FoilSurface surface) {
  const bool sharp_trailing_edge = edge == TrailingEdge::Sharp, upper = surface == FoilSurface::Upper;
  SEGWAVE_REQUIRE(x >= 0.0 && x <= 1.0, "NACA " << digits << ": chord fraction x = " << x << " outside [0, 1]");
  const NacaShape s = naca_shape(digits);
  return naca_point(s, sharp_trailing_edge, x, std::sqrt(x), upper);
}

Curve make_naca(const std::string& digits, TrailingEdge edge, SectionPlacement placement) {
  const bool sharp_trailing_edge = edge == TrailingEdge::Sharp;
  SEGWAVE_REQUIRE(placement.chord > 0.0, "NACA " << digits << ": chord = " << placement.chord << " (need > 0)");
  const NacaShape s = naca_shape(digits);
  // u in [0, 1], beta = 2 pi u: x = (1 + cos beta) / 2, sqrt(x) = |cos(beta / 2)|; upper for beta < pi.
  auto eval = [s, sharp_trailing_edge, placement](double u) {
    const double beta = 2 * pi * u;
    const double x = 0.5 * (1 + std::cos(beta));
    const double sqrt_x = std::abs(std::cos(0.5 * beta));
    return place(naca_point(s, sharp_trailing_edge, x, sqrt_x, beta < pi), placement);
  };
  const std::string name = "NACA " + digits + (sharp_trailing_edge ? " (sharp TE)" : " (blunt TE)");
  // Even number of panels: the leading edge (u = 1/2) is a panel boundary.
  return Curve::analytic(name, eval, {}, sharp_trailing_edge ? Closure::Closed : Closure::Open, 1024);
}

// ---------------------------------------------------------------- conformal sections

double ConformalSection::exponent() const { return 2.0 - trailing_edge_angle / pi; }

std::complex<double> ConformalSection::map(std::complex<double> zeta) const {
  const double n = exponent();
  const std::complex<double> w = std::pow((zeta - c) / (zeta + c), n);
  return n * c * (1.0 + w) / (1.0 - w);
}

std::complex<double> ConformalSection::derivative(std::complex<double> zeta) const {
  const double n = exponent();
  if (std::abs(zeta - c) <= 1e-300) return n > 1.0 ? std::complex<double>{0.0, 0.0} : std::complex<double>{1.0, 0.0};
  const std::complex<double> w = std::pow((zeta - c) / (zeta + c), n);
  return 4.0 * n * n * c * c * w / ((zeta * zeta - c * c) * (1.0 - w) * (1.0 - w));
}

std::complex<double> ConformalSection::circle_point(double u) const {
  return centre + radius() * std::polar(1.0, trailing_edge_theta() + 2 * pi * u);
}

Curve make_conformal_section(const ConformalSection& sec) {
  SEGWAVE_REQUIRE(sec.c > 0.0, "conformal section: c = " << sec.c << " (need > 0)");
  SEGWAVE_REQUIRE(sec.trailing_edge_angle >= 0.0 && sec.trailing_edge_angle < pi,
                  "conformal section: trailing-edge angle " << sec.trailing_edge_angle << " rad (need 0 <= tau < pi)");
  SEGWAVE_REQUIRE(std::abs(-sec.c - sec.centre) < sec.radius(),
                  "conformal section: the circle of centre (" << sec.centre.real() << ", " << sec.centre.imag()
                                                              << ") does not enclose zeta = -c = " << -sec.c);
  const bool joukowski_map = sec.trailing_edge_angle == 0.0;
  auto eval = [sec](double u) {
    const std::complex<double> z = sec.map(sec.circle_point(u));
    return Point{z.real(), z.imag()};
  };
  auto deriv = [sec](double u) {
    const std::complex<double> zeta = sec.circle_point(u);
    const std::complex<double> dzeta = std::complex<double>(0.0, 2 * pi) * (zeta - sec.centre);
    const std::complex<double> dz = sec.derivative(zeta) * dzeta;
    return Point{dz.real(), dz.imag()};
  };
  return Curve::analytic(joukowski_map ? "Joukowski section" : "Karman-Trefftz section", eval, deriv,
                         Closure::Closed, 1024);
}

}  // namespace segwave::grid
