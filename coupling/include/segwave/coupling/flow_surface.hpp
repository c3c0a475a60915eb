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
/// with the stream (transport_wake), and the stage's bound circulation Gamma, which enters
/// linearly (flow::LiftingProblem: phi = phi_0 + Gamma phi_1, one factorisation, two
/// right-hand sides), is fixed by the Kutta condition. Unconditionally stable for any time
/// step, exact for a uniform stream up to the linear interpolation. A stage far from its
/// step's start (a long travel) carries the trailing-edge value over the whole cut: one
/// solve then gives the steady lifting flow.
///
/// Forces are not part of a solve: PressureForces evaluates them after a step from the
/// solve at the step's start, with the phi_t history as its own explicit state.
#include <memory>
#include <optional>
#include <vector>

#include "segwave/coupling/free_surface.hpp"
#include "segwave/coupling/moving_grid.hpp"
#include "segwave/flow/lifting.hpp"

namespace segwave::coupling {

/// Lumped arc length of each point of a polyline (half of each adjacent edge): the
/// mass that turns the consistent flux R_i at a surface point into d(phi)/dn.
std::vector<double> lumped_lengths(const grid::Coordinates& xy, const std::vector<int>& points);

/// The wake's jump at a stage, linear in the stage's trailing-edge circulation Gamma:
/// jump(k) = carried[k] + Gamma shed[k] at the cut points of arc length s[k] from the
/// trailing edge (s[0] = 0, increasing), semi-Lagrangian along the cut. A point with
/// s >= travel takes the start-of-step jump at s - travel (linear interpolation); one
/// with s < travel was shed within the stage, at the fraction 1 - s / travel of its time:
/// carried = (s / travel) J0 (J0 the start-of-step trailing-edge value) and shed =
/// 1 - s / travel, linear in time between the two circulations. An empty start: no wake
/// yet (zero).
struct WakeStage {
  std::vector<double> carried;
  std::vector<double> shed;
};
WakeStage transport_wake(const std::vector<double>& s, const std::vector<double>& start_jump, double travel);

struct FlowSurfaceOptions {
  std::vector<grid::SideRef> surface;     ///< fixed sides that form the free surface
  /// The body: fixed sides with the body condition, in loop order for forces and the
  /// Kutta condition (each piece starting on the previous one; a lifting body starting at
  /// the trailing edge); the wake cut pieces from the trailing edge to the downstream end
  /// (empty: a non-lifting body, no circulation). The Kutta condition fixes the
  /// circulation at every stage.
  flow::LiftingBody body;
  grid::GenerationOptions generation;     ///< grid regeneration at every stage
  /// Converged grids the regeneration's start is predicted from (MovingGrid::set_prediction;
  /// below 2: the last grid).
  int grid_prediction = 4;
  flow::LaplaceSolveOptions laplace;      ///< the Laplace solves of every stage
};

class FlowSurfaceSolver : public SurfaceSolver {
 public:
  FlowSurfaceSolver(grid::GridSpec spec, FlowSurfaceOptions options);
  /// On a moving grid made by the caller (e.g. from a built grid, MovingGrid's second
  /// constructor) with options.surface as its surface.
  FlowSurfaceSolver(std::unique_ptr<MovingGrid> grid, FlowSurfaceOptions options);
  /// Moves the surface to state.eta, regenerates, solves and returns W; the wake from
  /// state.wake_jump (at stage.step_start) carried by stage.travel, U = stage.speed.
  SurfaceFlow solve(const FreeSurfaceState& state, const Stage& stage) override;

  const MovingGrid& grid() const { return *grid_; }
  /// Continues from a checkpoint's grid (MovingGrid::restore).
  void restore_grid(const grid::Coordinates& xy, const std::string& source) { grid_->restore(xy, source); }
  /// At a checkpoint: the next solve starts as a resumed run's does (MovingGrid::drop_factorisation,
  /// LaplaceSolver::forget_kept_factorisation).
  void drop_factorisation() {
    grid_->drop_factorisation();
    lifting_->laplace().forget_kept_factorisation();
  }
  /// Stations of the free surface (its points' x, increasing).
  const std::vector<double>& stations() const { return grid_->stations(); }
  /// Potential of the last solve (A-side values on the cut, the cut's jumps).
  const flow::Potential& potential() const { return potential_; }
  bool lifting() const { return lifting_->lifting(); }
  /// Unknowns of the Laplace system (points not on the free surface).
  int n_unknowns() const { return lifting_->laplace().n_unknowns(); }
  const flow::LaplaceSolver& laplace() const { return lifting_->laplace(); }
  /// Number of points of the wake cut (the size of FreeSurfaceState::wake_jump).
  int n_wake_points() const { return static_cast<int>(lifting_->wake_points().size()); }
  /// Counters for the benchmark: stages solved, grid iterations, seconds per part.
  struct Timing {
    long stages = 0;
    long grid_iterations = 0;
    double regenerate_seconds = 0.0, assemble_seconds = 0.0, solve_seconds = 0.0;
  };
  const Timing& timing() const { return timing_; }

 private:
  void set_up_problem();  // the boundary conditions and the lifting problem on grid_
  FlowSurfaceOptions options_;
  std::unique_ptr<MovingGrid> grid_;
  std::unique_ptr<flow::LiftingProblem> lifting_;
  flow::Potential potential_;
  Timing timing_;
};

/// Lift and drag per unit span / rho, hydrostatics excluded (m^3/s^2): lift along +y,
/// drag along +x (the wave resistance in a steady state).
struct BodyForces {
  double lift = 0.0;
  double drag = 0.0;
};

/// The pressure forces on the body over a run, p / rho = -(phi_t + vt^2 / 2 - U^2 / 2)
/// integrated over the body polygon (the constant drops out), evaluated after each step
/// from the solve at the step's start (StepFlows::start). phi_t at the body points, fixed
/// in the body frame, from the body potential at the earlier evaluations: second-order
/// backward differences once two earlier ones of the same interval exist, first order
/// after one, 0 at the first start. The history is this object's state (a checkpoint
/// carries it); surface solves neither read nor change it.
class PressureForces {
 public:
  struct Sample {
    double time = 0.0;
    std::vector<double> phi;  ///< body loop values
  };

  /// The forces of a flow solved at `time`; nullopt without a body. Records its body
  /// potential for the next evaluations; an evaluation at or before an earlier one's time
  /// (a repeated or resumed time) first drops those samples.
  std::optional<BodyForces> evaluate(double time, const SurfaceFlow& flow);

  /// The last two evaluations, newest last (for a checkpoint).
  const std::vector<Sample>& history() const { return history_; }
  /// Continues from a checkpoint's history.
  void restore(std::vector<Sample> history) { history_ = std::move(history); }

 private:
  std::vector<Sample> history_;  ///< the last two evaluations, newest last
};

}  // namespace segwave::coupling
