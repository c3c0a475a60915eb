#pragma once
/// The Dirichlet-to-Neumann step on a segmented grid: the SurfaceSolver that moves the
/// free-surface sides to the stage's eta (MovingGrid: grid regenerated, warm start),
/// assembles and factorises the conservative Laplace operator (flow::LaplaceSolver,
/// symbolic analysis once), solves with phi = phi_s on the surface, d(phi)/dn = -U n_x on
/// body sides and 0 on the other fixed sides, and returns W = phi_y at the stations
/// (one-sided second-order differences in the grid). Non-lifting bodies only: no wake
/// cut, circulation 0 (the lifting case with the unsteady Kutta condition is future work).
#include <memory>
#include <vector>

#include "segwave/coupling/free_surface.hpp"
#include "segwave/coupling/moving_grid.hpp"
#include "segwave/flow/laplace.hpp"

namespace segwave::coupling {

struct FlowSurfaceOptions {
  std::vector<SurfaceSide> surface;       ///< fixed sides that form the free surface
  std::vector<SurfaceSide> body;          ///< fixed sides with the body condition
  grid::GenerationOptions generation;     ///< grid regeneration at every stage
};

class FlowSurfaceSolver : public SurfaceSolver {
 public:
  FlowSurfaceSolver(grid::GridSpec spec, FlowSurfaceOptions options);
  SurfaceFlow solve(const FreeSurfaceState& state, double U) override;

  const MovingGrid& grid() const { return *grid_; }
  /// Stations of the free surface (its points' x, increasing).
  const std::vector<double>& stations() const { return grid_->stations(); }
  /// Potential of the last solve, per global point.
  const std::vector<double>& potential() const { return phi_; }
  /// Counters for the benchmark: stages solved, grid iterations, seconds per part.
  struct Timing {
    long stages = 0;
    long grid_iterations = 0;
    double regenerate_seconds = 0.0, assemble_seconds = 0.0, solve_seconds = 0.0;
  };
  const Timing& timing() const { return timing_; }

 private:
  FlowSurfaceOptions options_;
  std::unique_ptr<MovingGrid> grid_;
  std::unique_ptr<flow::LaplaceSolver> laplace_;
  std::vector<char> is_body_edge_;
  std::vector<double> phi_;
  Timing timing_;
};

}  // namespace segwave::coupling
