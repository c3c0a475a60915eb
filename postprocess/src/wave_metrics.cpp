#include "segwave/postprocess/wave_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "segwave/grid/error.hpp"

namespace segwave::postprocess {
namespace {

// Vertex of the parabola through three neighbouring samples around index k.
void parabolic_extremum(const std::vector<double>& x, const std::vector<double>& f, std::size_t k, double& xe,
                        double& fe) {
  xe = x[k];
  fe = f[k];
  if (k == 0 || k + 1 >= x.size()) return;
  const double x0 = x[k - 1], x1 = x[k], x2 = x[k + 1], f0 = f[k - 1], f1 = f[k], f2 = f[k + 1];
  const double d = (x0 - x1) * (x0 - x2) * (x1 - x2);
  const double a = (x2 * (f1 - f0) + x1 * (f0 - f2) + x0 * (f2 - f1)) / d;
  const double b = (x2 * x2 * (f0 - f1) + x1 * x1 * (f2 - f0) + x0 * x0 * (f1 - f2)) / d;
  const double c = (x1 * x2 * (x1 - x2) * f0 + x2 * x0 * (x2 - x0) * f1 + x0 * x1 * (x0 - x1) * f2) / d;
  if (a == 0.0) return;
  xe = -b / (2 * a);
  fe = c - b * b / (4 * a);
}

}  // namespace

WaveMetrics wave_metrics(const std::vector<double>& x, const std::vector<double>& eta, double x_from, double noise) {
  SEGWAVE_REQUIRE(x.size() == eta.size() && x.size() >= 3, "wave_metrics: need matching x and eta, 3 or more points");
  for (std::size_t k = 1; k < x.size(); ++k)
    SEGWAVE_REQUIRE(x[k] > x[k - 1], "wave_metrics: x is not increasing at index " << k << " (x = " << x[k] << ")");
  std::vector<double> cross;
  std::vector<int> kind;  // -1 down-crossing, +1 up-crossing
  std::vector<std::size_t> after;
  for (std::size_t k = 1; k < x.size(); ++k) {
    if (x[k - 1] < x_from) continue;
    const double a = eta[k - 1], b = eta[k];
    if ((a > 0) == (b > 0) || (std::abs(a) <= noise && std::abs(b) <= noise)) continue;
    cross.push_back(x[k - 1] + (x[k] - x[k - 1]) * a / (a - b));
    kind.push_back(b > a ? 1 : -1);
    after.push_back(k);
  }
  SEGWAVE_REQUIRE(cross.size() >= 3, "wave_metrics: only " << cross.size()
                                                           << " zero crossings downstream; no wave train to measure");
  WaveMetrics m;
  m.n_crossings = static_cast<int>(cross.size());
  m.wavelength = 2.0 * (cross.back() - cross.front()) / static_cast<double>(cross.size() - 1);
  // First trough: the lowest point downstream of x_from before the first up-crossing
  // (the surface behind a body first dips); first crest: the highest point between that
  // up-crossing and the next down-crossing.
  std::size_t u = 0;
  while (u < kind.size() && kind[u] != 1) ++u;
  SEGWAVE_REQUIRE(u < kind.size(), "wave_metrics: no up-crossing downstream of x = " << x_from);
  auto extremum = [&](std::size_t from, std::size_t to, bool minimum, double& xe, double& fe) {
    std::size_t best = from;
    for (std::size_t k = from; k < to; ++k)
      if (minimum ? eta[k] < eta[best] : eta[k] > eta[best]) best = k;
    parabolic_extremum(x, eta, best, xe, fe);
  };
  std::size_t start = 0;
  while (start < x.size() && x[start] < x_from) ++start;
  extremum(start, after[u], true, m.first_trough_x, m.first_trough);
  const std::size_t crest_end = u + 1 < after.size() ? after[u + 1] : x.size();
  extremum(after[u], crest_end, false, m.first_crest_x, m.first_crest);
  return m;
}

TrainHeight train_height(const std::vector<double>& x, const std::vector<double>& eta, double min_separation) {
  SEGWAVE_REQUIRE(x.size() == eta.size() && x.size() >= 3, "train_height: need matching x and eta, 3 or more points");
  std::vector<double> xe, fe;
  std::vector<bool> is_max;
  for (std::size_t k = 1; k + 1 < x.size(); ++k) {
    const double a = eta[k] - eta[k - 1], b = eta[k + 1] - eta[k];
    if (!(a * b < 0)) continue;
    const bool maximum = a > 0;
    double xv = 0, fv = 0;
    parabolic_extremum(x, eta, k, xv, fv);
    if (!xe.empty() && (xv - xe.back() < min_separation || is_max.back() == maximum)) {
      // a ripple: keep the larger excursion of the same kind, drop a too-close opposite one
      if (is_max.back() == maximum) {
        if (maximum ? fv > fe.back() : fv < fe.back()) xe.back() = xv, fe.back() = fv;
      } else {
        xe.pop_back(), fe.pop_back(), is_max.pop_back();
      }
      continue;
    }
    xe.push_back(xv), fe.push_back(fv), is_max.push_back(maximum);
  }
  SEGWAVE_REQUIRE(xe.size() >= 2, "train_height: " << xe.size() << " extrema; no wave train");
  TrainHeight h;
  for (std::size_t k = 0; k + 1 < fe.size(); ++k) h.mean += std::abs(fe[k + 1] - fe[k]);
  h.n_heights = static_cast<int>(fe.size()) - 1;
  h.mean /= h.n_heights;
  return h;
}

ProfileComparison compare_profiles(const std::vector<double>& xc, const std::vector<double>& ec,
                                   const std::vector<double>& xm, const std::vector<double>& em, double from_c,
                                   double from_m) {
  const WaveMetrics a = wave_metrics(xc, ec, from_c), b = wave_metrics(xm, em, from_m);
  ProfileComparison r;
  r.shift = b.first_trough_x - a.first_trough_x;
  double sum = 0;
  for (std::size_t k = 0; k < xm.size(); ++k) {
    const double xq = xm[k] - r.shift;  // measured station in computed coordinates
    if (xq < xc.front() || xq > xc.back()) continue;
    const auto it = std::upper_bound(xc.begin(), xc.end(), xq);
    const std::size_t j = std::min<std::size_t>(static_cast<std::size_t>(it - xc.begin()), xc.size() - 1);
    const double t = (xq - xc[j - 1]) / (xc[j] - xc[j - 1]);
    const double diff = (1 - t) * ec[j - 1] + t * ec[j] - em[k];
    sum += diff * diff;
    r.max_difference = std::max(r.max_difference, std::abs(diff));
    ++r.n_points;
  }
  SEGWAVE_REQUIRE(r.n_points > 0, "compare_profiles: the aligned profiles do not overlap");
  r.rms_difference = std::sqrt(sum / r.n_points);
  return r;
}

}  // namespace segwave::postprocess
