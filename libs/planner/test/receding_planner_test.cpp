#include "helmsman/planner/receding_planner.hpp"

#include <gtest/gtest.h>

#include "helmsman/planner/path_checker.hpp"
#include "helmsman/planner/reference_problems.hpp"

namespace helmsman::planner {
namespace {

TEST(RecedingHorizonPlanner, EveryPublishedPlanIsSafeOrAHold) {
  RecedingParams rp;
  rp.horizon_steps = 16;
  rp.solver_time_limit_s = 0.5;
  VesselLimits limits;
  limits.safety_margin_m = 1.0;
  RecedingHorizonPlanner planner(PlannerParams{}, rp, limits);
  ReplanInput in;
  in.position_m = {0.0, 0.0};
  in.velocity_mps = Vec2{0.0, 0.0};
  in.goal_m = {0.0, 40.0};
  int fresh = 0;
  for (int i = 0; i < 12; ++i) {
    in.now_s = rp.replan_period_s * i;
    in.obstacles = moving_traffic(2, in.now_s);
    const Plan plan = planner.replan(in);
    ASSERT_FALSE(plan.points.empty());
    if (is_usable(plan.status)) {
      EXPECT_TRUE(plan.verified) << to_string(plan.status);
      EXPECT_TRUE(
          PathChecker::for_problem(planner.problem_for(in)).check(plan.points, in.obstacles).ok);
    } else {
      EXPECT_EQ(plan.status, PlanStatus::hold) << plan.reason;
    }
    fresh += plan.status == PlanStatus::optimal || plan.status == PlanStatus::feasible_time_limit;
    if (i > 0 && is_usable(plan.status)) {
      EXPECT_TRUE(plan.warm_start_used);
    }
    // Follow the plan for one period.
    const double t = rp.replan_period_s;
    const PlanPoint& a = plan.points[0];
    in.position_m = a.position_m + t * a.velocity_mps;
    in.velocity_mps = a.velocity_mps;
  }
  EXPECT_GE(fresh, 10);
}

}  // namespace
}  // namespace helmsman::planner
