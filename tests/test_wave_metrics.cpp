// Wave-train figures against exact values of synthetic profiles, and the Duncan (1983)
// measured profile read from the case directory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "segwave/grid/curve.hpp"
#include "segwave/core/error.hpp"
#include "segwave/postprocess/wave_metrics.hpp"

using namespace segwave;
using namespace segwave::postprocess;

TEST(WaveMetrics, SinusoidGivesItsWavelengthTroughAndCrest) {
  // eta = -A sin(k (x - x0)) for x > x0: first trough at x0 + lambda/4, crest at x0 + 3 lambda/4.
  const double lambda = 0.41, A = 0.02, x0 = 0.3, k = 2 * std::numbers::pi / lambda;
  std::vector<double> x, eta;
  for (int j = 0; j <= 600; ++j) {
    x.push_back(-0.2 + 2.4 * j / 600.0);
    eta.push_back(x.back() > x0 ? -A * std::sin(k * (x.back() - x0)) : 0.0);
  }
  const WaveMetrics m = wave_metrics(x, eta, 0.0);
  EXPECT_NEAR(m.wavelength, lambda, 1e-6);
  EXPECT_NEAR(m.first_trough_x, x0 + lambda / 4, 1e-4);
  EXPECT_NEAR(m.first_trough, -A, 2e-6);
  EXPECT_NEAR(m.first_crest_x, x0 + 3 * lambda / 4, 1e-4);
  EXPECT_NEAR(m.first_crest, A, 2e-6);
}

namespace {

// Stations on [x0, x1] with the spacing varying by +-30 % (n + 1 stations).
std::vector<double> stretched_stations(double x0, double x1, int n) {
  std::vector<double> x;
  const double w = 2 * std::numbers::pi * 7;  // whole cycles: the ends stay at x0 and x1
  for (int j = 0; j <= n; ++j) {
    const double s = static_cast<double>(j) / n;
    x.push_back(x0 + (x1 - x0) * (s + 0.3 * std::sin(w * s) / w));
  }
  return x;
}

}  // namespace

TEST(WaveMetrics, WavelengthMeasuresOfASinusoidOnNonUniformStations) {
  // eta = A sin(k x + p) on 6.4 wavelengths, 30 stations per wavelength on average, the
  // spacing varying by +-30 %. Each measure's error: crests (parabolic vertices) and
  // crossings (linear interpolation) are in error by O(h^3) where the sine's second or
  // third derivative vanishes (measured 1.0e-5 and 5e-6 wavelengths on the mean spacing
  // over 4 and 5 waves; 3e-5 asserted); the fit is exact to round-off.
  const double lambda = 0.41, A = 0.01, p = 0.4, k = 2 * std::numbers::pi / lambda;
  const std::vector<double> x = stretched_stations(0.0, 6.4 * lambda, 192);
  std::vector<double> eta;
  for (const double xx : x) eta.push_back(A * std::sin(k * xx + p));
  const WavelengthMeasures w = wavelength_measures(x, eta);
  EXPECT_EQ(w.n_crests, 5);
  EXPECT_EQ(w.n_same_sense, 6);
  EXPECT_FALSE(w.up_crossings);  // sin(k x + 0.4) first crosses downwards
  EXPECT_NEAR(w.crest_to_crest / lambda, 1.0, 3e-5);
  EXPECT_NEAR(w.zero_crossing / lambda, 1.0, 3e-5);
  EXPECT_NEAR(w.fitted / lambda, 1.0, 1e-9);
  EXPECT_LT(w.fit_rms_residual, 1e-12);
  // The fit's window runs from the first down-crossing to the last: five whole waves.
  EXPECT_NEAR(w.fit_from, (std::numbers::pi - p) / k, 1e-4 * lambda);
  EXPECT_NEAR(w.fit_to - w.fit_from, 5 * lambda, 1e-4 * lambda);
}

