#pragma once
/// Figures of a steady wave train behind a body, and its comparison with a measured
/// profile (Duncan 1983): wavelength, first trough and crest, phase alignment.
/// x increases downstream; eta is the elevation; both in the same length unit.
#include <vector>

namespace segwave::postprocess {

struct WaveMetrics {
  double wavelength = 0.0;      ///< twice the mean spacing of successive zero crossings
  int n_crossings = 0;          ///< zero crossings found downstream of x_from
  double first_trough_x = 0.0;  ///< position and elevation of the first trough (parabolic fit)
  double first_trough = 0.0;
  double first_crest_x = 0.0;   ///< the crest that follows the first trough
  double first_crest = 0.0;
};

/// Throws segwave::Error if the profile has fewer than 3 zero crossings after x_from or
/// is not sorted in x. Crossings with |eta| below `noise` on both sides are ignored.
WaveMetrics wave_metrics(const std::vector<double>& x, const std::vector<double>& eta, double x_from = -1e300,
                         double noise = 0.0);

/// Mean crest-to-trough height of a wave train: the mean of |eta_k+1 - eta_k| over the
/// successive local extrema (parabolic vertices) of the profile, extrema closer than
/// min_separation in x merged (grid-scale ripples), and how many heights were averaged.
/// Throws segwave::Error if there are fewer than 2 extrema.
struct TrainHeight {
  double mean = 0.0;
  int n_heights = 0;
};
TrainHeight train_height(const std::vector<double>& x, const std::vector<double>& eta, double min_separation);

/// Least-squares fit eta ~ offset + slope (x - x_mid) + amplitude sin(wavenumber x + phase),
/// x_mid = (x.front() + x.back()) / 2,
/// over all the samples, the wavenumber the best in [k_min, k_max] (a scan of 400
/// values, then golden-section refinement of the residual). Unlike half the largest
/// crest-to-trough height, it is not biased high by noise or a modulation of the train;
/// the offset and slope take up a mean level and a long wave across the window.
struct SinusoidFit {
  double amplitude = 0.0;   ///< >= 0
  double wavenumber = 0.0;  ///< 2 pi / wavelength
  double phase = 0.0;       ///< radians
  double offset = 0.0, slope = 0.0;
  double rms_residual = 0.0;  ///< of the fit over the samples
};

/// Throws segwave::Error on fewer than 8 samples, mismatched sizes or 0 < k_min < k_max violated.
SinusoidFit fit_sinusoid(const std::vector<double>& x, const std::vector<double>& eta, double k_min, double k_max);

struct ProfileComparison {
  double shift = 0.0;           ///< added to the computed x so that the first troughs coincide
  double rms_difference = 0.0;  ///< over the measured points inside the computed range
  double max_difference = 0.0;
  int n_points = 0;
};

/// Aligns the computed profile on the measured one by their first troughs and compares
/// them at the measured stations (linear interpolation of the computed profile).
ProfileComparison compare_profiles(const std::vector<double>& x_computed, const std::vector<double>& eta_computed,
                                   const std::vector<double>& x_measured, const std::vector<double>& eta_measured,
                                   double x_from_computed = -1e300, double x_from_measured = -1e300);

}  // namespace segwave::postprocess
