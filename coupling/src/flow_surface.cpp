#include "segwave/coupling/flow_surface.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "segwave/core/error.hpp"

namespace segwave::coupling {
namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

std::vector<double> lumped_lengths(const grid::Coordinates& xy, const std::vector<int>& points) {
  const std::size_t n = points.size();
  std::vector<double> m(n, 0.0);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double len = std::hypot(xy.x[points[k + 1]] - xy.x[points[k]], xy.y[points[k + 1]] - xy.y[points[k]]);
    m[k] += 0.5 * len;
    m[k + 1] += 0.5 * len;
  }
  return m;
}

FlowSurfaceSolver::FlowSurfaceSolver(grid::GridSpec spec, FlowSurfaceOptions options) : options_(std::move(options)) {
  grid_ = std::make_unique<MovingGrid>(std::move(spec), options_.surface, options_.generation);
  set_up_problem();
}

FlowSurfaceSolver::FlowSurfaceSolver(std::unique_ptr<MovingGrid> grid, FlowSurfaceOptions options)
    : options_(std::move(options)), grid_(std::move(grid)) {
  SEGWAVE_ASSERT(grid_ != nullptr);
  set_up_problem();
}

void FlowSurfaceSolver::set_up_problem() {
  grid_->set_prediction(options_.grid_prediction);
  const grid::Linking& L = grid_->linking();
  flow::BoundaryConditions bc(L.n_segments());
  for (const grid::SideRef& s : options_.body.sides)
    if (s.segment >= 0 && s.segment < L.n_segments()) bc[s] = {flow::SideCondition::Kind::Body};
  bc.set(options_.surface, {flow::SideCondition::Kind::Potential});  // phi = phi_s
  lifting_ = std::make_unique<flow::LiftingProblem>(L, std::move(bc), options_.body, grid_->spec().source);
  lifting_->laplace().set_solve_options(options_.laplace);
}

WakeStage transport_wake(const std::vector<double>& s, const std::vector<double>& start_jump, double travel) {
  const std::size_t nw = s.size();
  WakeStage w{std::vector<double>(nw, 0.0), std::vector<double>(nw, 0.0)};
  const double d = travel;
  const double j0 = start_jump.empty() ? 0.0 : start_jump[0];
  std::size_t m = 0;  // interval of s - d in the start-of-step profile
  for (std::size_t k = 0; k < nw; ++k) {
    if (k == 0 || s[k] < d) {
      const double f = d > 0 ? s[k] / d : 0.0;  // shed at the fraction 1 - f of the stage's time
      w.carried[k] = f * j0;
      w.shed[k] = 1.0 - f;
      continue;
    }
    if (start_jump.empty()) continue;
    const double q = s[k] - d;
    while (m + 2 < nw && s[m + 1] < q) ++m;
    const double f = std::clamp((q - s[m]) / std::max(s[m + 1] - s[m], 1e-300), 0.0, 1.0);
    w.carried[k] = (1 - f) * start_jump[m] + f * start_jump[m + 1];
  }
  return w;
}

