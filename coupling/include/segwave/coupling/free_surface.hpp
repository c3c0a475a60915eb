#pragma once
/// The free-surface initial-value problem on fixed x stations (semi-Lagrangian in y),
/// body frame of DESIGN.md: stream U(t) in +x, gravity g in -y, still water y = 0.
///
///   eta_t   = W (1 + eta_x^2) - (U + phi_s,x) eta_x                     - nu(x) eta
///   phi_s,t = -U phi_s,x - phi_s,x^2 / 2 - g eta + W^2 (1 + eta_x^2) / 2 - nu(x) phi_s
///
/// W = phi_y at the surface comes from a SurfaceSolver (the Dirichlet-to-Neumann step:
/// for the full problem, move the free-surface side, regenerate the grid, solve Laplace
/// with phi = phi_s on it, differentiate). nu is the damping of the numerical beaches.
/// Units: SI (m, s, m/s) unless a case scales them; eta, x in metres.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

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
  /// time wake_time; empty: no wake yet (all zero). Carried by the surface solver.
  std::vector<double> wake_jump;
  /// Time of wake_jump. Equal to `time` between steps; inside a step the stages keep the
  /// step's start, so a solver sees how far the wake has travelled since.
  double wake_time = 0.0;
};

/// What a flow solve returns besides W.
struct SurfaceFlow {
  std::vector<double> w;      ///< phi_y at every station (m/s)
  double circulation = 0.0;   ///< counter-clockwise, after the Kutta condition (m^2/s)
  std::vector<double> wake_jump;  ///< the wake's jump at this stage (see FreeSurfaceState)
  bool has_forces = false;    ///< lift and drag were evaluated (solvers do it at the start of a step)
  double lift = 0.0;          ///< force per unit span / rho, +y, hydrostatics excluded (m^3/s^2)
  double drag = 0.0;          ///< force per unit span / rho, +x (the wave resistance in a steady state)
};

/// The Dirichlet-to-Neumann step. Implementations may keep warm-start state (grid,
/// factorisations) between calls; `solve` must not change `state`.
class SurfaceSolver {
 public:
  virtual ~SurfaceSolver() = default;
  virtual SurfaceFlow solve(const FreeSurfaceState& state, double U) = 0;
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
  std::function<double(double)> speed = [](double) { return 0.0; };  ///< U(t)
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

/// Right-hand side (eta_t, phi_s_t) for a given W.
void free_surface_rhs(const FreeSurfaceState& s, const std::vector<double>& w, double U,
                      const FreeSurfaceParameters& p, std::vector<double>& eta_t, std::vector<double>& phi_t);

/// Energy per unit span / rho of the linearised problem in a closed tank:
/// 1/2 int (g eta^2 + phi_s W) dx, trapezoidal rule.
double wave_energy(const FreeSurfaceState& s, const std::vector<double>& w, double g);

/// Classical RK4 in time; every stage asks the SurfaceSolver for W at the stage's surface.
class FreeSurfaceIntegrator {
 public:
  FreeSurfaceIntegrator(SurfaceSolver& solver, FreeSurfaceParameters parameters);

  /// Advances `state` by dt. On a non-finite value or a slope beyond max_slope it throws
  /// NumericalError and leaves `state` at its value before the step (the last good state).
  SurfaceFlow step(FreeSurfaceState& state, double dt);

  const FreeSurfaceParameters& parameters() const { return p_; }

 private:
  SurfaceSolver* solver_;
  FreeSurfaceParameters p_;
};

/// Checkpoints: full-precision text, readable by read_checkpoint; resuming from one
/// continues the run as if uninterrupted (given the same solver state).
void write_checkpoint(const std::filesystem::path& file, const FreeSurfaceState& state);
FreeSurfaceState read_checkpoint(const std::filesystem::path& file);

}  // namespace segwave::coupling
