#include "helmsman/control/kpi.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hc = helmsman::control;

TEST(Kpi, TotalVariationAndDominantFrequency) {
  EXPECT_DOUBLE_EQ(hc::total_variation({0.0, 1.0, -1.0, -1.0}), 3.0);
  std::vector<double> s;
  for (int k = 0; k < 1200; ++k)
    s.push_back(0.01 * k + std::sin(2 * std::numbers::pi * 0.2 * k * 0.05));
  EXPECT_NEAR(hc::dominant_frequency_hz(s, 0.05), 0.2, 0.02);  // the trend is removed
  EXPECT_EQ(hc::dominant_frequency_hz(std::vector<double>(100, 3.0), 0.05), 0.0);
}

TEST(Kpi, SignedDistanceToPolygon) {
  const hc::Polygon sq{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_NEAR(hc::signed_distance(sq, 2.0, 0.5), 1.0, 1e-12);
  EXPECT_NEAR(hc::signed_distance(sq, 0.5, 0.6), -0.4, 1e-12);
}

TEST(Kpi, HeadingOvershootOfAStep) {
  EXPECT_NEAR(hc::heading_overshoot_pct({0.0, 0.5, 1.1, 1.0}, 1.0), 10.0, 1e-9);
  EXPECT_EQ(hc::heading_overshoot_pct({0.0, 0.5, 0.9, 1.0}, 1.0), 0.0);
  // Across the +-pi seam.
  EXPECT_NEAR(hc::heading_overshoot_pct({3.0, -3.1, -3.0}, -3.1),
              100.0 * 0.1 / (2 * std::numbers::pi - 6.1), 1e-9);
}

TEST(Kpi, TableFromASyntheticRun) {
  const hc::Trajectory ref(0, {{0.0, 0.0, 0.0}, {10.0, 2.0, 0.0}, {20.0, 2.0, 0.0}});
  hc::RunLog log;
  log.actuator_names = {"a"};
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.1 * k;
    const double x = std::min(2.0, 0.2 * t) + (t > 15.0 ? 0.0 : 0.0);
    log.samples.push_back({t, x, k == 50 ? 0.3 : 0.1, 0.0, {k % 2 ? 1.0 : 0.0}});
  }
  const hc::Polygon box{{1.0, 0.6}, {1.5, 0.6}, {1.5, 1.0}, {1.0, 1.0}};
  const auto k = hc::compute_kpis(log, ref, {box}, {5.0, 0.1});
  EXPECT_NEAR(k.max_path_deviation_m, 0.3, 1e-9);
  EXPECT_NEAR(k.steady_state_error_m, 0.1, 1e-9);
  EXPECT_NEAR(k.min_clearance_m, 0.6 - 0.3 - 0.1, 1e-9);
  EXPECT_TRUE(k.obstacles_avoided);
  ASSERT_EQ(k.actuators.size(), 1u);
  EXPECT_DOUBLE_EQ(k.actuators[0].total_variation, 200.0);
  EXPECT_NEAR(k.actuators[0].dominant_frequency_hz, 5.0, 0.05);  // Nyquist at 10 Hz sampling
  EXPECT_EQ(k.heading_overshoot_pct, 0.0);
}
