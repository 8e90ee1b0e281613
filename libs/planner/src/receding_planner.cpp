#include "helmsman/planner/receding_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "geometric_seed.hpp"
#include "helmsman/planner/path_checker.hpp"

namespace helmsman::planner {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

PlannerParams for_receding(PlannerParams p, const RecedingParams& receding) {
  p.time_limit_s = receding.solver_time_limit_s;
  p.terminal_weight = receding.terminal_weight;
  // The warm start is already near a local optimum; CBC keeps the short limit to itself
  // (no switch or face descent).
  p.switch_descent = false;
  p.multi_seed_descent = false;
  return p;
}

// Position of a timed path at time t (held before the first and after the last sample).
geometry::Vec2 position_at(const std::vector<PlanPoint>& points, double t) {
  if (t <= points.front().t_s) return points.front().position_m;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const PlanPoint& a = points[k];
    const PlanPoint& b = points[k + 1];
    if (t <= b.t_s) {
      const double s = (t - a.t_s) / (b.t_s - a.t_s);
      return a.position_m + s * (b.position_m - a.position_m);
    }
  }
  return points.back().position_m;
}

geometry::Vec2 centroid(const geometry::ConvexPolygon& shape) {
  geometry::Vec2 sum;
  for (const geometry::Vec2& v : shape.vertices) sum = sum + v;
  return (1.0 / static_cast<double>(std::max<std::size_t>(1, shape.vertices.size()))) * sum;
}

// A plan made while an encounter given up earlier is still on says so.
Plan still_given_up(Plan plan, bool given_up) {
  if (!given_up) return plan;
  plan.colregs_relaxed = true;
  plan.reason = "COLREGs relaxed: an encounter given up earlier is still unrestricted" +
                (plan.reason.empty() ? "" : "; " + plan.reason);
  return plan;
}

}  // namespace

void RecedingHorizonPlanner::forgive_start_deficits(PlanningProblem& p) const {
  constexpr double kOutside = 0.01;  // the start ends this far outside the eased margin [m]
  for (Obstacle& o : p.obstacles) {
    if (distance(p.start_m, o.shape) < receding_.min_recovery_clearance_m) continue;
    // The MILP inflates by offsetting the faces (sharp corners): measure the clearance the
    // same way, which near a corner is less than the Euclidean distance.
    double clearance = -kInfinity;
    for (const geometry::HalfPlane& f : outward_faces(o.shape, 0.0)) {
      clearance = std::max(clearance, dot(f.normal, p.start_m) - f.offset);
    }
    const double lacking = o.margin_at(p.safety_margin_m, 0.0) + kOutside - clearance;
    if (lacking <= kOutside) continue;
    o.margin_deficit_m = std::min(p.safety_margin_m, o.margin_deficit_m + lacking);
    // Paid off exactly at a sample time: the demanded clearance then bends only at
    // samples, where the MILP's per-sample faces bound it exactly (a bend inside a
    // segment would demand more there than the ends promise).
    // No faster than the vessel can open the distance from rest in the first step.
    double rate = std::max(receding_.margin_recovery_mps, 1e-6);
    if (p.max_accel_mps2) rate = std::min(rate, *p.max_accel_mps2 * p.dt_s);
    const double steps = std::ceil(o.margin_deficit_m / (rate * p.dt_s));
    o.margin_recovery_mps = o.margin_deficit_m / (steps * p.dt_s);
  }
}

RecedingHorizonPlanner::RecedingHorizonPlanner(PlannerParams milp, RecedingParams receding,
                                               VesselLimits limits, SecondsClock clock)
    : planner_(for_receding(milp, receding), clock),
      receding_(receding),
      limits_(limits),
      clock_(std::move(clock)) {}

PlanningProblem RecedingHorizonPlanner::problem_for(const ReplanInput& input) const {
  PlanningProblem p;
  p.start_m = input.position_m;
  p.start_velocity_mps = input.velocity_mps;
  p.goal_m = input.goal_m;
  p.nominal_speed_mps = limits_.nominal_speed_mps;
  p.dt_s = receding_.dt_s;
  p.steps = receding_.horizon_steps;
  p.max_speed_mps = limits_.max_speed_mps;
  p.max_accel_mps2 = limits_.max_accel_mps2;
  p.safety_margin_m = limits_.safety_margin_m;
  // Used only once a caller sets start_heading_rad (global plans setting off).
  p.start_cone_rad = limits_.start_cone_rad;
  p.start_turn_rate_radps = limits_.start_turn_rate_radps;
  p.obstacles = input.obstacles;
  p.reference_lead_m = lead_m_;
  if (receding_.route_extra_margin_m >= 0.0) {
    p.waypoints_m = detail::route_corners(p, receding_.route_extra_margin_m);
  }
  forgive_start_deficits(p);
  return p;
}

