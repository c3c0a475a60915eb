#pragma once
/// Derived quantities of a potential solution: velocity at grid points, surface velocity
/// and pressure coefficient on a body, forces by pressure integration, circulation.
#include <vector>

#include "segwave/flow/laplace.hpp"

namespace segwave::flow {

/// phi seen from local point p: the stored value plus the jump of every cut whose side
/// sigma belongs to p's segment, at depth 0 or 1 of sigma (the B side's view across the cut).
double local_value(const LaplaceSolver& solver, const Potential& potential, const grid::LocalPoint& p);

/// Gradient of phi at every global point from the metric terms in computational space:
/// central differences in the host segment for interior points, one-sided second-order
/// differences across segment edges for fixed points (first local copy), and a linear
/// least-squares fit over the edge neighbours for irregular junction points (first order).
struct PointField {
  std::vector<double> x, y;
};
PointField point_gradient(const LaplaceSolver& solver, const grid::Coordinates& xy, const Potential& potential);

/// Integrals over a vertical section x = x0 of a grid, from its lowest crossing to its
/// highest (a free-surface grid: the bottom to the surface), of a stream U along +x plus a
/// gradient field (phi_x, phi_y) given at every global point (point_gradient), interpolated
/// bilinearly in each unique cell (Linking::cells(), the cell's bilinear map inverted) and
/// integrated over each cell's chord of the line by 4-point Gauss-Legendre; where cells
/// overlap, each stretch of the line is taken from one of them. Junction polygons are not
/// covered: a line through one is a gap.
/// With u = U + phi_x, v = phi_y and the steady Bernoulli pressure of a stream that is
/// uniform at y < 0 under a still surface y = 0 where p = 0,
///   p / rho = U^2 / 2 - (u^2 + v^2) / 2 - g y,
/// mass = int u dy (m^2/s) and flow_force = int (p / rho + u^2) dy (m^3/s^2). In a steady
/// flow the x-force on the body between two sections a < b (per unit span / rho) is
/// flow_force(a) - flow_force(b), and mass(a) = mass(b); see momentum_flux_drag.
struct SectionFlux {
  double x = 0.0;
  double bottom = 0.0, top = 0.0;  ///< the line's lowest and highest crossing of the grid
  double mass = 0.0;
  double flow_force = 0.0;
};
/// The integrals at each of the sections x0 (any order). Throws segwave::Error if a line
/// misses the grid or crosses a gap in it (e.g. a body).
std::vector<SectionFlux> section_fluxes(const grid::Linking& linking, const grid::Coordinates& xy,
                                        const PointField& gradient, const std::vector<double>& x0, double U,
                                        double gravity);

/// The x-force on what lies between an upstream section a and a downstream one b, per unit
/// span / rho, from the momentum balance of a steady flow: flow_force(a) - flow_force(b) -
/// U (mass(a) - mass(b)). In a steady flow the mass fluxes are equal and the last term is
/// zero; in an unsteady one it is the rate of change of the U-momentum between the sections
/// (U times the rate of change of their volume), so the difference is exact for a steady
/// state and free of the volume's change otherwise. Equivalently, with u' = phi_x, the
/// difference of int (u'^2 - v^2) / 2 dy - g top^2 / 2 between b and a.
double momentum_flux_drag(const SectionFlux& upstream, const SectionFlux& downstream, double U);

/// A body on a fixed side, points k = 0..N in side order. If the side closes on itself
/// (an O-grid's self-matched East/West), the loop stops where the first point recurs, so
/// point N is point 0 seen from the B side of the cut (phi_N = phi_0 + jump).
struct BodySurface {
  std::vector<int> points;           ///< global indices, k = 0..N
  std::vector<double> x, y, s, phi;  ///< coordinates, arc length from point 0, phi seen along the loop
  std::vector<double> tx, ty;        ///< unit tangent in increasing k
  std::vector<double> vt;            ///< tangential velocity U t_x + dphi/ds (signed, increasing k)
  std::vector<double> cp;            ///< 1 - vt^2 / U^2 (the normal velocity vanishes by the body condition)
  bool closed = false;
  double orientation = 1.0;          ///< +1: the loop runs counter-clockwise
};
/// The points of a body along fixed sides in order (one side, or e.g. the upper and the
/// lower half of an O-ring of two segments): each piece continues where it overlaps the
/// previous one (its first point must be on the previous piece), and the loop stops where
/// point 0 recurs. Topology only; throws segwave::Error naming the side that does not
/// continue the loop or a loop of fewer than 4 points.
struct BodyLoop {
  std::vector<int> points;               ///< global indices, k = 0..N
  std::vector<grid::LocalPoint> local;   ///< the local point each value is seen from
  bool closed = false;
};
BodyLoop body_loop(const grid::Linking& linking, const std::vector<grid::SideRef>& pieces);

/// How the surface derivatives treat the loop's ends: SharpEdge, the loop ends at a sharp
/// trailing edge (one-sided differences at k = 0 and N: the velocity differs on both
/// sides); Smooth, a closed loop is differenced periodically across its closing point.
enum class LoopEnds { SharpEdge, Smooth };

/// The body surface of a potential along a loop.
BodySurface body_surface(const LaplaceSolver& solver, const grid::Coordinates& xy, const Potential& potential,
                         const BodyLoop& loop, double U, LoopEnds ends);

/// Force coefficients from the pressure on the body polygon (trapezoidal cp on each edge):
/// C_F = -(1 / chord) sum cp n ds, n out of the body. Stream in +x: drag = x, lift = y.
/// circulation: counter-clockwise, the trapezoidal integral of vt along the loop.
struct Forces {
  double cx = 0.0, cy = 0.0;
  double circulation = 0.0;
};
Forces pressure_forces(const BodySurface& surface, double chord);

}  // namespace segwave::flow
