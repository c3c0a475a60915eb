// The lifting problem: body loop, wake cut over its pieces, phi_0 + J phi_1 and the Kutta condition.
#include "segwave/flow/lifting.hpp"

#include <algorithm>
#include <cmath>

#include "segwave/core/error.hpp"

namespace segwave::flow {
namespace {

// Every problem of the body and cut sides against the grid's topology.
std::vector<std::string> side_problems(const grid::Linking& L, const LiftingBody& b) {
  std::vector<std::string> problems;
  auto exists = [&](const grid::SideRef& s) { return s.segment >= 0 && s.segment < L.n_segments(); };
  for (const grid::SideRef& s : b.sides)
    if (!exists(s) || !L.is_fixed(s)) problems.push_back("body: " + grid::side_label(s) + " is not a fixed side");
  for (const grid::SideRef& s : b.cut)
    if (!exists(s) || L.is_fixed(s)) problems.push_back("wake: " + grid::side_label(s) + " is not a matched (M) side");
  if (b.kutta && !b.cut.empty() && b.sides.empty()) problems.push_back("wake: a wake cut needs a body");
  return problems;
}

// The Laplace operator, after the sides are known to be valid.
LaplaceSolver checked_laplace(const grid::Linking& L, BoundaryConditions conditions, const LiftingBody& b,
                              const std::string& source) {
  std::vector<std::string> problems = side_problems(L, b);
  if (!problems.empty()) throw InputError(source, std::move(problems));
  return LaplaceSolver(L, std::move(conditions), b.cut);
}

}  // namespace

LiftingProblem::LiftingProblem(const grid::Linking& linking, BoundaryConditions conditions, LiftingBody body,
                               const std::string& source)
    : body_(std::move(body)), laplace_(checked_laplace(linking, std::move(conditions), body_, source)) {
  if (has_body()) loop_ = body_loop(linking, body_.sides);
  // The joined cut: a piece continues the previous one where they overlap (the end of one
  // piece lies in the overlap strip of the next connection: one or two shared points).
  for (int c = 0; c < static_cast<int>(body_.cut.size()); ++c) {
    const auto& pts = laplace_.cut_points(c);
    std::vector<int> index;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const auto found = std::find(wake_points_.begin(), wake_points_.end(), pts[k]);
      if (found != wake_points_.end()) {
        index.push_back(static_cast<int>(found - wake_points_.begin()));
        continue;
      }
      if (c > 0 && k == 0)
        throw InputError(source, {"wake: " + grid::side_label(body_.cut[c]) +
                                  " does not start on the previous piece of the cut"});
      index.push_back(static_cast<int>(wake_points_.size()));
      wake_points_.push_back(pts[k]);
    }
    wake_index_.push_back(std::move(index));
  }
  if (lifting() && body_.kutta && loop_.points.front() != wake_points_.front())
    throw InputError(source, {"wake: the cut starts at point " + std::to_string(wake_points_.front()) +
                              ", but the body loop at point " + std::to_string(loop_.points.front()) +
                              "; list the body sides from the trailing edge"});
}

std::vector<std::vector<double>> LiftingProblem::piece_jumps(const std::vector<double>& wake) const {
  std::vector<std::vector<double>> out;
  for (const auto& index : wake_index_) {
    std::vector<double> j(index.size());
    for (std::size_t k = 0; k < index.size(); ++k) j[k] = wake[index[k]];
    out.push_back(std::move(j));
  }
  return out;
}

BodySurface LiftingProblem::body_surface(const grid::Coordinates& xy, const Potential& potential, double U) const {
  return flow::body_surface(laplace_, xy, potential, loop_, U,
                            body_.sharp_trailing_edge ? LoopEnds::SharpEdge : LoopEnds::Smooth);
}

LiftingSolution LiftingProblem::solve(const grid::Coordinates& xy, const LaplaceData& d0, const LaplaceData& d1,
                                      double U, double imposed_jump) const {
  LiftingSolution r;
  if (!lifting()) {
    r.potential = {laplace_.solve(d0), d0.jumps};
  } else {
    std::vector<std::vector<double>> sol = laplace_.solve(std::vector<LaplaceData>{d0, d1});
    r.potential = {std::move(sol[0]), d0.jumps};
    const Potential unit{std::move(sol[1]), d1.jumps};
    r.jump = imposed_jump;
    if (body_.kutta) {
      const BodySurface b0 = body_surface(xy, r.potential, U), b1 = body_surface(xy, unit, 0.0);
      const int N = static_cast<int>(b0.points.size()) - 1;
      const double ka = b0.vt[1] + b0.vt[N - 1], kb = b1.vt[1] + b1.vt[N - 1];
      if (!(std::abs(kb) > 0.0) || !std::isfinite(ka))
        throw NumericalError("Kutta condition: the unit circulation gives no trailing-edge velocity");
      r.jump = -ka / kb;
    }
    for (std::size_t g = 0; g < r.potential.phi.size(); ++g) r.potential.phi[g] += r.jump * unit.phi[g];
    for (std::size_t c = 0; c < r.potential.jumps.size() && c < unit.jumps.size(); ++c)
      for (std::size_t k = 0; k < r.potential.jumps[c].size() && k < unit.jumps[c].size(); ++k)
        r.potential.jumps[c][k] += r.jump * unit.jumps[c][k];
  }
  if (has_body()) r.body = body_surface(xy, r.potential, U);
  return r;
}

}  // namespace segwave::flow
