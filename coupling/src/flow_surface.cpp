#include "segwave/coupling/flow_surface.hpp"

#include <chrono>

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
  const flow::PointField grad = flow::point_gradient(*laplace_, xy, phi_, {});
  SurfaceFlow out;
  out.w.resize(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) out.w[k] = grad.y[ids[k]];
  timing_.solve_seconds += seconds_since(t0);
  ++timing_.stages;
  return out;
}

}  // namespace segwave::coupling
