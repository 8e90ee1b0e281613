#include "helmsman/planner/params_yaml.hpp"

#include <gtest/gtest.h>

namespace helmsman::planner {
namespace {

TEST(PlannerConfig, ReadsEveryKey) {
  auto r = config::Reader::from_string(R"(
milp: {formulation: paper, cost_x: 2.0, threads: 2, time_limit_s: 1.5}
receding: {horizon_steps: 30, dt_s: 0.5, replan_period_s: 0.5, solver_time_limit_s: 0.1}
limits: {max_speed_mps: 0.7, max_accel_mps2: 0.0, safety_margin_m: 1.5}
refine: {enabled: false, fine_step_s: 0.25, jerk_weight: 5.0, corridor_m: 0.5}
)",
                                       "test.yaml");
  const PlannerConfig c = read_planner_config(r);
  EXPECT_EQ(c.milp.formulation, Formulation::paper);
  EXPECT_EQ(c.milp.cost_x, 2.0);
  EXPECT_EQ(c.milp.threads, 2);
  EXPECT_EQ(c.receding.horizon_steps, 30);
  EXPECT_FALSE(c.limits.max_accel_mps2.has_value());
  EXPECT_EQ(c.limits.max_speed_mps, 0.7);
  EXPECT_FALSE(c.refine.enabled);
  EXPECT_EQ(c.refine.fine_step_s, 0.25);
  EXPECT_EQ(c.refine.jerk_weight, 5.0);
  EXPECT_EQ(c.refine.corridor_m, 0.5);
}

TEST(PlannerConfig, RejectsUnknownKeyAndBadRange) {
  auto typo = config::Reader::from_string("milp: {formulaton: ours}\n", "t.yaml");
  EXPECT_THROW(read_planner_config(typo), config::ConfigError);
  auto range = config::Reader::from_string("milp: {threads: 0}\n", "t.yaml");
  EXPECT_THROW(read_planner_config(range), config::ConfigError);
  auto slow = config::Reader::from_string(
      "receding: {replan_period_s: 0.5, solver_time_limit_s: 0.9}\n", "t.yaml");
  EXPECT_THROW(read_planner_config(slow), config::ConfigError);
  auto cone = config::Reader::from_string("refine: {fine_step_s: 0.0}\n", "t.yaml");
  EXPECT_THROW(read_planner_config(cone), config::ConfigError);
}

}  // namespace
}  // namespace helmsman::planner
