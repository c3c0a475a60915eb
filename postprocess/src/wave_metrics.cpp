#include "segwave/postprocess/wave_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "segwave/core/error.hpp"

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

// The basis of the fits: cos kx, sin kx, 1, x - xm, then cos m kx, sin m kx for the
// harmonics m = 2 .. harmonics.
constexpr int max_harmonics = 3;
constexpr int max_basis = 2 + 2 * max_harmonics;
int basis_size(int harmonics) { return 2 + 2 * harmonics; }
void basis(double x, double k, double xm, int harmonics, double b[max_basis]) {
  b[0] = std::cos(k * x), b[1] = std::sin(k * x), b[2] = 1.0, b[3] = x - xm;
  for (int m = 2; m <= harmonics; ++m) b[2 * m] = std::cos(m * k * x), b[2 * m + 1] = std::sin(m * k * x);
}

// Linear least squares on the basis for a fixed k: the normal equations by Gaussian
// elimination with partial pivoting. Returns the sum of squared residuals; c gets the
// coefficients.
double linear_fit(const std::vector<double>& x, const std::vector<double>& f, double k, double xm, int harmonics,
                  double c[max_basis]) {
  const int n = basis_size(harmonics);
  double A[max_basis][max_basis + 1] = {};
  double b[max_basis];
  for (std::size_t j = 0; j < x.size(); ++j) {
    basis(x[j], k, xm, harmonics, b);
    for (int r = 0; r < n; ++r) {
      for (int q = 0; q < n; ++q) A[r][q] += b[r] * b[q];
      A[r][n] += b[r] * f[j];
    }
  }
  for (int col = 0; col < n; ++col) {
    int piv = col;
    for (int r = col + 1; r < n; ++r)
      if (std::abs(A[r][col]) > std::abs(A[piv][col])) piv = r;
    for (int q = 0; q <= n; ++q) std::swap(A[col][q], A[piv][q]);
    SEGWAVE_REQUIRE(A[col][col] != 0.0, "fit_sinusoid: singular normal equations (k = " << k << ")");
    for (int r = col + 1; r < n; ++r) {
      const double m = A[r][col] / A[col][col];
      for (int q = col; q <= n; ++q) A[r][q] -= m * A[col][q];
    }
  }
  for (int r = n - 1; r >= 0; --r) {
    double v = A[r][n];
    for (int q = r + 1; q < n; ++q) v -= A[r][q] * c[q];
    c[r] = v / A[r][r];
  }
  double ss = 0.0;
  for (std::size_t j = 0; j < x.size(); ++j) {
    basis(x[j], k, xm, harmonics, b);
    double r = -f[j];
    for (int q = 0; q < n; ++q) r += c[q] * b[q];
    ss += r * r;
  }
  return ss;
}

// The wavenumber in [k_min, k_max] of least residual of linear_fit (a scan of 400 values,
// then golden-section refinement); c gets its coefficients, ss its sum of squares.
double best_wavenumber(const std::vector<double>& x, const std::vector<double>& eta, double k_min, double k_max,
                       int harmonics, double c[max_basis], double& ss) {
  SEGWAVE_REQUIRE(x.size() == eta.size() && x.size() >= 8,
                  "fit_sinusoid: need matching x and eta, 8 or more samples (got " << x.size() << ")");
  SEGWAVE_REQUIRE(k_min > 0 && k_max > k_min, "fit_sinusoid: need 0 < k_min < k_max (got " << k_min << ", " << k_max << ")");
  const double xm = 0.5 * (x.front() + x.back());
  auto residual = [&](double k) { return linear_fit(x, eta, k, xm, harmonics, c); };
  constexpr int n_scan = 400;
  double best_k = k_min, best = residual(k_min);
  for (int i = 1; i <= n_scan; ++i) {
    const double k = k_min + (k_max - k_min) * i / n_scan;
    const double r = residual(k);
    if (r < best) best = r, best_k = k;
  }
  // Golden section on the bracket around the best scanned value.
  const double h = (k_max - k_min) / n_scan;
  double a = std::max(k_min, best_k - h), b = std::min(k_max, best_k + h);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double k1 = b - g * (b - a), k2 = a + g * (b - a), r1 = residual(k1), r2 = residual(k2);
  for (int it = 0; it < 60 && b - a > 1e-12 * best_k; ++it) {
    if (r1 < r2) {
      b = k2, k2 = k1, r2 = r1, k1 = b - g * (b - a), r1 = residual(k1);
    } else {
      a = k1, k1 = k2, r1 = r2, k2 = a + g * (b - a), r2 = residual(k2);
    }
  }
  const double k = 0.5 * (a + b);
  ss = residual(k);  // also sets c
  return k;
}

// The zero crossings downstream of x_from (linearly interpolated), their sense and the
// index of the sample after each.
struct Crossings {
  std::vector<double> x;
  std::vector<int> sense;  // -1 down-crossing, +1 up-crossing (in increasing x)
  std::vector<std::size_t> after;
};