std::optional<std::vector<geometry::Vec2>> RecedingHorizonPlanner::shifted_previous(
    double now_s, int steps) const {
  if (!previous_ || previous_->points.empty()) return std::nullopt;
  std::vector<geometry::Vec2> out;
  for (int k = 0; k <= steps; ++k) {
    const double t = now_s - previous_->planned_at_s + receding_.dt_s * k;
    out.push_back(position_at(previous_->points, t));
  }
  return out;
}

void RecedingHorizonPlanner::advance_lead(const ReplanInput& input, const PlanningProblem& p) {
  const double dt =
      lead_at_s_ ? std::clamp(input.now_s - *lead_at_s_, 0.0, 2.0 * receding_.replan_period_s)
                 : 0.0;
  lead_at_s_ = input.now_s;
  const geometry::Vec2 towards =
      (p.waypoints_m.empty() ? p.goal_m : p.waypoints_m.front()) - p.start_m;
  const double length = norm(towards);
  double along = 0.0;
  if (input.velocity_mps && length > 1e-6) along = dot(*input.velocity_mps, towards) / length;
  lead_m_ =
      std::clamp(lead_m_ + (p.nominal_speed_mps - along) * dt, 0.0, receding_.max_reference_lead_m);
}

Plan RecedingHorizonPlanner::replan(const ReplanInput& input) {
  const double t0 = clock_ ? clock_() : 0.0;
  advance_lead(input, problem_for(input));
  PlanningProblem problem = problem_for(input);
  const auto warm = shifted_previous(input.now_s, problem.steps);
  Plan plan =
      receding_.colregs ? colregs_plan(problem, input.now_s, warm) : planner_.plan(problem, warm);
  if (!(is_usable(plan.status) && plan.verified)) plan = fallback(problem, input, std::move(plan));
  if (is_usable(plan.status)) previous_ = Previous{input.now_s, plan.points};
  if (clock_) plan.solve_time_s = clock_() - t0;
  return plan;
}

Plan RecedingHorizonPlanner::colregs_plan(PlanningProblem& problem, double now_s,
                                          const std::optional<std::vector<geometry::Vec2>>& warm) {
  PlanningProblem ruled = problem;
  bool given_up = false;
  const std::vector<int> restricted = apply_colregs(ruled, now_s, given_up);
  // The steered reference without the passing sides: the relaxed plan and the fallback
  // still alter course as the rules demand.
  problem.waypoints_m = ruled.waypoints_m;
  if (restricted.empty()) return still_given_up(planner_.plan(problem, warm), given_up);
  Plan plan = planner_.plan(ruled, warm);
  if (is_usable(plan.status) && plan.verified) return still_given_up(std::move(plan), given_up);
  for (int id : restricted) encounters_.at(id).relaxed = true;
  // Never hold for the rules: what is safe without them beats standing in the way.
  Plan free = planner_.plan(problem, warm);
  free.colregs_relaxed = true;
  free.reason = "COLREGs relaxed: within the rules " + std::string(to_string(plan.status)) + " (" +
                plan.reason + ")" + (free.reason.empty() ? "" : "; " + free.reason);
  return free;
}

