#pragma once
/// The Dirichlet-to-Neumann step on a segmented grid: the SurfaceSolver that moves the
/// free-surface sides to the stage's eta (MovingGrid: grid regenerated, warm start),
/// assembles and factorises the conservative Laplace operator (flow::LaplaceSolver,
/// symbolic analysis once), solves with phi = phi_s on the surface, d(phi)/dn = -U n_x on
/// body sides and 0 on the other fixed sides, and returns W = phi_y at the stations
/// (from the variationally consistent surface flux, LaplaceSolver::reaction).
///
/// Lifting bodies (docs/coupling.md, "Lifting bodies"): a wake cut from the trailing edge
/// to the downstream boundary (one or more M connections in order). Its jump is carried
/// with the stream, semi-Lagrangian along the cut: at a stage a time tau after the step's
/// start, the cut point at arc length s takes the start-of-step jump from s - d (d the
/// distance the stream travelled in tau); points with s < d take the circulation shed
/// since, linear in time between the start-of-step value and the stage's own. The stage's
/// bound circulation Gamma enters linearly (phi = phi_0 + Gamma phi_1, one factorisation,
/// two right-hand sides) and is fixed by the Kutta condition (equal and opposite
/// tangential velocity at the two body points next to the trailing edge). Unconditionally
/// stable for any time step, exact for a uniform stream up to the linear interpolation.
/// A stage far from its step's start (time - wake_time large) carries the trailing-edge
/// value over the whole cut: one solve then gives the steady lifting flow.
///
/// Forces (lift +y, drag +x, per unit span / rho, hydrostatics excluded) by integrating
/// p / rho = -(phi_t + |V|^2 / 2 - U^2 / 2) over the body polygon, at the first stage of
/// every step (stage time == wake time); phi_t at the body points (fixed in the body frame)
/// from the previous steps: second-order backward difference once two earlier steps of
/// the same length exist, first order after one, none at the first solve after a start or
/// a resume (the history is not checkpointed).
#include <functional>
#include <memory>
#include <vector>

#include "segwave/coupling/free_surface.hpp"
#include "segwave/coupling/moving_grid.hpp"
#include "segwave/flow/derived.hpp"
#include "segwave/flow/laplace.hpp"

namespace segwave::coupling {

/// Lumped arc length of each point of a polyline (half of each adjacent edge): the
/// mass that turns the consistent flux R_i at a surface point into d(phi)/dn.
std::vector<double> lumped_lengths(const grid::Coordinates& xy, const std::vector<int>& points);

struct FlowSurfaceOptions {
  std::vector<SurfaceSide> surface;       ///< fixed sides that form the free surface
  /// Fixed sides with the body condition. For forces and the Kutta condition they must
  /// form the body loop in order (each piece starting on the previous one; a lifting body
  /// starting at the trailing edge).
  std::vector<SurfaceSide> body;
  /// Wake cut pieces (1-based segment, side of the M connection whose segment is the B
  /// side), from the trailing edge (first point of the first piece) to the downstream end;
  /// empty: a non-lifting body (no circulation).
  std::vector<SurfaceSide> wake;
  bool sharp_trailing_edge = true;        ///< one-sided body differences at the loop's ends
  /// U(t): the distance the wake travels within a stage (empty: U of the stage times tau).
  std::function<double(double)> speed;
  grid::GenerationOptions generation;     ///< grid regeneration at every stage
  flow::LaplaceSolveOptions laplace;      ///< the Laplace solves of every stage
};

class FlowSurfaceSolver : public SurfaceSolver {
 public:
  FlowSurfaceSolver(grid::GridSpec spec, FlowSurfaceOptions options);
  SurfaceFlow solve(const FreeSurfaceState& state, double U) override;

  const MovingGrid& grid() const { return *grid_; }
  /// Stations of the free surface (its points' x, increasing).
  const std::vector<double>& stations() const { return grid_->stations(); }
  /// Potential of the last solve, per global point (A-side values on the cut).
  const std::vector<double>& potential() const { return phi_; }
  /// The body loop of the last solve (empty points if there is no body).
  const flow::BodySurface& body_surface() const { return body_; }
  bool lifting() const { return !options_.wake.empty(); }
  /// Unknowns of the Laplace system (points not on the free surface).
  int n_unknowns() const { return laplace_->n_unknowns(); }
  const flow::LaplaceSolver& laplace() const { return *laplace_; }
  /// Number of points of the wake cut (the size of FreeSurfaceState::wake_jump).
  int n_wake_points() const { return static_cast<int>(wake_points_.size()); }
  /// Counters for the benchmark: stages solved, grid iterations, seconds per part.
  struct Timing {
    long stages = 0;
    long grid_iterations = 0;
    double regenerate_seconds = 0.0, assemble_seconds = 0.0, solve_seconds = 0.0;
  };
  const Timing& timing() const { return timing_; }

 private:
  /// Per cut piece, the jump vector from the unified wake vector.
  std::vector<std::vector<double>> piece_jumps(const std::vector<double>& unified) const;
  void forces(double time, SurfaceFlow& out);

  FlowSurfaceOptions options_;
  std::unique_ptr<MovingGrid> grid_;
  std::unique_ptr<flow::LaplaceSolver> laplace_;
  std::vector<char> is_body_edge_;
  std::vector<flow::BodySide> body_pieces_;
  std::vector<int> wake_points_;                 ///< global points of the cut, trailing edge first
  std::vector<std::vector<int>> wake_index_;     ///< per piece and cut point: index into wake_points_
  std::vector<double> phi_;
  std::vector<std::vector<double>> jumps_;       ///< per piece, of the last solve
  flow::BodySurface body_;
  struct Sample {
    double time = 0.0;
    std::vector<double> phi;  ///< body loop values
  };
  std::vector<Sample> history_;                  ///< body loop at the last step starts (newest last)
  Timing timing_;
};

}  // namespace segwave::coupling
