#include "segwave/coupling/free_surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>

#include "segwave/core/differences.hpp"
#include "segwave/core/error.hpp"

namespace segwave::coupling {

double DampingZone::nu(double xx) const {
  const double len = end - start;
  if (len == 0.0) return 0.0;
  const double t = (xx - start) / len;
  return (t > 0.0 && t <= 1.0) ? strength * t * t : 0.0;
}

std::function<double(double)> speed_history(double U0, double ramp) {
  if (ramp <= 0.0) return [U0](double t) { return t > 0.0 ? U0 : 0.0; };
  return [U0, ramp](double t) {
    if (t <= 0.0) return 0.0;
    if (t >= ramp) return U0;
    return 0.5 * U0 * (1.0 - std::cos(std::numbers::pi * t / ramp));
  };
}

double stream_travel(const std::function<double(double)>& speed, double t0, double t1) {
  if (!(t1 > t0)) return 0.0;
  return (t1 - t0) * (speed(t0) + 4.0 * speed(0.5 * (t0 + t1)) + speed(t1)) / 6.0;
}

Stage state_stage(const FreeSurfaceState& state, double speed) {
  Stage st;
  st.step_start = st.time = state.time;
  st.speed = speed;
  st.eta_x = derivative(state.x, state.eta);
  st.phi_x = derivative(state.x, state.phi_s);
  return st;
}

std::vector<double> derivative(const std::vector<double>& x, const std::vector<double>& f) {
  const std::size_t n = x.size();
  SEGWAVE_REQUIRE(n >= 3 && f.size() == n, "derivative: need at least 3 stations and one value per station");
  std::vector<double> d(n);
  for (std::size_t j = 1; j + 1 < n; ++j)
    d[j] = derivative_middle(x[j] - x[j - 1], x[j + 1] - x[j], f[j - 1], f[j], f[j + 1]);
  d[0] = derivative_end(x[1] - x[0], x[2] - x[0], f[0], f[1], f[2]);
  d[n - 1] = derivative_end(x[n - 2] - x[n - 1], x[n - 3] - x[n - 1], f[n - 1], f[n - 2], f[n - 3]);
  return d;
}

namespace {
// The 5-point Longuet-Higgins & Cokelet formula at j (2 <= j < n - 2).
double lhc5(const std::vector<double>& f, std::size_t j) {
  return (-f[j - 2] + 4.0 * f[j - 1] + 10.0 * f[j] + 4.0 * f[j + 1] - f[j + 2]) / 16.0;
}
}  // namespace

void smooth5(std::vector<double>& f) {
  const std::size_t n = f.size();
  if (n < 5) return;
  std::vector<double> g(f);
  for (std::size_t j = 2; j + 2 < n; ++j) g[j] = lhc5(f, j);
  f.swap(g);
}

void smooth7(std::vector<double>& f) {
  const std::size_t n = f.size();
  if (n < 7) return smooth5(f);
  std::vector<double> g(f);
  for (std::size_t j = 3; j + 3 < n; ++j)
    g[j] = f[j] + (f[j - 3] - 6.0 * f[j - 2] + 15.0 * f[j - 1] - 20.0 * f[j] + 15.0 * f[j + 1] - 6.0 * f[j + 2] +
                   f[j + 3]) / 64.0;
  for (const std::size_t j : {std::size_t{2}, n - 3}) g[j] = lhc5(f, j);
  f.swap(g);
}

double stable_time_step(const std::vector<double>& x, double g, double U_max, double courant) {
  double dx = 1e300;
  for (std::size_t j = 1; j < x.size(); ++j) dx = std::min(dx, x[j] - x[j - 1]);
  SEGWAVE_REQUIRE(dx > 0 && dx < 1e300, "free-surface stations must be strictly increasing");
  double dt = 2.8 / std::sqrt(g * std::numbers::pi / dx);
  if (U_max > 0) dt = std::min(dt, 2.8 * dx / (std::numbers::pi * U_max));
  return courant * dt;
}

void free_surface_rhs(const FreeSurfaceState& s, const Stage& stage, const std::vector<double>& w,
                      const FreeSurfaceParameters& p, std::vector<double>& eta_t, std::vector<double>& phi_t) {
  const std::size_t n = s.x.size();
  SEGWAVE_REQUIRE(stage.eta_x.size() == n && stage.phi_x.size() == n,
                  "free surface: stage slopes for " << stage.eta_x.size() << " stations, the state has " << n);
  const std::vector<double>& ex = stage.eta_x;
  const std::vector<double>& px = stage.phi_x;
  const double U = stage.speed;
  eta_t.resize(n);
  phi_t.resize(n);
  // The potential each beach relaxes to: its nu-weighted mean over the zone, or 0.
  std::vector<double> target(p.beaches.size(), 0.0);
  for (std::size_t z = 0; z < p.beaches.size(); ++z) {
    if (!p.beaches[z].potential_to_mean) continue;
    double sw = 0.0, sp = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const double dxj = 0.5 * (s.x[std::min(j + 1, n - 1)] - s.x[j == 0 ? 0 : j - 1]);
      const double wj = p.beaches[z].nu(s.x[j]) * dxj;
      sw += wj;
      sp += wj * s.phi_s[j];
    }
    if (sw > 0) target[z] = sp / sw;
  }
  for (std::size_t j = 0; j < n; ++j) {
    const double q = 1.0 + ex[j] * ex[j];
    double nu = 0.0, damp_phi = 0.0;
    for (std::size_t z = 0; z < p.beaches.size(); ++z) {
      const double v = p.beaches[z].nu(s.x[j]);
      nu += v;
      damp_phi += v * (s.phi_s[j] - target[z]);
    }
    eta_t[j] = w[j] * q - (U + px[j]) * ex[j] - nu * s.eta[j];
    phi_t[j] = -U * px[j] - 0.5 * px[j] * px[j] - p.gravity * s.eta[j] + 0.5 * w[j] * w[j] * q - damp_phi;
  }
  if (p.hold_ends_with_stream && U != 0.0) {
    eta_t.front() = eta_t.back() = 0.0;
    phi_t.front() = phi_t[1];
    phi_t.back() = phi_t[n - 2];
  }
}

