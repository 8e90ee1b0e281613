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

// North 10 s, a 90 degree turn to starboard over 5 s, east 15 s, at 0.2 m/s; a small
// 3 degree jog later. The heading overshoots the turn by 9 degrees and the jog by 3.
TEST(Kpi, TurnOvershootCountsCornersNotRipples) {
  std::vector<hc::TrajectoryPoint> pts;
  double x = 0.0, y = 0.0, course = 0.0;
  for (int k = 0; k <= 300; ++k) {
    const double t = 0.1 * k;
    pts.push_back({t, x, y});
    if (t >= 10.0 && t < 15.0) course += 0.1 * (std::numbers::pi / 2) / 5.0;
    if (t >= 22.0 && t < 23.0) course += 0.1 * 0.05;  // jog of 0.05 rad over 1 s
    x += 0.02 * std::cos(course), y += 0.02 * std::sin(course);
  }
  const hc::Trajectory ref(0, pts);
  const auto run = [&](double turn_extra, double jog_extra) {
    hc::RunLog log;
    for (const auto& p : pts) {
      const hc::TrajectorySample r = ref.at_s(p.t_s);
      double psi = r.course_rad;
      if (p.t_s > 16.0 && p.t_s < 18.0) psi += turn_extra;
      if (p.t_s > 24.0 && p.t_s < 25.0) psi += jog_extra;
      log.samples.push_back({p.t_s, p.x_m, p.y_m, psi, {}});
    }
    return hc::turn_overshoot_pct(log, ref);
  };
  const double nine_deg = 9.0 * std::numbers::pi / 180.0;
  EXPECT_NEAR(run(nine_deg, 0.0), 10.0, 0.5);
  EXPECT_NEAR(run(0.0, 0.05), 0.0, 0.1);       // 100 % of the jog, but the jog is no turn
  EXPECT_NEAR(run(-nine_deg, 0.0), 0.0, 0.1);  // short of the course is no overshoot
}

// After a 90 degree turn the path keeps curving, slower than a turn counts (0.005 rad/s):
// a heading that follows the course exactly has not overshot, however far the course drifts
// past where the turn ended.
TEST(Kpi, TurnOvershootIsAgainstTheCourseOfTheMoment) {
  std::vector<hc::TrajectoryPoint> pts;
  double x = 0.0, y = 0.0, course = 0.0;
  for (int k = 0; k <= 300; ++k) {
    const double t = 0.1 * k;
    pts.push_back({t, x, y});
    course += t < 5.0 ? 0.1 * (std::numbers::pi / 2) / 5.0 : 0.1 * 0.005;
    x += 0.02 * std::cos(course), y += 0.02 * std::sin(course);
  }
  const hc::Trajectory ref(0, pts);
  hc::RunLog log;
  for (const auto& p : pts)
    log.samples.push_back({p.t_s, p.x_m, p.y_m, ref.at_s(p.t_s).course_rad, {}});
  EXPECT_NEAR(hc::turn_overshoot_pct(log, ref), 0.0, 0.5);  // 8 % against the turn's end
  // Held at the end: the vessel keeping station may point anywhere.
  std::vector<hc::TrajectoryPoint> held = pts;
  for (int k = 1; k <= 50; ++k) held.push_back({30.0 + 0.1 * k, pts.back().x_m, pts.back().y_m});
  const hc::Trajectory ref_held(0, held);
  hc::RunLog swung = log;
  for (int k = 1; k <= 50; ++k) {
    swung.samples.push_back({30.0 + 0.1 * k, pts.back().x_m, pts.back().y_m, 3.0, {}});
  }
  EXPECT_NEAR(hc::turn_overshoot_pct(swung, ref_held), 0.0, 0.5);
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
