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

// Distance the stream travels from t0 to t1 (Simpson's rule; U(t) is smooth or constant
// within a step).
double travel(const std::function<double(double)>& speed, double U1, double t0, double t1) {
  if (!(t1 > t0)) return 0.0;
  if (!speed) return U1 * (t1 - t0);
  return (t1 - t0) * (speed(t0) + 4.0 * speed(0.5 * (t0 + t1)) + speed(t1)) / 6.0;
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
  const grid::Linking& L = grid_->linking();
  flow::SideConditions bc = flow::all_neumann(L);
  for (const SurfaceSide& s : options_.surface) bc[s.segment - 1][grid::side_index(s.side)] = flow::BcType::Dirichlet;
  std::vector<std::string> problems;
  for (const SurfaceSide& s : options_.body) {
    if (s.segment < 1 || s.segment > L.n_segments() || !grid_->spec().segment(s.segment).side(s.side).fixed())
      problems.push_back("body: " + grid::side_label(s.segment, s.side) + " is not a fixed side");
    else
      body_pieces_.push_back({s.segment - 1, s.side});
  }
  std::vector<flow::WakeCut> cuts;
  for (const SurfaceSide& s : options_.wake) {
    if (s.segment < 1 || s.segment > L.n_segments() || grid_->spec().segment(s.segment).side(s.side).fixed())
      problems.push_back("wake: " + grid::side_label(s.segment, s.side) + " is not a matched (M) side");
    else
      cuts.push_back({s.segment - 1, s.side});
  }
  if (!options_.wake.empty() && options_.body.empty()) problems.push_back("wake: a wake cut needs a body");
  if (!problems.empty()) throw InputError(grid_->spec().source, std::move(problems));
  laplace_ = std::make_unique<flow::LaplaceSolver>(L, bc, cuts);
  laplace_->set_solve_options(options_.laplace);
  for (const auto& e : laplace_->boundary_edges()) {
    bool body = false;
    for (const SurfaceSide& s : options_.body) body = body || (e.segment == s.segment - 1 && e.side == s.side);
    is_body_edge_.push_back(body);
  }
  // The unified cut: a piece continues the previous one where they overlap (the end of
  // one piece lies in the overlap strip of the next connection: one or two shared points).
  for (int c = 0; c < static_cast<int>(cuts.size()); ++c) {
    const auto& pts = laplace_->cut_points(c);
    std::vector<int> index;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const auto found = std::find(wake_points_.begin(), wake_points_.end(), pts[k]);
      if (found != wake_points_.end()) {
        index.push_back(static_cast<int>(found - wake_points_.begin()));
        continue;
      }
      SEGWAVE_REQUIRE(c == 0 || k > 0,
                      "wake: " << grid::side_label(options_.wake[c].segment, options_.wake[c].side)
                               << " does not start on the previous piece of the cut");
      index.push_back(static_cast<int>(wake_points_.size()));
      wake_points_.push_back(pts[k]);
    }
    wake_index_.push_back(std::move(index));
  }
  if (lifting()) {
    // The first cut point is the trailing edge: the first point of the body loop.
    const std::vector<double> zero(static_cast<std::size_t>(L.n_points()), 0.0);
    const flow::BodySurface b =
        flow::body_surface(*laplace_, grid_->coordinates(), zero, piece_jumps(std::vector<double>(wake_points_.size(), 0.0)),
                           body_pieces_, 0.0, options_.sharp_trailing_edge);
    SEGWAVE_REQUIRE(b.points.front() == wake_points_.front(),
                    "wake: the cut starts at point " << wake_points_.front() << ", but the body loop at point "
                                                     << b.points.front() << "; list the body sides from the trailing edge");
  }
}

std::vector<std::vector<double>> FlowSurfaceSolver::piece_jumps(const std::vector<double>& unified) const {
  std::vector<std::vector<double>> out;
  for (const auto& index : wake_index_) {
    std::vector<double> j(index.size());
    for (std::size_t k = 0; k < index.size(); ++k) j[k] = unified[index[k]];
    out.push_back(std::move(j));
  }
  return out;
}

