// Control node conversions: state validity bits and NaN, trajectory validation, command
// layout and hold flag.
#include "convert.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace helmsman::control_service {
namespace {

msg::VesselState good_state() {
  msg::VesselState s;
  s.vessel_id("own");
  s.pose().x(1.0);
  s.pose().y(2.0);
  s.pose().psi(0.5);
  s.u(0.3);
  s.r(0.1);
  s.valid_mask(msg::STATE_POSITION_VALID | msg::STATE_HEADING_VALID | msg::STATE_VELOCITY_VALID);
  return s;
}

TEST(ControlServiceConvert, StateNeedsPoseAndVelocityBitsAndFiniteValues) {
  const auto x = to_core_state(good_state());
  ASSERT_TRUE(x);
  EXPECT_DOUBLE_EQ(x->x_m, 1.0);
  EXPECT_DOUBLE_EQ(x->r_radps, 0.0) << "yaw rate not valid: not used";
  auto no_velocity = good_state();
  no_velocity.valid_mask(msg::STATE_POSITION_VALID | msg::STATE_HEADING_VALID);
  EXPECT_FALSE(to_core_state(no_velocity));
  auto nan = good_state();
  nan.u(NAN);
  EXPECT_FALSE(to_core_state(nan));
}

msg::Trajectory trajectory(std::initializer_list<std::int64_t> times_ns) {
  msg::Trajectory t;
  double y = 0.0;
  for (auto ns : times_ns) {
    msg::TrajectoryPoint p;
    p.time_ns(ns);
    p.position().y(y += 0.1);
    p.heading(NAN);  // not planned: allowed
    t.points().push_back(p);
  }
  return t;
}

TEST(ControlServiceConvert, TrajectoryTimesBecomeRelativeToItsFirstPoint) {
  std::string why;
  const auto t = to_core_trajectory(trajectory({5'000'000'000, 5'500'000'000}), why);
  ASSERT_TRUE(t) << why;
  EXPECT_EQ(t->start_ns(), 5'000'000'000);
  EXPECT_DOUBLE_EQ(t->duration_s(), 0.5);
}

TEST(ControlServiceConvert, BadTrajectoriesAreRejectedWithAReason) {
  std::string why;
  EXPECT_FALSE(to_core_trajectory(msg::Trajectory{}, why));
  EXPECT_FALSE(why.empty());
  why.clear();
  EXPECT_FALSE(to_core_trajectory(trajectory({2, 1}), why));
  EXPECT_FALSE(why.empty());
  auto nan = trajectory({1, 2});
  nan.points()[1].position().x(NAN);
  EXPECT_FALSE(to_core_trajectory(nan, why));
}

TEST(ControlServiceConvert, CommandFollowsTheAzimuthLayoutAndCarriesHold) {
  vessel::ThrusterCommand c;
  c.azimuths = {{10.0, 0.1}, {-5.0, -0.2}};
  c.bow_pwm = 0.3;
  const auto m = to_message(c, AzimuthLayout{1, 0}, "own", 7, 3, true);
  EXPECT_DOUBLE_EQ(m.starboard().propeller_speed(), -5.0);
  EXPECT_DOUBLE_EQ(m.port().angle(), 0.1);
  EXPECT_DOUBLE_EQ(m.bow_pwm(), 0.3);
  EXPECT_TRUE(m.hold());
  EXPECT_EQ(m.header().seq(), 3u);
}

}  // namespace
}  // namespace helmsman::control_service
