#pragma once
/// Linear Dirichlet-to-Neumann operator of a rectangular tank 0 < x < L, depth D, with
/// walls at both ends and a flat bottom: for phi_s = sum a_k cos(k pi x / L),
/// W = sum a_k (k pi / L) tanh(k pi D / L) cos(k pi x / L), evaluated at y = 0. Exact for
/// the linearised problem; checks the free-surface time integration on its own.
#include "segwave/coupling/free_surface.hpp"

namespace segwave::coupling {

class TankDtN : public SurfaceSolver {
 public:
  /// Stations must be x_j = j L / N, j = 0..N (N >= 2).
  TankDtN(double length, double depth, int n_intervals);
  SurfaceFlow solve(const FreeSurfaceState& state, const Stage& stage) override;
  /// The stations of this tank.
  std::vector<double> stations() const;

 private:
  double length_, depth_;
  int n_;
  std::vector<double> matrix_;  ///< (N+1) x (N+1), row major: W = M phi_s
};

}  // namespace segwave::coupling
