#include "segwave/coupling/flow_surface.hpp"

#include <chrono>
#include <cmath>

#include "segwave/flow/derived.hpp"
#include "segwave/grid/error.hpp"

namespace segwave::coupling {
namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

FlowSurfaceSolver::FlowSurfaceSolver(grid::GridSpec spec, FlowSurfaceOptions options) : options_(std::move(options)) {
  grid_ = std::make_unique<MovingGrid>(std::move(spec), options_.surface, options_.generation);
  const grid::Linking& L = grid_->linking();
  flow::SideConditions bc = flow::all_neumann(L);
  for (const SurfaceSide& s : options_.surface) bc[s.segment - 1][grid::side_index(s.side)] = flow::BcType::Dirichlet;
  for (const SurfaceSide& s : options_.body)
    SEGWAVE_REQUIRE(s.segment >= 1 && s.segment <= L.n_segments() && grid_->spec().segment(s.segment).side(s.side).fixed(),
                    "body: " << grid::side_label(s.segment, s.side) << " is not a fixed side");
  laplace_ = std::make_unique<flow::LaplaceSolver>(L, bc);
  for (const auto& e : laplace_->boundary_edges()) {
    bool body = false;
    for (const SurfaceSide& s : options_.body) body = body || (e.segment == s.segment - 1 && e.side == s.side);
    is_body_edge_.push_back(body);
  }
}

SurfaceFlow FlowSurfaceSolver::solve(const FreeSurfaceState& state, double U) {
  SEGWAVE_REQUIRE(state.x.size() == grid_->stations().size(),
                  "free surface: " << state.x.size() << " stations, the grid has " << grid_->stations().size());
  auto t0 = std::chrono::steady_clock::now();
  const grid::GenerationResult r = grid_->regenerate(state.eta);
  timing_.regenerate_seconds += seconds_since(t0);
  timing_.grid_iterations += r.iterations;

  t0 = std::chrono::steady_clock::now();
  const grid::Coordinates& xy = grid_->coordinates();
  laplace_->assemble(xy);
  timing_.assemble_seconds += seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  flow::LaplaceData data;
  data.dirichlet.assign(xy.x.size(), 0.0);
  const auto& ids = grid_->station_points();
  for (std::size_t k = 0; k < ids.size(); ++k) data.dirichlet[ids[k]] = state.phi_s[k];
  // Body condition d(phi)/dn = -U n_x (n out of the fluid), walls 0.
  const auto& edges = laplace_->boundary_edges();
  data.flux = [this, U, &edges](const flow::BoundaryEdge& e, double, double) {
    const auto k = static_cast<std::size_t>(&e - edges.data());
    return is_body_edge_[k] ? -U * e.nx : 0.0;
  };
  phi_ = laplace_->solve(data);
  // W from the variationally consistent flux at the surface points: d(phi)/dn = R_i / m_i
  // (m_i the lumped arc length), then phi_y from d(phi)/dn and the surface derivative:
  // phi_y = (phi_n sqrt(1 + eta_x^2) + phi_s,x eta_x) / (1 + eta_x^2). A discrete
  // Dirichlet-to-Neumann map that is symmetric keeps the wave energy (docs/free_surface.md).
  const std::vector<double> flux = laplace_->reaction(phi_);
  const std::size_t n = ids.size();
  std::vector<double> m(n, 0.0);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double len = std::hypot(xy.x[ids[k + 1]] - xy.x[ids[k]], xy.y[ids[k + 1]] - xy.y[ids[k]]);
    m[k] += 0.5 * len;
    m[k + 1] += 0.5 * len;
  }
  const std::vector<double> ex = derivative(state.x, state.eta), px = derivative(state.x, state.phi_s);
  SurfaceFlow out;
  out.w.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double q = 1.0 + ex[k] * ex[k];
    const double phi_n = flux[ids[k]] / m[k];
    out.w[k] = (phi_n * std::sqrt(q) + px[k] * ex[k]) / q;
  }
  timing_.solve_seconds += seconds_since(t0);
  ++timing_.stages;
  return out;
}

}  // namespace segwave::coupling
