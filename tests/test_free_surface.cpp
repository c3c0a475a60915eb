// The free-surface time integration on its own: a standing wave in a closed tank with the
// exact linear Dirichlet-to-Neumann operator (coupling/tank_dtn.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "segwave/coupling/checkpoint.hpp"
#include "segwave/coupling/free_surface.hpp"
#include "segwave/coupling/tank_dtn.hpp"
#include "segwave/core/error.hpp"

using namespace segwave;
using namespace segwave::coupling;

namespace {

constexpr double g = 9.81, L = 2.0, D = 0.5;
constexpr int mode = 2;  // eta = a cos(2 pi x / L)

double omega() {
  const double k = mode * std::numbers::pi / L;
  return std::sqrt(g * k * std::tanh(k * D));
}

FreeSurfaceState standing_wave(const TankDtN& tank, double a) {
  FreeSurfaceState s;
  s.x = tank.stations();
  for (double x : s.x) {
    s.eta.push_back(a * std::cos(mode * std::numbers::pi * x / L));
    s.phi_s.push_back(0.0);
  }
  return s;
}

}  // namespace

TEST(FreeSurface, DerivativeIsSecondOrderOnNonUniformStations) {
  auto err = [](int n) {
    std::vector<double> x, f;
    for (int j = 0; j <= n; ++j) {
      const double u = static_cast<double>(j) / n;
      x.push_back(u + 0.2 * u * u);
      f.push_back(std::sin(3 * x.back()));
    }
    const auto d = derivative(x, f);
    double e = 0;
    for (std::size_t j = 0; j < x.size(); ++j) e = std::max(e, std::abs(d[j] - 3 * std::cos(3 * x[j])));
    return e;
  };
  EXPECT_NEAR(std::log2(err(40) / err(80)), 2.0, 0.1);
}

TEST(FreeSurface, FilterRemovesTheSawToothAndKeepsSmoothWaves) {
  std::vector<double> saw(41), smooth(41);
  for (int j = 0; j < 41; ++j) {
    saw[j] = (j % 2 ? 1.0 : -1.0);
    smooth[j] = std::cos(2 * std::numbers::pi * j / 40.0);
  }
  auto s2 = smooth;
  smooth5(saw);
  smooth5(s2);
  for (int j = 2; j < 39; ++j) EXPECT_NEAR(saw[j], 0.0, 1e-15);
  // amplitude factor of the 5-point filter for k dx = 2 pi / 40: 1 - (1 - cos)^2 / 4
  const double kdx = 2 * std::numbers::pi / 40, factor = 1 - std::pow(1 - std::cos(kdx), 2) / 4;
  for (int j = 2; j < 39; ++j) EXPECT_NEAR(s2[j], factor * smooth[j], 1e-12);
}

TEST(FreeSurface, SevenPointFilterRemovesTheSawToothAndDampsResolvedWavesLess) {
  std::vector<double> saw(41), smooth(41);
  for (int j = 0; j < 41; ++j) {
    saw[j] = (j % 2 ? 1.0 : -1.0);
    smooth[j] = std::cos(2 * std::numbers::pi * j / 20.0);  // 20 points per wavelength
  }
  auto s7 = smooth, s5 = smooth;
  smooth7(saw);
  smooth7(s7);
  smooth5(s5);
  for (int j = 2; j < 39; ++j) EXPECT_NEAR(saw[j], 0.0, 1e-15);
  const double kdx = 2 * std::numbers::pi / 20, h = (1 - std::cos(kdx)) / 2;
  for (int j = 3; j < 38; ++j) EXPECT_NEAR(s7[j], (1 - h * h * h) * smooth[j], 1e-12);
  for (int j = 3; j < 38; ++j) EXPECT_NEAR(s5[j], (1 - h * h) * smooth[j], 1e-12);
  EXPECT_LT(h * h * h, h * h / 40);  // 1.6e-5 against 6.0e-4 per pass
}