TEST(WaveMetrics, WavelengthMeasuresOfAnAsymmetricWaveCountWholeWaves) {
  // A Stokes-like wave eta = A (cos t + e cos 2t), t = k x, e = 0.2: sharp crests (width
  // 2 t* with cos t* = c* = (sqrt(1 + 8 e^2) - 1) / (4 e)) and flat troughs (2 pi - 2 t*).
  // The profile starts just behind a crest and ends after the third up-crossing: crossings
  // down, up, ..., up (6 crossings, 5 half-waves: 3 troughs, 2 crests), so the half-wave
  // mean is 2 (3 lambda - 2 t* / k) / 5, 2.4 % long, while every whole-wave measure is
  // exact up to the sampling error (60 stations per wavelength on average, +-30 %). Here
  // eta'' does not vanish at the crossings: their linear interpolation is in error by
  // O(h^2), about 6e-5 wavelengths on the two-wave mean (1e-4 asserted); the crests' by
  // O(h^3) as for the sine.
  const double lambda = 0.41, A = 0.01, e = 0.2, k = 2 * std::numbers::pi / lambda;
  const double c_star = (std::sqrt(1 + 8 * e * e) - 1) / (4 * e), t_star = std::acos(c_star);
  const std::vector<double> x = stretched_stations(0.05 * lambda, 3.1 * lambda, 183);
  std::vector<double> eta;
  for (const double xx : x) eta.push_back(A * (std::cos(k * xx) + e * std::cos(2 * k * xx)));
  const WavelengthMeasures w = wavelength_measures(x, eta);
  const double half_wave_exact = 2 * (3 * lambda - 2 * t_star / k) / 5;
  EXPECT_GT(half_wave_exact / lambda - 1, 0.02);
  EXPECT_NEAR(w.half_wave_mean / half_wave_exact, 1.0, 1e-4);
  EXPECT_EQ(w.n_crests, 2);      // the crests at x = lambda and 2 lambda (the one at 3 lambda is cut)
  EXPECT_EQ(w.n_same_sense, 3);  // down-crossings at t*, 2 pi + t*, 4 pi + t*
  EXPECT_FALSE(w.up_crossings);
  EXPECT_NEAR(w.crest_to_crest / lambda, 1.0, 3e-5);
  EXPECT_NEAR(w.zero_crossing / lambda, 1.0, 1e-4);
  // The fit carries the harmonics, so it is exact for this wave; a single sinusoid fitted
  // over the same two waves would read 0.45 % long.
  EXPECT_NEAR(w.fitted / lambda, 1.0, 1e-9);
  EXPECT_LT(w.fit_rms_residual, 1e-12);
  // wave_metrics reports the zero-crossing measure as its wavelength.
  const WaveMetrics m = wave_metrics(x, eta);
  EXPECT_EQ(m.wavelength, w.zero_crossing);
  EXPECT_EQ(m.n_crossings, 6);
}

TEST(WaveMetrics, ComparisonAlignsOnTheFirstTrough) {
  const double lambda = 0.5, k = 2 * std::numbers::pi / lambda;
  std::vector<double> xc, ec, xm, em;
  for (int j = 0; j <= 400; ++j) {
    xc.push_back(2.0 * j / 400.0);
    ec.push_back(xc.back() > 0.1 ? -0.01 * std::sin(k * (xc.back() - 0.1)) : 0.0);
  }
  for (int j = 0; j <= 50; ++j) {
    xm.push_back(0.5 + 1.2 * j / 50.0);
    em.push_back(xm.back() > 0.6 ? -0.011 * std::sin(k * (xm.back() - 0.6)) : 0.0);
  }
  const ProfileComparison c = compare_profiles(xc, ec, xm, em);
  EXPECT_NEAR(c.shift, 0.5, 1e-3);
  EXPECT_NEAR(c.max_difference, 0.001, 5e-5);  // the amplitudes differ by 10 %
}

TEST(WaveMetrics, DuncanMeasuredProfile) {
  // cases/duncan1983/duncan1983_h21cm.txt (cm): the published non-breaking profile.
  const auto p = grid::read_point_file(std::string(SEGWAVE_SOURCE_DIR) + "/cases/duncan1983/duncan1983_h21cm.txt");
  std::vector<double> x, eta;
  for (const auto& q : p) {
    x.push_back(q.x);
    eta.push_back(q.y);
  }
  const WaveMetrics m = wave_metrics(x, eta);
  // Linear theory for U = 0.8 m/s: lambda = 2 pi U^2 / g = 41.0 cm; the measured train
  // is within 1 % of it (measured 40.95 cm from 5 crossings).
  EXPECT_NEAR(m.wavelength / (2 * std::numbers::pi * 0.64 / 9.81 * 100), 1.0, 0.01);
  EXPECT_EQ(m.n_crossings, 5);
  // The profile starts in the first trough: 3 up-crossings (two whole waves), 2 crests.
  // Each whole-wave measure is within 1.5 % of linear theory (crest-to-crest 41.28 cm,
  // fitted 41.35 cm).
  EXPECT_TRUE(m.wavelengths.up_crossings);
  EXPECT_EQ(m.wavelengths.n_same_sense, 3);
  EXPECT_EQ(m.wavelengths.n_crests, 2);
  EXPECT_EQ(m.wavelength, m.wavelengths.zero_crossing);
  EXPECT_NEAR(m.wavelengths.crest_to_crest / (2 * std::numbers::pi * 0.64 / 9.81 * 100), 1.0, 0.015);
  EXPECT_NEAR(m.wavelengths.fitted / (2 * std::numbers::pi * 0.64 / 9.81 * 100), 1.0, 0.015);
  // The table's lowest and highest samples are -2.109 (x = 33.7) and 2.023 (x = 57.9);
  // the parabolic vertices lie just beyond them.
  EXPECT_NEAR(m.first_trough, -2.116, 0.005);
  EXPECT_NEAR(m.first_trough_x, 34.66, 0.05);
  EXPECT_NEAR(m.first_crest, 2.026, 0.005);
  EXPECT_NEAR(m.first_crest_x, 58.17, 0.05);
  RecordProperty("duncan_wavelength_cm", std::to_string(m.wavelength));
}

