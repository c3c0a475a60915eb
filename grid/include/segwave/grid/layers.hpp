#pragma once
/// Near-body layers and generation with held points, for the body-fitted grid builders.
///
/// Near a body the elliptic generator alone folds the cells at a sharp trailing edge when the
/// body spacing is fine, the section thin or the grid refined. The builders therefore march
/// the first rows out from the body algebraically and hold them while the rest of the grid is
/// generated elliptically (the near-body layers of hyperbolic generators):
///
///   X(sigma, d) = P(sigma) + d nu(sigma, beta d),
///
/// P the body at arc length sigma, d the row's height, nu the outward unit normal whose angle
/// is the body's normal angle smoothed by a triangular kernel of half-width beta d. At the
/// body the rows follow the normals; further out the smoothing widens with the height, so the
/// fan of normals at a trailing edge spreads over an arc that grows with d, concave parts
/// straighten, and every row is a smooth loop. The points are a function of (sigma, d): rows
/// sampled at nested sigma and d (the refinement levels) are nested too.
///
/// The builders generate the grid outside the layers on a spec whose inner fixed side is the
/// layers' top row (the layers are Dirichlet data for the elliptic part), then complete the
/// grid with the layers. The control functions at the layer points are then the ones for
/// which the two generation equations hold with the point's stencil (reproducing_control), so
/// the whole grid with its ControlSet is a fixed point of the unchanged
/// EllipticGenerator::generate: a later regeneration (e.g. with a moving free surface) keeps
/// the layers unless their surroundings move.
#include <span>
#include <vector>

#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/elliptic.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/grid/spec.hpp"

namespace segwave::grid {

/// The outward normal angle of a closed polyline, smoothed. Arc length s runs along the
/// polyline from its first point in its own order; the angle is unwrapped (continuous, it
/// changes by 2 pi once round, with the sign of the loop's sense).
class NormalField {
 public:
  /// loop: >= 3 distinct points, the first not repeated; either sense. Throws Error for a
  /// degenerate loop (repeated consecutive points, zero area).
  explicit NormalField(std::vector<Point> loop);
  double length() const { return cumulative_.back(); }
  /// Normal angle at s smoothed by the triangular kernel (1 - |u| / w) / w, |u| < w; w = 0:
  /// the edge's normal (the mean of the two at a vertex).
  double angle(double s, double w) const;
  Point direction(double s, double w) const;
  /// +1 for a counter-clockwise loop, -1 for clockwise.
  int sense() const { return sense_; }

 private:
  double unwrapped(double s) const;  // piecewise-constant raw angle with the periodic trend
  std::vector<Point> p_;
  std::vector<double> cumulative_;  // arc length at the vertices, size n + 1
  std::vector<double> phi_;         // unwrapped normal angle of edge k (vertex k to k + 1)
  double turn_ = 0.0;               // angle change once round (+-2 pi)
  int sense_ = 1;
};

/// Points of near-body layers: rows[j][i] = P_i + d_ij nu(s_i, beta d_ij) for body point i at
/// polyline arc length s_i, with heights d_ij (rows j = 0 .. heights.size() - 1, per point i
/// when heights[j] has one value per body point, else heights[j][0] for all). Row 0 should
/// have height 0 (the body).
std::vector<std::vector<Point>> march_layers(const NormalField& field, std::span<const Point> body,
                                             std::span<const double> body_arclength,
                                             const std::vector<std::vector<double>>& heights, double beta);

/// For each interior point g in `points` (others are skipped), the control (phi, psi) at its
/// host's local point for which the generation equations hold exactly with the current
/// stencil of xy. Throws NumericalError naming the point if its stencil is degenerate (zero
/// Jacobian).
void reproducing_control(const Linking& linking, const Coordinates& xy, std::span<const int> points,
                         ControlSet& control);

/// Barycentric initial fill: every point that is not `known` is placed at the mean of its
/// cell-edge neighbours (one sparse solve): a starting grid for the elliptic generator. When
/// the known points are the boundary of a convex region this is Tutte's embedding, which
/// never folds; with known points inside (held layers) it is not guaranteed. known has one
/// flag per global point; throws Error if some free points connect to no known point.
void barycentric_fill(const Linking& linking, std::span<const char> known, Coordinates& xy);

}  // namespace segwave::grid
