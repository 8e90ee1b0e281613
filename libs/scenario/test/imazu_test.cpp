#include "helmsman/scenario/imazu.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sc = helmsman::scenario;

namespace {

helmsman::geometry::Vec2 position_at(const sc::TrafficVessel& v, double t_s) {
  return sc::traffic_state_at(v, t_s).pose.position();
}

}  // namespace

TEST(Imazu, EveryTargetReachesTheMeetingPointWhenTheOwnShipDoes) {
  sc::ImazuParams p;
  p.heading_deg = 30.0;
  for (int n = 1; n <= static_cast<int>(sc::imazu_situations().size()); ++n) {
    const sc::ImazuEncounter e = sc::imazu_encounter(n, p);
    ASSERT_EQ(e.traffic.size(), sc::imazu_situations()[static_cast<std::size_t>(n - 1)].size());
    EXPECT_NEAR(norm(e.meeting_m - e.start.position()), p.own_speed_mps * p.meet_s, 1e-9);
    for (const auto& t : e.traffic) {
      EXPECT_LT(norm(position_at(t, p.meet_s) - e.meeting_m), 1e-9) << e.name << " " << t.id;
    }
  }
}

TEST(Imazu, CourseSpeedAndOffsetOfOneTarget) {
  sc::ImazuParams p;
  p.offset_m = 1.0;
  // Crossing from starboard: course 270 deg (heading west), track 1 m to its starboard,
  // i.e. north of the meeting point.
  const sc::TrafficVessel v = sc::imazu_target({-90.0, false}, p, {12.0, 0.0}, "t");
  EXPECT_NEAR(v.start.psi, -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(v.velocity_north_mps, 0.0, 1e-12);
  EXPECT_NEAR(v.velocity_east_mps, -0.3, 1e-12);
  const auto at_meeting = position_at(v, p.meet_s);
  EXPECT_NEAR(at_meeting.x, 13.0, 1e-9);
  EXPECT_NEAR(at_meeting.y, 0.0, 1e-9);
  const sc::TrafficVessel slow = sc::imazu_target({0.0, true}, p, {12.0, 0.0}, "o");
  EXPECT_NEAR(slow.velocity_north_mps, p.own_speed_mps * p.overtaken_ratio, 1e-12);
}

TEST(Imazu, SituationOutOfRangeThrows) {
  EXPECT_THROW(sc::imazu_encounter(0, {}), std::out_of_range);
  EXPECT_THROW(sc::imazu_encounter(23, {}), std::out_of_range);
}

// An overtaken target sails along the own ship's track through its goal: the duration leaves
// 30 s after it has passed the goal by the margin and 2 m of hulls. Situations without one
// keep the nominal passage plus 60 s.
TEST(Imazu, DurationWaitsForATargetCrossingTheGoal) {
  const sc::ImazuParams p;
  const sc::ImazuEncounter crossing = sc::imazu_encounter(17, p);  // target1 overtaken
  const auto& slow = crossing.traffic.front();
  double t_clear = 0.0;
  for (double t = 0.0; t < 1000.0; t += 0.1) {
    if (norm(position_at(slow, t) - crossing.goal_m) <= p.margin_m + 2.0) t_clear = t;
  }
  EXPECT_GT(t_clear, 2.0 * p.own_speed_mps * p.meet_s / p.own_speed_mps);
  EXPECT_GE(crossing.duration_s, t_clear + 30.0);
  EXPECT_LT(crossing.duration_s, t_clear + 40.1);
  EXPECT_DOUBLE_EQ(sc::imazu_encounter(1, p).duration_s, 140.0);
}
