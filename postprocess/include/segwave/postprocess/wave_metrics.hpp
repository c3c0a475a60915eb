#pragma once
/// Figures of a steady wave train behind a body, and its comparison with a measured
/// profile (Duncan 1983): wavelength, first trough and crest, phase alignment.
/// x increases downstream; eta is the elevation; both in the same length unit.
#include <vector>

namespace segwave::postprocess {

/// The wavelength of a train by three measures, each over whole waves so that the crest
/// and the trough half-waves of an asymmetric (Stokes-like) train enter equally, and the
/// half-wave mean that mixes them. A measure that has too few features is 0.
struct WavelengthMeasures {
  /// Mean spacing of successive crests, (x_last - x_first) / (n_crests - 1). A crest is the
  /// vertex of the parabola through the highest sample between an up-crossing and the next
  /// down-crossing and its two neighbours (a crest cut by the profile's end is not used).
  double crest_to_crest = 0.0;
  int n_crests = 0;
  /// Mean spacing of the zero crossings of the same sense as the first one behind x_from
  /// (down-crossings when the train starts with a crest, up-crossings when it starts in
  /// a trough): (x_last - x_first) / (n_same_sense - 1).
  double zero_crossing = 0.0;
  int n_same_sense = 0;
  bool up_crossings = false;  ///< the sense the zero-crossing measure uses
  /// 2 pi / k of the least-squares fit offset + slope (x - x_mid) + sum over m = 1, 2, 3
  /// of (a_m cos m k x + b_m sin m k x), k within 0.7 to 1.3 times 2 pi / zero_crossing
  /// (scan and golden section, as fit_sinusoid), over the samples in [fit_from, fit_to],
  /// the first crossing and the last one of the same sense: whole waves. The harmonics
  /// keep an asymmetric wave from biasing k. 0 with fewer than 16 samples there;
  /// fit_rms_residual is that fit's.
  double fitted = 0.0;
  double fit_from = 0.0, fit_to = 0.0;
  double fit_rms_residual = 0.0;
  /// Twice the mean spacing of all successive crossings. Over an odd number of half-waves it
  /// counts one crest or trough half-wave more than the other: biased when they differ.
  double half_wave_mean = 0.0;
};

/// The three wavelength measures of the profile downstream of x_from; crossings with |eta|
/// below `noise` on both sides are ignored. Throws segwave::Error if the profile has fewer
/// than 3 zero crossings after x_from (one whole wave) or is not sorted in x.
WavelengthMeasures wavelength_measures(const std::vector<double>& x, const std::vector<double>& eta,
                                       double x_from = -1e300, double noise = 0.0);

struct WaveMetrics {
  /// The zero-crossing wavelength (WavelengthMeasures::zero_crossing): the project's one
  /// measure for comparisons (Duncan's profile, docs/validation.md).
  double wavelength = 0.0;
  WavelengthMeasures wavelengths;  ///< all three measures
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