SurfaceFlow FlowSurfaceSolver::solve(const FreeSurfaceState& state, const Stage& stage) {
  SEGWAVE_REQUIRE(state.x.size() == grid_->stations().size(),
                  "free surface: " << state.x.size() << " stations, the grid has " << grid_->stations().size());
  const std::vector<int>& wake_points = lifting_->wake_points();
  const std::size_t nw = wake_points.size();
  SEGWAVE_REQUIRE(state.wake_jump.empty() || state.wake_jump.size() == nw,
                  "free surface: " << state.wake_jump.size() << " wake values, the cut has " << nw << " points");
  const std::size_t n = state.x.size();
  SEGWAVE_REQUIRE(stage.eta_x.size() == n && stage.phi_x.size() == n,
                  "free surface: stage slopes for " << stage.eta_x.size() << " stations, the grid has " << n);
  const double U = stage.speed;
  auto t0 = std::chrono::steady_clock::now();
  const grid::GenerationResult r = grid_->regenerate(state.eta);
  timing_.regenerate_seconds += seconds_since(t0);
  timing_.grid_iterations += r.iterations;

  t0 = std::chrono::steady_clock::now();
  const grid::Coordinates& xy = grid_->coordinates();
  flow::LaplaceSolver& laplace = lifting_->laplace();
  laplace.assemble(xy);
  timing_.assemble_seconds += seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  const auto& ids = grid_->station_points();
  flow::LaplaceData d0;  // the surface potential, the body condition, the carried wake
  d0.dirichlet.assign(xy.x.size(), 0.0);
  for (std::size_t k = 0; k < ids.size(); ++k) d0.dirichlet[ids[k]] = state.phi_s[k];
  d0.flux = [U](const flow::BoundaryEdge& e, double, double) { return e.condition.normal_derivative(U, e.nx); };
  flow::LaplaceData d1;  // unit trailing-edge circulation, nothing else
  WakeStage wake{std::vector<double>(nw, 0.0), std::vector<double>(nw, 0.0)};  // jump = carried + Gamma shed
  if (lifting()) {
    std::vector<double> s(nw, 0.0);
    for (std::size_t k = 1; k < nw; ++k)
      s[k] = s[k - 1] + std::hypot(xy.x[wake_points[k]] - xy.x[wake_points[k - 1]],
                                   xy.y[wake_points[k]] - xy.y[wake_points[k - 1]]);
    wake = transport_wake(s, state.wake_jump, stage.travel);
    d0.jumps = lifting_->piece_jumps(wake.carried);
    d1.dirichlet.assign(xy.x.size(), 0.0);
    d1.jumps = lifting_->piece_jumps(wake.shed);
  }
  flow::LiftingSolution sol;
  try {
    sol = lifting_->solve(xy, d0, d1, U);
  } catch (const NumericalError& e) {
    throw NumericalError(std::string(e.what()) + " (t = " + std::to_string(stage.time) + ")");
  }
  potential_ = std::move(sol.potential);

  // W from the variationally consistent flux at the surface points: d(phi)/dn = R_i / m_i
  // (m_i the lumped arc length), then phi_y from d(phi)/dn and the surface derivative:
  // phi_y = (phi_n sqrt(1 + eta_x^2) + phi_s,x eta_x) / (1 + eta_x^2). A discrete
  // Dirichlet-to-Neumann map that is symmetric keeps the wave energy (docs/free_surface.md).
  const std::vector<double> flux = laplace.reaction(potential_);
  const std::vector<double> m = lumped_lengths(xy, ids);
  const std::vector<double>& ex = stage.eta_x;
  const std::vector<double>& px = stage.phi_x;
  SurfaceFlow out;
  out.w.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double q = 1.0 + ex[k] * ex[k];
    const double phi_n = flux[ids[k]] / m[k];
    out.w[k] = (phi_n * std::sqrt(q) + px[k] * ex[k]) / q;
  }
  out.wake_jump.resize(nw);
  for (std::size_t k = 0; k < nw; ++k) out.wake_jump[k] = wake.carried[k] + sol.jump * wake.shed[k];
  if (lifting_->has_body()) {
    out.circulation = lifting() ? sol.jump * sol.body.orientation : 0.0;
    out.body = std::move(sol.body);
  }
  timing_.solve_seconds += seconds_since(t0);
  ++timing_.stages;
  return out;
}

std::optional<BodyForces> PressureForces::evaluate(double time, const SurfaceFlow& flow) {
  const flow::BodySurface& b = flow.body;
  if (b.points.empty()) return std::nullopt;
  const std::size_t np = b.phi.size();
  // phi_t at the body points from the earlier evaluations (body frame: the points are fixed).
  std::vector<double> phi_t(np, 0.0);
  while (!history_.empty() && !(history_.back().time < time)) history_.pop_back();  // a repeated or resumed time
  const std::size_t h = history_.size();
  if (h >= 1 && history_.back().phi.size() == np) {
    const double dt1 = time - history_[h - 1].time;
    const bool bdf2 = h >= 2 && history_[h - 2].phi.size() == np &&
                      std::abs((history_[h - 1].time - history_[h - 2].time) - dt1) < 1e-9 * dt1;
    for (std::size_t k = 0; k < np; ++k)
      phi_t[k] = bdf2 ? (3 * b.phi[k] - 4 * history_[h - 1].phi[k] + history_[h - 2].phi[k]) / (2 * dt1)
                      : (b.phi[k] - history_[h - 1].phi[k]) / dt1;
  }
  history_.push_back({time, b.phi});
  if (history_.size() > 2) history_.erase(history_.begin());
  // F / rho = -int p n ds with p / rho = -(phi_t + vt^2 / 2 - U^2 / 2): the constant drops
  // out on the closed polygon. n out of the body, trapezoidal on each edge.
  BodyForces f;
  for (std::size_t k = 0; k + 1 < np; ++k) {
    const double dx = b.x[k + 1] - b.x[k], dy = b.y[k + 1] - b.y[k];
    const double nx = b.orientation * dy, ny = -b.orientation * dx;
    const double q = 0.5 * ((phi_t[k] + 0.5 * b.vt[k] * b.vt[k]) + (phi_t[k + 1] + 0.5 * b.vt[k + 1] * b.vt[k + 1]));
    f.drag += q * nx;
    f.lift += q * ny;
  }
  return f;
}

}  // namespace segwave::coupling
