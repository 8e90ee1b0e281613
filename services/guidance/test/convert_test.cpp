#include "convert.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace helmsman::guidance {
namespace {

msg::VesselState state(double x, double y, double psi, double u, std::uint32_t mask) {
  msg::VesselState s;
  s.vessel_id("own");
  s.pose().x(x);
  s.pose().y(y);
  s.pose().psi(psi);
  s.u(u);
  s.valid_mask(mask);
  return s;
}

constexpr std::uint32_t kAllValid =
    msg::STATE_POSITION_VALID | msg::STATE_HEADING_VALID | msg::STATE_VELOCITY_VALID;

msg::Obstacle box(double x, double y, double vx) {
  msg::Obstacle o;
  o.pose().x(x);
  o.pose().y(y);
  o.pose().psi(0.0);
  o.length(1.0);
  o.width(0.4);
  o.velocity().vx(vx);
  return o;
}

TEST(GuidanceConvert, OwnShipRotatesBodyVelocityToNed) {
  auto own = own_ship(state(1, 2, M_PI / 2, 0.5, kAllValid));
  ASSERT_TRUE(own && own->velocity_mps);
  EXPECT_NEAR(own->velocity_mps->x, 0.0, 1e-12);
  EXPECT_NEAR(own->velocity_mps->y, 0.5, 1e-12);  // heading east: surge goes east
}

TEST(GuidanceConvert, InvalidOrNonFiniteStateIsNotPlannedFrom) {
  EXPECT_FALSE(own_ship(state(1, 2, 0, 0, msg::STATE_HEADING_VALID)));
  EXPECT_FALSE(own_ship(state(NAN, 2, 0, 0, kAllValid)));
  auto no_vel = own_ship(state(1, 2, 0, NAN, kAllValid));
  ASSERT_TRUE(no_vel);
  EXPECT_FALSE(no_vel->velocity_mps);
}

TEST(GuidanceConvert, ObstaclesMovedToNowAndBadOnesRejected) {
  msg::ObstacleList l;
  l.obstacles().push_back(box(5, 0, 0.2));
  l.obstacles().push_back(box(NAN, 0, 0));
  auto degenerate = box(1, 1, 0);
  degenerate.polygon().push_back({});
  degenerate.polygon().push_back({});
  l.obstacles().push_back(degenerate);
  auto zero = box(1, 1, 0);
  zero.length(0);
  l.obstacles().push_back(zero);
  auto conv = obstacles_now(l, 2.0, 0.05);
  EXPECT_EQ(conv.rejected, 3);
  ASSERT_EQ(conv.obstacles.size(), 1u);
  double cx = 0;
  for (const auto& v : conv.obstacles[0].shape.vertices) cx += v.x / 4;
  EXPECT_NEAR(cx, 5.4, 1e-9);  // seen 2 s ago at 0.2 m/s north
  EXPECT_NEAR(conv.obstacles[0].margin_growth_mps, 0.05, 1e-12);
}

TEST(GuidanceConvert, SlowObstaclesArePlannedAsMoored) {
  msg::ObstacleList l;
  l.obstacles().push_back(box(5, 0, 0.03));  // a moored tug's estimate jitters
  l.obstacles().push_back(box(5, 0, 0.2));
  auto conv = obstacles_now(l, 2.0, 0.05, 0.05);
  ASSERT_EQ(conv.obstacles.size(), 2u);
  EXPECT_FALSE(conv.obstacles[0].is_moving());
  EXPECT_NEAR(conv.obstacles[0].margin_growth_mps, 0.0, 1e-12);
  EXPECT_TRUE(conv.obstacles[1].is_moving());
  EXPECT_NEAR(conv.obstacles[1].margin_growth_mps, 0.05, 1e-12);
}

// The planner keeps a vessel's COLREGs encounter by obstacle id: the id must follow the
// track when the list reorders, drops or adds tracks.
TEST(GuidanceConvert, TrackIdsStayWithTheirTracks) {
  auto named = [](const std::string& id, double x) {
    auto o = box(x, 0, 0.2);
    o.id(id);
    return o;
  };
  TrackIds ids;
  msg::ObstacleList first;
  first.obstacles() = {named("tug", 1), named("osv", 2)};
  msg::ObstacleList later;
  later.obstacles() = {named("new", 3), named("bad", std::nan("")), named("osv", 2),
                       named("tug", 1)};
  const auto a = obstacles_now(first, 0.0, 0.05, 0.0, &ids);
  const auto b = obstacles_now(later, 0.0, 0.05, 0.0, &ids);
  ASSERT_EQ(a.obstacles.size(), 2u);
  ASSERT_EQ(b.obstacles.size(), 3u);
  EXPECT_EQ(b.obstacles[2].id, a.obstacles[0].id);  // tug
  EXPECT_EQ(b.obstacles[1].id, a.obstacles[1].id);  // osv
  EXPECT_NE(b.obstacles[0].id, a.obstacles[0].id);
  EXPECT_NE(b.obstacles[0].id, a.obstacles[1].id);
  // Untracked entries never share an id; without TrackIds the place in the list.
  EXPECT_NE(ids.id_for(""), ids.id_for(""));
  EXPECT_EQ(obstacles_now(later, 0.0, 0.05).obstacles[2].id, 3);
}

TEST(GuidanceConvert, TrajectoryTimesHeadingsAndHoldMode) {
  planner::Plan plan;
  plan.status = planner::PlanStatus::optimal;
  plan.points = {{0.0, {0, 0}, {0.2, 0}}, {0.5, {0.1, 0}, {0, 0}}};
  auto t = to_trajectory(plan, "own", 1'000'000'000, 7, true);
  ASSERT_EQ(t.points().size(), 2u);
  EXPECT_EQ(t.points()[1].time_ns(), 1'500'000'000);
  EXPECT_NEAR(t.points()[0].heading(), 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(t.points()[1].heading()));
  EXPECT_EQ(t.mode(), msg::PLAN_RECEDING);
  plan.status = planner::PlanStatus::infeasible;
  EXPECT_EQ(to_trajectory(plan, "own", 0, 8, true).mode(), msg::PLAN_HOLD);
  auto s = to_status(plan, "own", 0, 8);
  EXPECT_EQ(s.status(), msg::SOLVER_INFEASIBLE);
  EXPECT_EQ(to_solver_status(planner::PlanStatus::hold), msg::SOLVER_FALLBACK_HOLD);
}

}  // namespace
}  // namespace helmsman::guidance
