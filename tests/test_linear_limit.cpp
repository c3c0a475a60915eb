// The time-domain solver against the linear reference in the limit of small disturbance,
// in the cut-down form of cases/linear_limit (README.md): the circular cylinder 0.4 m deep
// at U = 1.0 m/s with the radius 0.05 and 0.035 m, on the body-grid builder's circle with
// 0.04 m surface spacing and 64 body points (cases/linear_limit/cut_down.toml, the radius
// set with --set), ramp 4 s, run to 12 s. The downstream amplitude over that of
// `segwave linear` for the same circle (both the sinusoid fit over the window
// 0.6 < x < 2.2 m), extrapolated to a = 0 as r0 + r2 a^2: the nonlinear part r2 a^2 is
// positive (second-order theory: the near field's products force the wave in phase) and
// r0 is the solver's linear limit on this grid. Tolerances the full study beats (README:
// 0.02 m spacing, 128 body points, to 24 s); the coarse grid's own error is the discrete
// dispersion of 16 stations per wavelength (its linear counterpart is 0.87 of linear theory).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "case_harness.hpp"
#include "commands.hpp"
#include "segwave/postprocess/wave_metrics.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path study = fs::path(SEGWAVE_SOURCE_DIR) / "cases" / "linear_limit";
constexpr double g = 9.81, U = 1.0, depth = 0.4, w0 = 0.6, w1 = 2.2;

// The window fit of `segwave linear`'s profile for a circle of radius a.
double linear_window_amplitude(const fs::path& dir, double a) {
  fs::create_directories(dir);
  const fs::path file = dir / "linear.toml";
  std::ofstream(file) << "[body]\nsection = \"circle\"\nradius = " << a << "\ndepth = " << depth
                      << "\n\n[stream]\nspeed = " << U << "\ngravity = " << g << "\n\n[panels]\ncount = 256\n";
  std::ostringstream out, err;
  EXPECT_EQ(segwave::app::run_segwave({"linear", file.string(), "--out", dir.string()}, out, err), 0) << err.str();
  std::ifstream in(dir / "eta.csv");
  std::string line;
  std::getline(in, line);  // x,eta,eta_train
  std::vector<double> x, eta;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    double xv = 0, ev = 0;
    char comma = 0;
    if (ls >> xv >> comma >> ev && xv >= w0 && xv <= w1) x.push_back(xv), eta.push_back(ev);
  }
  const double k0 = g / (U * U);
  return segwave::postprocess::fit_sinusoid(x, eta, 0.7 * k0, 1.3 * k0).amplitude;
}

}  // namespace

TEST(LinearLimit, ShrinkingCylinderTendsToTheLinearReference) {
  const fs::path dir = case_harness::test_output_dir("linear_limit");
  const double radii[2] = {0.05, 0.035};
  double ratio[2] = {}, wavelength[2] = {};
  for (int i = 0; i < 2; ++i) {
    const std::string tag = i == 0 ? "a0.05" : "a0.035";
    const std::string radius = std::to_string(radii[i]);
    std::ostringstream out, err;
    ASSERT_EQ(segwave::app::run_segwave({"run", (study / "cut_down.toml").string(), "--out", (dir / tag).string(),
                                         "--set", "body_grid.radius=" + radius, "--set", "reference.radius=" + radius},
                                        out, err),
              0)
        << err.str();
    const auto j = case_harness::read_summary(dir / tag);
    ASSERT_EQ(j["status"], "completed");
    const double linear = linear_window_amplitude(dir / ("linear_" + tag), radii[i]);
    ratio[i] = j["downstream_amplitude"].get<double>() / linear;
    wavelength[i] = j["wavelength"].get<double>();
    std::printf("a = %.3f m: run / linear %.4f, wavelength %.4f m\n", radii[i], ratio[i], wavelength[i]);
  }
  const double a0 = radii[0] * radii[0], a1 = radii[1] * radii[1];
  const double r2 = (ratio[0] - ratio[1]) / (a0 - a1), r0 = ratio[1] - r2 * a1;
  const double lambda0 = 2 * std::numbers::pi * U * U / g;
  const double l2 = (wavelength[0] - wavelength[1]) / (a0 - a1), l0 = wavelength[1] - l2 * a1;
  std::printf("extrapolated to a = 0: run / linear %.4f, r2 %.1f 1/m^2; wavelength %.4f m (%+.2f %%)\n", r0, r2, l0,
              100 * (l0 / lambda0 - 1));
  // This grid (the builder's circle, uniform in angle): ratios 1.127 and 1.020, r0 = 0.918,
  // r2 = 84 1/m^2; wavelength at a = 0 -3.1 % (16 stations per wavelength: k about 4 % high).
  EXPECT_GT(r2, 0.0);
  EXPECT_NEAR(r0, 1.0, 0.15);
  EXPECT_NEAR(l0 / lambda0, 1.0, 0.05);
  RecordProperty("linear_limit_ratio", std::to_string(r0));
}
