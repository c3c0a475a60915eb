#include "segwave/grid/section.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "segwave/core/error.hpp"
#include "segwave/grid/spline.hpp"

namespace segwave::grid {
namespace {

constexpr double pi = std::numbers::pi;

double dist(Point a, Point b) { return std::hypot(b.x - a.x, b.y - a.y); }

// Golden-section maximum of f on [lo, hi] (f unimodal there).
template <class F>
double golden_max(F f, double lo, double hi) {
  for (int it = 0; it < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(hi)); ++it) {
    const double m1 = lo + (hi - lo) * 0.381966011250105, m2 = hi - (hi - lo) * 0.381966011250105;
    if (f(m1) < f(m2)) lo = m1;
    else hi = m2;
  }
  return 0.5 * (lo + hi);
}

// Arc length of the point of a closed curve farthest from its start (dense sampling, then
// golden section about the best sample).
double farthest_from_start(const Curve& c) {
  const Point te = c.point_at_arclength(0.0);
  const double L = c.length();
  const int m = 4000;
  int best = 1;
  double dbest = 0.0;
  for (int k = 1; k < m; ++k) {
    const double d = dist(te, c.point_at_arclength(L * k / m));
    if (d > dbest) dbest = d, best = k;
  }
  return golden_max([&](double s) { return dist(te, c.point_at_arclength(s)); }, L * (best - 1) / m,
                    L * (best + 1) / m);
}

Curve point_file_section(const std::filesystem::path& file) {
  std::vector<Point> p = read_point_file(file);
  if (p.size() >= 2 && dist(p.front(), p.back()) == 0.0) p.pop_back();
  SEGWAVE_REQUIRE(p.size() >= 8, file.string() << ": " << p.size()
                                               << " distinct points around the section (need at least 8)");
  // Start at the trailing edge (largest x), counter-clockwise.
  const auto te = std::max_element(p.begin(), p.end(), [](Point a, Point b) { return a.x < b.x; });
  std::rotate(p.begin(), te, p.end());
  double area = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Point a = p[k], b = p[(k + 1) % p.size()];
    area += a.x * b.y - b.x * a.y;
  }
  if (area < 0) std::reverse(p.begin() + 1, p.end());
  p.push_back(p.front());  // open spline from the trailing edge back to it: a corner there
  const TensionSpline spline(std::move(p), 0.0, Closure::Open);
  const double total = spline.parameter_length();
  return Curve::analytic(
      "points from " + file.filename().string(), [spline, total](double u) { return spline.at(u * total); },
      [spline, total](double u) {
        const Point d = spline.derivative(u * total);
        return Point{d.x * total, d.y * total};
      },
      Closure::Closed, std::max(512, 8 * static_cast<int>(spline.knots().size())));
}

Curve native_curve(const SectionShape& shape) {
  switch (shape.kind) {
    case SectionShape::Kind::Naca: return make_naca(shape.naca, TrailingEdge::Sharp);
    case SectionShape::Kind::Joukowski: return make_conformal_section(joukowski(shape.eps, shape.delta));
    case SectionShape::Kind::KarmanTrefftz:
      return make_conformal_section({{-shape.eps, shape.delta}, 1.0, shape.trailing_edge_angle_deg * pi / 180.0});
    case SectionShape::Kind::Circle: return make_circle({0.0, 0.0}, 0.5, 0.0);
    case SectionShape::Kind::PointFile: return point_file_section(shape.file);
  }
  return make_circle({0.0, 0.0}, 0.5, 0.0);
}

}  // namespace

std::string section_label(const SectionShape& shape) {
  std::ostringstream out;
  switch (shape.kind) {
    case SectionShape::Kind::Naca: out << "NACA " << shape.naca; break;
    case SectionShape::Kind::Joukowski: out << "Joukowski (eps " << shape.eps << ", delta " << shape.delta << ")"; break;
    case SectionShape::Kind::KarmanTrefftz:
      out << "Karman-Trefftz (eps " << shape.eps << ", delta " << shape.delta << ", tau " << shape.trailing_edge_angle_deg
          << " deg)";
      break;
    case SectionShape::Kind::Circle: out << "circle"; break;
    case SectionShape::Kind::PointFile: out << "points from " << shape.file.string(); break;
  }
  return out.str();
}

double conformal_chord(const ConformalSection& sec) {
  const std::complex<double> te = sec.map(std::complex<double>(sec.c, 0.0));
  auto d = [&](double u) { return std::abs(sec.map(sec.circle_point(u)) - te); };
  const int m = 20000;
  int best = 1;
  for (int k = 1; k < m; ++k)
    if (d(static_cast<double>(k) / m) > d(static_cast<double>(best) / m)) best = k;
  return d(golden_max(d, (best - 1.0) / m, (best + 1.0) / m));
}

