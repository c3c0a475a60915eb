#pragma once
/// Steady potential flow past a body in a stream U (+x), with a wake cut and the Kutta
/// condition (or a prescribed circulation): phi = phi_0 + J phi_1 from one factorisation,
/// phi_0 the flow with no circulation (jump 0), phi_1 the unit-jump solution, J fixed by
/// the Kutta condition. Far-field "vortex" sides carry phi = Gamma theta / (2 pi) (a
/// point vortex at vortex_centre, theta measured from the cut in the body's sense), so
/// both the cut and the far field are linear in J.
#include <vector>

#include "segwave/flow/derived.hpp"
#include "segwave/flow/lifting.hpp"

namespace segwave::flow {

struct SteadyCase {
  double U = 1.0;
  /// Per fixed side; Vortex sides carry phi = J theta / (2 pi) about vortex_centre, theta
  /// measured from the cut's far end in the body's sense.
  BoundaryConditions conditions;
  /// The body loop (its forces and surface; vortex sense +1 without a body), the cut from
  /// the trailing edge (point 0 of the body) to the far field over one or more connections
  /// (one jump J on all of it), the Kutta condition or the circulation below.
  LiftingBody body;
  double circulation = 0.0;    ///< counter-clockwise, imposed without the Kutta condition
  grid::Point vortex_centre{0.0, 0.0};
  double chord = 1.0;          ///< reference length of the coefficients
};

struct SteadyResult {
  Potential potential;      ///< phi (A-side values on the cut) and the cut's jumps
  double jump = 0.0;        ///< the cut's jump J = phi_B - phi_A
  double circulation = 0.0;          ///< counter-clockwise, from J
  double surface_circulation = 0.0;  ///< counter-clockwise, integral of vt along the body
  double lift_coefficient = 0.0;     ///< pressure integration, force along y / (U^2 chord / 2)
  double drag_coefficient = 0.0;     ///< along x
  double kutta_joukowski_lift = 0.0; ///< -2 Gamma / (U chord)
  BodySurface surface;
  PointField velocity;     ///< total velocity (U + phi_x, phi_y) at every point
  std::vector<double> cp;  ///< 1 - |V|^2 / U^2 at every point
  int unknowns = 0;
  double assemble_seconds = 0.0;  ///< assembly + numeric factorisation
  double solve_seconds = 0.0;     ///< right-hand sides, solves, Kutta, derived quantities
};

class SteadySolver {
 public:
  /// Topology (and the symbolic factorisation). The linking must outlive the solver.
  SteadySolver(const grid::Linking& linking, SteadyCase problem);
  /// Assembles and factorises for this geometry and solves.
  SteadyResult solve(const grid::Coordinates& xy);
  const LaplaceSolver& laplace() const { return lifting_.laplace(); }
  const SteadyCase& problem() const { return case_; }

 private:
  SteadyCase case_;
  LiftingProblem lifting_;
};

}  // namespace segwave::flow