Crossings zero_crossings(const std::vector<double>& x, const std::vector<double>& eta, double x_from, double noise) {
  SEGWAVE_REQUIRE(x.size() == eta.size() && x.size() >= 3, "wave_metrics: need matching x and eta, 3 or more points");
  for (std::size_t k = 1; k < x.size(); ++k)
    SEGWAVE_REQUIRE(x[k] > x[k - 1], "wave_metrics: x is not increasing at index " << k << " (x = " << x[k] << ")");
  Crossings c;
  for (std::size_t k = 1; k < x.size(); ++k) {
    if (x[k - 1] < x_from) continue;
    const double a = eta[k - 1], b = eta[k];
    if ((a > 0) == (b > 0) || (std::abs(a) <= noise && std::abs(b) <= noise)) continue;
    c.x.push_back(x[k - 1] + (x[k] - x[k - 1]) * a / (a - b));
    c.sense.push_back(b > a ? 1 : -1);
    c.after.push_back(k);
  }
  SEGWAVE_REQUIRE(c.x.size() >= 3, "wave_metrics: only " << c.x.size()
                                                         << " zero crossings downstream; no wave train to measure");
  return c;
}

// Index of the highest (Crest) or lowest (Trough) sample in [from, to).
enum class Extremum { Trough, Crest };
std::size_t extreme_sample(const std::vector<double>& eta, std::size_t from, std::size_t to, Extremum which) {
  std::size_t best = from;
  for (std::size_t k = from; k < to; ++k)
    if (which == Extremum::Trough ? eta[k] < eta[best] : eta[k] > eta[best]) best = k;
  return best;
}

WavelengthMeasures measures_of(const std::vector<double>& x, const std::vector<double>& eta, const Crossings& c) {
  WavelengthMeasures w;
  const std::size_t n = c.x.size();
  w.half_wave_mean = 2.0 * (c.x.back() - c.x.front()) / static_cast<double>(n - 1);
  // Same-sense crossings: the first one's sense.
  w.up_crossings = c.sense.front() == 1;
  std::size_t last = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (c.sense[k] == c.sense.front()) ++w.n_same_sense, last = k;
  if (w.n_same_sense >= 2) w.zero_crossing = (c.x[last] - c.x.front()) / (w.n_same_sense - 1);
  // Crests: one between each up-crossing and the down-crossing that follows it.
  std::vector<double> crests;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    if (c.sense[k] != 1 || c.sense[k + 1] != -1) continue;
    double xe = 0, fe = 0;
    parabolic_extremum(x, eta, extreme_sample(eta, c.after[k], c.after[k + 1], Extremum::Crest), xe, fe);
    crests.push_back(xe);
  }
  w.n_crests = static_cast<int>(crests.size());
  if (crests.size() >= 2) w.crest_to_crest = (crests.back() - crests.front()) / static_cast<double>(crests.size() - 1);
  // The fit over whole waves, first crossing to the last of the same sense.
  w.fit_from = c.x.front();
  w.fit_to = c.x[last];
  std::vector<double> xs, es;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (x[k] >= w.fit_from && x[k] <= w.fit_to) xs.push_back(x[k]), es.push_back(eta[k]);
  if (w.zero_crossing > 0 && xs.size() >= 2 * static_cast<std::size_t>(max_basis)) {
    // With the harmonics: a single sinusoid fitted to a Stokes-like wave over a few whole
    // waves is biased in k by the second harmonic (0.45 % over two waves at e = 0.2).
    const double k0 = 2 * std::numbers::pi / w.zero_crossing;
    double coef[max_basis], ss = 0.0;
    w.fitted = 2 * std::numbers::pi / best_wavenumber(xs, es, 0.7 * k0, 1.3 * k0, max_harmonics, coef, ss);
    w.fit_rms_residual = std::sqrt(ss / static_cast<double>(xs.size()));
  }
  return w;
}

}  // namespace

SinusoidFit fit_sinusoid(const std::vector<double>& x, const std::vector<double>& eta, double k_min, double k_max) {
  double c[max_basis], ss = 0.0;
  SinusoidFit fit;
  fit.wavenumber = best_wavenumber(x, eta, k_min, k_max, 1, c, ss);
  // c0 cos kx + c1 sin kx = A sin(kx + p): A cos p = c1, A sin p = c0.
  fit.amplitude = std::hypot(c[0], c[1]);
  fit.phase = std::atan2(c[0], c[1]);
  fit.offset = c[2];
  fit.slope = c[3];
  fit.rms_residual = std::sqrt(ss / static_cast<double>(x.size()));
  return fit;
}

WavelengthMeasures wavelength_measures(const std::vector<double>& x, const std::vector<double>& eta, double x_from,
                                       double noise) {
  return measures_of(x, eta, zero_crossings(x, eta, x_from, noise));
}

WaveMetrics wave_metrics(const std::vector<double>& x, const std::vector<double>& eta, double x_from, double noise) {
  const Crossings c = zero_crossings(x, eta, x_from, noise);
  WaveMetrics m;
  m.n_crossings = static_cast<int>(c.x.size());
  m.wavelengths = measures_of(x, eta, c);
  m.wavelength = m.wavelengths.zero_crossing;
  // First trough: the lowest point downstream of x_from before the first up-crossing
  // (the surface behind a body first dips); first crest: the highest point between that
  // up-crossing and the next down-crossing.
  std::size_t u = 0;
  while (u < c.sense.size() && c.sense[u] != 1) ++u;
  SEGWAVE_REQUIRE(u < c.sense.size(), "wave_metrics: no up-crossing downstream of x = " << x_from);
  std::size_t start = 0;
  while (start < x.size() && x[start] < x_from) ++start;
  parabolic_extremum(x, eta, extreme_sample(eta, start, c.after[u], Extremum::Trough), m.first_trough_x,
                     m.first_trough);
  const std::size_t crest_end = u + 1 < c.after.size() ? c.after[u + 1] : x.size();
  parabolic_extremum(x, eta, extreme_sample(eta, c.after[u], crest_end, Extremum::Crest), m.first_crest_x,
                     m.first_crest);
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