PlacedSection::PlacedSection(const SectionShape& shape, double chord, double incidence_deg, Point mid_chord)
    : native_(make_circle({0.0, 0.0}, 1.0)), mid_(mid_chord), label_(section_label(shape)) {
  std::vector<std::string> problems;
  if (!(chord > 0.0) || !std::isfinite(chord)) problems.push_back("chord = " + std::to_string(chord) + " (need > 0)");
  if (!std::isfinite(incidence_deg) || std::abs(incidence_deg) >= 90.0)
    problems.push_back("incidence = " + std::to_string(incidence_deg) + " deg (need |incidence| < 90)");
  try {
    native_ = native_curve(shape);
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    problems.push_back(label_ + ": " + e.what());
  }
  if (!problems.empty()) throw InputError("section " + label_, std::move(problems));

  const double Ln = native_.length();
  // Leading edge: the nose point (0, 0) of a NACA section's definition (parameter 1/2),
  // otherwise the point farthest from the trailing edge.
  double s_le = 0.0;
  if (shape.kind == SectionShape::Kind::Naca) {
    double lo = 0.0, hi = Ln;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * Ln; ++it) {
      const double m = 0.5 * (lo + hi);
      (native_.parameter_at_arclength(m) < 0.5 ? lo : hi) = m;
    }
    s_le = 0.5 * (lo + hi);
  } else {
    s_le = farthest_from_start(native_);
  }
  const Point te = native_.point_at_arclength(0.0), le = native_.point_at_arclength(s_le);
  const double native_chord = dist(te, le);
  SEGWAVE_REQUIRE(native_chord > 0.0, label_ << ": the leading and trailing edges coincide");
  native_mid_ = {0.5 * (te.x + le.x), 0.5 * (te.y + le.y)};
  scale_ = chord / native_chord;
  const double turn = -incidence_deg * pi / 180.0 - std::atan2(te.y - le.y, te.x - le.x);
  cos_ = std::cos(turn);
  sin_ = std::sin(turn);
  length_ = Ln * scale_;
  chord_ = chord;
  sigma_le_ = (Ln - s_le) * scale_;  // clockwise from the trailing edge
  te_ = at(0.0);
  le_ = at(sigma_le_);
  // Trailing-edge angle from the chords to points 1e-7 of the perimeter along each side.
  const double e = 1e-7 * length_;
  const Point a = at(e), b = at(-e);
  const double ax = a.x - te_.x, ay = a.y - te_.y, bx = b.x - te_.x, by = b.y - te_.y;
  te_angle_deg_ = std::abs(std::atan2(ax * by - ay * bx, ax * bx + ay * by)) * 180.0 / pi;
  lifting_ = shape.kind != SectionShape::Kind::Circle && te_angle_deg_ < 179.0;
}

Point PlacedSection::at(double sigma) const {
  double s = std::fmod(sigma, length_);
  if (s < 0) s += length_;
  const Point p = native_.point_at_arclength(native_.length() - s / scale_);
  const double x = scale_ * (p.x - native_mid_.x), y = scale_ * (p.y - native_mid_.y);
  return {mid_.x + cos_ * x - sin_ * y, mid_.y + sin_ * x + cos_ * y};
}

double PlacedSection::chord_fraction(Point p) const {
  return ((p.x - le_.x) * (te_.x - le_.x) + (p.y - le_.y) * (te_.y - le_.y)) / (chord_ * chord_);
}

double PlacedSection::sigma_at_chord_fraction(double x, FoilSurface surface) const {
  SEGWAVE_REQUIRE(x > 0.0 && x < 1.0, label_ << ": chord fraction " << x << " outside (0, 1)");
  const bool upper = surface == FoilSurface::Upper;
  // Lower surface: sigma in [0, sigma_le], the fraction falls from 1 to 0; upper: rises.
  double lo = upper ? sigma_le_ : 0.0, hi = upper ? length_ : sigma_le_;
  for (int it = 0; it < 200 && hi - lo > 1e-14 * length_; ++it) {
    const double m = 0.5 * (lo + hi);
    const bool beyond = upper ? chord_fraction(at(m)) > x : chord_fraction(at(m)) < x;
    (beyond ? hi : lo) = m;
  }
  return 0.5 * (lo + hi);
}

std::vector<Point> PlacedSection::polyline(int n) const {
  std::vector<Point> p(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) p[static_cast<std::size_t>(k)] = at(length_ * k / n);
  return p;
}

}  // namespace segwave::grid