double wave_energy(const FreeSurfaceState& s, const std::vector<double>& w, double g) {
  double e = 0.0;
  for (std::size_t j = 1; j < s.x.size(); ++j) {
    const double a = g * s.eta[j - 1] * s.eta[j - 1] + s.phi_s[j - 1] * w[j - 1];
    const double b = g * s.eta[j] * s.eta[j] + s.phi_s[j] * w[j];
    e += 0.25 * (a + b) * (s.x[j] - s.x[j - 1]);
  }
  return e;
}

FreeSurfaceIntegrator::FreeSurfaceIntegrator(SurfaceSolver& solver, FreeSurfaceParameters parameters)
    : solver_(&solver), p_(std::move(parameters)) {}

namespace {

// A stage's surface (eta_x its slope): finite and within the slope limit.
void check_stage(const FreeSurfaceState& s, const std::vector<double>& eta_x, const FreeSurfaceParameters& p,
                 const char* where) {
  for (std::size_t j = 0; j < s.x.size(); ++j) {
    if (!std::isfinite(s.eta[j]) || !std::isfinite(s.phi_s[j])) {
      std::ostringstream m;
      m << "free surface: non-finite value at x = " << s.x[j] << " (" << where << ", t = " << s.time << ")";
      throw NumericalError(m.str());
    }
    if (std::abs(eta_x[j]) > p.max_slope) {
      std::ostringstream m;
      m << "free surface: slope |eta_x| = " << std::abs(eta_x[j]) << " at x = " << s.x[j] << " exceeds the limit "
        << p.max_slope << " (" << where << ", t = " << s.time
        << "): the wave is breaking or the surface is no longer single-valued";
      throw NumericalError(m.str());
    }
  }
}

}  // namespace

Stage FreeSurfaceIntegrator::stage(const FreeSurfaceState& state, double step_start, int index) const {
  Stage st = state_stage(state, p_.speed(state.time));
  st.step_start = step_start;
  st.index = index;
  st.travel = stream_travel(p_.speed, step_start, state.time);
  return st;
}

SurfaceFlow FreeSurfaceIntegrator::flow_at(const FreeSurfaceState& state) {
  return solver_->solve(state, stage(state, state.time, 0));
}

StepFlows FreeSurfaceIntegrator::step(FreeSurfaceState& state, double dt) {
  SEGWAVE_REQUIRE(dt > 0, "time step dt = " << dt << " must be positive");
  const std::size_t n = state.x.size();
  SEGWAVE_REQUIRE(state.eta.size() == n && state.phi_s.size() == n,
                  "free-surface state: " << n << " stations but " << state.eta.size() << " eta and "
                                         << state.phi_s.size() << " phi_s values");
  const double t0 = state.time;
  static constexpr double c[4] = {0.0, 0.5, 0.5, 1.0};
  static constexpr double b[4] = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6};
  // The stage states keep the step's start wake (wake_jump at t0); each stage's record
  // says how far the stream has carried it since.
  FreeSurfaceState at = state;
  std::vector<double> eta_acc(state.eta), phi_acc(state.phi_s), et, pt;
  StepFlows flows;
  for (int k = 0; k < 4; ++k) {
    at.time = t0 + c[k] * dt;
    const Stage st = stage(at, t0, k);
    if (k > 0) check_stage(at, st.eta_x, p_, "Runge-Kutta stage");
    SurfaceFlow flow = solver_->solve(at, st);
    SEGWAVE_REQUIRE(flow.w.size() == n, "surface solver returned " << flow.w.size() << " values for " << n << " stations");
    free_surface_rhs(at, st, flow.w, p_, et, pt);
    for (std::size_t j = 0; j < n; ++j) {
      eta_acc[j] += dt * b[k] * et[j];
      phi_acc[j] += dt * b[k] * pt[j];
    }
    if (k < 3) {
      for (std::size_t j = 0; j < n; ++j) {
        at.eta[j] = state.eta[j] + dt * c[k + 1] * et[j];
        at.phi_s[j] = state.phi_s[j] + dt * c[k + 1] * pt[j];
      }
      at.circulation = flow.circulation;
    }
    if (k == 0) flows.start = std::move(flow);
    if (k == 3) flows.end = std::move(flow);
  }
  FreeSurfaceState next = state;
  next.eta = std::move(eta_acc);
  next.phi_s = std::move(phi_acc);
  next.time = t0 + dt;
  next.step = state.step + 1;
  // The last stage sits at the end of the step: its wake is the new state's (it was
  // carried with the stream from the step's start, the trailing-edge value from the Kutta
  // condition on the predicted surface; the next step's first stage recomputes it).
  next.circulation = flows.end.circulation;
  next.wake_jump = flows.end.wake_jump;
  for (double v : next.wake_jump)
    if (!std::isfinite(v)) throw NumericalError("free surface: non-finite wake jump at t = " + std::to_string(next.time));
  if (p_.filter_every > 0 && next.step % p_.filter_every == 0) {
    const auto filter = p_.filter_points == 7 ? smooth7 : smooth5;
    filter(next.eta);
    filter(next.phi_s);
  }
  check_stage(next, derivative(next.x, next.eta), p_, "end of step");
  state = std::move(next);  // only now: a failed step leaves the last good state
  return flows;
}

}  // namespace segwave::coupling
