#pragma once
/// A body in the potential flow and its lift: the body loop (fixed sides in order, from
/// the trailing edge), the wake cut (M connections in order, from the trailing edge), and
/// the Kutta condition. The steady solver and the free-surface solver both solve through
/// this class (docs/design.md, "The flow problem").
///
/// The cut's jump is J(k) = a(k) + Gamma b(k) along the cut (wake point k, trailing edge
/// first), with a and b given: a steady body has a = 0, b = 1 (a uniform jump); the
/// time-dependent wake has a = the jump carried from the step's start and b = the share
/// of the circulation shed within the stage. phi is linear in the jump, so two right-hand
/// sides with one factorisation give phi = phi_0 + Gamma phi_1, and Gamma follows from
/// the Kutta condition: equal and opposite tangential velocity at the two body points next
/// to the trailing edge (k = 1 and N - 1 of the loop), equal pressure there. Its unsteady
/// form, dJ/dt = -(q_B^2 - q_A^2) / 2, holds the circulation back further on the hydrofoil
/// grids (Gamma / Gamma_steady 0.36 against 0.50 one semichord after an impulsive start,
/// Wagner 0.59; docs/coupling.md), so the steady form is used at every stage.
#include <string>
#include <vector>

#include "segwave/flow/conditions.hpp"
#include "segwave/flow/derived.hpp"
#include "segwave/flow/laplace.hpp"
#include "segwave/flow/potential.hpp"

namespace segwave::flow {

/// Where the body and its wake are.
struct LiftingBody {
  /// Fixed sides of the body loop in order, each starting on the previous one; a lifting
  /// body starts at its trailing edge. Empty: no body (no surface, forces or circulation).
  std::vector<grid::SideRef> sides;
  /// Wake cut pieces, each the M connection named by the segment on the cut's B side,
  /// from the trailing edge (the first point of the first piece) on. Empty: no circulation.
  std::vector<grid::SideRef> cut;
  /// The circulation from the Kutta condition (needs a body starting at the cut's first
  /// point); otherwise the jump is given to every solve.
  bool kutta = true;
  bool sharp_trailing_edge = true;  ///< one-sided surface differences at the ends of the loop
};

/// The result of a lifting solve.
struct LiftingSolution {
  Potential potential;  ///< phi_0 + J phi_1, jumps a + J b per cut piece
  double jump = 0.0;    ///< J, the multiplier of phi_1 (the trailing-edge jump when b(0) = 1); 0 without a cut
  BodySurface body;     ///< the body loop of `potential` (empty without a body)
};

class LiftingProblem {
 public:
  /// The Laplace operator of the linking with these conditions and the body's cut
  /// (topology and symbolic factorisation), the body loop and the cut joined over its
  /// pieces. Throws InputError (source: the input's name, for the message) listing every
  /// body side that is not fixed and every cut piece that is not matched, or naming a cut
  /// piece that does not start on the previous one; with the Kutta condition also a cut
  /// without a body or one that does not start at the body loop's first point. The
  /// linking must outlive the problem.
  LiftingProblem(const grid::Linking& linking, BoundaryConditions conditions, LiftingBody body,
                 const std::string& source = "");

  LaplaceSolver& laplace() { return laplace_; }
  const LaplaceSolver& laplace() const { return laplace_; }
  const LiftingBody& body() const { return body_; }
  bool has_body() const { return !body_.sides.empty(); }
  bool lifting() const { return !body_.cut.empty(); }

  /// Global points of the cut over all pieces, trailing edge first, each once (consecutive
  /// pieces share their overlap points).
  const std::vector<int>& wake_points() const { return wake_points_; }
  /// Per cut piece (the LaplaceSolver's cuts), the jump at its points from one value per
  /// wake point.
  std::vector<std::vector<double>> piece_jumps(const std::vector<double>& wake) const;

  /// The body loop's surface of a potential (U: the stream in the tangential velocity).
  BodySurface body_surface(const grid::Coordinates& xy, const Potential& potential, double U) const;

  /// Solves d0 (the flow at J = 0: its jumps are a) and, with a cut, d1 (its jumps are b,
  /// nothing else that phi_0 carries) with the factorisation of the last assembly, then
  /// J from the Kutta condition, or J = imposed_jump without it. Without a cut only d0 is
  /// solved. Throws NumericalError if the Kutta condition is singular.
  LiftingSolution solve(const grid::Coordinates& xy, const LaplaceData& d0, const LaplaceData& d1, double U,
                        double imposed_jump = 0.0) const;

 private:
  LiftingBody body_;
  LaplaceSolver laplace_;
  BodyLoop loop_;
  std::vector<int> wake_points_;
  std::vector<std::vector<int>> wake_index_;  ///< per piece and cut point: index into wake_points_
};

}  // namespace segwave::flow
