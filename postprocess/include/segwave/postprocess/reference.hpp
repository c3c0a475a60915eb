#pragma once
/// The reference figures of the free-surface cases (the [reference] table of a case file,
/// docs/free_surface.md) as summary entries: a standing wave against linear dispersion, a
/// submerged cylinder's downstream train against linear theory, a hydrofoil's train
/// against Duncan's (1983) measured profile, and the wave resistance of a train from its
/// energy flux. x increases downstream; lengths in metres, times in seconds.
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "segwave/postprocess/wave_metrics.hpp"

namespace segwave::postprocess {

/// A surface profile eta(x), x increasing.
struct Profile {
  std::vector<double> x, eta;
};
/// The stations of a profile with x0 <= x <= x1.
Profile window(const Profile& profile, double x0, double x1);

/// Linear dispersion: the period 2 pi / sqrt(g k tanh(k depth)) of a standing wave.
double standing_wave_period(double gravity, double wavenumber, double depth);
/// Linear theory in deep water: the downstream amplitude 4 pi k0 a^2 exp(-k0 h) behind a
/// cylinder of radius a at depth h in a stream U (a dipole U a^2), k0 = g / U^2.
double cylinder_wave_amplitude(double gravity, double speed, double radius, double depth);

/// "probe_period": the period of a probe record from its downward zero crossings (the
/// mean interval between the first and the last, crossings linearly interpolated); with
/// linear_period > 0 also "linear_period" and "period_relative_error". Empty with fewer
/// than two crossings.
nlohmann::json standing_wave_summary(const std::vector<double>& t, const std::vector<double>& eta,
                                     double linear_period);

/// The three wavelength measures of a train (WavelengthMeasures) as a summary entry:
/// "crest_to_crest", "crests", "zero_crossing", "crossing_sense" ("up" or "down"),
/// "same_sense_crossings", "fitted", "fit_window" [from, to], "fit_rms_residual",
/// "half_wave_mean"; a measure without enough features is null.
nlohmann::json wavelengths_summary(const WavelengthMeasures& w);

/// A cylinder's train in the window against linear theory: "linear_amplitude",
/// "linear_wavelength" and, from a least-squares sinusoid with a mean level and a slope
/// (wavenumber within 0.7 to 1.3 k0, fit_sinusoid), "downstream_amplitude",
/// "amplitude_relative_difference", "wavelength" (2 pi / k of that fit), "fit_rms_residual" (absent with fewer
/// than 8 stations in the window), and "wavelengths" (wavelengths_summary over the window;
/// absent with less than one whole wave there). Half the largest crest-to-trough height would be biased
/// high by any noise or modulation of the train.
nlohmann::json cylinder_summary(const Profile& in_window, double gravity, double speed, double linear_amplitude);

/// The wave resistance of the train in the window from its energy flux, R / rho = g A^2 / 4
/// with A = H / 2 (deep water; H the mean crest-to-trough height, extrema closer than a
/// fifth of the linear wavelength merged): "mean_height", "heights",
/// "wave_resistance_per_rho", "wave_resistance_coefficient" (R / (rho q_ref)). A check of
/// the pressure drag independent of the body's surface resolution. Null without a train.
nlohmann::json train_summary(const Profile& in_window, double gravity, double speed, double q_ref);

/// The final profile against a measured one (Duncan 1983): the measured file has x and eta
/// columns in data_unit metres (0.01 for cm) and '#' comments. Wave figures of both (the
/// computed one inside the window: behind the body's bow wave, ahead of the beach), the
/// shift that aligns the first troughs, the differences at the measured stations:
/// "data", "measured", "computed" (each with "wavelength", the zero-crossing measure, and
/// "wavelengths", all three), "relative_difference" (of "wavelength" and of each measure:
/// "wavelength_crest_to_crest", "wavelength_zero_crossing", "wavelength_fitted"),
/// "wavelength_measure", "phase_alignment", "shift",
/// "rms_difference", "max_difference", "compared_points"; "error" instead when there is
/// no train to compare. Writes dir/duncan_profile.csv (x_shifted, eta: the whole computed
/// profile, aligned).
nlohmann::json duncan_summary(const Profile& profile, const Profile& in_window, const std::filesystem::path& data,
                              double data_unit, const std::filesystem::path& dir);

}  // namespace segwave::postprocess