TEST(WaveMetrics, TooFewCrossingsIsAClearError) {
  EXPECT_THROW(wave_metrics({0, 1, 2, 3}, {1, 1, -1, -1}), segwave::Error);
  EXPECT_THROW(wave_metrics({0, 2, 1}, {1, -1, 1}), segwave::Error);
}

TEST(WaveMetrics, TrainHeightOfASinusoidIgnoresRipples) {
  // eta = A sin(k x) + a grid-scale ripple: the mean crest-to-trough height is 2 A.
  std::vector<double> x, eta;
  const double A = 0.02, k = 2 * std::numbers::pi / 0.4;
  for (int i = 0; i <= 400; ++i) {
    x.push_back(0.005 * i);
    eta.push_back(A * std::sin(k * x.back()) + 2e-4 * ((i % 2) ? 1.0 : -1.0) * (i % 40 == 7 ? 1.0 : 0.0));
  }
  const auto h = segwave::postprocess::train_height(x, eta, 0.05);
  EXPECT_NEAR(h.mean, 2 * A, 1e-3 * 2 * A);
  EXPECT_EQ(h.n_heights, 9);  // 10 extrema in 5 wavelengths
}

TEST(WaveMetrics, SinusoidFitRecoversAmplitudeWavenumberAndPhaseUnderNoiseAndALongWave) {
  // eta = 0.2 + 0.05 x + A sin(k x + p) + a long wave (k/4) + saw-tooth noise at 1/4 of A:
  // the fit takes up the level, the slope and most of the long wave; half the largest
  // crest-to-trough height of the same samples is biased high by the noise.
  const double A = 1.0e-3, k = 15.3, p = 0.7;
  std::vector<double> x, eta;
  for (int j = 0; j <= 80; ++j) {
    x.push_back(0.6 + 0.02 * j);
    const double xx = x.back();
    eta.push_back(2e-4 + 5e-5 * xx + A * std::sin(k * xx + p) + 0.1 * A * std::cos(0.25 * k * xx) +
                  0.25 * A * (j % 2 == 0 ? 1.0 : -1.0));
  }
  const SinusoidFit f = fit_sinusoid(x, eta, 0.7 * k, 1.3 * k);
  EXPECT_NEAR(f.amplitude / A, 1.0, 0.03);
  EXPECT_NEAR(f.wavenumber / k, 1.0, 0.005);
  EXPECT_NEAR(std::remainder(f.phase - p, 2 * std::numbers::pi), 0.0, 0.05);
  EXPECT_NEAR(f.rms_residual / A, 0.25, 0.03);  // what remains is the saw-tooth
  double half_height = 0.0;
  for (std::size_t a = 0; a < x.size(); ++a)
    for (std::size_t b = a; b < x.size() && x[b] - x[a] < 0.6 * 2 * std::numbers::pi / k; ++b)
      half_height = std::max(half_height, 0.5 * std::abs(eta[a] - eta[b]));
  EXPECT_GT(half_height / A, 1.2);

  // A clean sinusoid: exact to round-off.
  for (std::size_t j = 0; j < x.size(); ++j) eta[j] = A * std::sin(k * x[j] + p);
  const SinusoidFit g = fit_sinusoid(x, eta, 0.7 * k, 1.3 * k);
  EXPECT_NEAR(g.amplitude, A, 1e-9);
  EXPECT_NEAR(g.wavenumber, k, 1e-6);
  EXPECT_LT(g.rms_residual, 1e-10);
}

TEST(WaveMetrics, SinusoidFitRejectsTooFewSamplesAndABadRange) {
  const std::vector<double> x = {0, 1, 2, 3, 4, 5, 6, 7}, e = {0, 1, 0, -1, 0, 1, 0, -1};
  EXPECT_NO_THROW(fit_sinusoid(x, e, 1.0, 2.0));
  EXPECT_THROW(fit_sinusoid({0, 1, 2}, {0, 1, 0}, 1.0, 2.0), segwave::Error);
  EXPECT_THROW(fit_sinusoid(x, e, 2.0, 1.0), segwave::Error);
  EXPECT_THROW(fit_sinusoid(x, e, 0.0, 1.0), segwave::Error);
}
