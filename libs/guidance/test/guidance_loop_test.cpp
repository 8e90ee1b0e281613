#include "helmsman/guidance/guidance_loop.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "helmsman/planner/path_checker.hpp"

namespace helmsman::guidance {
namespace {

constexpr std::int64_t operator""_ms(unsigned long long v) {
  return static_cast<std::int64_t>(v) * 1'000'000;
}
constexpr std::int64_t operator""_s(unsigned long long v) {
  return static_cast<std::int64_t>(v) * 1'000'000'000;
}

// A start time far from 0, as the service's system clock gives.
constexpr std::int64_t kT0 = 1'700'000'000 * 1'000'000'000LL;

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

GuidanceParams shipped(bool receding) {
  config::Reader r = config::Reader::from_string(
      std::string("planner_file: config/planner.yaml\nmode: ") + (receding ? "receding" : "global"),
      "test.yaml");
  GuidanceParams p = load_guidance_params(r, HELMSMAN_SOURCE_DIR);
  r.finish();
  // Room for sanitizer builds: every plan of these small problems is proven optimal.
  p.planner.receding.solver_time_limit_s = 2.0;
  p.planner.milp.time_limit_s = 10.0;
  return p;
}

MissionSpec mission(const std::string& id = "m1") {
  MissionSpec m;
  m.id = id;
  m.goal_m = {20.0, 0.0};
  m.nominal_speed_mps = 0.3;
  m.safety_margin_m = 1.0;
  return m;
}

OwnShipReport at(double x, double y) {
  return OwnShipReport{x, y, 0.0, 0.0, 0.0, true, true, true};
}

ObstacleReport box(const std::string& id, double x, double y, double vx = 0.0, double vy = 0.0) {
  ObstacleReport o;
  o.track_id = id;
  o.x_m = x;
  o.y_m = y;
  o.length_m = 2.0;
  o.width_m = 2.0;
  o.velocity_mps = {vx, vy};
  return o;
}

GuidanceInputs fresh(std::int64_t now, std::vector<ObstacleReport> obstacles = {}) {
  GuidanceInputs in;
  in.mission = mission();
  in.state = at(0.0, 0.0);
  in.state_received_ns = now;
  in.obstacles = std::move(obstacles);
  in.obstacles_received_ns = now;
  return in;
}

bool has(const GuidanceOutput& out, const std::string& name) {
  for (const auto& d : out.diagnostics) {
    if (d.name == name) return true;
  }
  return false;
}

TEST(GuidanceLoop, WaitsForAMission) {
  GuidanceLoop loop(shipped(true), steady_seconds);
  GuidanceInputs in = fresh(kT0);
  in.mission.reset();
  const auto out = loop.step(kT0, in);
  EXPECT_FALSE(out.plan);
  EXPECT_TRUE(has(out, "no_mission"));
}

TEST(GuidanceLoop, PlansOnlyFromAFreshValidState) {
  GuidanceLoop loop(shipped(true), steady_seconds);
  GuidanceInputs in = fresh(kT0);
  in.state.reset();
  auto out = loop.step(kT0, in);
  EXPECT_FALSE(out.plan);
  EXPECT_TRUE(has(out, "vessel_state_stale"));

  in = fresh(kT0);
  out = loop.step(kT0 + 1100_ms, in);  // state_timeout_s 1.0
  EXPECT_FALSE(out.plan);
  EXPECT_TRUE(has(out, "vessel_state_stale"));

  in = fresh(kT0 + 2_s);
  in.state->x_m = NAN;
  out = loop.step(kT0 + 2_s, in);
  EXPECT_FALSE(out.plan);
  EXPECT_TRUE(has(out, "vessel_state_invalid"));

  in = fresh(kT0 + 3_s);
  out = loop.step(kT0 + 3_s + 900_ms, in);
  ASSERT_TRUE(out.plan);
  EXPECT_TRUE(planner::is_usable(out.plan->plan.status));
  EXPECT_TRUE(out.plan->receding);
  EXPECT_FALSE(out.plan->starts_at_publication);
  EXPECT_TRUE(out.diagnostics.empty());
}

TEST(GuidanceLoop, OldObstaclesArePredictedForward) {
  GuidanceLoop loop(shipped(true), steady_seconds);
  // Seen 2.5 s ago at (6, 1) heading west at 0.4 m/s: now at (6, 0), across the route.
  GuidanceInputs in = fresh(kT0 + 2500_ms, {box("tug", 6.0, 1.0, 0.0, -0.4)});
  in.obstacles_received_ns = kT0;
  const auto out = loop.step(kT0 + 2500_ms, in);
  EXPECT_FALSE(has(out, "obstacles_stale"));
  ASSERT_TRUE(out.plan);
  ASSERT_TRUE(planner::is_usable(out.plan->plan.status));
  // Checked against where the vessel is now: the plan keeps the margin to it.
  planner::Obstacle now = planner::Obstacle::rectangle(0, {6.0, 0.0}, 0.0, 2.0, 2.0, {0.0, -0.4});
  const planner::PathChecker checker({0.6, std::nullopt, 0.95});
  EXPECT_TRUE(checker.check(out.plan->plan.points, {now}).ok);
}

// Perception gone for good: past obstacle_timeout_s (3 s) the vessel holds.
TEST(GuidanceLoop, ObstaclesOlderThanTheTimeoutHoldTheVessel) {
  GuidanceLoop loop(shipped(true), steady_seconds);
  GuidanceInputs in = fresh(kT0 + 3500_ms, {box("tug", 10.0, 3.0)});
  in.obstacles_received_ns = kT0;
  const auto out = loop.step(kT0 + 3500_ms, in);
  EXPECT_TRUE(has(out, "obstacles_stale"));
  ASSERT_TRUE(out.plan);
  EXPECT_EQ(out.plan->plan.status, planner::PlanStatus::kInvalidInput);
}

// Where an invalid obstacle is cannot be known: the vessel holds (fail closed) while one is
// reported, and plans again once the lists are valid.
TEST(GuidanceLoop, BadObstaclesAreCountedAndHoldTheVessel) {
  for (const bool receding : {true, false}) {
    SCOPED_TRACE(receding ? "receding" : "global");
    GuidanceLoop loop(shipped(receding), steady_seconds);
    auto bad = box("bad", 6.0, 0.0);
    bad.width_m = NAN;
    auto out = loop.step(kT0, fresh(kT0, {bad, box("tug", 10.0, 3.0)}));
    EXPECT_TRUE(has(out, "obstacle_rejected"));
    ASSERT_TRUE(out.plan);
    EXPECT_EQ(out.plan->plan.status, planner::PlanStatus::kInvalidInput);
    EXPECT_FALSE(planner::is_usable(out.plan->plan.status));
    out = loop.step(kT0 + 1_s, fresh(kT0 + 1_s, {box("tug", 10.0, 3.0)}));
    ASSERT_TRUE(out.plan);
    EXPECT_TRUE(planner::is_usable(out.plan->plan.status));
  }
}

// No obstacle list ever (no perception): the mission waits, unless the setting allows it.
TEST(GuidanceLoop, NoObstacleSourceMeansNoPlanUnlessAllowed) {
  GuidanceInputs in = fresh(kT0);
  in.obstacles.reset();
  GuidanceLoop strict(shipped(true), steady_seconds);
  auto out = strict.step(kT0, in);
  EXPECT_FALSE(out.plan);
  EXPECT_TRUE(has(out, "no_obstacle_source"));
  GuidanceParams p = shipped(true);
  p.plan_without_obstacle_source = true;
  GuidanceLoop allowed(p, steady_seconds);
  out = allowed.step(kT0, in);
  ASSERT_TRUE(out.plan);
  EXPECT_TRUE(planner::is_usable(out.plan->plan.status));
}

TEST(GuidanceLoop, AnUnusablePlanIsPublishedAsAHoldAndDiagnosed) {
  GuidanceParams p = shipped(true);
  p.planner.receding.evasive = false;
  GuidanceLoop loop(p, steady_seconds);
  // The vessel sits inside an obstacle's footprint: no plan from there.
  const auto out = loop.step(kT0, fresh(kT0, {box("quay", 0.0, 0.0)}));
  ASSERT_TRUE(out.plan);
  EXPECT_FALSE(planner::is_usable(out.plan->plan.status));
  const std::string status(planner::to_string(out.plan->plan.status));
  EXPECT_TRUE(has(out, "plan_" + status)) << status;
  ASSERT_FALSE(out.log.empty());
  EXPECT_EQ(out.log.back().severity, Severity::kWarn);
}

// With the evasive fallback (the shipped setting) the same start gets a manoeuvre out,
// published as a usable plan and still diagnosed: no MILP plan was found.
TEST(GuidanceLoop, AnEvasivePlanIsPublishedAndDiagnosed) {
  GuidanceLoop loop(shipped(true), steady_seconds);
  const auto out = loop.step(kT0, fresh(kT0, {box("quay", 0.0, 0.0)}));
  ASSERT_TRUE(out.plan);
  ASSERT_EQ(out.plan->plan.status, planner::PlanStatus::kEvasive);
  EXPECT_TRUE(planner::is_usable(out.plan->plan.status));
  EXPECT_TRUE(has(out, "plan_evasive"));
  ASSERT_FALSE(out.log.empty());
  EXPECT_EQ(out.log.back().severity, Severity::kWarn);
}

// COLREGs on: a head-on tug, then reported close on the own ship's port bow, leaves no
// plan that keeps Rule 14's side; the planner relaxes the rule rather than hold, and the
// loop publishes that plan and raises colregs_relaxed (as the planner's own test, through
// the loop's reports and mission).
TEST(GuidanceLoop, ARelaxedColregsPlanIsPublishedAndDiagnosed) {
  GuidanceParams p = shipped(true);
  p.planner.receding.colregs = true;
  p.planner.receding.solver_time_limit_s = 0.5;
  p.planner.limits.max_speed_mps = 0.6;
  p.planner.limits.max_accel_mps2 = 0.3;
  GuidanceLoop loop(p, steady_seconds);
  const auto tug = [](double x, double y) {
    ObstacleReport o = box("tug", x, y, 0.0, -0.25);
    o.psi_rad = -M_PI / 2.0;
    o.length_m = 1.0;
    o.width_m = 0.4;
    return o;
  };
  GuidanceInputs in = fresh(kT0, {tug(-0.4, 9.0)});
  in.mission->goal_m = {0.0, 30.0};
  in.mission->nominal_speed_mps = 0.5;
  in.state = OwnShipReport{0.0, 0.0, M_PI / 2.0, 0.5, 0.0, true, true, true};
  const auto first = loop.step(kT0, in);
  ASSERT_TRUE(first.plan);
  ASSERT_TRUE(planner::is_usable(first.plan->plan.status)) << first.plan->plan.reason;
  EXPECT_FALSE(has(first, "colregs_relaxed"));
  // Head-on (Rule 14), giving way early and substantially (Rule 16): said.
  EXPECT_TRUE(has(first, "colregs_course_altered"));
  in = fresh(kT0 + 500_ms, {tug(-1.6, 0.5)});
  in.mission->goal_m = {0.0, 30.0};
  in.mission->nominal_speed_mps = 0.5;
  in.state = OwnShipReport{0.0, 0.0, M_PI / 2.0, 0.5, 0.0, true, true, true};
  const auto out = loop.step(kT0 + 500_ms, in);
  ASSERT_TRUE(out.plan);
  EXPECT_TRUE(out.plan->plan.colregs_relaxed) << out.plan->plan.reason;
  EXPECT_TRUE(planner::is_usable(out.plan->plan.status)) << out.plan->plan.reason;
  EXPECT_TRUE(has(out, "colregs_relaxed"));
  ASSERT_FALSE(out.log.empty());
  EXPECT_EQ(out.log.front().severity, Severity::kWarn);
}

TEST(GuidanceLoop, AMissionsSpeedAndMarginAreUsedAndANewMissionRestarts) {
  GuidanceLoop loop(shipped(true), steady_seconds);
  GuidanceInputs in = fresh(kT0);
  in.mission->nominal_speed_mps = 0.2;
  auto out = loop.step(kT0, in);
  ASSERT_FALSE(out.log.empty());
  EXPECT_NE(out.log.front().text.find("0.20 m/s, margin 1.00 m"), std::string::npos);
  out = loop.step(kT0 + 500_ms, in);
  EXPECT_TRUE(out.log.empty());  // same mission: same planner
  in.mission = mission("m2");
  in.mission->nominal_speed_mps = 9.0;  // capped by the vessel's limit
  in.mission->safety_margin_m = NAN;    // the planner's own margin
  out = loop.step(kT0 + 1_s, in);
  ASSERT_FALSE(out.log.empty());
  EXPECT_NE(out.log.front().text.find("0.50 m/s, margin 2.00 m"), std::string::npos);
}

TEST(GuidanceLoop, GlobalModePlansOnceAndItsScheduleStartsAtPublication) {
  GuidanceLoop loop(shipped(false), steady_seconds);
  auto out = loop.step(kT0, fresh(kT0));
  ASSERT_TRUE(out.plan);
  ASSERT_TRUE(planner::is_usable(out.plan->plan.status));
  EXPECT_FALSE(out.plan->receding);
  EXPECT_TRUE(out.plan->starts_at_publication);
  loop.plan_started(out.plan->plan_id, kT0 + 3_s);
  // Kept while safe: no new plan.
  out = loop.step(kT0 + 5_s, fresh(kT0 + 5_s));
  EXPECT_FALSE(out.plan);
  EXPECT_FALSE(loop.receding_now());
}

TEST(GuidanceLoop, GlobalModeRetriesAPlanThatWasNotPublished) {
  GuidanceLoop loop(shipped(false), steady_seconds);
  auto out = loop.step(kT0, fresh(kT0));
  ASSERT_TRUE(out.plan);
  // Never reported as published: the next step plans again.
  out = loop.step(kT0 + 500_ms, fresh(kT0 + 500_ms));
  ASSERT_TRUE(out.plan);
  EXPECT_FALSE(out.plan->receding);
}

// An obstacle reported later that the rest of the plan runs into: receding from then on.
TEST(GuidanceLoop, GlobalModeGivesWayToRecedingWhenAnObstacleBlocksThePlan) {
  GuidanceLoop loop(shipped(false), steady_seconds);
  auto out = loop.step(kT0, fresh(kT0));
  ASSERT_TRUE(out.plan);
  loop.plan_started(out.plan->plan_id, kT0);
  // Beside the plan, nearer than the margin (1.0) but within the tolerance (0.2): kept.
  out = loop.step(kT0 + 1_s, fresh(kT0 + 1_s, {box("o", 12.0, 1.9)}));
  EXPECT_FALSE(out.plan);
  // On the straight plan, ahead of the vessel: given up.
  out = loop.step(kT0 + 2_s, fresh(kT0 + 2_s, {box("o", 12.0, 0.0)}));
  EXPECT_TRUE(has(out, "global_plan_abandoned"));
  ASSERT_TRUE(out.plan);
  EXPECT_TRUE(out.plan->receding);
  EXPECT_TRUE(loop.receding_now());
  // Behind the vessel (the part of the plan already flown) does not count.
  GuidanceLoop kept(shipped(false), steady_seconds);
  out = kept.step(kT0, fresh(kT0));
  ASSERT_TRUE(out.plan);
  kept.plan_started(out.plan->plan_id, kT0);
  const double t_end = out.plan->plan.points.back().t_s;
  const auto late = kT0 + static_cast<std::int64_t>(t_end * 0.9e9);
  out = kept.step(late, fresh(late, {box("o", 3.0, 0.0)}));
  EXPECT_FALSE(out.plan);
  EXPECT_FALSE(kept.receding_now());
}

}  // namespace
}  // namespace helmsman::guidance