std::vector<int> RecedingHorizonPlanner::apply_colregs(PlanningProblem& p, double now_s,
                                                       bool& any_relaxed) {
  const ColregsParams& rules = receding_.colregs_rules;
  // The own ship's course is the reference's, not the measured velocity, which the
  // avoidance itself turns: the encounter is judged as if the vessel kept to its route.
  const VesselMotion own{p.start_m, (1.0 / p.dt_s) * (p.reference_at(1) - p.reference_at(0))};
  const double route_course = std::atan2(own.velocity_mps.y, own.velocity_mps.x);
  std::map<int, Remembered> kept;
  std::vector<int> restricted;
  double alteration = 0.0;
  double passed_at_s = -kInfinity;  // the last closest approach of those demanding it
  any_relaxed = false;
  altered_now_ = false;
  for (Obstacle& o : p.obstacles) {
    if (!o.is_moving()) continue;
    const VesselMotion target{centroid(o.shape), o.velocity_mps};
    const EncounterAssessment fresh = classify_encounter(own, target, rules);
    Remembered now = settled_encounter(o.id, own, target, fresh);
    if (now.encounter == Encounter::kNone) continue;
    const double course = std::atan2(o.velocity_mps.y, o.velocity_mps.x);
    const double demanded = demanded_alteration(now, fresh, now_s, course - route_course);
    if (demanded > 0.0) {
      alteration = std::max(alteration, demanded);
      passed_at_s = std::max(passed_at_s, *now.acted_until_s);
    }
    kept[o.id] = now;
    any_relaxed = any_relaxed || now.relaxed;
    const auto side = forbidden_direction(manoeuvre_for(now.encounter, rules), o.velocity_mps);
    if (!side || now.relaxed) continue;
    o.forbidden_direction = side;
    o.forbidden_berth_m = rules.cpa_distance_m;
    restricted.push_back(o.id);
  }
  encounters_ = std::move(kept);
  alter_course(p, now_s, route_course, alteration, passed_at_s);
  return restricted;
}

RecedingHorizonPlanner::Remembered RecedingHorizonPlanner::settled_encounter(
    int id, const VesselMotion& own, const VesselMotion& target,
    const EncounterAssessment& fresh) const {
  constexpr double kSameCourse = 0.8;  // [rad] a target turned more is a new encounter
  const ColregsParams& rules = receding_.colregs_rules;
  const double course = std::atan2(target.velocity_mps.y, target.velocity_mps.x);
  const auto it = encounters_.find(id);
  if (it == encounters_.end() || std::abs(std::remainder(course - it->second.course_rad,
                                                         2.0 * std::numbers::pi)) >= kSameCourse) {
    return {fresh.encounter, course, false, std::nullopt};
  }
  // Once classified, an encounter keeps its role (Rules 16-17) until it is over: the closest
  // approach passed and the target clear. The manoeuvre itself opens the CPA and turns the
  // bearings, and the own ship's route course turns as it leaves the route; classified
  // afresh, a target beside it would flip between stand-on and give-way.
  const bool approaching = fresh.tcpa_s > 0.0 && fresh.tcpa_s <= rules.horizon_s;
  const bool clear = norm(target.position_m - own.position_m) >= rules.cpa_distance_m;
  if (approaching || !clear) return it->second;
  return {fresh.encounter, course, false, std::nullopt};
}

double RecedingHorizonPlanner::demanded_alteration(Remembered& encounter,
                                                   const EncounterAssessment& fresh, double now_s,
                                                   double target_course_rad) const {
  // A given-up encounter has the own ship on the other side already: a starboard turn
  // would cut across its bow. A passed one needs none.
  if (encounter.relaxed || !(fresh.tcpa_s > 0.0)) return 0.0;
  // One alteration per encounter (Rule 16: one clear action; Rule 17: the stand-on vessel
  // acts once), held until the closest approach foreseen when it began. After that the
  // passing sides and the MILP's avoidance do the rest: starting it again from wherever the
  // first one has taken the own ship turns it further away each time.
  if (encounter.acted_until_s && now_s > *encounter.acted_until_s) return 0.0;
  const double demanded = starboard_alteration_rad(encounter.encounter, fresh.tcpa_s,
                                                   target_course_rad, receding_.colregs_rules);
  if (demanded > 0.0 && !encounter.acted_until_s) encounter.acted_until_s = now_s + fresh.tcpa_s;
  return demanded;
}

