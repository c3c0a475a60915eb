#include "segwave/flow/laplace.hpp"
#include "segwave/grid/error.hpp"

namespace segwave::flow {

std::vector<double> LaplaceSolver::reaction(const std::vector<double>& phi) const {
  SEGWAVE_REQUIRE(cuts_.empty(), "flow: reaction() does not support wake cuts");
  SEGWAVE_REQUIRE(static_cast<int>(phi.size()) == linking_->n_points(),
                  "flow: reaction of " << phi.size() << " values, the grid has " << linking_->n_points());
  std::vector<double> r(phi.size(), 0.0), K;
  for (int e = 0; e < static_cast<int>(elements_.size()); ++e) {
    element_matrix(e, xy_, K);
    const Element& el = elements_[e];
    for (int a = 0; a < el.n; ++a) {
      double s = 0.0;
      for (int b = 0; b < el.n; ++b) s += K[static_cast<std::size_t>(a * el.n + b)] * phi[nodes_[el.first + b]];
      r[nodes_[el.first + a]] += s;
    }
  }
  return r;
}

}  // namespace segwave::flow
