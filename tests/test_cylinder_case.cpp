// `segwave run` on the submerged cylinder in cut-down form: the committed case (its grid
// from the [body_grid] table: the builder's circle, 0.02 m surface spacing, 96 body
// points), stopped at t = 8 s instead of 16 s (cases/submerged_cylinder/README.md).
//
// What this asserts and why: linear theory (4 pi k0 a^2 exp(-k0 h) = 1.047 mm) is NOT a
// reference this case can meet. At a / h = 0.125 and k0 h = 6.13 the second-order
// correction to the downstream amplitude is +53 % (cases/submerged_cylinder/second_order.py:
// the near field over the body, -3.4 mm, is not exponentially small while the wave is).
// The amplitude is therefore checked against linear + second-order theory, 1.528 x 1.047 =
// 1.600 mm, within 15 %, a tolerance the full case beats (README: this cut-down run +2.8 %,
// the 16 s run in the README's table). The 15 % is not an accuracy claim: at this surface
// spacing the grid's linear counterpart is 14 % low (the stations' dispersion: wavenumber
// 2.2 % high, and the amplitude goes as k exp(-k h)), and the run's nonlinear ratio is above
// the second-order one; they partly cancel.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.hpp"

using namespace segwave;
namespace fs = std::filesystem;

namespace {

const fs::path cylinder_case = fs::path(SEGWAVE_SOURCE_DIR) / "cases" / "submerged_cylinder" / "submerged_cylinder.toml";

}  // namespace

TEST(SubmergedCylinderCase, CutDownRunGivesTheSecondOrderAmplitudeAndTheWavelength) {
  const fs::path dir = fs::path(SEGWAVE_BINARY_DIR) / "test_output" / "cylinder";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ostringstream out, err;
  ASSERT_EQ(app::run_segwave({"run", cylinder_case.string(), "--out", (dir / "run").string(), "--set",
                              "free_surface.end_time=8.0", "--set", "free_surface.output_every=1000"},
                             out, err),
            0)
      << err.str();
  std::ifstream in(dir / "run" / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "completed");

  const double g = 9.81, U = 0.8, a = 0.05, h = 0.4, k0 = g / (U * U);
  const double linear = 4 * std::numbers::pi * k0 * a * a * std::exp(-k0 * h);
  EXPECT_NEAR(j["linear_amplitude"].get<double>(), linear, 1e-12);
  const double second_order = 1.528 * linear;  // cases/submerged_cylinder/second_order.py
  const double A = j["downstream_amplitude"].get<double>();
  EXPECT_NEAR(A / second_order, 1.0, 0.15) << "A = " << A << " m";
  // The train is clearly above linear theory: the nonlinear correction is present.
  EXPECT_GT(A / linear, 1.3) << "A = " << A << " m";
  // Wavelength: linear 0.410 m; the discrete dispersion at 20 stations per wavelength
  // (central differences, k about 2 to 3 % high) makes it short (this run: -1.6 %).
  const double lambda = j["wavelength"].get<double>();
  EXPECT_NEAR(lambda / (2 * std::numbers::pi / k0), 1.0, 0.06) << "lambda = " << lambda << " m";
  RecordProperty("cylinder_amplitude_mm", std::to_string(A * 1e3));
  RecordProperty("cylinder_wavelength_m", std::to_string(lambda));
}