void RecedingHorizonPlanner::alter_course(PlanningProblem& p, double now_s, double route_course_rad,
                                          double alteration_rad, double passed_at_s) {
  if (!(alteration_rad > 0.0)) {
    alteration_.reset();
    return;
  }
  // Held on one course (Rule 16: a clear, steady alteration), not re-aimed at the goal as the
  // vessel moves off the route. Only a larger demand (a stand-on vessel acting on top of a
  // give-way one) turns it further. It ends at the closest approach foreseen when it began or
  // grew, not when the route's closest approach has passed: on the altered course the own
  // ship may run beside a target whose closest approach on the route course never comes; by
  // then the passing sides and the MILP's avoidance do the rest.
  if (!alteration_) alteration_ = Alteration{route_course_rad, 0.0, passed_at_s};
  // The demand is relative to the route's course now, which turns as the vessel leaves the
  // route: compare it as a course, not as an angle added to the held alteration's start.
  const double by_rad = std::remainder(
      route_course_rad + alteration_rad - alteration_->route_course_rad, 2.0 * std::numbers::pi);
  if (by_rad > alteration_->by_rad) {
    alteration_->by_rad = by_rad;
    alteration_->until_s = std::max(alteration_->until_s, passed_at_s);
  }
  if (now_s > alteration_->until_s) return;
  const double course = alteration_->route_course_rad + alteration_->by_rad;
  // One leg on that course, longer than the horizon's reference, then the route again.
  const double leg_m = p.reference_lead_m + p.nominal_speed_mps * p.dt_s * p.steps + 1.0;
  p.waypoints_m.insert(p.waypoints_m.begin(),
                       p.start_m + leg_m * geometry::Vec2{std::cos(course), std::sin(course)});
  altered_now_ = true;
}

std::optional<double> RecedingHorizonPlanner::altered_course_rad() const {
  if (!alteration_ || !altered_now_) return std::nullopt;
  return alteration_->route_course_rad + alteration_->by_rad;
}

std::map<int, Encounter> RecedingHorizonPlanner::encounters() const {
  std::map<int, Encounter> out;
  for (const auto& [id, e] : encounters_) out[id] = e.encounter;
  return out;
}

Plan RecedingHorizonPlanner::fallback(const PlanningProblem& problem, const ReplanInput& input,
                                      Plan failed) const {
  const PathChecker checker = PathChecker::for_problem(problem);
  auto shifted = shifted_previous(input.now_s, problem.steps);
  // A previous plan the vessel has drifted away from would be steered to straight across
  // whatever lies between: only one that still starts at the vessel is a fallback.
  if (shifted && norm(shifted->front() - input.position_m) > receding_.max_fallback_offset_m) {
    shifted.reset();
  }
  if (shifted) {
    Plan previous = failed;
    previous.status = PlanStatus::kFallbackPrevious;
    previous.reason = "replan " + std::string(to_string(failed.status)) + " (" + failed.reason +
                      "): previous plan shifted";
    previous.points = timed_points(*shifted, problem.dt_s);
    const CheckResult check = checker.check(previous.points, problem.obstacles);
    previous.verified = check.ok;
    previous.min_clearance_m = check.min_clearance_m;
    if (check.ok) return previous;
  }
  const std::string why =
      "replan " + std::string(to_string(failed.status)) + " (" + failed.reason + ")";
  if (receding_.evasive) {
    // Holding still is no safe action where other vessels keep their course: evade, and
    // stop only where stopping keeps the most clearance.
    const EvasiveManoeuvre best = best_evasive_manoeuvre(problem, receding_.evasive_fan);
    if (!best.positions.empty() && !best.stop) {
      Plan evasive = failed;
      evasive.status = PlanStatus::kEvasive;
      evasive.points = timed_points(best.positions, problem.dt_s);
      const CheckResult check = checker.check(evasive.points, problem.obstacles);
      evasive.verified = check.ok;
      evasive.min_clearance_m = check.min_clearance_m;
      evasive.colregs_relaxed = receding_.colregs;
      evasive.objective = deviation_cost(problem, planner_.params(), best.positions);
      evasive.reason = why + " and no safe previous plan: evasive manoeuvre, least slack " +
                       std::to_string(best.min_slack_m) + " m";
      return evasive;
    }
  }
  Plan hold = hold_plan(problem, input.position_m, PlanStatus::kHold,
                        why + " and no safe previous plan: stop and hold" +
                            (receding_.evasive ? " (stopping keeps the most clearance)" : ""));
  hold.formulation = failed.formulation;
  hold.variables = failed.variables, hold.binaries = failed.binaries;
  hold.constraints = failed.constraints;
  const CheckResult check = checker.check(hold.points, problem.obstacles);
  hold.verified = check.ok;
  hold.min_clearance_m = check.min_clearance_m;
  return hold;
}

}  // namespace helmsman::planner
