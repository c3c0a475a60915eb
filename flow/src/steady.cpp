// Steady lifting potential flow: phi_0 + J phi_1, Kutta condition, forces.
#include "segwave/flow/steady.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

#include "segwave/core/error.hpp"

namespace segwave::flow {

SteadySolver::SteadySolver(const grid::Linking& linking, SteadyCase problem)
    : case_(std::move(problem)), lifting_(linking, case_.conditions, case_.body) {
  SEGWAVE_REQUIRE(!case_.body.kutta || lifting_.lifting(), "flow: the Kutta condition needs a wake cut");
  SEGWAVE_REQUIRE(!case_.body.kutta || lifting_.has_body(), "flow: the Kutta condition needs a body");
  SEGWAVE_REQUIRE(case_.U != 0.0, "flow: the stream speed U must not be 0");
}

SteadyResult SteadySolver::solve(const grid::Coordinates& xy) {
  using clock = std::chrono::steady_clock;
  LaplaceSolver& laplace = lifting_.laplace();
  const grid::Linking& L = laplace.linking();
  const double U = case_.U;
  const auto t0 = clock::now();
  laplace.assemble(xy);
  const auto t1 = clock::now();
  SteadyResult r;
  r.unknowns = laplace.n_unknowns();
  const int np = L.n_points();

  // Body orientation (the sense of increasing k) for the vortex far field.
  const bool has_body = lifting_.has_body();
  const double sense =
      has_body ? lifting_.body_surface(xy, {std::vector<double>(static_cast<std::size_t>(np), 0.0), {}}, U).orientation
               : 1.0;

  // Right-hand sides: phi_0 (U, no jump) and phi_1 (unit jump, U = 0).
  LaplaceData d0, d1;
  d0.flux = [U](const BoundaryEdge& e, double, double) { return e.condition.normal_derivative(U, e.nx); };
  d0.dirichlet.assign(static_cast<std::size_t>(np), 0.0);
  d1.dirichlet.assign(static_cast<std::size_t>(np), 0.0);
  const bool has_cut = lifting_.lifting();
  double theta_cut = 0.0;
  int cut_far = -1;
  if (has_cut) {
    const std::size_t nw = lifting_.wake_points().size();
    d0.jumps = lifting_.piece_jumps(std::vector<double>(nw, 0.0));
    d1.jumps = lifting_.piece_jumps(std::vector<double>(nw, 1.0));
    for (int c = 0; c < static_cast<int>(laplace.cuts().size()); ++c) {
      const auto& cp = laplace.cut_points(c);
      for (int g : {cp.front(), cp.back()})
        if (laplace.is_dirichlet(g)) cut_far = g;
    }
    if (cut_far >= 0)
      theta_cut = std::atan2(xy.y[cut_far] - case_.vortex_centre.y, xy.x[cut_far] - case_.vortex_centre.x);
  }
  for (int s = 0; s < L.n_segments(); ++s)
    for (grid::Side side : grid::all_sides) {
      const SideCondition& bc = case_.conditions[{s, side}];
      if (!bc.dirichlet()) continue;
      for (int g : L.side_points(grid::SideRef{s, side}, 0)) {
        if (g < 0) continue;
        if (bc.kind == SideCondition::Kind::Potential) {
          d0.dirichlet[g] = bc.value;
          continue;
        }
        SEGWAVE_REQUIRE(has_cut, "flow: a vortex far field needs a wake cut");
        const double th = std::atan2(xy.y[g] - case_.vortex_centre.y, xy.x[g] - case_.vortex_centre.x);
        double a = std::fmod(sense * (th - theta_cut), 2 * std::numbers::pi);
        if (a < 0) a += 2 * std::numbers::pi;
        if (g == cut_far) a = 0.0;
        d1.dirichlet[g] = a / (2 * std::numbers::pi);
      }
    }

  // The circulation: Kutta (equal and opposite tangential velocity at the points next to
  // the trailing edge, i.e. equal pressure) or imposed.
  LiftingSolution sol = lifting_.solve(xy, d0, d1, U, case_.circulation * sense);
  r.jump = sol.jump;
  r.potential = std::move(sol.potential);
  r.circulation = r.jump * sense;
  if (has_body) {
    r.surface = std::move(sol.body);
    const Forces f = pressure_forces(r.surface, case_.chord);
    r.lift_coefficient = f.cy;
    r.drag_coefficient = f.cx;
    r.surface_circulation = f.circulation;
  }
  r.kutta_joukowski_lift = -2.0 * r.circulation / (U * case_.chord);
  PointField g = point_gradient(laplace, xy, r.potential);
  r.cp.resize(static_cast<std::size_t>(np));
  for (int k = 0; k < np; ++k) {
    g.x[k] += U;
    r.cp[k] = 1.0 - (g.x[k] * g.x[k] + g.y[k] * g.y[k]) / (U * U);
  }
  r.velocity = std::move(g);
  const auto t2 = clock::now();
  r.assemble_seconds = std::chrono::duration<double>(t1 - t0).count();
  r.solve_seconds = std::chrono::duration<double>(t2 - t1).count();
  return r;
}

}  // namespace segwave::flow