TEST(FreeSurface, StandingWavePeriodFollowsLinearDispersionAndEnergyIsConserved) {
  TankDtN tank(L, D, 64);
  FreeSurfaceParameters p;
  p.gravity = g;
  FreeSurfaceIntegrator rk(tank, p);
  FreeSurfaceState s = standing_wave(tank, 0.002);  // ak = 0.0063
  const double T = 2 * std::numbers::pi / omega(), dt = T / 200;
  const double e0 = wave_energy(s, tank.solve(s, state_stage(s, 0.0)).w, g);
  // Period from the downward zero crossings of eta(0, t), over 20 periods.
  std::vector<double> crossings;
  double prev = s.eta[0];
  for (int n = 0; n < 20 * 200 + 50; ++n) {
    rk.step(s, dt);
    if (prev > 0 && s.eta[0] <= 0) crossings.push_back(s.time - dt * s.eta[0] / (s.eta[0] - prev));
    prev = s.eta[0];
  }
  ASSERT_GE(crossings.size(), 20u);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  EXPECT_NEAR(period / T, 1.0, 2e-4) << "period " << period << " linear " << T;
  const double e1 = wave_energy(s, tank.solve(s, state_stage(s, 0.0)).w, g);
  EXPECT_NEAR(e1 / e0, 1.0, 1e-4);
}

TEST(FreeSurface, RungeKuttaIsFourthOrderInTime) {
  // Amplitude 1e-7: the linear solution a cos(kx) cos(wt) is exact to ~1e-14.
  auto err = [](int steps_per_period) {
    TankDtN tank(L, D, 16);
    FreeSurfaceParameters p;
    p.gravity = g;
    FreeSurfaceIntegrator rk(tank, p);
    FreeSurfaceState s = standing_wave(tank, 1e-7);
    const double T = 2 * std::numbers::pi / omega();
    for (int n = 0; n < steps_per_period; ++n) rk.step(s, T / steps_per_period);
    // At t = T, phi_s = -(g a / w) cos(kx) sin(wt) crosses zero: its error measures the
    // phase error, which is what is fourth order (the amplitude error is fifth order).
    double e = 0;
    const double scale = g * 1e-7 / omega();
    for (std::size_t j = 0; j < s.x.size(); ++j) e = std::max(e, std::abs(s.phi_s[j]) / scale);
    return e;
  };
  const double e1 = err(20), e2 = err(40), e3 = err(80);
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.3) << e1 << " " << e2;
  EXPECT_NEAR(std::log2(e2 / e3), 4.0, 0.2) << e2 << " " << e3;
}

TEST(FreeSurface, CheckpointResumeGivesTheUninterruptedResult) {
  TankDtN tank(L, D, 32);
  FreeSurfaceParameters p;
  p.gravity = g;
  FreeSurfaceIntegrator rk(tank, p);
  const double dt = 0.01;
  FreeSurfaceState a = standing_wave(tank, 0.01), b = a;
  for (int n = 0; n < 100; ++n) rk.step(a, dt);
  for (int n = 0; n < 50; ++n) rk.step(b, dt);
  const auto file = std::filesystem::temp_directory_path() / "segwave_checkpoint_test.txt";
  Checkpoint checkpoint;
  checkpoint.state = b;
  write_checkpoint(file, checkpoint);
  FreeSurfaceState c = read_checkpoint(file).state;
  for (int n = 0; n < 50; ++n) rk.step(c, dt);
  EXPECT_EQ(c.step, a.step);
  EXPECT_EQ(c.time, a.time);
  for (std::size_t j = 0; j < a.x.size(); ++j) {
    EXPECT_EQ(c.eta[j], a.eta[j]);  // bit for bit
    EXPECT_EQ(c.phi_s[j], a.phi_s[j]);
  }
  std::filesystem::remove(file);
}

