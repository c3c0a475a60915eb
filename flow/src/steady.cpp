// Steady lifting potential flow: phi_0 + J phi_1, Kutta condition, forces.
#include "segwave/flow/steady.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

#include "segwave/core/error.hpp"

namespace segwave::flow {

namespace {

SideConditions conditions_of(const grid::Linking& L, const SideBcs& sides) {
  SEGWAVE_REQUIRE(static_cast<int>(sides.size()) == L.n_segments(),
                  "flow: side conditions for " << sides.size() << " segments, the grid has " << L.n_segments());
  SideConditions c = all_neumann(L);
  for (std::size_t s = 0; s < sides.size(); ++s)
    for (int k = 0; k < 4; ++k) {
      const auto kind = sides[s][k].kind;
      c[s][k] = (kind == SideBc::Kind::Potential || kind == SideBc::Kind::Vortex) ? BcType::Dirichlet : BcType::Neumann;
    }
  return c;
}

std::vector<grid::SideRef> cuts_of(const SteadyCase& p) {
  std::vector<grid::SideRef> c;
  if (p.cut) c.push_back(*p.cut);
  c.insert(c.end(), p.cut_continuations.begin(), p.cut_continuations.end());
  return c;
}

}  // namespace

SteadySolver::SteadySolver(const grid::Linking& linking, SteadyCase problem)
    : case_(std::move(problem)), laplace_(linking, conditions_of(linking, case_.sides), cuts_of(case_)) {
  SEGWAVE_REQUIRE(!case_.kutta || case_.cut, "flow: the Kutta condition needs a wake cut");
  SEGWAVE_REQUIRE(case_.cut || case_.cut_continuations.empty(), "flow: cut continuations without a cut");
  SEGWAVE_REQUIRE(!case_.kutta || case_.body, "flow: the Kutta condition needs a body");
  SEGWAVE_REQUIRE(!case_.body || case_.body->segment < linking.n_segments(),
                  "flow: body on segment " << case_.body->segment + 1 << " of " << linking.n_segments());
  SEGWAVE_REQUIRE(case_.U != 0.0, "flow: the stream speed U must not be 0");
}

SteadyResult SteadySolver::solve(const grid::Coordinates& xy) {
  using clock = std::chrono::steady_clock;
  const grid::Linking& L = laplace_.linking();
  const double U = case_.U;
  const auto t0 = clock::now();
  laplace_.assemble(xy);
  const auto t1 = clock::now();
  SteadyResult r;
  r.unknowns = laplace_.n_unknowns();
  const int np = L.n_points();

  // Body orientation (the sense of increasing k) for the vortex far field.
  const std::vector<double> zero(static_cast<std::size_t>(np), 0.0);
  const bool has_body = case_.body.has_value();
  std::vector<grid::SideRef> body_pieces;
  if (has_body) body_pieces.push_back(*case_.body);
  body_pieces.insert(body_pieces.end(), case_.body_continuations.begin(), case_.body_continuations.end());
  const double sense = has_body ? body_surface(laplace_, xy, zero, {}, body_pieces, U,
                                               case_.sharp_trailing_edge)
                                      .orientation
                                : 1.0;

  // Right-hand sides: phi_0 (U, no jump) and phi_1 (unit jump, U = 0).
  LaplaceData d0, d1;
  d0.flux = [this, U](const BoundaryEdge& e, double, double) {
    const SideBc& bc = case_.sides[e.side.segment][grid::side_index(e.side.side)];
    if (bc.kind == SideBc::Kind::Body) return -U * e.nx;
    if (bc.kind == SideBc::Kind::Flux) return bc.value;
    return 0.0;
  };
  d0.dirichlet.assign(static_cast<std::size_t>(np), 0.0);
  d1.dirichlet.assign(static_cast<std::size_t>(np), 0.0);
  const bool has_cut = case_.cut.has_value();
  double theta_cut = 0.0;
  int cut_far = -1;
  const int n_cuts = static_cast<int>(laplace_.cuts().size());
  if (has_cut) {
    for (int c = 0; c < n_cuts; ++c) {
      const auto& cp = laplace_.cut_points(c);
      d0.jumps.push_back(std::vector<double>(cp.size(), 0.0));
      d1.jumps.push_back(std::vector<double>(cp.size(), 1.0));
      for (int g : {cp.front(), cp.back()})
        if (laplace_.is_dirichlet(g)) cut_far = g;
    }
    if (cut_far >= 0)
      theta_cut = std::atan2(xy.y[cut_far] - case_.vortex_centre.y, xy.x[cut_far] - case_.vortex_centre.x);
  }
  for (int s = 0; s < L.n_segments(); ++s)
    for (grid::Side side : grid::all_sides) {
      const SideBc& bc = case_.sides[s][grid::side_index(side)];
      if (bc.kind != SideBc::Kind::Potential && bc.kind != SideBc::Kind::Vortex) continue;
      for (int g : L.side_points(s, side, 0)) {
        if (g < 0) continue;
        if (bc.kind == SideBc::Kind::Potential) {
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
  std::vector<std::vector<double>> sol = laplace_.solve(has_cut ? std::vector<LaplaceData>{d0, d1} : std::vector<LaplaceData>{d0});

  // Circulation: Kutta (equal and opposite tangential velocity at the points next to the
  // trailing edge, i.e. equal pressure) or imposed.
  double J = 0.0;
  if (has_cut) {
    if (case_.kutta) {
      const BodySurface b0 = body_surface(laplace_, xy, sol[0], d0.jumps, body_pieces, U,
                                          case_.sharp_trailing_edge);
      const BodySurface b1 = body_surface(laplace_, xy, sol[1], d1.jumps, body_pieces, 0.0,
                                          case_.sharp_trailing_edge);
      const int N = static_cast<int>(b0.points.size()) - 1;
      const double a = b0.vt[1] + b0.vt[N - 1], b = b1.vt[1] + b1.vt[N - 1];
      SEGWAVE_REQUIRE(b != 0.0, "flow: Kutta condition is singular (unit jump gives no trailing-edge velocity)");
      J = -a / b;
    } else {
      J = case_.circulation * sense;
    }
  }
  r.jump = J;
  r.phi = sol[0];
  if (has_cut)
    for (int g = 0; g < np; ++g) r.phi[g] += J * sol[1][g];
  std::vector<std::vector<double>> jumps;
  if (has_cut)
    for (int c = 0; c < n_cuts; ++c) jumps.push_back(std::vector<double>(laplace_.cut_points(c).size(), J));
  r.circulation = J * sense;
  if (has_body) {
    r.surface =
        body_surface(laplace_, xy, r.phi, jumps, body_pieces, U, case_.sharp_trailing_edge);
    const Forces f = pressure_forces(r.surface, case_.chord);
    r.lift_coefficient = f.cy;
    r.drag_coefficient = f.cx;
    r.surface_circulation = f.circulation;
  }
  r.kutta_joukowski_lift = -2.0 * r.circulation / (U * case_.chord);
  PointField g = point_gradient(laplace_, xy, r.phi, jumps);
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
