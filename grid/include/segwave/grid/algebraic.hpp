#pragma once
/// Algebraic grid generation (the algebraic mesh generation report):
/// transfinite interpolation (Gordon-Hall / Coons) and the multi-surface transformation.
///
/// Conventions: a StructuredPoints holds ni x nj points, index k = i + ni * j (i fastest),
/// i = 0..ni-1 along xi (west to east), j = 0..nj-1 along eta (south to north).
/// Boundary arrays are given in INMESH *normal order*: south and north west -> east (ni points),
/// west and east south -> north (nj points). Corners must agree (shared points).
#include <functional>
#include <span>
#include <vector>

#include "segwave/grid/spec.hpp"

namespace segwave::grid {

/// ni x nj points, i fastest (k = i + ni * j).
struct StructuredPoints {
  int ni = 0;
  int nj = 0;
  std::vector<double> x;  ///< size ni*nj
  std::vector<double> y;  ///< size ni*nj

  std::size_t index(int i, int j) const { return static_cast<std::size_t>(i) + static_cast<std::size_t>(ni) * static_cast<std::size_t>(j); }
  Point at(int i, int j) const { return {x[index(i, j)], y[index(i, j)]}; }
};

/// Transfinite interpolation (Gordon-Hall, bilinear blending; the Coons patch) of four boundary
/// point arrays in normal order. The interior parameter of each point is the normalised
/// arc length along the boundaries (averaged linearly between opposite sides), so that
/// boundary point spacing is carried into the interior; with `arclength_blending = false`
/// the uniform index parameters i/(ni-1), j/(nj-1) are used (exact for bilinear maps).
/// Requires south.size() == north.size() >= 2, west.size() == east.size() >= 2 and matching
/// corners (within 1e-9 of the boundary size); throws segwave::Error naming the corner otherwise.
/// The result reproduces the boundaries exactly.
StructuredPoints transfinite_interpolation(std::span<const Point> south, std::span<const Point> north,
                                           std::span<const Point> west, std::span<const Point> east,
                                           bool arclength_blending = false);

// ---------------------------------------------------------------------------------------------
// Multi-surface transformation (Eiseman; the algebraic mesh generation report, equations 1-27).
//
// N parametrised surfaces (curves in 2D) P_1(t) .. P_N(t) are sampled at the same ni values of
// the surface parameter t: surfaces[k][i] = P_{k+1}(t_i). P_1 and P_N are the bounding surfaces,
// the others intermediate control surfaces (not coordinate lines). With N-1 interpolants psi_k
// of the tangent directions P_{k+1} - P_k and their integrals G_k, the general form (eq 5) is
//   P(r, t) = P_1(t) + sum_{k=1}^{N-1} [G_k(r) / G_k(r_end)] (P_{k+1}(t) - P_k(t)).
// A "blending" below returns the N-1 normalised values g_k = G_k(r) / G_k(r_end).
// ---------------------------------------------------------------------------------------------

/// Equation 5 at one t: P_1 + sum_k g_k (P_{k+1} - P_k). surfaces_at_t.size() == g.size() + 1.
Point multi_surface_point(std::span<const Point> surfaces_at_t, std::span<const double> g);

/// Polynomial interpolants (eq 18) psi_k(r) = prod_{i != k} (r - r_i) on the partition
/// r_1 < ... < r_{N-1} of [0, 1], integrated exactly from 0 and normalised by their integral over
/// [0, 1] (eqs 4-5). N-1 = partition.size() values. {any one point}: the 2-surface form g = r
/// (eq 6); {0, 1}: the 3-surface form (eq 9); {0, 1/2, 1}: the 4-surface form (eq 12).
/// Throws if the partition is not strictly increasing or an integral over [0, 1] vanishes.
std::vector<double> polynomial_blending(std::span<const double> partition, double r);

/// Local piecewise-linear interpolants (eqs 19-21) on the uniform partition r_k = k,
/// k = 1..N-1, normalised to unit integral, and their integrals G_k (eqs 22-24); r in [1, N-1].
/// Returns the N-1 values G_1(r) .. G_{N-1}(r) (already normalised: G_k(N-1) = 1). Only G_k and
/// G_{k+1} of the interval k <= r <= k+1 are strictly between 0 and 1 (eq 25). Requires N >= 3.
std::vector<double> local_linear_blending(int n_surfaces, double r);

/// Grid of the multi-surface transformation: i along t (ni = surfaces[0].size()), j along the
/// given r values (nj = r_values.size()); blending(r) returns the N-1 values g_k.
StructuredPoints multi_surface_grid(std::span<const std::vector<Point>> surfaces, std::span<const double> r_values,
                                    const std::function<std::vector<double>(double)>& blending);

/// Closed forms, r in [0, 1]: eq 6, P_1 + r (P_2 - P_1).
Point two_surface(Point p1, Point p2, double r);
/// Eq 9: P_1 + r (2 - r) (P_2 - P_1) + r^2 (P_3 - P_2).
Point three_surface(Point p1, Point p2, Point p3, double r);
/// Eq 12: P_1 + r (6 - 9 r + 4 r^2) (P_2 - P_1) + r^2 (3 - 2 r) (P_3 - P_2) + r^2 (4 r - 3) (P_4 - P_3).
Point four_surface(Point p1, Point p2, Point p3, Point p4, double r);
/// Eq 17 (Hermite cubic): (1 - 3r^2 + 2r^3) P(0) + r^2 (3 - 2r) P(1) + r (1 - r)^2 P_r(0) - r^2 (1 - r) P_r(1).
/// Equivalent to eq 12 with P_2 = P(0) + P_r(0) / 6, P_3 = P(1) - P_r(1) / 6 (eq 16).
Point hermite_cubic(Point p0, Point p1, Point dp0, Point dp1, double r);

/// Smith and Weigel's form: eq 17 with P_r at both boundaries along the boundary normals, so
/// that the r-lines leave both boundaries orthogonally. inner and outer have ni points each (same
/// t); the unit normals are computed from the point arrays (central differences, one-sided at the
/// ends) and oriented from inner towards outer; magnitudes m0, m1 > 0 (length units) scale
/// P_r(0) = m0 n_inner and P_r(1) = m1 n_outer. Grid: i along t, j along r_values in [0, 1].
StructuredPoints hermite_orthogonal_grid(std::span<const Point> inner, std::span<const Point> outer,
                                         std::span<const double> r_values, double m0, double m1);

/// The report's worked example (Figures 7-9, Table 1): the 7 control surfaces of the transition
/// from the Cartesian system below the line l(t) = (2t - 1, 0) to the polar system beyond the arc
/// sqrt(2) u(t), u(t) = (-cos theta, sin theta), theta = (2t + 1) pi / 4, at the surface parameter
/// t: P_1..P_4 = l - (0, 5/2), l - (0, 2), l - (0, 1), l; P_5..P_7 = sqrt 2 u, (1 + sqrt 2) u,
/// (3/2 + sqrt 2) u. (The OCR garbles the offsets; these follow from the report's uniformity
/// conditions 2 C_1 = C_2 = C_3 and C_5 = 2 C_6 with T = (0, 1) and w = u, eqs 30-38.)
std::vector<Point> cartesian_polar_surfaces(double t);
/// The example grid: ni points in t on [0, 1] (i), nj points in r on [1, 6] (j), local linear
/// blending of the 7 surfaces. The report's mesh is 9 x 21 in (t, r).
StructuredPoints cartesian_polar_example(int ni = 9, int nj = 21);

}  // namespace segwave::grid
