#pragma once
/// The free-surface initial-value problem on fixed x stations (semi-Lagrangian in y),
/// in the body frame of docs/design.md: stream U(t) in +x, gravity g in -y, still water y = 0.
///
///   eta_t   = W (1 + eta_x^2) - (U + phi_s,x) eta_x                     - nu(x) eta
///   phi_s,t = -U phi_s,x - phi_s,x^2 / 2 - g eta + W^2 (1 + eta_x^2) / 2 - nu(x) phi_s
///
/// W = phi_y at the surface comes from a SurfaceSolver (the Dirichlet-to-Neumann step:
/// for the full problem, move the free-surface side, regenerate the grid, solve Laplace
/// with phi = phi_s on it, differentiate). nu is the damping of the numerical beaches.
/// Units: SI (m, s, m/s) unless a case scales them; eta, x in metres.
///
/// The split follows MFEM's ODESolver / TimeDependentOperator: FreeSurfaceIntegrator is
/// the time integrator, a SurfaceSolver evaluates the operator at one stage, and the
/// Stage record carries everything the stage depends on besides the state (the step's
/// start, the stage's time and index, U(t) there, the stream's travel since the step's
/// start and the surface slopes), so a solve is a function of (state, stage) alone.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "segwave/flow/derived.hpp"

