// The lift part of a thin section's train against the linear reference, in the cut-down form
// of cases/lifting_linear_limit (README.md): NACA 0004, chord 0.203 m, U = 0.8 m/s, the
// mid-chord 0.21 m deep (h/c = 1.034), on a coarse builder grid (0.04 m surface spacing, 48
// body points, cut_down.toml), ramp 2 s, run to 10 s at 0 and 1 deg. The lift part
// eta(1 deg) - eta(0) of the run (the same stations) and of `segwave linear` for the same
// section, depth and incidences, each fitted by a sinusoid with offset and slope over the window
// 0.5 < x < 1.9 m (on linear theory's profile that fit is within 0.3 % of the far-field train
// at this depth). Tolerances the full study at this depth beats (README: level 0, 0.02 m and 96
// body points, to 12 s); the coarse grid's own error is the discrete dispersion of 10 stations
// per wavelength (k about 12 % high), and the lift part at 1 deg carries its nonlinear
// correction (README: it grows with the incidence). The circulation part
// Gamma(1 deg) - Gamma(0) at the end against linear theory's is the sharper check.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "case_harness.hpp"
#include "commands.hpp"
#include "segwave/postprocess/wave_metrics.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path study = fs::path(SEGWAVE_SOURCE_DIR) / "cases" / "lifting_linear_limit";
constexpr double g = 9.81, U = 0.8, chord = 0.203, depth = 0.21, w0 = 0.5, w1 = 1.9;

struct Profile {
  std::vector<double> x, eta;
};

// Columns 0 (x or time), then x and eta: the rows of the last time of free_surface.csv
// (time,x,eta,phi_s), or every row of eta.csv (x,eta,eta_train) when `timed` is false.
Profile read_profile(const fs::path& file, bool timed) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  Profile p;
  double last_time = -1;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    double t = 0, xv = 0, ev = 0;
    char comma = 0;
    if (timed ? !(ls >> t >> comma >> xv >> comma >> ev) : !(ls >> xv >> comma >> ev)) continue;
    if (timed && t != last_time) p.x.clear(), p.eta.clear(), last_time = t;
    p.x.push_back(xv), p.eta.push_back(ev);
  }
  return p;
}

// The sinusoid fit of a - b over the window: (amplitude, wavelength).
segwave::postprocess::SinusoidFit lift_part_fit(const Profile& a, const Profile& b) {
  std::vector<double> x, d;
  for (std::size_t i = 0; i < a.x.size(); ++i)
    if (a.x[i] >= w0 && a.x[i] <= w1) x.push_back(a.x[i]), d.push_back(a.eta[i] - b.eta[i]);
  const double k0 = g / (U * U);
  return segwave::postprocess::fit_sinusoid(x, d, 0.7 * k0, 1.3 * k0);
}

// `segwave linear` at alpha: its profile; its circulation in *circulation.
Profile linear_profile(const fs::path& dir, double alpha, double* circulation) {
  fs::create_directories(dir);
  const fs::path file = dir / "linear.toml";
  std::ofstream(file) << "[body]\nsection = \"naca\"\ndigits = \"0004\"\nchord = " << chord << "\nalpha_deg = " << alpha
                      << "\ndepth = " << depth << "\n\n[stream]\nspeed = " << U << "\ngravity = " << g
                      << "\n\n[panels]\ncount = 256\n\n[elevation]\nx_from = 0.0\nx_to = 2.5\npoints = 501\n";
  std::ostringstream out, err;
  EXPECT_EQ(segwave::app::run_segwave({"linear", file.string(), "--out", dir.string()}, out, err), 0) << err.str();
  *circulation = case_harness::read_summary(dir)["results"]["circulation"]["value"].get<double>();
  return read_profile(dir / "eta.csv", false);
}

}  // namespace

TEST(LiftingLinearLimit, LiftPartPerDegreeAgainstTheLinearReference) {
  const fs::path dir = case_harness::test_output_dir("lifting_linear_limit");
  Profile run[2];
  double gamma_run[2] = {}, gamma_linear[2] = {};
  for (int i = 0; i < 2; ++i) {
    const std::string tag = i == 0 ? "a0" : "a1";
    std::ostringstream out, err;
    ASSERT_EQ(segwave::app::run_segwave({"run", (study / "cut_down.toml").string(), "--out", (dir / tag).string(),
                                         "--set", "body_grid.incidence=" + std::to_string(i)},
                                        out, err),
              0)
        << err.str();
    ASSERT_EQ(case_harness::read_summary(dir / tag)["status"], "completed");
    run[i] = read_profile(dir / tag / "free_surface.csv", true);
    const auto forces = case_harness::read_forces(dir / tag / "forces.csv");
    ASSERT_FALSE(forces.empty());
    gamma_run[i] = forces.back().circulation;
    ASSERT_EQ(run[i].x, run[0].x);  // the same stations at both incidences
  }
  const auto fit_run = lift_part_fit(run[1], run[0]);
  const auto fit_linear = lift_part_fit(linear_profile(dir / "linear_a1", 1.0, &gamma_linear[1]),
                                        linear_profile(dir / "linear_a0", 0.0, &gamma_linear[0]));
  const double ratio = fit_run.amplitude / fit_linear.amplitude;
  const double circulation_ratio = (gamma_run[1] - gamma_run[0]) / (gamma_linear[1] - gamma_linear[0]);
  const double lambda0 = 2 * std::numbers::pi * U * U / g;
  const double wavelength = 2 * std::numbers::pi / fit_run.wavenumber;
  std::printf("lift part at 1 deg: run %.5f mm, linear %.5f mm, ratio %.4f; wavelength %.4f m (%+.2f %%); "
              "circulation part, run / linear %.4f\n",
              1e3 * fit_run.amplitude, 1e3 * fit_linear.amplitude, ratio, wavelength, 100 * (wavelength / lambda0 - 1),
              circulation_ratio);
  // This grid (README): circulation part 0.974 (the full study 0.975 to 0.988); the train's
  // lift part 1.171 of linear theory (the full study at this depth, level 0: 1.331, its
  // excess growing with the incidence), wavelength -10.3 % (the dispersion of 10 stations per
  // wavelength, k = k0 (1 + (k0 dx)^2 / 3); level 0: -2.1 %).
  EXPECT_NEAR(circulation_ratio, 1.0, 0.04);
  EXPECT_NEAR(ratio, 1.0, 0.4);
  EXPECT_NEAR(wavelength / lambda0, 1.0, 0.13);
  EXPECT_LT(wavelength, lambda0);  // the stations' dispersion shortens the wave
  RecordProperty("lift_part_ratio", std::to_string(ratio));
}
