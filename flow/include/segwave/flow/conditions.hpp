#pragma once
/// Boundary conditions of the potential on the fixed sides of a segmented grid: the one
/// vocabulary of the Laplace operator, the steady solver and the free-surface solver
/// (docs/design.md, "The flow problem"). n is the unit normal out of the fluid, U the
/// stream speed along +x.
#include <array>
#include <vector>

#include "segwave/core/error.hpp"
#include "segwave/grid/spec.hpp"

namespace segwave::flow {

/// The condition on one fixed side.
struct SideCondition {
  enum class Kind {
    Wall,       ///< d(phi)/dn = 0 (default)
    Body,       ///< d(phi)/dn = -U n_x: no flow through the body
    Flux,       ///< d(phi)/dn = value
    Potential,  ///< phi given: `value` (steady cases) or per point (the free surface's phi_s)
    Vortex      ///< phi = Gamma theta / (2 pi) about the steady case's vortex centre
  };
  Kind kind = Kind::Wall;
  double value = 0.0;  ///< Flux: d(phi)/dn; Potential: phi (where the data give no per-point values)

  /// Potential and Vortex sides fix phi (Dirichlet); the others its normal derivative.
  bool dirichlet() const { return kind == Kind::Potential || kind == Kind::Vortex; }
  /// d(phi)/dn on a Neumann side where the outward normal has x-component nx.
  double normal_derivative(double U, double nx) const {
    if (kind == Kind::Body) return -U * nx;
    if (kind == Kind::Flux) return value;
    return 0.0;
  }
};

/// The condition of every side of every segment, Wall unless set. Only fixed sides are
/// read; a condition on a matched side is ignored.
class BoundaryConditions {
 public:
  BoundaryConditions() = default;
  explicit BoundaryConditions(int n_segments) : sides_(static_cast<std::size_t>(n_segments)) {}

  int n_segments() const { return static_cast<int>(sides_.size()); }
  SideCondition& operator[](grid::SideRef side) {
    SEGWAVE_ASSERT(side.segment >= 0 && side.segment < n_segments());
    return sides_[static_cast<std::size_t>(side.segment)][grid::side_index(side.side)];
  }
  const SideCondition& operator[](grid::SideRef side) const {
    SEGWAVE_ASSERT(side.segment >= 0 && side.segment < n_segments());
    return sides_[static_cast<std::size_t>(side.segment)][grid::side_index(side.side)];
  }
  /// Gives every listed side the condition.
  void set(const std::vector<grid::SideRef>& sides, SideCondition condition) {
    for (const grid::SideRef& s : sides) (*this)[s] = condition;
  }

 private:
  std::vector<std::array<SideCondition, 4>> sides_;
};

}  // namespace segwave::flow
