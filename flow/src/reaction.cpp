#include "segwave/flow/laplace.hpp"
#include "segwave/core/error.hpp"

namespace segwave::flow {

std::vector<double> LaplaceSolver::reaction(const Potential& potential) const {
  const std::vector<double>& phi = potential.phi;
  const std::vector<std::vector<double>>& jumps = potential.jumps;
  SEGWAVE_REQUIRE(static_cast<int>(phi.size()) == linking_->n_points(),
                  "flow: reaction of " << phi.size() << " values, the grid has " << linking_->n_points());
  SEGWAVE_REQUIRE(jumps.empty() || jumps.size() == cuts_.size(),
                  "flow: jumps for " << jumps.size() << " cuts, the solver has " << cuts_.size());
  std::vector<int> shifted_of(elements_.size(), -1);
  if (!jumps.empty())
    for (std::size_t k = 0; k < shifted_.size(); ++k) shifted_of[shifted_[k].element] = static_cast<int>(k);
  std::vector<double> r(phi.size(), 0.0), K, v;
  for (int e = 0; e < static_cast<int>(elements_.size()); ++e) {
    element_matrix(e, xy_, K);
    const Element& el = elements_[e];
    v.assign(static_cast<std::size_t>(el.n), 0.0);
    for (int b = 0; b < el.n; ++b) v[b] = phi[nodes_[el.first + b]];
    if (shifted_of[e] >= 0)
      for (int b = 0; b < el.n; ++b) {
        const auto [c, kk] = shifted_[shifted_of[e]].shift[b];
        if (c >= 0 && !jumps[c].empty()) v[b] += jumps[c][kk];
      }
    for (int a = 0; a < el.n; ++a) {
      double s = 0.0;
      for (int b = 0; b < el.n; ++b) s += K[static_cast<std::size_t>(a * el.n + b)] * v[b];
      r[nodes_[el.first + a]] += s;
    }
  }
  return r;
}

}  // namespace segwave::flow