namespace segwave::coupling {

/// Everything that evolves. x is fixed and strictly increasing.
struct FreeSurfaceState {
  double time = 0.0;
  long step = 0;
  std::vector<double> x;      ///< stations (m)
  std::vector<double> eta;    ///< elevation (m)
  std::vector<double> phi_s;  ///< surface potential (m^2/s)
  double circulation = 0.0;   ///< Gamma of a lifting body (m^2/s, counter-clockwise), set by the surface solver
  /// [phi] = phi_B - phi_A at the points of the wake cut from the trailing edge (index 0,
  /// where it equals the bound circulation in the cut's sense) to the downstream end, at
  /// `time` (inside a step: at the step's start, Stage::step_start); empty: no wake yet
  /// (all zero). Carried by the surface solver.
  std::vector<double> wake_jump;
};

/// Where a surface solve sits in its time step: the inputs of a stage besides its state.
struct Stage {
  double step_start = 0.0;  ///< time of the state the step started from (the time of its wake_jump), s
  double time = 0.0;        ///< the stage's time, step_start + c_k dt (s)
  int index = 0;            ///< 0..3 (RK4); stage 0 solves at the step's start state
  double speed = 0.0;       ///< U(time), m/s
  double travel = 0.0;      ///< distance the stream moved from step_start to time, int U dt (m)
  std::vector<double> eta_x;  ///< d(eta)/dx of the stage's state at the stations (derivative())
  std::vector<double> phi_x;  ///< d(phi_s)/dx of the stage's state
};

/// The stage of a solve at a state between steps (a step's first stage, or an output):
/// step_start = time = state.time, index 0, no travel, U = speed, the state's slopes.
Stage state_stage(const FreeSurfaceState& state, double speed);

/// What a flow solve returns besides W.
struct SurfaceFlow {
  std::vector<double> w;      ///< phi_y at every station (m/s)
  double circulation = 0.0;   ///< counter-clockwise, after the Kutta condition (m^2/s)
  std::vector<double> wake_jump;  ///< the wake's jump at this stage (see FreeSurfaceState)
  flow::BodySurface body;     ///< the body loop of the solve (no points without a body)
};

/// The Dirichlet-to-Neumann step. Implementations may keep warm-start state (grid,
/// factorisations) between calls, but the flow they return depends on (state, stage)
/// only; `solve` must not change `state`.
class SurfaceSolver {
 public:
  virtual ~SurfaceSolver() = default;
  virtual SurfaceFlow solve(const FreeSurfaceState& state, const Stage& stage) = 0;
};

/// Numerical beach: nu(x) = strength * ((x - start) / (end - start))^2 inside [start, end]
/// (start > end for an upstream beach, growing towards the upstream end), 0 outside.
/// eta relaxes to 0; phi_s relaxes to its nu-weighted mean over the zone (or to 0): the
/// potential of a lifting body's far field is a constant that differs between the two
/// ends (by about the circulation), and pulling it to 0 would drive a current and a
/// set-down of the surface in the beach.
struct DampingZone {
  double start = 0.0;
  double end = 0.0;
  double strength = 0.0;  ///< 1/s
  bool potential_to_mean = true;
  double nu(double x) const;
};

struct FreeSurfaceParameters {
  double gravity = 9.81;
  /// U(t), the one source of the stream speed: the integrator puts U and the travelled
  /// distance into every Stage.
  std::function<double(double)> speed = [](double) { return 0.0; };
  std::vector<DampingZone> beaches;
  int filter_every = 0;          ///< apply the smoothing filter every N steps (0: never)
  int filter_points = 5;         ///< 5 (smooth5) or 7 (smooth7)
  double max_slope = 1.0;        ///< |eta_x| above this stops the run (breaking / multi-valued)
  /// With a stream (U != 0) the end stations keep their elevation (normally 0 behind the
  /// beaches): the inflow end needs a condition, and one-sided advection there is
  /// unstable; their phi_s moves with the neighbouring station's (no jump against a far
  /// field constant). Without a stream (a tank) the ends move freely.
  bool hold_ends_with_stream = true;
};

/// U(t) for an impulsive start (U0 for t > 0) or a half-cosine ramp over `ramp` seconds.
std::function<double(double)> speed_history(double U0, double ramp);

/// Distance the stream travels from t0 to t1, int U dt by Simpson's rule (U(t) is smooth
/// or constant within a step); 0 unless t1 > t0.
double stream_travel(const std::function<double(double)>& speed, double t0, double t1);

/// d/dx on the stations: second-order three-point formula on the non-uniform stations,
/// one-sided second order at both ends.
std::vector<double> derivative(const std::vector<double>& x, const std::vector<double>& f);

/// Longuet-Higgins & Cokelet 5-point filter (removes the saw-tooth mode exactly), end
/// points and their neighbours left as they are.
void smooth5(std::vector<double>& f);

/// The 7-point filter of the same family, f - (-delta^2 / 4)^3 f: amplitude factor
/// 1 - ((1 - cos k dx) / 2)^3 (the 5-point one: 1 - ((1 - cos k dx) / 2)^2), so it also
/// removes the saw-tooth exactly but damps a resolved wave far less (at 20 points per
/// wavelength 1.6e-5 per pass against 6.5e-4). The points next to the ends take the
/// 5-point filter, the end points and their neighbours are left as they are.
void smooth7(std::vector<double>& f);

/// The largest stable RK4 step for the stations: min of the gravity-wave limit
/// 2.8 / sqrt(g pi / dx) and the advection limit 2.8 dx / (pi U), times `courant`.
double stable_time_step(const std::vector<double>& x, double g, double U_max, double courant = 0.5);

/// Right-hand side (eta_t, phi_s_t) for a given W, with U and the slopes of the stage.
void free_surface_rhs(const FreeSurfaceState& s, const Stage& stage, const std::vector<double>& w,
                      const FreeSurfaceParameters& p, std::vector<double>& eta_t, std::vector<double>& phi_t);

/// Energy per unit span / rho of the linearised problem in a closed tank:
/// 1/2 int (g eta^2 + phi_s W) dx, trapezoidal rule.
double wave_energy(const FreeSurfaceState& s, const std::vector<double>& w, double g);

/// The solves of a step that its caller may use.
struct StepFlows {
  /// The solve at the state the step started from (stage 0): W, circulation and body loop
  /// of that state, where the forces of that time are evaluated.
  SurfaceFlow start;
  /// The last stage (at the step's end time, on the predicted surface): its wake and
  /// circulation are the new state's; the next step's first stage recomputes them.
  SurfaceFlow end;
};

/// Classical RK4 in time; every stage asks the SurfaceSolver for W at the stage's surface.
class FreeSurfaceIntegrator {
 public:
  FreeSurfaceIntegrator(SurfaceSolver& solver, FreeSurfaceParameters parameters);

  /// Advances `state` by dt. On a non-finite value or a slope beyond max_slope it throws
  /// NumericalError and leaves `state` at its value before the step (the last good state).
  StepFlows step(FreeSurfaceState& state, double dt);
  /// The flow at a state between steps (its own stage 0), e.g. the final state's.
  SurfaceFlow flow_at(const FreeSurfaceState& state);
  /// The record of stage `index` at time `state.time` of a step that started at step_start.
  Stage stage(const FreeSurfaceState& state, double step_start, int index) const;

  const FreeSurfaceParameters& parameters() const { return p_; }

 private:
  SurfaceSolver* solver_;
  FreeSurfaceParameters p_;
};

}  // namespace segwave::coupling
