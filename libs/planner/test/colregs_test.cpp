#include "helmsman/planner/colregs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <string>

#include "formulation.hpp"
#include "helmsman/planner/milp_planner.hpp"
#include "helmsman/planner/params_yaml.hpp"
#include "helmsman/planner/path_checker.hpp"
#include "helmsman/planner/receding_planner.hpp"
#include "helmsman/planner/reference_problems.hpp"
#include "vessel_limits.hpp"

namespace helmsman::planner {
namespace {

using geometry::Vec2;

constexpr double kPi = std::numbers::pi;

Vec2 heading(double course_deg, double speed) {
  const double c = course_deg * kPi / 180.0;
  return {speed * std::cos(c), speed * std::sin(c)};
}

// Own ship at the origin heading north at 0.5 m/s.
const VesselMotion kOwn{{0.0, 0.0}, {0.5, 0.0}};

// A target on course_deg that meets the own ship (CPA 0) after t_s.
VesselMotion collision_course(double course_deg, double speed, double t_s) {
  const Vec2 v = heading(course_deg, speed);
  return {t_s * kOwn.velocity_mps - t_s * v, v};
}

// A target on course_deg at relative bearing bearing_deg (from own north-going bow).
VesselMotion at_bearing(double bearing_deg, double range_m, double course_deg, double speed) {
  return {heading(bearing_deg, range_m), heading(course_deg, speed)};
}

void expect_near(Vec2 a, Vec2 b) {
  EXPECT_NEAR(a.x, b.x, 1e-9);
  EXPECT_NEAR(a.y, b.y, 1e-9);
}

TEST(Colregs, HeadOnPassesPortToPort) {
  const ColregsParams params;
  const EncounterAssessment a =
      classify_encounter(kOwn, collision_course(180.0, 0.5, 20.0), params);
  EXPECT_EQ(a.encounter, Encounter::kHeadOn);
  EXPECT_EQ(a.manoeuvre, Manoeuvre::kPassPortToPort);
  EXPECT_NEAR(a.tcpa_s, 20.0, 1e-9);
  EXPECT_NEAR(a.dcpa_m, 0.0, 1e-9);
  // The target heads south: its starboard side is west, where the own ship must not be.
  const auto side = forbidden_direction(a.manoeuvre, {-0.5, 0.0});
  ASSERT_TRUE(side);
  expect_near(*side, {0.0, -1.0});
}

TEST(Colregs, HeadOnCourseToleranceIsTheBoundary) {
  const ColregsParams params;  // 10 deg
  EXPECT_EQ(classify_encounter(kOwn, collision_course(189.9, 0.5, 20.0), params).encounter,
            Encounter::kHeadOn);
  EXPECT_EQ(classify_encounter(kOwn, collision_course(170.1, 0.5, 20.0), params).encounter,
            Encounter::kHeadOn);
  // 10.1 deg off reciprocal, coming from a little to starboard: a crossing.
  EXPECT_EQ(classify_encounter(kOwn, collision_course(190.1, 0.5, 20.0), params).encounter,
            Encounter::kCrossingGiveWay);
  EXPECT_EQ(classify_encounter(kOwn, collision_course(169.9, 0.5, 20.0), params).encounter,
            Encounter::kCrossingStandOn);
  ColregsParams wide = params;
  wide.head_on_course_deg = 15.0;
  EXPECT_EQ(classify_encounter(kOwn, collision_course(190.1, 0.5, 20.0), wide).encounter,
            Encounter::kHeadOn);
}

TEST(Colregs, HeadOnNeedsTheTargetNearlyAhead) {
  ColregsParams params;
  params.cpa_distance_m = 100.0;  // the bearing decides, not the CPA
  EXPECT_EQ(classify_encounter(kOwn, at_bearing(9.9, 20.0, 180.0, 0.5), params).encounter,
            Encounter::kHeadOn);
  EXPECT_EQ(classify_encounter(kOwn, at_bearing(10.1, 20.0, 180.0, 0.5), params).encounter,
            Encounter::kCrossingGiveWay);
  EXPECT_EQ(classify_encounter(kOwn, at_bearing(-10.1, 20.0, 180.0, 0.5), params).encounter,
            Encounter::kCrossingStandOn);
}

TEST(Colregs, CrossingFromStarboardGivesWayAstern) {
  const ColregsParams params;
  // Heading west, so it comes from the east: own starboard side.
  const VesselMotion target = collision_course(270.0, 0.5, 20.0);
  const EncounterAssessment a = classify_encounter(kOwn, target, params);
  EXPECT_EQ(a.encounter, Encounter::kCrossingGiveWay);
  EXPECT_EQ(a.manoeuvre, Manoeuvre::kPassAstern);
  EXPECT_NEAR(a.relative_bearing_rad, kPi / 4.0, 1e-9);
  EXPECT_NEAR(a.aspect_rad, -kPi / 4.0, 1e-9);  // own ship on the target's port bow
  const auto side = forbidden_direction(a.manoeuvre, target.velocity_mps);
  ASSERT_TRUE(side);
  expect_near(*side, {0.0, -1.0});  // its bow
}

TEST(Colregs, CrossingFromPortStandsOn) {
  const EncounterAssessment a =
      classify_encounter(kOwn, collision_course(90.0, 0.5, 20.0), ColregsParams{});
  EXPECT_EQ(a.encounter, Encounter::kCrossingStandOn);
  EXPECT_EQ(a.manoeuvre, Manoeuvre::kUnrestricted);
  EXPECT_FALSE(forbidden_direction(a.manoeuvre, {0.0, 0.5}));
}

TEST(Colregs, OvertakingLeavesTheSideFreeUnlessConfigured) {
  ColregsParams params;
  const VesselMotion slow{{10.0, 0.2}, {0.2, 0.0}};
  const EncounterAssessment a = classify_encounter(kOwn, slow, params);
  EXPECT_EQ(a.encounter, Encounter::kOvertaking);
  EXPECT_EQ(a.manoeuvre, Manoeuvre::kUnrestricted);
  params.overtaking_side = TargetSide::kPort;
  const EncounterAssessment port = classify_encounter(kOwn, slow, params);
  EXPECT_EQ(port.manoeuvre, Manoeuvre::kPassTargetPort);
  expect_near(*forbidden_direction(port.manoeuvre, slow.velocity_mps), {0.0, 1.0});
  params.overtaking_side = TargetSide::kStarboard;
  const EncounterAssessment stbd = classify_encounter(kOwn, slow, params);
  EXPECT_EQ(stbd.manoeuvre, Manoeuvre::kPassTargetStarboard);
  expect_near(*forbidden_direction(stbd.manoeuvre, slow.velocity_mps), {0.0, -1.0});
}

// The own ship 20 m from a north-going target at `aspect_deg` from its bow, heading
// straight at it (the target is dead ahead of the own ship).
EncounterAssessment coming_up_from(double aspect_deg) {
  ColregsParams params;
  params.cpa_distance_m = 100.0;
  const VesselMotion target{{0.0, 0.0}, {0.1, 0.0}};
  const Vec2 own_position = heading(aspect_deg, 20.0);
  const VesselMotion own{own_position, heading(aspect_deg + 180.0, 0.5)};
  return classify_encounter(own, target, params);
}

TEST(Colregs, OvertakingStartsAt22Point5DegreesAbaftTheBeam) {
  EXPECT_EQ(coming_up_from(112.6).encounter, Encounter::kOvertaking);
  EXPECT_EQ(coming_up_from(-112.6).encounter, Encounter::kOvertaking);
  EXPECT_EQ(coming_up_from(180.0).encounter, Encounter::kOvertaking);
  // Forward of that sector it is a crossing; dead ahead of the own ship counts as starboard.
  EXPECT_EQ(coming_up_from(112.4).encounter, Encounter::kCrossingGiveWay);
  EXPECT_NEAR(coming_up_from(112.4).aspect_rad, 112.4 * kPi / 180.0, 1e-9);
}

TEST(Colregs, BeingOvertakenStandsOn) {
  const VesselMotion fast{{-10.0, 0.3}, {1.0, 0.0}};
  const EncounterAssessment a = classify_encounter(kOwn, fast, ColregsParams{});
  EXPECT_EQ(a.encounter, Encounter::kOvertaken);
  EXPECT_EQ(a.manoeuvre, Manoeuvre::kUnrestricted);
}

TEST(Colregs, NoRiskOfCollisionIsNoEncounter) {
  const ColregsParams params;  // CPA 4 m within 60 s
  // Reciprocal courses 6 m apart: passes clear.
  const EncounterAssessment wide =
      classify_encounter(kOwn, at_bearing(15.0, 23.2, 180.0, 0.5), params);
  EXPECT_EQ(wide.encounter, Encounter::kNone);
  EXPECT_GT(wide.dcpa_m, 4.0);
  EXPECT_GT(wide.tcpa_s, 0.0);
  // Just inside the CPA distance it is one.
  EXPECT_EQ(classify_encounter(kOwn, {{20.0, 3.9}, {-0.5, 0.0}}, params).encounter,
            Encounter::kCrossingGiveWay);
  // Already past: opening.
  const EncounterAssessment past = classify_encounter(kOwn, {{-5.0, 0.5}, {-0.5, 0.0}}, params);
  EXPECT_EQ(past.encounter, Encounter::kNone);
  EXPECT_LT(past.tcpa_s, 0.0);
  // Meeting beyond the horizon.
  const EncounterAssessment far =
      classify_encounter(kOwn, collision_course(180.0, 0.5, 61.0), params);
  EXPECT_EQ(far.encounter, Encounter::kNone);
  EXPECT_NEAR(far.tcpa_s, 61.0, 1e-9);
  // A target not under way is an obstacle, not a vessel to apply the rules to.
  EXPECT_EQ(classify_encounter(kOwn, {{10.0, 0.0}, {0.01, 0.0}}, params).encounter,
            Encounter::kNone);
  // The same speeds: nothing closes.
  EXPECT_EQ(classify_encounter(kOwn, {{10.0, 0.0}, {0.5, 0.0}}, params).encounter,
            Encounter::kNone);
  // NaN in: no encounter, no restriction.
  const EncounterAssessment nan =
      classify_encounter(kOwn, {{std::nan(""), 0.0}, {-0.5, 0.0}}, params);
  EXPECT_EQ(nan.encounter, Encounter::kNone);
  EXPECT_FALSE(forbidden_direction(Manoeuvre::kPassAstern, {std::nan(""), 0.0}));
}

TEST(Colregs, Rule16GiveWayAltersToStarboardAtOnceByTheConfiguredChange) {
  ColregsParams params;
  const double thirty = 30.0 * kPi / 180.0;
  for (Encounter e : {Encounter::kHeadOn, Encounter::kCrossingGiveWay}) {
    // Early: from the first assessment, however far off the closest approach still is.
    EXPECT_NEAR(starboard_alteration_rad(e, 59.0, kPi, params), thirty, 1e-12) << to_string(e);
    EXPECT_NEAR(starboard_alteration_rad(e, 3.0, -kPi / 2.0, params), thirty, 1e-12)
        << to_string(e);
  }
  params.give_way_course_change_deg = 45.0;
  EXPECT_NEAR(starboard_alteration_rad(Encounter::kHeadOn, 30.0, kPi, params), kPi / 4.0, 1e-12);
  params.give_way_course_change_deg = 0.0;
  EXPECT_EQ(starboard_alteration_rad(Encounter::kCrossingGiveWay, 30.0, -kPi / 2.0, params), 0.0);
  // Overtaking gives way too, but on a side Rule 13 leaves free: no turn demanded.
  EXPECT_EQ(starboard_alteration_rad(Encounter::kOvertaking, 30.0, 0.0, ColregsParams{}), 0.0);
  EXPECT_EQ(starboard_alteration_rad(Encounter::kNone, 30.0, 0.0, ColregsParams{}), 0.0);
}

TEST(Colregs, Rule17StandOnKeepsCourseUntilTheClosestApproachIsNear) {
  ColregsParams params;
  params.stand_on_action_tcpa_s = 20.0;
  params.stand_on_course_change_deg = 40.0;
  const Encounter stand_on = Encounter::kCrossingStandOn;
  const double forty = 40.0 * kPi / 180.0;
  const double square = kPi / 2.0;  // crossing at right angles from port
  EXPECT_EQ(starboard_alteration_rad(stand_on, 20.5, square, params), 0.0);
  EXPECT_NEAR(starboard_alteration_rad(stand_on, 20.0, square, params), forty, 1e-12);
  EXPECT_NEAR(starboard_alteration_rad(stand_on, 2.0, square, params), forty, 1e-12);
  EXPECT_EQ(starboard_alteration_rad(stand_on, std::nan(""), square, params), 0.0);
  // A target on course 45 deg (Imazu 4, from the port quarter): 40 deg would run beside
  // it, so beyond its course by 40; from 80 deg on, 40 keeps the courses that far apart.
  EXPECT_NEAR(starboard_alteration_rad(stand_on, 10.0, kPi / 4.0, params), kPi / 4.0 + forty,
              1e-12);
  EXPECT_NEAR(starboard_alteration_rad(stand_on, 10.0, 2.0 * forty, params), forty, 1e-12);
  EXPECT_NEAR(starboard_alteration_rad(stand_on, 10.0, square + 2.0 * kPi, params), forty, 1e-12);
  // Overtaken: the overtaker may pass either side, a turn could meet it.
  EXPECT_EQ(starboard_alteration_rad(Encounter::kOvertaken, 5.0, 0.0, params), 0.0);
  // The classification feeds it: a target from port meeting in 40 s is a stand-on case
  // that does not act yet.
  const EncounterAssessment a = classify_encounter(kOwn, collision_course(90.0, 0.5, 40.0), {});
  ASSERT_EQ(a.encounter, stand_on);
  EXPECT_EQ(starboard_alteration_rad(a.encounter, a.tcpa_s, kPi / 2.0, params), 0.0);
}

// Own ship east along x = 0 from the origin (as the scenarios), 20 s horizon.
PlanningProblem eastward(Obstacle target) {
  PlanningProblem p = route_problem({0.0, 0.0}, {0.0, 30.0}, {0.5, 0.6, 0.3}, 0.5, 40, 1.0);
  p.start_velocity_mps = Vec2{0.0, 0.5};
  p.obstacles = {std::move(target)};
  return p;
}

PlannerParams generous() {
  PlannerParams params;
  params.time_limit_s = 3.0;     // a plan within the rules is compliant, optimal or not
  params.terminal_weight = 5.0;  // as in receding mode: waiting in front is no way out
  return params;
}

// Restricts the problem's only obstacle as its encounter with the own ship demands (own
// course: the reference's, as the receding planner judges it).
Encounter restrict_by_rules(PlanningProblem& p) {
  Obstacle& o = p.obstacles[0];
  Vec2 centre;
  for (const Vec2& v : o.shape.vertices) centre = centre + 0.25 * v;
  const VesselMotion own{p.start_m, (1.0 / p.dt_s) * (p.reference_at(1) - p.reference_at(0))};
  const ColregsParams rules;
  const EncounterAssessment a = classify_encounter(own, {centre, o.velocity_mps}, rules);
  o.forbidden_direction = forbidden_direction(a.manoeuvre, o.velocity_mps);
  o.forbidden_berth_m = rules.cpa_distance_m;
  return a.encounter;
}

// Where the own ship is in the target's frame (bow, starboard) at every plan point.
struct TargetFrame {
  double along, lateral;
};
std::vector<TargetFrame> in_target_frame(const Plan& plan, const Obstacle& o) {
  const double speed = norm(o.velocity_mps);
  const Vec2 bow = (1.0 / speed) * o.velocity_mps;
  const Vec2 starboard{-bow.y, bow.x};
  Vec2 centre;
  for (const Vec2& v : o.shape.vertices) centre = centre + 0.25 * v;
  std::vector<TargetFrame> out;
  for (const PlanPoint& q : plan.points) {
    const Vec2 rel = q.position_m - (centre + q.t_s * o.velocity_mps);
    out.push_back({dot(rel, bow), dot(rel, starboard)});
  }
  return out;
}

// The target's side the plan passes it on: lateral where the own ship crosses its beam
// (> 0: the target's starboard side); NaN if it does not within the horizon.
double lateral_at_beam(const Plan& plan, const Obstacle& o) {
  const auto f = in_target_frame(plan, o);
  for (std::size_t k = 1; k < f.size(); ++k) {
    if (f[k - 1].along > 0.0 && f[k].along <= 0.0) return f[k].lateral;
  }
  return std::nan("");
}

// Where along the target's course the plan crosses its track line (> 0: ahead of it);
// NaN if it does not within the horizon.
double along_at_track(const Plan& plan, const Obstacle& o) {
  const auto f = in_target_frame(plan, o);
  for (std::size_t k = 1; k < f.size(); ++k) {
    if ((f[k - 1].lateral < 0.0) != (f[k].lateral < 0.0)) return f[k].along;
  }
  return std::nan("");
}

// A tug on a reciprocal course 0.4 m to the own ship's starboard (south): the short way
// round is north, starboard to starboard.
Obstacle tug_head_on() {
  return Obstacle::rectangle(7, {-0.4, 9.0}, -kPi / 2.0, 1.0, 0.4, {0.0, -0.25});
}

TEST(ColregsPlanning, HeadOnPassesPortToPortAgainstTheCheaperSide) {
  PlanningProblem p = eastward(tug_head_on());
  const Plan free = MilpPlanner(generous()).plan(p);
  ASSERT_TRUE(is_usable(free.status) && free.verified) << free.reason;
  // Without the rules: the target's starboard side (north), the cheaper way.
  EXPECT_GT(lateral_at_beam(free, p.obstacles[0]), 1.2);

  ASSERT_EQ(restrict_by_rules(p), Encounter::kHeadOn);
  const Plan ruled = MilpPlanner(generous()).plan(p);
  ASSERT_TRUE(is_usable(ruled.status) && ruled.verified) << ruled.reason;
  EXPECT_LT(lateral_at_beam(ruled, p.obstacles[0]), -1.2);  // its port side: own to starboard
  EXPECT_GT(ruled.objective, free.objective);
  // The lazy rounds saw the restriction too: no step of the plan uses the forbidden side
  // nearer than the berth while beside the target.
  for (const TargetFrame& f : in_target_frame(ruled, p.obstacles[0])) {
    if (std::abs(f.along) < 1.5) {
      EXPECT_LT(f.lateral, 0.0);
    }
  }
}

// An offshore vessel from the south (own starboard) heading north; the own ship gets to
// its track first, so crossing ahead is the cheaper way.
Obstacle osv_from_starboard() {
  return Obstacle::rectangle(8, {-5.0, 6.0}, 0.0, 1.0, 0.4, {0.35, 0.0});
}

TEST(ColregsPlanning, GiveWayCrossingPassesAstern) {
  PlanningProblem p = eastward(osv_from_starboard());
  const Plan free = MilpPlanner(generous()).plan(p);
  ASSERT_TRUE(is_usable(free.status) && free.verified) << free.reason;
  EXPECT_GT(along_at_track(free, p.obstacles[0]), 0.0);  // ahead of its bow

  ASSERT_EQ(restrict_by_rules(p), Encounter::kCrossingGiveWay);
  const Plan ruled = MilpPlanner(generous()).plan(p);
  ASSERT_TRUE(is_usable(ruled.status) && ruled.verified) << ruled.reason;
  EXPECT_LT(along_at_track(ruled, p.obstacles[0]), 0.0);  // astern
}

// The lazy rounds add the units a round's solution violates: a path on the wrong side
// must count as violating them, or a round could slip past between its active units.
TEST(ColregsPlanning, TheWrongSideViolatesTheRestrictedUnits) {
  PlanningProblem p = eastward(tug_head_on());
  const Plan free = MilpPlanner(generous()).plan(p);
  ASSERT_TRUE(is_usable(free.status) && free.verified) << free.reason;
  std::vector<Vec2> path;
  for (const PlanPoint& q : free.points) path.push_back(q.position_m);
  const detail::ModelOptions options = detail::options_for(generous());
  auto count = [&](const PlanningProblem& problem) {
    const auto violated = detail::violated_units(problem, options, path);
    return std::count(violated[0].begin(), violated[0].end(), 1);
  };
  EXPECT_EQ(count(p), 0);
  restrict_by_rules(p);
  EXPECT_GT(count(p), 0);
}

TEST(ColregsPlanning, TheWrongSideStaysOpenBeyondTheBerth) {
  PlanningProblem p = eastward(tug_head_on());
  restrict_by_rules(p);
  // A berth of 0.1 m barely costs: the cheaper north side again, 0.1 m wider.
  p.obstacles[0].forbidden_berth_m = 0.1;
  const Plan plan = MilpPlanner(generous()).plan(p);
  ASSERT_TRUE(is_usable(plan.status) && plan.verified) << plan.reason;
  EXPECT_GT(lateral_at_beam(plan, p.obstacles[0]), 1.3);
}

TEST(ColregsPlanning, BadRestrictionValuesNeverLoosenSafety) {
  PlanningProblem p = eastward(tug_head_on());
  const Plan free = MilpPlanner(generous()).plan(p);
  ASSERT_TRUE(is_usable(free.status) && free.verified) << free.reason;
  p.obstacles[0].forbidden_direction = Vec2{std::nan(""), 0.0};  // restricts nothing
  const Plan nan_side = MilpPlanner(generous()).plan(p);
  ASSERT_TRUE(is_usable(nan_side.status) && nan_side.verified) << nan_side.reason;
  EXPECT_NEAR(nan_side.objective, free.objective, 1e-6 * free.objective);
  restrict_by_rules(p);
  p.obstacles[0].forbidden_berth_m = -5.0;  // counts as no berth, not as less margin
  const Plan negative = MilpPlanner(generous()).plan(p);
  ASSERT_TRUE(is_usable(negative.status) && negative.verified) << negative.reason;
  EXPECT_NEAR(negative.objective, free.objective, 1e-6 * free.objective);
  p.obstacles[0].forbidden_berth_m = std::nan("");  // drops the wrong side
  const Plan dropped = MilpPlanner(generous()).plan(p);
  ASSERT_TRUE(is_usable(dropped.status) && dropped.verified) << dropped.reason;
  EXPECT_LT(lateral_at_beam(dropped, p.obstacles[0]), -1.2);
}

RecedingParams colregs_receding(bool on) {
  RecedingParams rp;
  rp.solver_time_limit_s = 0.5;  // CBC's own clock: room for slow (sanitizer) builds
  rp.colregs = on;
  return rp;
}

// Follows receding plans for 17 s against the head-on tug (abeam at about 12 s); the
// own ship's lateral offset in the tug's frame while abeam (> 0: its starboard side).
double receding_head_on_pass(bool colregs, std::map<int, Encounter>* seen) {
  RecedingHorizonPlanner planner(generous(), colregs_receding(colregs), test::one_metre_margin());
  const Obstacle tug = tug_head_on();
  ReplanInput in;
  in.position_m = {0.0, 0.0};
  in.velocity_mps = Vec2{0.0, 0.5};
  in.goal_m = {0.0, 30.0};
  double beside = std::nan("");
  for (int i = 0; i < 34; ++i) {
    in.now_s = 0.5 * i;
    Obstacle now = tug;
    now.shape = translated(tug.shape, in.now_s * tug.velocity_mps);
    in.obstacles = {now};
    const Plan plan = planner.replan(in);
    EXPECT_TRUE(is_usable(plan.status) && plan.verified) << i << ": " << plan.reason;
    EXPECT_FALSE(plan.colregs_relaxed) << plan.reason;
    if (i == 0 && seen) *seen = planner.encounters();
    in.position_m = plan.points[1].position_m;
    in.velocity_mps = plan.points[0].velocity_mps;
    const Vec2 rel = in.position_m - (Vec2{-0.4, 9.0} + (in.now_s + 0.5) * tug.velocity_mps);
    if (std::abs(rel.y) < 1.0) beside = rel.x;  // the tug heads west: starboard is north
  }
  return beside;
}

TEST(ColregsPlanning, RecedingHeadOnPortToPortOnlyWhenOn) {
  std::map<int, Encounter> seen;
  EXPECT_GT(receding_head_on_pass(false, &seen), 0.0);
  EXPECT_TRUE(seen.empty());
  EXPECT_LT(receding_head_on_pass(true, &seen), 0.0);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen.at(7), Encounter::kHeadOn);
}

TEST(ColregsPlanning, NoCompliantPlanRelaxesInsteadOfHolding) {
  RecedingParams rp = colregs_receding(true);
  RecedingHorizonPlanner planner(generous(), rp, test::one_metre_margin());
  ReplanInput in;
  in.position_m = {0.0, 0.0};
  in.velocity_mps = Vec2{0.0, 0.5};
  in.goal_m = {0.0, 30.0};
  in.obstacles = {tug_head_on()};
  ASSERT_TRUE(is_usable(planner.replan(in).status));
  ASSERT_EQ(planner.encounters().at(7), Encounter::kHeadOn);
  // Then the tug is reported 1.6 m to the south, just ahead of the own ship's beam: the own
  // ship is on its starboard side with no room to leave it by the berth in time.
  in.now_s = 0.5;
  in.obstacles = {Obstacle::rectangle(7, {-1.6, 0.5}, -kPi / 2.0, 1.0, 0.4, {0.0, -0.25})};
  const Plan plan = planner.replan(in);
  EXPECT_TRUE(plan.colregs_relaxed);
  EXPECT_NE(plan.reason.find("COLREGs relaxed"), std::string::npos) << plan.reason;
  ASSERT_TRUE(is_usable(plan.status)) << plan.reason;
  EXPECT_TRUE(plan.verified);
  EXPECT_EQ(planner.encounters().at(7), Encounter::kHeadOn);  // still the same encounter
  // Given up for the rest of the encounter: no later replan cuts back across its bow.
  in.now_s = 1.0;
  in.position_m = plan.points[1].position_m;
  in.obstacles = {Obstacle::rectangle(7, {-1.6, 0.375}, -kPi / 2.0, 1.0, 0.4, {0.0, -0.25})};
  const Plan later = planner.replan(in);
  ASSERT_TRUE(is_usable(later.status)) << later.reason;
  EXPECT_TRUE(later.colregs_relaxed);
  EXPECT_NE(later.reason.find("given up earlier"), std::string::npos) << later.reason;
}

// Receding plans followed for duration_s against one target moving straight at
// target_velocity that meets the own ship (east at 0.5 m/s from the origin, goal 40 m
// east) 20 m east after 40 s, beyond the 15 s horizon at first. Per replan: the own ship's
// course over the step taken [deg, 90 = east] and the planner's altered course (NaN: none).
struct RuleTrace {
  std::vector<double> t_s, course_deg, altered_deg;
};
RuleTrace follow_against(bool colregs, Vec2 target_velocity, double duration_s) {
  RecedingHorizonPlanner planner(generous(), colregs_receding(colregs), test::one_metre_margin());
  const Vec2 start = Vec2{0.0, 20.0} - 40.0 * target_velocity;
  const Obstacle target = Obstacle::rectangle(
      9, start, std::atan2(target_velocity.y, target_velocity.x), 1.0, 0.4, target_velocity);
  ReplanInput in;
  in.position_m = {0.0, 0.0};
  in.velocity_mps = Vec2{0.0, 0.5};
  in.goal_m = {0.0, 40.0};
  RuleTrace trace;
  for (int i = 0; 0.5 * i < duration_s; ++i) {
    in.now_s = 0.5 * i;
    Obstacle now = target;
    now.shape = translated(target.shape, in.now_s * target.velocity_mps);
    in.obstacles = {now};
    const Plan plan = planner.replan(in);
    EXPECT_TRUE(is_usable(plan.status) && plan.verified) << in.now_s << ": " << plan.reason;
    EXPECT_FALSE(plan.colregs_relaxed) << plan.reason;
    const Vec2 step = plan.points[1].position_m - in.position_m;
    in.position_m = plan.points[1].position_m;
    in.velocity_mps = plan.points[1].velocity_mps;
    const auto altered = planner.altered_course_rad();
    trace.t_s.push_back(in.now_s);
    trace.course_deg.push_back(std::atan2(step.y, step.x) * 180.0 / kPi);
    trace.altered_deg.push_back(altered ? *altered * 180.0 / kPi : std::nan(""));
  }
  return trace;
}

TEST(ColregsPlanning, Rule16GiveWayAltersEarlyAndSubstantially) {
  // From the south (own starboard) heading north: a give-way crossing 40 s ahead.
  const Vec2 northward{0.4, 0.0};
  const RuleTrace off = follow_against(false, northward, 8.0);
  const RuleTrace on = follow_against(true, northward, 8.0);
  // Without the rules the conflict is beyond the horizon: straight on.
  for (double c : off.course_deg) EXPECT_NEAR(c, 90.0, 3.0);
  // With them: the reference held 30 deg to starboard (south of east) from the first
  // replan, and the own ship on it within a few seconds, 25 s before the MILP would see
  // the conflict.
  for (double a : on.altered_deg) EXPECT_NEAR(a, 120.0, 1e-6);
  for (std::size_t k = 0; k < on.t_s.size(); ++k) {
    if (on.t_s[k] >= 4.0) {
      EXPECT_GT(on.course_deg[k], 115.0) << on.t_s[k];
    }
  }
}

TEST(ColregsPlanning, Rule17StandOnKeepsCourseThenAltersToStarboard) {
  // From the north (own port side) heading south: the own ship stands on.
  const Vec2 southward{-0.4, 0.0};
  const RuleTrace on = follow_against(true, southward, 26.0);
  for (std::size_t k = 0; k < on.t_s.size(); ++k) {
    const double t = on.t_s[k];
    if (t < 19.0) {  // the closest approach more than 20 s ahead: course and speed kept
      EXPECT_NEAR(on.course_deg[k], 90.0, 3.0) << t;
      EXPECT_TRUE(std::isnan(on.altered_deg[k])) << t;
    }
    if (t >= 21.0) {
      EXPECT_NEAR(on.altered_deg[k], 120.0, 1e-6) << t;  // then it acts
    }
    if (t >= 24.0) {
      EXPECT_GT(on.course_deg[k], 115.0) << t;  // to starboard, not to port
    }
  }
}

// One replan of a COLREGs planner with the own ship at own heading east at 0.5 m/s, the
// goal 40 m away on goal_course_deg, and one tug moving at velocity with its centre at at.
Plan replan_against(RecedingHorizonPlanner& planner, double now_s, Vec2 own, double goal_course_deg,
                    Vec2 at, Vec2 velocity) {
  ReplanInput in;
  in.now_s = now_s;
  in.position_m = own;
  in.velocity_mps = Vec2{0.0, 0.5};
  in.goal_m = own + heading(goal_course_deg, 40.0);
  in.obstacles = {
      Obstacle::rectangle(9, at, std::atan2(velocity.y, velocity.x), 1.0, 0.4, velocity)};
  return planner.replan(in);
}

double degrees(std::optional<double> rad) {
  return rad ? std::remainder(*rad, 2.0 * kPi) * 180.0 / kPi : std::nan("");
}

TEST(ColregsPlanning, Rule17AlterationIsACourseNotAnAngleOnTheTurningRoute) {
  // A tug on the own ship's port beam, 1.6 m off, on course 100 deg, converging slowly
  // (Imazu 17's second target): stand on, and with the closest approach 18 s ahead act,
  // to the tug's course plus 30 deg so as to pass ahead of it rather than run beside it.
  RecedingHorizonPlanner planner(generous(), colregs_receding(true), test::one_metre_margin());
  const Vec2 tug = heading(100.0, 0.5);
  replan_against(planner, 0.0, {0.0, 0.0}, 90.0, {1.6, 0.0}, tug);
  ASSERT_EQ(planner.encounters().at(9), Encounter::kCrossingStandOn);
  EXPECT_NEAR(degrees(planner.altered_course_rad()), 130.0, 1e-6);
  // Half a second on, the route to the goal has turned 20 deg to port (the vessel is off
  // it to starboard). The demand, relative to that route, is now 60 deg: still the course
  // 130 deg, not 60 deg on top of the route's course when the alteration began (150 deg:
  // each replan off the route would turn the own ship further away).
  replan_against(planner, 0.5, {0.0, 0.25}, 70.0, Vec2{1.6, 0.0} + 0.5 * tug, tug);
  ASSERT_EQ(planner.encounters().at(9), Encounter::kCrossingStandOn);
  EXPECT_NEAR(degrees(planner.altered_course_rad()), 130.0, 1e-6);
}

TEST(ColregsPlanning, AnEncounterKeepsItsRoleUntilPassedAndClear) {
  RecedingHorizonPlanner planner(generous(), colregs_receding(true), test::one_metre_margin());
  const Vec2 north{0.4, 0.0};
  // From the south, meeting the own ship 5 m east after 10 s: give way.
  replan_against(planner, 0.0, {0.0, 0.0}, 90.0, {-4.0, 5.0}, north);
  ASSERT_EQ(planner.encounters().at(9), Encounter::kCrossingGiveWay);
  // 12 s on, the tug has crossed ahead and the closest approach has passed, but it is
  // 2.5 m away: the encounter is not over (classified afresh it would be none now, and
  // something else at the next replan that finds a risk again).
  replan_against(planner, 12.0, {-1.5, 4.0}, 88.0, {0.8, 5.0}, north);
  ASSERT_EQ(planner.encounters().count(9), 1u);
  EXPECT_EQ(planner.encounters().at(9), Encounter::kCrossingGiveWay);
  EXPECT_FALSE(planner.altered_course_rad());  // a passed encounter demands no alteration
  // Passed and 5.8 m away: over.
  replan_against(planner, 20.0, {-1.0, 8.0}, 88.0, {4.0, 5.0}, north);
  EXPECT_TRUE(planner.encounters().empty());
}

TEST(ColregsPlanning, AnEncounterAltersCourseOnce) {
  RecedingHorizonPlanner planner(generous(), colregs_receding(true), test::one_metre_margin());
  const Vec2 south{-0.4, 0.0};
  const auto meeting_after = [&](Vec2 own, double t_s) {
    return own + t_s * Vec2{0.0, 0.5} - t_s * south;
  };
  // From the north (own port side), the closest approach 15 s ahead: the stand-on vessel
  // acts, 30 deg to starboard.
  replan_against(planner, 0.0, {0.0, 0.0}, 90.0, meeting_after({0.0, 0.0}, 15.0), south);
  EXPECT_NEAR(degrees(planner.altered_course_rad()), 120.0, 1e-6);
  // Past the closest approach foreseen then, the same encounter (the tug reported further
  // off: 25 s, then 15 s to go again, as when the own ship's alteration keeps opening it)
  // gets no second alteration from wherever the first has taken the own ship.
  const Vec2 own{-3.0, 9.0};
  replan_against(planner, 16.0, own, 90.0, meeting_after(own, 25.0), south);
  replan_against(planner, 16.5, own, 90.0, meeting_after(own, 15.0), south);
  ASSERT_EQ(planner.encounters().at(9), Encounter::kCrossingStandOn);
  EXPECT_FALSE(planner.altered_course_rad());
}

TEST(ColregsPlanning, ConfigReadsTheKeysAndRefusesBadValues) {
  auto r = config::Reader::from_string(R"(
receding: {colregs: true, colregs_cpa_m: 6.0, colregs_horizon_s: 30.0,
           colregs_head_on_course_deg: 6.0, colregs_head_on_bearing_deg: 8.0,
           colregs_min_speed_mps: 0.1, colregs_overtaking_side: port,
           colregs_give_way_course_change_deg: 40.0, colregs_stand_on_action_tcpa_s: 25.0,
           colregs_stand_on_course_change_deg: 50.0}
)",
                                       "t.yaml");
  const PlannerConfig c = read_planner_config(r);
  EXPECT_TRUE(c.receding.colregs);
  EXPECT_EQ(c.receding.colregs_rules.cpa_distance_m, 6.0);
  EXPECT_EQ(c.receding.colregs_rules.horizon_s, 30.0);
  EXPECT_EQ(c.receding.colregs_rules.head_on_course_deg, 6.0);
  EXPECT_EQ(c.receding.colregs_rules.head_on_bearing_deg, 8.0);
  EXPECT_EQ(c.receding.colregs_rules.min_speed_mps, 0.1);
  EXPECT_EQ(c.receding.colregs_rules.overtaking_side, TargetSide::kPort);
  EXPECT_EQ(c.receding.colregs_rules.give_way_course_change_deg, 40.0);
  EXPECT_EQ(c.receding.colregs_rules.stand_on_action_tcpa_s, 25.0);
  EXPECT_EQ(c.receding.colregs_rules.stand_on_course_change_deg, 50.0);
  auto off = config::Reader::from_string("receding: {horizon_steps: 30}\n", "t.yaml");
  EXPECT_FALSE(read_planner_config(off).receding.colregs);
  for (const char* bad :
       {"receding: {colregs: maybe}\n", "receding: {colregs: 1.5}\n",
        "receding: {colregs_overtaking_side: left}\n", "receding: {colregs_cpa_m: -1.0}\n",
        "receding: {colregs_head_on_course_deg: .nan}\n",
        "receding: {colregs_head_on_bearing_deg: 90.0}\n",
        "receding: {colregs_give_way_course_change_deg: 91.0}\n",
        "receding: {colregs_stand_on_action_tcpa_s: -1.0}\n",
        "receding: {colregs_stand_on_course_change_deg: .nan}\n"}) {
    auto reader = config::Reader::from_string(bad, "t.yaml");
    EXPECT_THROW(read_planner_config(reader), config::ConfigError) << bad;
  }
}

}  // namespace
}  // namespace helmsman::planner
