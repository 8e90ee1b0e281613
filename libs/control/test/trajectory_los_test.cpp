#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "helmsman/control/los_guidance.hpp"
#include "helmsman/control/trajectory.hpp"

namespace hc = helmsman::control;
constexpr double kPi = std::numbers::pi;

namespace {
hc::Trajectory north_line() { return hc::Trajectory(0, {{0.0, 0.0, 0.0}, {10.0, 2.0, 0.0}}); }
}  // namespace

TEST(Trajectory, InterpolatesInTimeAndClampsAtTheEnds) {
  const auto t = north_line();
  const auto s = t.at_s(5.0);
  EXPECT_DOUBLE_EQ(s.x_m, 1.0);
  EXPECT_DOUBLE_EQ(s.vx_mps, 0.2);
  EXPECT_DOUBLE_EQ(s.along_m, 1.0);
  EXPECT_DOUBLE_EQ(t.at(20'000'000'000).x_m, 2.0);
  EXPECT_DOUBLE_EQ(t.at(20'000'000'000).vx_mps, 0.0);
  EXPECT_THROW(hc::Trajectory(0, {{1.0, 0, 0}, {1.0, 1, 0}}), std::invalid_argument);
  EXPECT_THROW(hc::Trajectory(0, {{0.0, NAN, 0}}), std::invalid_argument);
}

TEST(Trajectory, CrossTrackSignIsPositiveToStarboard) {
  const auto t = north_line();
  EXPECT_NEAR(t.project(1.0, 0.3).cross_m, 0.3, 1e-12);  // east of a northbound path
  EXPECT_NEAR(t.project(1.0, -0.3).cross_m, -0.3, 1e-12);
  EXPECT_NEAR(t.project(1.0, 0.3).along_m, 1.0, 1e-12);
}

TEST(Trajectory, MadeTrajectoryHasSpeedTurnAndRest) {
  hc::TrajectorySpec spec;
  spec.legs = {{2.0, kPi / 2.0}};
  spec.turn_radius_m = 1.0;
  const auto t = hc::make_trajectory(spec);
  EXPECT_NEAR(t.length_m(), 2.0 + kPi / 2.0, 1e-3);
  const auto& end = t.points().back();
  EXPECT_NEAR(end.x_m, 3.0, 1e-9);  // quarter circle to starboard of radius 1
  EXPECT_NEAR(end.y_m, 1.0, 1e-9);
  EXPECT_NEAR(std::hypot(t.at_s(2.0).vx_mps, t.at_s(2.0).vy_mps), 0.2, 1e-6);
  // Course from a chord over +-0.5 s: lags the arc's tangent by half a chord angle.
  EXPECT_NEAR(t.at_s(t.duration_s()).course_rad, kPi / 2.0, 0.02);
  EXPECT_NEAR(t.at_s(12.0).course_rate_radps, 0.2, 0.01);  // v / R on the arc
}

TEST(LosGuidance, SteersBackTowardsThePathAtTheLookaheadAngle) {
  hc::LosParams p;
  p.lookahead_m = 1.0;
  p.tangent_preview_m = 0.0;
  hc::LosGuidance los(p);
  const auto t = north_line();
  const auto out = los.update(t, 1.0, 1.0, 0.0, 0.0, 0.05);  // 1 m to starboard
  EXPECT_NEAR(out.cross_track_m, 1.0, 1e-12);
  EXPECT_NEAR(out.heading_ref_rad, -kPi / 4.0, 1e-12);  // atan(1/1) towards port
  const auto on = los.update(t, 1.2, 0.0, 0.0, 0.0, 0.05);
  EXPECT_NEAR(on.heading_ref_rad, 0.0, 1e-12);
}

// A corner 0.5 m ahead: at rest the 0.2 m preview still sees the northbound leg; at
// 0.5 m/s the preview grows to 0.75 m and the heading reference already points east.
TEST(LosGuidance, AnticipatesATurnFurtherAheadTheFasterTheVesselGoes) {
  const hc::Trajectory corner(0, {{0.0, 0.0, 0.0}, {10.0, 2.0, 0.0}, {20.0, 2.0, 2.0}});
  hc::LosParams p;
  p.lookahead_time_s = 0.0;  // a fixed 0.5 m look-ahead, on the path: no cross-track term
  p.min_speed_for_sideslip_mps = 10.0;
  hc::LosGuidance slow(p), fast(p);
  EXPECT_NEAR(slow.update(corner, 1.5, 0.0, 0.0, 0.0, 0.05).heading_ref_rad, 0.0, 1e-12);
  EXPECT_NEAR(fast.update(corner, 1.5, 0.0, 0.5, 0.0, 0.05).heading_ref_rad, kPi / 2.0, 1e-12);
  p.tangent_preview_time_s = 0.0;  // the fixed distance of before
  hc::LosGuidance fixed(p);
  EXPECT_NEAR(fixed.update(corner, 1.5, 0.0, 0.5, 0.0, 0.05).heading_ref_rad, 0.0, 1e-12);
  p.tangent_preview_time_s = -1.0;
  EXPECT_THROW(hc::LosGuidance{p}, std::invalid_argument);
}

// A refined plan's kink: 1 m north, a 3.6 cm segment running back east-south-east (106
// degrees), then north again. The look-ahead point lands on the kink: its own direction
// would swing the heading reference 106 degrees for the time it takes to pass; the chord
// over +-0.2 m about it keeps within 6 degrees of north.
TEST(LosGuidance, AKinkInThePathDoesNotSwingTheHeadingReference) {
  const hc::Trajectory kinked(
      0, {{0.0, 0.0, 0.0}, {5.0, 1.0, 0.0}, {5.2, 0.99, 0.035}, {10.0, 2.0, 0.035}});
  EXPECT_NEAR(kinked.chord_direction(0.2, 0.8), 0.0, 1e-12);
  EXPECT_NEAR(kinked.chord_direction(0.815, 1.215), std::atan2(0.035, 0.354), 2e-3);
  hc::LosParams p;
  p.lookahead_time_s = 0.0;
  hc::LosGuidance chord(p);
  EXPECT_NEAR(chord.update(kinked, 0.815, 0.0, 0.0, 0.0, 0.05).heading_ref_rad, 0.0, 0.1);
  p.tangent_chord_m = 0.0;  // the segment at the look-ahead point, as before
  hc::LosGuidance segment(p);
  EXPECT_GT(segment.update(kinked, 0.815, 0.0, 0.0, 0.0, 0.05).heading_ref_rad, 1.5);
}

TEST(LosGuidance, CompensatesSideslip) {
  hc::LosGuidance los({});
  const auto t = north_line();
  const auto out = los.update(t, 1.0, 0.0, 0.2, 0.02, 0.05);  // drifting to starboard
  EXPECT_NEAR(out.heading_ref_rad, -std::atan2(0.02, 0.2), 1e-12);
}

TEST(LosGuidance, IntegralRemovesSteadyOffsetDirection) {
  hc::LosParams p;
  p.integral_gain_per_s = 0.5;
  hc::LosGuidance los(p);
  const auto t = north_line();
  double first = 0.0, last = 0.0;
  for (int k = 0; k < 100; ++k) {
    last = los.update(t, 1.0, 0.1, 0.0, 0.0, 0.05).heading_ref_rad;
    if (k == 0) first = last;
  }
  EXPECT_LT(last, first);  // a persistent starboard offset steers further to port
}
