// Reference figures of the free-surface cases: linear dispersion, linear theory behind a
// cylinder, the energy flux of a train, Duncan's measured profile.
#include "segwave/core/atomic_file.hpp"
#include "segwave/postprocess/reference.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <string>

#include "segwave/core/error.hpp"
#include "segwave/postprocess/wave_metrics.hpp"

namespace segwave::postprocess {

Profile window(const Profile& p, double x0, double x1) {
  Profile w;
  for (std::size_t a = 0; a < p.x.size(); ++a)
    if (p.x[a] >= x0 && p.x[a] <= x1) w.x.push_back(p.x[a]), w.eta.push_back(p.eta[a]);
  return w;
}

double standing_wave_period(double gravity, double wavenumber, double depth) {
  const double k = wavenumber;
  return 2 * std::numbers::pi / std::sqrt(gravity * k * std::tanh(k * depth));
}

double cylinder_wave_amplitude(double gravity, double speed, double radius, double depth) {
  const double k0 = gravity / (speed * speed);
  return 4 * std::numbers::pi * k0 * radius * radius * std::exp(-k0 * depth);
}

nlohmann::json standing_wave_summary(const std::vector<double>& t, const std::vector<double>& eta,
                                     double linear_period) {
  nlohmann::json j = nlohmann::json::object();
  std::vector<double> crossings;
  for (std::size_t k = 1; k < t.size(); ++k)
    if (eta[k - 1] > 0 && eta[k] <= 0)
      crossings.push_back(t[k - 1] + (t[k] - t[k - 1]) * eta[k - 1] / (eta[k - 1] - eta[k]));
  if (crossings.size() < 2) return j;
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  j["probe_period"] = period;
  if (linear_period > 0) {
    j["linear_period"] = linear_period;
    j["period_relative_error"] = period / linear_period - 1.0;
  }
  return j;
}

nlohmann::json wavelengths_summary(const WavelengthMeasures& w) {
  auto positive = [](double v) { return v > 0 ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"crest_to_crest", positive(w.crest_to_crest)},
          {"crests", w.n_crests},
          {"zero_crossing", positive(w.zero_crossing)},
          {"crossing_sense", w.up_crossings ? "up" : "down"},
          {"same_sense_crossings", w.n_same_sense},
          {"fitted", positive(w.fitted)},
          {"fit_window", {w.fit_from, w.fit_to}},
          {"fit_rms_residual", w.fit_rms_residual},
          {"half_wave_mean", w.half_wave_mean}};
}

nlohmann::json cylinder_summary(const Profile& w, double gravity, double speed, double linear_amplitude) {
  const double k0 = gravity / (speed * speed);
  nlohmann::json j;
  j["linear_amplitude"] = linear_amplitude;
  j["linear_wavelength"] = 2 * std::numbers::pi / k0;
  try {
    const auto f = fit_sinusoid(w.x, w.eta, 0.7 * k0, 1.3 * k0);
    j["downstream_amplitude"] = f.amplitude;
    j["amplitude_relative_difference"] = f.amplitude / linear_amplitude - 1.0;
    j["wavelength"] = 2 * std::numbers::pi / f.wavenumber;
    j["fit_rms_residual"] = f.rms_residual;
  } catch (const Error&) {
    // fewer than 8 stations in the window: no measurement
  }
  try {
    j["wavelengths"] = wavelengths_summary(wavelength_measures(w.x, w.eta));
  } catch (const Error&) {
    // less than one whole wave in the window
  }
  return j;
}

nlohmann::json train_summary(const Profile& w, double gravity, double speed, double q_ref) {
  try {
    const double lambda0 = 2 * std::numbers::pi * speed * speed / gravity;
    const auto h = train_height(w.x, w.eta, 0.2 * lambda0);
    const double r = gravity * h.mean * h.mean / 16;
    return {{"mean_height", h.mean}, {"heights", h.n_heights}, {"wave_resistance_per_rho", r},
            {"wave_resistance_coefficient", r / q_ref}};
  } catch (const Error&) {
    return nullptr;  // no train in the window yet
  }
}

nlohmann::json duncan_summary(const Profile& profile, const Profile& w, const std::filesystem::path& data,
                              double data_unit, const std::filesystem::path& dir) {
  std::vector<double> xm, em;
  std::ifstream in(data);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    double a = 0, b = 0;
    if (ls >> a >> b) xm.push_back(a * data_unit), em.push_back(b * data_unit);
  }
  nlohmann::json j;
  j["data"] = data.filename().string();
  try {
    const auto m = wave_metrics(xm, em);
    const auto k = wave_metrics(w.x, w.eta);
    const auto cmp = compare_profiles(w.x, w.eta, xm, em);
    j["measured"] = {{"wavelength", m.wavelength}, {"wavelengths", wavelengths_summary(m.wavelengths)},
                     {"first_trough", m.first_trough}, {"first_crest", m.first_crest},
                     {"first_trough_x", m.first_trough_x}};
    j["computed"] = {{"wavelength", k.wavelength}, {"wavelengths", wavelengths_summary(k.wavelengths)},
                     {"first_trough", k.first_trough}, {"first_crest", k.first_crest},
                     {"first_trough_x", k.first_trough_x}, {"first_crest_x", k.first_crest_x}};
    auto relative = [](double computed, double measured) {
      return computed > 0 && measured > 0 ? nlohmann::json(computed / measured - 1) : nlohmann::json(nullptr);
    };
    j["relative_difference"] = {
        {"wavelength", k.wavelength / m.wavelength - 1},
        {"wavelength_crest_to_crest", relative(k.wavelengths.crest_to_crest, m.wavelengths.crest_to_crest)},
        {"wavelength_zero_crossing", relative(k.wavelengths.zero_crossing, m.wavelengths.zero_crossing)},
        {"wavelength_fitted", relative(k.wavelengths.fitted, m.wavelengths.fitted)},
        {"first_trough", k.first_trough / m.first_trough - 1},
        {"first_crest", k.first_crest / m.first_crest - 1}};
    j["wavelength_measure"] = "zero_crossing: mean spacing of same-sense zero crossings over whole waves";
    j["phase_alignment"] = "measured x = computed x + shift (first troughs coincide)";
    j["shift"] = cmp.shift;
    j["rms_difference"] = cmp.rms_difference;
    j["max_difference"] = cmp.max_difference;
    j["compared_points"] = cmp.n_points;
    write_file_atomically(dir / "duncan_profile.csv", [&](std::ostream& f) {
      f << "x_shifted,eta\n" << std::setprecision(10);
      for (std::size_t a = 0; a < profile.x.size(); ++a) f << profile.x[a] + cmp.shift << ',' << profile.eta[a] << '\n';
    });
  } catch (const Error& e) {
    j["error"] = std::string("no comparison: ") + e.what();
  }
  return j;
}

}  // namespace segwave::postprocess
