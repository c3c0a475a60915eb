#include "segwave/coupling/tank_dtn.hpp"

#include <cmath>
#include <numbers>

#include "segwave/core/error.hpp"

namespace segwave::coupling {

TankDtN::TankDtN(double length, double depth, int n_intervals) : length_(length), depth_(depth), n_(n_intervals) {
  SEGWAVE_REQUIRE(length > 0 && depth > 0 && n_intervals >= 2,
                  "tank: length " << length << ", depth " << depth << ", " << n_intervals << " intervals");
  const int n = n_ + 1;
  matrix_.assign(static_cast<std::size_t>(n * n), 0.0);
  const double pi = std::numbers::pi;
  // DCT-I: a_k = (2/N) sum_j'' phi_j cos(pi k j / N); phi_j = sum_k'' a_k cos(pi k j / N).
  for (int k = 0; k <= n_; ++k) {
    const double kk = k * pi / length_;
    const double sigma = kk * std::tanh(kk * depth_);
    const double wk = (k == 0 || k == n_) ? 0.5 : 1.0;
    for (int i = 0; i <= n_; ++i) {
      const double ci = std::cos(pi * k * i / n_);
      for (int j = 0; j <= n_; ++j) {
        const double wj = (j == 0 || j == n_) ? 0.5 : 1.0;
        matrix_[static_cast<std::size_t>(i * n + j)] += wk * sigma * ci * (2.0 / n_) * wj * std::cos(pi * k * j / n_);
      }
    }
  }
}

std::vector<double> TankDtN::stations() const {
  std::vector<double> x(static_cast<std::size_t>(n_ + 1));
  for (int j = 0; j <= n_; ++j) x[j] = length_ * j / n_;
  return x;
}

SurfaceFlow TankDtN::solve(const FreeSurfaceState& state, const Stage&) {
  const std::size_t n = static_cast<std::size_t>(n_ + 1);
  SEGWAVE_REQUIRE(state.phi_s.size() == n, "tank: " << state.phi_s.size() << " stations, expected " << n);
  SurfaceFlow f;
  f.w.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double s = 0.0;
    for (std::size_t j = 0; j < n; ++j) s += matrix_[i * n + j] * state.phi_s[j];
    f.w[i] = s;
  }
  return f;
}

}  // namespace segwave::coupling
