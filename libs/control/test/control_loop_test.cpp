// The control loop helmsman-control and the lockstep runner fly: tracking on fresh data,
// the failsafe's holds on stale state or trajectory, the NaN guard; the strict control
// config.
#include "helmsman/control/control_loop.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "helmsman/control/control_config.hpp"
#include "helmsman/vessel/params.hpp"
#include "tito_neri.hpp"

namespace helmsman::control {
namespace {

using test::tito_neri;

Trajectory straight_east(std::int64_t start_ns) {
  std::vector<TrajectoryPoint> pts;
  for (int k = 0; k <= 40; ++k) pts.push_back({0.5 * k, 0.0, 0.15 * k});
  return Trajectory(start_ns, pts);
}

TEST(ControlLoop, TracksFreshDataAndHoldsWithZeroThrustOnStaleState) {
  ControlLoop loop(default_loop_params(tito_neri()));
  const auto traj = straight_east(0);
  ControlInputs in;
  in.state = vessel::VesselState{0.0, 0.0, 1.5708, 0.3, 0.0, 0.0};
  in.state_received_ns = 0;
  in.trajectory = &traj;
  in.trajectory_fresh_ns = 0;
  const auto tracking = loop.step(50'000'000, in, 0.05);
  EXPECT_EQ(tracking.mode, ControlMode::kTracking);
  EXPECT_FALSE(tracking.hold);
  EXPECT_TRUE(std::isfinite(tracking.heading_ref_rad));
  // 300 ms later without a new state: past the 250 ms deadline.
  const auto held = loop.step(300'000'000, in, 0.05);
  EXPECT_EQ(held.mode, ControlMode::kHoldZeroThrust);
  EXPECT_TRUE(held.hold);
  EXPECT_TRUE(std::isnan(held.heading_ref_rad)) << "no heading is steered to in a hold";
  for (const auto& a : held.output.command.azimuths) EXPECT_EQ(a.speed_rps, 0.0);
  EXPECT_EQ(held.output.command.bow_pwm, 0.0);
  in.state_received_ns = 300'000'000;
  EXPECT_EQ(loop.step(350'000'000, in, 0.05).mode, ControlMode::kTracking);
}

// The force_command is the thrust model's force of the command sent: forward along the
// plan while tracking, zero in a zero-thrust hold.
TEST(ControlLoop, CommandedForceIsTheThrustModelsForceOfTheCommand) {
  const auto vessel = tito_neri();
  ControlLoop loop(default_loop_params(vessel));
  const ThrustAllocator model(allocator_params(vessel));
  const auto traj = straight_east(0);
  ControlInputs in;
  in.state = vessel::VesselState{0.0, 0.0, 1.5708, 0.3, 0.0, 0.0};
  in.trajectory = &traj;
  ControlStep step;
  for (std::int64_t t = 50'000'000; t <= 2'000'000'000; t += 50'000'000) {
    in.state_received_ns = in.trajectory_fresh_ns = t;
    step = loop.step(t, in, 0.05);
    ASSERT_EQ(step.mode, ControlMode::kTracking);
    EXPECT_TRUE(step.tau_commanded.isApprox(model.tau_of(step.output.command), 1e-12));
  }
  EXPECT_GT(step.tau_commanded.x(), 0.0) << "no forward force while tracking at speed";
  const auto held = loop.step(2'300'000'000, in, 0.05);
  ASSERT_TRUE(held.hold);
  EXPECT_EQ(held.tau_commanded, Eigen::Vector3d::Zero());
}

TEST(ControlLoop, StaleTrajectoryAndPlanHoldKeepStation) {
  ControlLoop loop(default_loop_params(tito_neri()));
  const auto traj = straight_east(0);
  ControlInputs in;
  in.state = vessel::VesselState{0.0, 0.1, 1.5708, 0.0, 0.0, 0.0};
  in.state_received_ns = 3'000'000'000;
  in.trajectory = &traj;
  in.trajectory_fresh_ns = 0;  // 3 s old, deadline 2 s
  const auto stale = loop.step(3'000'000'000, in, 0.05);
  EXPECT_EQ(stale.mode, ControlMode::kHoldStationKeeping);
  EXPECT_FALSE(stale.hold);
  in.trajectory_fresh_ns = 3'000'000'000;
  in.plan_hold = true;
  EXPECT_EQ(loop.step(3'050'000'000, in, 0.05).mode, ControlMode::kHoldStationKeeping);
}

TEST(ControlLoop, NoTrajectoryMeansHoldAndNothingIsNonFinite) {
  ControlLoop loop(default_loop_params(tito_neri()));
  ControlInputs in;
  in.state = vessel::VesselState{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  in.state_received_ns = 0;
  const auto s = loop.step(10'000'000, in, 0.05);
  EXPECT_NE(s.mode, ControlMode::kTracking);
  EXPECT_TRUE(is_finite(s.output.command));
}

// A receding planner at the goal: every 0.5 s a short plan from the vessel's (noisy)
// position past the goal by 2 cm and back, then at rest there for 15 s.
Trajectory short_replan_to(double goal_x_m, double goal_y_m, double from_x_m, double from_y_m,
                           std::int64_t start_ns) {
  std::vector<TrajectoryPoint> pts{{0.0, from_x_m, from_y_m}, {0.5, goal_x_m, goal_y_m + 0.02}};
  for (int k = 2; k <= 30; ++k) pts.push_back({0.5 * k, goal_x_m, goal_y_m});
  return Trajectory(start_ns, pts);
}

// Arrived along a plan heading east at (0, 3), the vessel keeps station with the arrival
// heading through 10 s of short replans from positions scattered around the goal: the
// loop neither tracks their line of sight (pointing anywhere) nor re-captures the heading.
TEST(ControlLoop, ShortReplansAtTheGoalKeepStationWithTheArrivalHeading) {
  for (const std::string controller : {"mpc", "pid"}) {
    SCOPED_TRACE(controller);
    auto params = default_loop_params(tito_neri());
    params.controller = controller;
    ControlLoop loop(params);
    std::vector<TrajectoryPoint> approach;
    for (int k = 0; k <= 20; ++k) approach.push_back({0.5 * k, 0.0, 1.0 + 0.1 * k});
    for (int k = 21; k <= 30; ++k) approach.push_back({0.5 * k, 0.0, 3.0});
    const Trajectory long_plan(0, approach);
    ControlInputs in;
    in.state = vessel::VesselState{0.0, 1.0, M_PI / 2, 0.2, 0.0, 0.0};
    in.state_is_truth = true;  // the vessel is put at the goal below, not filtered there
    in.trajectory = &long_plan;
    std::int64_t t = 0;
    for (; t < 1'000'000'000; t += 50'000'000) {
      in.state_received_ns = in.trajectory_fresh_ns = t;
      ASSERT_EQ(loop.step(t, in, 0.05).mode, ControlMode::kTracking);
    }
    Trajectory replan;
    for (int k = 0; k < 200; ++k, t += 50'000'000) {
      // 3 cm of estimate noise around the goal, the bow swinging by up to 10 degrees.
      const double x = 0.03 * std::cos(0.7 * k), y = 3.0 + 0.03 * std::sin(1.3 * k);
      in.state = vessel::VesselState{x, y, M_PI / 2 + 0.17 * std::sin(0.1 * k), 0.0, 0.0, 0.0};
      if (k % 10 == 0) {
        replan = short_replan_to(0.0, 3.0, x, y, t);
        in.trajectory = &replan;
      }
      in.state_received_ns = in.trajectory_fresh_ns = t;
      const ControlStep step = loop.step(t, in, 0.05);
      ASSERT_EQ(step.mode, ControlMode::kHoldStationKeeping) << "step " << k;
      EXPECT_NEAR(wrap_angle(step.heading_ref_rad - M_PI / 2), 0.0, 0.05) << "step " << k;
    }
  }
}

// A receding plan made while the vessel arrives too fast runs 0.6 m past the goal and back:
// the heading held at the goal is the course it arrived on (east), not the way back (west),
// through the later short plans that begin near the goal.
TEST(ControlLoop, OvershootingPlanKeepsStationWithTheArrivalCourse) {
  ControlLoop loop(default_loop_params(tito_neri()));
  std::vector<TrajectoryPoint> overshoot;
  for (int k = 0; k <= 26; ++k) overshoot.push_back({0.5 * k, 0.0, 1.0 + 0.1 * k});
  for (int k = 1; k <= 6; ++k) overshoot.push_back({13.0 + 0.5 * k, 0.0, 3.6 - 0.1 * k});
  for (int k = 1; k <= 10; ++k) overshoot.push_back({16.0 + 0.5 * k, 0.0, 3.0});
  const Trajectory plan(0, overshoot);
  ControlInputs in;
  in.state = vessel::VesselState{0.0, 1.0, M_PI / 2, 0.2, 0.0, 0.0};
  in.state_is_truth = true;
  in.trajectory = &plan;
  in.state_received_ns = in.trajectory_fresh_ns = 0;
  ASSERT_EQ(loop.step(0, in, 0.05).mode, ControlMode::kTracking);
  const std::int64_t t = 500'000'000;
  const Trajectory at_goal = short_replan_to(0.0, 3.0, 0.0, 2.85, t);
  in.state = vessel::VesselState{0.0, 2.85, M_PI / 2, 0.05, 0.0, 0.0};
  in.trajectory = &at_goal;
  in.state_received_ns = in.trajectory_fresh_ns = t;
  const ControlStep step = loop.step(t, in, 0.05);
  ASSERT_EQ(step.mode, ControlMode::kHoldStationKeeping);
  EXPECT_NEAR(wrap_angle(step.heading_ref_rad - M_PI / 2), 0.0, 0.05);
}

// Station keeping at the goal ends when the plan leaves it: for a new goal, and for a detour
// (evading traffic) that comes back to the same goal.
TEST(ControlLoop, PlanLeavingTheHeldGoalIsTrackedAgain) {
  for (const bool detour : {false, true}) {
    SCOPED_TRACE(detour ? "detour" : "new goal");
    ControlLoop loop(default_loop_params(tito_neri()));
    ControlInputs in;
    in.state = vessel::VesselState{0.0, 3.0, M_PI / 2, 0.0, 0.0, 0.0};
    const Trajectory at_goal = short_replan_to(0.0, 3.0, 0.02, 3.0, 0);
    in.trajectory = &at_goal;
    in.state_received_ns = in.trajectory_fresh_ns = 0;
    ASSERT_EQ(loop.step(0, in, 0.05).mode, ControlMode::kHoldStationKeeping);
    std::vector<TrajectoryPoint> leaving;
    for (int k = 0; k <= 20; ++k) {
      const double out_m = detour ? 0.1 * std::min(k, 20 - k) : 0.0;
      leaving.push_back({0.5 * k, out_m, 3.0 + (detour ? 0.0 : 0.1 * k)});
    }
    for (int k = 0; k < 10; ++k)
      leaving.push_back({10.5 + 0.5 * k, leaving.back().x_m, leaving.back().y_m});
    const Trajectory leave(50'000'000, leaving);
    in.trajectory = &leave;
    in.state_received_ns = in.trajectory_fresh_ns = 50'000'000;
    EXPECT_EQ(loop.step(50'000'000, in, 0.05).mode, ControlMode::kTracking);
  }
}

TEST(ControlConfig, ReadsKeysWithUnitsAndRejectsUnknownOnes) {
  auto r = config::Reader::from_string(
      "controller: mpc\nrate_hz: 10\nfailsafe: {state_deadline_s: 0.3, hold_action: "
      "zero_thrust}\nmpc: {prediction_horizon: 20, control_horizon: 5}\n",
      "test.yaml");
  const ControlConfig c = read_control_config(r, tito_neri());
  r.finish();
  EXPECT_EQ(c.loop.controller, "mpc");
  EXPECT_DOUBLE_EQ(c.rate_hz, 10.0);
  EXPECT_EQ(c.loop.failsafe.state_deadline, std::chrono::milliseconds(300));
  EXPECT_EQ(c.loop.failsafe.hold_action, HoldAction::kZeroThrust);
  EXPECT_EQ(c.loop.mpc.mpc.prediction_horizon, 20);
  EXPECT_TRUE(c.loop.estimator.enabled);  // on by default, noise from the vessel file
  EXPECT_DOUBLE_EQ(c.loop.estimator.gnss_latency_s, 0.1);
  auto off = config::Reader::from_string("estimator: {enabled: false}\n", "off.yaml");
  EXPECT_FALSE(read_control_config(off, tito_neri()).loop.estimator.enabled);
  auto bad = config::Reader::from_string("pid: {lookahead: 0.5}\n", "bad.yaml");
  EXPECT_THROW(read_control_config(bad, tito_neri()), config::ConfigError);
  auto typo = config::Reader::from_string("controler: pid\n", "typo.yaml");
  read_control_config(typo, tito_neri());
  EXPECT_THROW(typo.finish(), config::ConfigError);
}

}  // namespace
}  // namespace helmsman::control
