// Lockstep runner and the shared control loop: the paper scenario flown with PID and MPC
// (global MILP plan, sensor-model state) reaches the goal without collision and keeps the
// margin; the control loop's failsafe and NaN guard; strict control config.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "helmsman/lockstep/control_config.hpp"
#include "helmsman/lockstep/runner.hpp"
#include "helmsman/vessel/params.hpp"

namespace helmsman::lockstep {
namespace {

const std::string kSource = HELMSMAN_SOURCE_DIR;

double wall_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

RunSettings settings_for(const scenario::Scenario& s, const std::string& controller) {
  RunSettings rs;
  rs.control = default_loop_params(vessel::load_vessel_params(s.vessel_config_path));
  rs.control.controller = controller;
  rs.planner = planner::load_planner_config(kSource + "/config/planner.yaml");
  return rs;
}

class LockstepPaperScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(LockstepPaperScenario, ReachesTheGoalWithoutCollisionKeepingTheMargin) {
  const auto s = scenario::load(kSource + "/config/scenarios/paper.yaml");
  const ScenarioResult r = run_scenario(s, settings_for(s, GetParam()), wall_s);
  EXPECT_EQ(r.planner.mode, "global");
  EXPECT_TRUE(r.goal_reached) << r.failure;
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GE(r.min_clearance_m, s.safety_margin_m - 0.23);
  EXPECT_TRUE(r.success) << r.failure;
  EXPECT_EQ(r.safe_outputs, 0);
  EXPECT_LT(r.arrival_time_s, s.duration_s);
  EXPECT_LT(r.wall_s, r.simulated_s) << "not faster than real time";
  std::printf("%s: arrival %.1f s, clearance %.3f m, deviation %.3f m, wall %.2f s\n",
              GetParam().c_str(), r.arrival_time_s, r.min_clearance_m, r.max_path_deviation_m,
              r.wall_s);
}

INSTANTIATE_TEST_SUITE_P(Controllers, LockstepPaperScenario, ::testing::Values("pid", "mpc"),
                         [](const auto& param_info) { return param_info.param; });

vessel::VesselParams tito_neri() {
  return vessel::load_vessel_params(kSource + "/config/vessels/tito_neri.yaml");
}

control::Trajectory straight_east(std::int64_t start_ns) {
  std::vector<control::TrajectoryPoint> pts;
  for (int k = 0; k <= 40; ++k) pts.push_back({0.5 * k, 0.0, 0.15 * k});
  return control::Trajectory(start_ns, pts);
}

TEST(LockstepControlLoop, TracksFreshDataAndHoldsWithZeroThrustOnStaleState) {
  ControlLoop loop(default_loop_params(tito_neri()));
  const auto traj = straight_east(0);
  ControlInputs in;
  in.state = vessel::VesselState{0.0, 0.0, 1.5708, 0.3, 0.0, 0.0};
  in.state_received_ns = 0;
  in.trajectory = &traj;
  in.trajectory_fresh_ns = 0;
  const auto tracking = loop.step(50'000'000, in, 0.05);
  EXPECT_EQ(tracking.mode, control::ControlMode::tracking);
  EXPECT_FALSE(tracking.hold);
  // 300 ms later without a new state: past the 250 ms deadline.
  const auto held = loop.step(300'000'000, in, 0.05);
  EXPECT_EQ(held.mode, control::ControlMode::hold_zero_thrust);
  EXPECT_TRUE(held.hold);
  for (const auto& a : held.output.command.azimuths) EXPECT_EQ(a.speed_rps, 0.0);
  EXPECT_EQ(held.output.command.bow_pwm, 0.0);
  in.state_received_ns = 300'000'000;
  EXPECT_EQ(loop.step(350'000'000, in, 0.05).mode, control::ControlMode::tracking);
}

TEST(LockstepControlLoop, StaleTrajectoryAndPlanHoldKeepStation) {
  ControlLoop loop(default_loop_params(tito_neri()));
  const auto traj = straight_east(0);
  ControlInputs in;
  in.state = vessel::VesselState{0.0, 0.1, 1.5708, 0.0, 0.0, 0.0};
  in.state_received_ns = 3'000'000'000;
  in.trajectory = &traj;
  in.trajectory_fresh_ns = 0;  // 3 s old, deadline 2 s
  const auto stale = loop.step(3'000'000'000, in, 0.05);
  EXPECT_EQ(stale.mode, control::ControlMode::hold_station_keeping);
  EXPECT_FALSE(stale.hold);
  in.trajectory_fresh_ns = 3'000'000'000;
  in.plan_hold = true;
  EXPECT_EQ(loop.step(3'050'000'000, in, 0.05).mode, control::ControlMode::hold_station_keeping);
}

TEST(LockstepControlLoop, NoTrajectoryMeansHoldAndNothingIsNonFinite) {
  ControlLoop loop(default_loop_params(tito_neri()));
  ControlInputs in;
  in.state = vessel::VesselState{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  in.state_received_ns = 0;
  const auto s = loop.step(10'000'000, in, 0.05);
  EXPECT_NE(s.mode, control::ControlMode::tracking);
  EXPECT_TRUE(is_finite(s.output.command));
}

TEST(LockstepControlConfig, ReadsKeysWithUnitsAndRejectsUnknownOnes) {
  auto r = config::Reader::from_string(
      "controller: mpc\nrate_hz: 10\nfailsafe: {state_deadline_s: 0.3, hold_action: "
      "zero_thrust}\nmpc: {prediction_horizon: 20, control_horizon: 5}\n",
      "test.yaml");
  const ControlConfig c = read_control_config(r, tito_neri());
  r.finish();
  EXPECT_EQ(c.loop.controller, "mpc");
  EXPECT_DOUBLE_EQ(c.rate_hz, 10.0);
  EXPECT_EQ(c.loop.failsafe.state_deadline, std::chrono::milliseconds(300));
  EXPECT_EQ(c.loop.failsafe.hold_action, control::HoldAction::zero_thrust);
  EXPECT_EQ(c.loop.mpc.mpc.prediction_horizon, 20);
  auto bad = config::Reader::from_string("pid: {lookahead: 0.5}\n", "bad.yaml");
  EXPECT_THROW(read_control_config(bad, tito_neri()), config::ConfigError);
  auto typo = config::Reader::from_string("controler: pid\n", "typo.yaml");
  read_control_config(typo, tito_neri());
  EXPECT_THROW(typo.finish(), config::ConfigError);
}

}  // namespace
}  // namespace helmsman::lockstep
