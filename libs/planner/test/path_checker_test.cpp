#include "helmsman/planner/path_checker.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "helmsman/planner/milp_planner.hpp"

namespace helmsman::planner {
namespace {

const Obstacle kBox = Obstacle::rectangle(7, {5.0, 0.0}, 0.0, 2.0, 2.0);  // x,y in [4,6]x[-1,1]

PathChecker checker(double margin) { return PathChecker({2.0, std::nullopt, margin}); }

TEST(PlannerPathChecker, AcceptsClearPath) {
  const auto points = timed_points({{0, 3}, {2, 3}, {4, 3}, {6, 3}, {8, 3}}, 1.0);
  const CheckResult r = checker(1.0).check(points, {kBox});
  EXPECT_TRUE(r.ok) << r.violation;
  EXPECT_NEAR(r.min_clearance_m, 1.0, 1e-9);
}

TEST(PlannerPathChecker, CatchesCornerCutBetweenSafeSamples) {
  // Both samples are 1.4 m from the box, the chord between them crosses its corner.
  const auto points = timed_points({{3.0, 0.6}, {4.6, 2.2}}, 2.0);
  const CheckResult r = checker(0.5).check(points, {kBox});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.segment, 0);
  EXPECT_EQ(r.obstacle_id, 7);
}

TEST(PlannerPathChecker, CatchesMovingObstacleBetweenSamples) {
  // The vessel waits at (0, 0); the obstacle sweeps through it between t = 1 and t = 2.
  Obstacle moving = Obstacle::rectangle(3, {0.0, -3.0}, 0.0, 1.0, 1.0, {0.0, 2.0});
  const auto points = timed_points({{0, 0}, {0, 0}, {0, 0}, {0, 0}}, 1.0);
  const CheckResult r = checker(0.2).check(points, {moving});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.obstacle_id, 3);
  EXPECT_EQ(r.segment, 1);
}

TEST(PlannerPathChecker, CatchesSpeedAndAcceleration) {
  const auto fast = timed_points({{0, 10}, {2.5, 10}}, 1.0);
  EXPECT_FALSE(checker(0.0).check(fast, {}).ok);
  const PathChecker accel({2.0, 0.5, 0.0});
  const auto jerky = timed_points({{0, 10}, {0, 10}, {1.5, 10}}, 1.0);
  EXPECT_FALSE(accel.check(jerky, {}).ok);
  const auto smooth = timed_points({{0, 10}, {0.2, 10}, {0.6, 10}}, 1.0);
  EXPECT_TRUE(accel.check(smooth, {}).ok);
}

TEST(PlannerPathChecker, RejectsNonFinite) {
  const auto points = timed_points({{0, 0}, {std::nan(""), 0}}, 1.0);
  EXPECT_FALSE(checker(0.0).check(points, {}).ok);
}

}  // namespace
}  // namespace helmsman::planner