TEST(FreeSurface, SteepeningBeyondTheLimitStopsWithTheLastGoodState) {
  TankDtN tank(L, D, 64);
  FreeSurfaceParameters p;
  p.gravity = g;
  p.max_slope = 0.05;  // a low limit, reached by this wave (initial max slope 0.0314) as it evolves
  FreeSurfaceIntegrator rk(tank, p);
  FreeSurfaceState s = standing_wave(tank, 0.01);
  // phi_s chosen so that the crest grows: start a quarter period earlier, at max velocity
  for (std::size_t j = 0; j < s.x.size(); ++j) {
    s.phi_s[j] = 0.02 * g / omega() * std::cos(mode * std::numbers::pi * s.x[j] / L);
    s.eta[j] = 0.0;
  }
  long last_good = -1;
  try {
    for (int n = 0; n < 1000; ++n) {
      rk.step(s, 0.005);
      last_good = s.step;
    }
    FAIL() << "no stop";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("exceeds the limit 0.05"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.step, last_good);
  const auto ex = derivative(s.x, s.eta);
  for (double v : ex) EXPECT_LE(std::abs(v), 0.05);
  for (double v : s.eta) EXPECT_TRUE(std::isfinite(v));
}

TEST(FreeSurface, BeachAbsorbsTheWaveEnergy) {
  // Both ways of relaxing the potential: to 0, and to the zone's mean (the default).
  for (const bool to_mean : {false, true}) {
    TankDtN tank(L, D, 64);
    FreeSurfaceParameters p;
    p.gravity = g;
    p.beaches = {{0.5 * L, L, 5.0, to_mean}};
    FreeSurfaceIntegrator rk(tank, p);
    FreeSurfaceState s = standing_wave(tank, 0.002);
    const double e0 = wave_energy(s, tank.solve(s, state_stage(s, 0.0)).w, g);
    for (int n = 0; n < 1000; ++n) rk.step(s, 0.005);
    const double e1 = wave_energy(s, tank.solve(s, state_stage(s, 0.0)).w, g);
    std::printf("beach, potential to %s: energy left %.4g\n", to_mean ? "mean" : "zero", e1 / e0);
    // relaxing phi_s to 0 also damps the mode's part that is uniform over the zone
    EXPECT_LT(e1 / e0, to_mean ? 0.02 : 0.01);
    EXPECT_GT(e1, 0.0);
  }
}

TEST(FreeSurface, BeachRelaxingToTheMeanKeepsAUniformPotential) {
  // A lifting body's far field is a constant potential: the default beach must leave it
  // (and the flat surface) alone; relaxing to 0 drives it down and sets the surface down.
  for (const bool to_mean : {true, false}) {
    TankDtN tank(L, D, 64);
    FreeSurfaceParameters p;
    p.gravity = g;
    p.beaches = {{0.5 * L, L, 5.0, to_mean}};
    FreeSurfaceIntegrator rk(tank, p);
    FreeSurfaceState s = standing_wave(tank, 0.0);
    for (double& v : s.phi_s) v = 0.3;
    for (int n = 0; n < 50; ++n) rk.step(s, 0.005);
    double eta_max = 0.0, phi_dev = 0.0;
    for (std::size_t j = 0; j < s.x.size(); ++j) {
      eta_max = std::max(eta_max, std::abs(s.eta[j]));
      phi_dev = std::max(phi_dev, std::abs(s.phi_s[j] - 0.3));
    }
    if (to_mean) {
      EXPECT_LT(eta_max, 1e-12);
      EXPECT_LT(phi_dev, 1e-12);
    } else {
      EXPECT_GT(eta_max, 1e-4);
      EXPECT_GT(phi_dev, 1e-2);
    }
  }
}

TEST(FreeSurface, SpeedHistoryIsImpulsiveOrRamped) {
  const auto jump = speed_history(0.8, 0.0), ramp = speed_history(0.8, 2.0);
  EXPECT_EQ(jump(0.0), 0.0);
  EXPECT_EQ(jump(1e-9), 0.8);
  EXPECT_DOUBLE_EQ(ramp(1.0), 0.4);
  EXPECT_EQ(ramp(3.0), 0.8);
  EXPECT_GT(stable_time_step({0.0, 0.01, 0.02}, 9.81, 0.8), 0.0);
}
