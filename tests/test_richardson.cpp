// Richardson extrapolation and the grid convergence index on sequences with a known limit.
#include <gtest/gtest.h>

#include <cmath>

#include "segwave/core/error.hpp"
#include "segwave/postprocess/richardson.hpp"

using segwave::postprocess::richardson;

TEST(Richardson, RecoversOrderAndLimitOfAPowerLaw) {
  // f(h) = 2 + 0.3 h^1.7 on h = 1, 1/2, 1/4: order 1.7 and the limit 2 exactly (to rounding);
  // the error bar is 1.25 times the fine level's distance from the limit.
  auto f = [](double h) { return 2.0 + 0.3 * std::pow(h, 1.7); };
  const auto r = richardson(f(1.0), f(0.5), f(0.25));
  EXPECT_TRUE(r.converging);
  EXPECT_NEAR(r.order, 1.7, 1e-12);
  EXPECT_NEAR(r.extrapolated, 2.0, 1e-14);
  EXPECT_NEAR(r.error_bar, 1.25 * (f(0.25) - 2.0), 1e-14);
  // Ratio 3, decreasing towards the limit.
  auto g = [](double h) { return -1.0 - 0.05 * h * h; };
  const auto q = richardson(g(1.0), g(1.0 / 3), g(1.0 / 9), 3.0);
  EXPECT_NEAR(q.order, 2.0, 1e-10);
  EXPECT_NEAR(q.extrapolated, -1.0, 1e-14);
}

TEST(Richardson, OscillatingOrDivergingLevelsGetTheSafetyFactorThree) {
  const auto r = richardson(1.0, 1.2, 1.1);  // oscillating: differences +0.2, -0.1
  EXPECT_FALSE(r.converging);
  EXPECT_DOUBLE_EQ(r.order, 2.0);
  EXPECT_DOUBLE_EQ(r.extrapolated, 1.1);
  EXPECT_NEAR(r.error_bar, 3.0 * 0.1 / 3.0, 1e-15);
  const auto d = richardson(1.0, 1.1, 1.3, 2.0, 1.0);  // growing differences
  EXPECT_FALSE(d.converging);
  EXPECT_NEAR(d.error_bar, 3.0 * 0.2, 1e-15);
  const auto same = richardson(1.0, 0.5, 0.5);
  EXPECT_DOUBLE_EQ(same.error_bar, 0.0);
  EXPECT_THROW(richardson(1.0, 2.0, 3.0, 1.0), segwave::Error);
}
