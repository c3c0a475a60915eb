#pragma once
/// Body sections placed in the physical plane, for the body-fitted grid builders.
///
/// A section is a closed curve with a trailing edge (a corner for the lifting sections) and
/// a leading edge, the point of the section farthest from the trailing edge (for NACA
/// sections the nose point (0, 0) of the definition). The chord line joins them. Placing a
/// section scales it to the chord, turns it nose up by the incidence (the trailing edge goes
/// down) and puts the mid-chord (the middle of the chord line; the circle's centre) at a
/// given point. Positions on the placed section are given by sigma, the arc length measured
/// clockwise from the trailing edge (along the lower surface first when the section is
/// upright), periodic in the perimeter; lengths in the unit of the chord.
#include <complex>
#include <filesystem>
#include <string>
#include <vector>

#include "segwave/grid/curve.hpp"
#include "segwave/grid/spec.hpp"

namespace segwave::grid {

/// The shape of a section, before placement.
struct SectionShape {
  enum class Kind { Naca, Joukowski, KarmanTrefftz, Circle, PointFile };
  Kind kind = Kind::Naca;
  std::string naca = "0012";       ///< NACA 4- or 5-digit designation (sharp trailing edge, a4 = 0.1036)
  double eps = 0.1;                ///< conformal sections: circle centre (-eps, delta) in the zeta plane, c = 1
  double delta = 0.0;
  double trailing_edge_angle_deg = 10.0;  ///< Karman-Trefftz tau (degrees, 0 <= tau < 180)
  std::filesystem::path file;      ///< point file: x y per line (read_point_file), x along the chord
};

/// "NACA 0012", "Joukowski (eps 0.1, delta 0)", "circle", "points from foil.dat".
std::string section_label(const SectionShape& shape);

/// Chord of a conformal (Joukowski / Karman-Trefftz) section: the largest distance from the
/// trailing edge z(c) to a point of the section (dense sampling, golden-section refinement).
double conformal_chord(const ConformalSection& section);

class PlacedSection {
 public:
  /// chord > 0 (the circle: its diameter); incidence in degrees, nose up; the mid-chord at
  /// `mid_chord`. A point file needs at least 8 distinct points around the section; its
  /// trailing edge is the point of largest x, its points are interpolated by a cubic spline
  /// with a corner at the trailing edge. Throws InputError naming the problem (unknown NACA
  /// designation, invalid conformal centre, unreadable or too short point file).
  PlacedSection(const SectionShape& shape, double chord, double incidence_deg, Point mid_chord);

  const std::string& label() const { return label_; }
  /// Perimeter (length unit of the chord).
  double length() const { return length_; }
  double chord() const { return chord_; }
  /// Point at clockwise arc length sigma from the trailing edge (any real sigma: periodic).
  Point at(double sigma) const;
  /// sigma of the leading edge: the lower surface is [0, leading_edge()], the upper surface
  /// [leading_edge(), length()] (when the section is upright).
  double leading_edge() const { return sigma_le_; }
  Point trailing_edge_point() const { return at(0.0); }
  Point leading_edge_point() const { return at(sigma_le_); }
  /// Interior angle at the trailing edge (degrees): 180 for the circle, 0 for a cusp.
  double trailing_edge_angle_deg() const { return te_angle_deg_; }
  /// A lifting section: a sharp trailing edge (every kind but the circle).
  bool lifting() const { return lifting_; }
  /// Chord fraction of a point: its projection on the chord line, 0 at the leading edge, 1 at
  /// the trailing edge.
  double chord_fraction(Point p) const;
  /// sigma of the point of the given surface at chord fraction x in (0, 1) (bisection on the
  /// monotone chord fraction of that surface; the lower surface is [0, leading_edge()]).
  double sigma_at_chord_fraction(double x, FoilSurface surface) const;
  /// The section as a closed polyline of n points at equal steps of sigma from the trailing
  /// edge (clockwise): fine samples for the marching directions of near-body layers.
  std::vector<Point> polyline(int n) const;

 private:
  Curve native_;          // counter-clockwise from the trailing edge, as the shape's constructor gives it
  double scale_ = 1.0;    // placed length per native length
  double cos_ = 1.0, sin_ = 0.0;
  Point native_mid_, mid_;
  double length_ = 0.0, chord_ = 0.0, sigma_le_ = 0.0, te_angle_deg_ = 0.0;
  bool lifting_ = true;
  std::string label_;
  Point le_, te_;  // placed
};

}  // namespace segwave::grid
