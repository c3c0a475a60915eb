#pragma once
/// Steady potential flow past a body in a stream U (+x), with a wake cut and the Kutta
/// condition (or a prescribed circulation): phi = phi_0 + J phi_1 from one factorisation,
/// phi_0 the flow with no circulation (jump 0), phi_1 the unit-jump solution, J fixed by
/// the Kutta condition. Far-field "vortex" sides carry phi = Gamma theta / (2 pi) (a
/// point vortex at vortex_centre, theta measured from the cut in the body's sense), so
/// both the cut and the far field are linear in J.
#include <array>
#include <optional>
#include <vector>

#include "segwave/flow/derived.hpp"
#include "segwave/flow/laplace.hpp"

namespace segwave::flow {

/// Condition of one fixed side.
struct SideBc {
  enum class Kind {
    Wall,       ///< d(phi)/dn = 0 (default)
    Body,       ///< d(phi)/dn = -U n_x (no flow through the body)
    Flux,       ///< d(phi)/dn = value (outward)
    Potential,  ///< phi = value
    Vortex      ///< phi = Gamma theta / (2 pi) about SteadyCase::vortex_centre
  };
  Kind kind = Kind::Wall;
  double value = 0.0;
};
using SideBcs = std::vector<std::array<SideBc, 4>>;

struct SteadyCase {
  double U = 1.0;
  SideBcs sides;             ///< per segment, indexed by side_index()
  /// The body is this fixed side (a closed loop for a lifting body); none: no surface,
  /// forces or Kutta condition (vortex sense +1).
  std::optional<grid::SideRef> body = grid::SideRef{0, grid::Side::South};
  std::vector<grid::SideRef> body_continuations;  ///< further sides continuing the body loop (body_surface)
  std::optional<grid::SideRef> cut;  ///< from the trailing edge (point 0 of the body) towards the far field
  /// Further cuts continuing `cut` across other connections to the far field (a cut line
  /// crossing several segments); each carries the same jump J (steady). Consecutive pieces
  /// share their end points, whose jumps must agree.
  std::vector<grid::SideRef> cut_continuations;
  bool kutta = true;           ///< else the circulation below is imposed
  double circulation = 0.0;    ///< counter-clockwise, used when !kutta
  grid::Point vortex_centre{0.0, 0.0};
  double chord = 1.0;               ///< reference length of the coefficients
  bool sharp_trailing_edge = true;  ///< one-sided surface differences at the trailing edge
};

struct SteadyResult {
  std::vector<double> phi;  ///< per global point (A-side values on the cut)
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
  const LaplaceSolver& laplace() const { return laplace_; }
  const SteadyCase& problem() const { return case_; }

 private:
  SteadyCase case_;
  LaplaceSolver laplace_;
};

}  // namespace segwave::flow