namespace {
// The Kutta condition: equal and opposite tangential velocity at the two body points next
// to the trailing edge (k = 1 and N - 1 of the loop), linear in the trailing-edge jump.
// The unsteady form (equal pressure, dJ/dt = -(q_B^2 - q_A^2) / 2) was tried: on these
// grids it holds the circulation back further (Gamma / Gamma_steady 0.36 instead of 0.50
// at s = 1 semichord after an impulsive start, Wagner 0.59; docs/coupling.md).
double kutta(const flow::BodySurface& b0, const flow::BodySurface& b1, double time) {
  const int N = static_cast<int>(b0.points.size()) - 1;
  const double ka = b0.vt[1] + b0.vt[N - 1], kb = b1.vt[1] + b1.vt[N - 1];
  if (!(std::abs(kb) > 0.0) || !std::isfinite(ka))
    throw NumericalError("Kutta condition: the unit circulation gives no trailing-edge velocity (t = " +
                         std::to_string(time) + ")");
  return -ka / kb;
}
}  // namespace

SurfaceFlow FlowSurfaceSolver::solve(const FreeSurfaceState& state, double U) {
  SEGWAVE_REQUIRE(state.x.size() == grid_->stations().size(),
                  "free surface: " << state.x.size() << " stations, the grid has " << grid_->stations().size());
  const std::size_t nw = wake_points_.size();
  SEGWAVE_REQUIRE(state.wake_jump.empty() || state.wake_jump.size() == nw,
                  "free surface: " << state.wake_jump.size() << " wake values, the cut has " << nw << " points");
  auto t0 = std::chrono::steady_clock::now();
  const grid::GenerationResult r = grid_->regenerate(state.eta);
  timing_.regenerate_seconds += seconds_since(t0);
  timing_.grid_iterations += r.iterations;

  t0 = std::chrono::steady_clock::now();
  const grid::Coordinates& xy = grid_->coordinates();
  laplace_->assemble(xy);
  timing_.assemble_seconds += seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  const auto& ids = grid_->station_points();
  const auto& edges = laplace_->boundary_edges();
  flow::LaplaceData d0;  // the surface potential, the body condition, the carried wake
  d0.dirichlet.assign(xy.x.size(), 0.0);
  for (std::size_t k = 0; k < ids.size(); ++k) d0.dirichlet[ids[k]] = state.phi_s[k];
  d0.flux = [this, U, &edges](const flow::BoundaryEdge& e, double, double) {
    const auto k = static_cast<std::size_t>(&e - edges.data());
    return is_body_edge_[k] ? -U * e.nx : 0.0;  // n out of the fluid
  };
  std::vector<double> a(nw, 0.0), b(nw, 0.0);  // jump = a + Gamma_TE b
  if (lifting()) {
    const double d = travel(options_.speed, U, state.wake_time, state.time);
    std::vector<double> s(nw, 0.0);
    for (std::size_t k = 1; k < nw; ++k)
      s[k] = s[k - 1] + std::hypot(xy.x[wake_points_[k]] - xy.x[wake_points_[k - 1]],
                                   xy.y[wake_points_[k]] - xy.y[wake_points_[k - 1]]);
    const double j0 = state.wake_jump.empty() ? 0.0 : state.wake_jump[0];
    std::size_t m = 0;  // interval of s - d in the start-of-step profile
    for (std::size_t k = 0; k < nw; ++k) {
      if (k == 0 || s[k] < d) {
        const double w = d > 0 ? s[k] / d : 0.0;  // shed at the fraction 1 - w of the stage's time
        a[k] = w * j0;
        b[k] = 1.0 - w;
        continue;
      }
      if (state.wake_jump.empty()) continue;
      const double q = s[k] - d;
      while (m + 2 < nw && s[m + 1] < q) ++m;
      const double f = std::clamp((q - s[m]) / std::max(s[m + 1] - s[m], 1e-300), 0.0, 1.0);
      a[k] = (1 - f) * state.wake_jump[m] + f * state.wake_jump[m + 1];
    }
    d0.jumps = piece_jumps(a);
  }
  std::vector<std::vector<double>> sol;
  double gamma_te = 0.0;
  if (lifting()) {
    flow::LaplaceData d1;  // unit trailing-edge circulation, nothing else
    d1.dirichlet.assign(xy.x.size(), 0.0);
    d1.jumps = piece_jumps(b);
    sol = laplace_->solve(std::vector<flow::LaplaceData>{d0, d1});
    const flow::BodySurface b0 =
        flow::body_surface(*laplace_, xy, sol[0], d0.jumps, body_pieces_, U, options_.sharp_trailing_edge);
    const flow::BodySurface b1 =
        flow::body_surface(*laplace_, xy, sol[1], d1.jumps, body_pieces_, 0.0, options_.sharp_trailing_edge);
    gamma_te = kutta(b0, b1, state.time);
    phi_ = std::move(sol[0]);
    for (std::size_t g = 0; g < phi_.size(); ++g) phi_[g] += gamma_te * sol[1][g];
  } else {
    phi_ = laplace_->solve(d0);
  }
  std::vector<double> jump(nw);
  for (std::size_t k = 0; k < nw; ++k) jump[k] = a[k] + gamma_te * b[k];
  jumps_ = piece_jumps(jump);

  // W from the variationally consistent flux at the surface points: d(phi)/dn = R_i / m_i
  // (m_i the lumped arc length), then phi_y from d(phi)/dn and the surface derivative:
  // phi_y = (phi_n sqrt(1 + eta_x^2) + phi_s,x eta_x) / (1 + eta_x^2). A discrete
  // Dirichlet-to-Neumann map that is symmetric keeps the wave energy (docs/free_surface.md).
  const std::vector<double> flux = laplace_->reaction(phi_, jumps_);
  const std::size_t n = ids.size();
  const std::vector<double> m = lumped_lengths(xy, ids);
  const std::vector<double> ex = derivative(state.x, state.eta), px = derivative(state.x, state.phi_s);
  SurfaceFlow out;
  out.w.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double q = 1.0 + ex[k] * ex[k];
    const double phi_n = flux[ids[k]] / m[k];
    out.w[k] = (phi_n * std::sqrt(q) + px[k] * ex[k]) / q;
  }
  out.wake_jump = std::move(jump);
  if (!body_pieces_.empty()) {
    body_ = flow::body_surface(*laplace_, xy, phi_, jumps_, body_pieces_, U, options_.sharp_trailing_edge);
    out.circulation = lifting() ? gamma_te * body_.orientation : 0.0;
    if (state.time == state.wake_time) forces(state.time, out);
  }
  timing_.solve_seconds += seconds_since(t0);
  ++timing_.stages;
  return out;
}

void FlowSurfaceSolver::forces(double time, SurfaceFlow& out) {
  const flow::BodySurface& b = body_;
  const std::size_t np = b.phi.size();
  // phi_t at the body points from the earlier step starts (body frame: the points are fixed).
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
  double fx = 0.0, fy = 0.0;
  for (std::size_t k = 0; k + 1 < np; ++k) {
    const double dx = b.x[k + 1] - b.x[k], dy = b.y[k + 1] - b.y[k];
    const double nx = b.orientation * dy, ny = -b.orientation * dx;
    const double q = 0.5 * ((phi_t[k] + 0.5 * b.vt[k] * b.vt[k]) + (phi_t[k + 1] + 0.5 * b.vt[k + 1] * b.vt[k + 1]));
    fx += q * nx;
    fy += q * ny;
  }
  out.drag = fx;
  out.lift = fy;
  out.has_forces = true;
}

}  // namespace segwave::coupling
