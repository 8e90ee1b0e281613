#include "helmsman/guidance/guidance_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "helmsman/planner/milp_planner.hpp"
#include "helmsman/planner/path_checker.hpp"
#include "helmsman/planner/refine.hpp"

namespace helmsman::guidance {
namespace {

double seconds(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }

std::string mission_line(const MissionSpec& m, const planner::VesselLimits& l) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "to (%.2f, %.2f) at %.2f m/s, margin %.2f m", m.goal_m.x,
                m.goal_m.y, l.nominal_speed_mps, l.safety_margin_m);
  return "mission '" + m.id + "' " + buf;
}

// The mission's speed (capped by the vessel's) and margin, where it gives valid ones.
planner::VesselLimits mission_limits(planner::VesselLimits l, const MissionSpec& m) {
  if (std::isfinite(m.nominal_speed_mps) && m.nominal_speed_mps > 0) {
    l.nominal_speed_mps = std::min(m.nominal_speed_mps, l.max_speed_mps);
  }
  if (std::isfinite(m.safety_margin_m) && m.safety_margin_m >= 0) {
    l.safety_margin_m = m.safety_margin_m;
  }
  return l;
}

}  // namespace

GuidanceLoop::GuidanceLoop(GuidanceParams params, planner::SecondsClock solver_clock)
    : params_(std::move(params)), solver_clock_(std::move(solver_clock)) {}

double GuidanceLoop::seconds_at(std::int64_t t_ns) const {
  return seconds(t_ns - epoch_ns_.value_or(t_ns));
}

GuidanceOutput GuidanceLoop::step(std::int64_t now_ns, const GuidanceInputs& in) {
  if (!epoch_ns_) epoch_ns_ = now_ns;
  GuidanceOutput out;
  if (!in.mission) {
    out.diagnostics.push_back({"no_mission", Severity::kOk, "waiting for helmsman/mission"});
    return out;
  }
  ensure_planner(*in.mission, out);
  auto input = replan_input(now_ns, in, out);
  if (!input) return out;
  if (receding_now()) {
    emit(receding_->replan(*input), false, out);
  } else {
    step_global(in, *input, out);
  }
  return out;
}

// A new mission (or its first arrival) gets a fresh planner with its speed and margin.
void GuidanceLoop::ensure_planner(const MissionSpec& m, GuidanceOutput& out) {
  if (receding_ && m.id == mission_id_) return;
  mission_id_ = m.id;
  const planner::VesselLimits limits = mission_limits(params_.planner.limits, m);
  receding_.emplace(params_.planner.milp, params_.planner.receding, limits, solver_clock_);
  global_.reset();
  global_abandoned_ = false;
  out.log.push_back({Severity::kOk, mission_line(m, limits)});
}

std::optional<planner::ReplanInput> GuidanceLoop::replan_input(std::int64_t now_ns,
                                                               const GuidanceInputs& in,
                                                               GuidanceOutput& out) {
  if (!in.state || seconds(now_ns - in.state_received_ns) > params_.state_timeout_s) {
    out.diagnostics.push_back(
        {"vessel_state_stale", Severity::kWarn, "no fresh vessel state: not replanning"});
    return std::nullopt;
  }
  const auto own = own_ship(*in.state);
  if (!own) {
    out.diagnostics.push_back(
        {"vessel_state_invalid", Severity::kWarn, "vessel state without a valid finite position"});
    return std::nullopt;
  }
  planner::ReplanInput r;
  r.now_s = seconds_at(now_ns);
  r.position_m = own->position_m;
  r.velocity_mps = own->velocity_mps;
  r.goal_m = in.mission->goal_m;
  if (!in.obstacles) {
    if (params_.plan_without_obstacle_source) return r;
    out.diagnostics.push_back({"no_obstacle_source", Severity::kWarn,
                               "no obstacle list yet: the mission waits for perception "
                               "(plan_without_obstacle_source allows planning without)"});
    return std::nullopt;
  }
  const double age_s = seconds(now_ns - in.obstacles_received_ns);
  if (age_s > params_.obstacle_timeout_s) {
    // The obstacle source is gone: predictions that old are guesses, so hold (fail closed).
    char why[96];
    std::snprintf(why, sizeof why, "obstacle list %.1f s old (obstacle_timeout_s): holding", age_s);
    out.diagnostics.push_back({"obstacles_stale", Severity::kWarn, why});
    hold(r, why, out);
    return std::nullopt;
  }
  auto conv = obstacles_now(*in.obstacles, age_s, params_.margin_growth_mps,
                            params_.static_speed_mps, &track_ids_);
  r.obstacles = std::move(conv.obstacles);
  if (conv.rejected > 0) {
    // Where an invalid obstacle is cannot be known: fail closed, hold until lists are valid.
    const std::string why = std::to_string(conv.rejected) + " non-finite or degenerate";
    out.diagnostics.push_back({"obstacle_rejected", Severity::kWarn, why});
    hold(r, "invalid obstacle reported (" + why + "): holding", out);
    return std::nullopt;
  }
  return r;
}

// One plan per mission (an unusable one is retried on the next step). Perception reports
// the far obstacles late: once one comes too near the plan, the rest of the mission is
// planned in receding horizon, which replans from the vessel under way; a global plan
// from there (seconds-long steps, a start velocity held over the first of them) was often
// infeasible near the margins.
void GuidanceLoop::step_global(const GuidanceInputs& in, const planner::ReplanInput& input,
                               GuidanceOutput& out) {
  if (!global_ || !global_->start_ns) {
    make_global_plan(in, input, out);
    return;
  }
  const auto unsafe = global_plan_unsafe(input);
  if (!unsafe) return;
  out.log.push_back({Severity::kWarn, "global plan " + std::to_string(plan_id_) + ": " + *unsafe +
                                          "; receding horizon for the rest of the mission"});
  out.diagnostics.push_back({"global_plan_abandoned", Severity::kWarn, *unsafe});
  global_abandoned_ = true;
  emit(receding_->replan(input), false, out);
}

void GuidanceLoop::make_global_plan(const GuidanceInputs& in, const planner::ReplanInput& input,
                                    GuidanceOutput& out) {
  planner::PlanningProblem problem = planner::whole_route_problem(
      receding_->problem_for(input), in.mission->waypoints_m, params_.global_steps);
  problem.start_heading_rad = own_ship(*in.state)->heading_rad;
  const planner::MilpPlanner milp(params_.planner.milp, solver_clock_);
  const planner::GlobalPlan made = planner::plan_global(milp, problem, params_.planner.refine);
  if (made.start_cone_dropped) {
    out.log.push_back(
        {Severity::kWarn, "global plan: none within the start cone, made without it"});
  }
  if (!made.refined.refined) {
    out.log.push_back({Severity::kOk, "global plan not refined: " + made.refined.reason});
  }
  const planner::Plan& plan = made.refined.plan;
  emit(plan, true, out);
  global_.reset();
  if (planner::is_usable(plan.status) && plan.verified) {
    global_ = GlobalRoute{plan, plan_id_, problem.safety_margin_m, std::nullopt};
  }
}

void GuidanceLoop::plan_started(std::uint64_t plan_id, std::int64_t start_ns) {
  if (global_ && plan_id == global_->plan_id) global_->start_ns = start_ns;
}

// Why the rest of the global plan is no longer safe against the obstacles known now, if so.
std::optional<std::string> GuidanceLoop::global_plan_unsafe(
    const planner::ReplanInput& input) const {
  const double elapsed_s = input.now_s - seconds_at(*global_->start_ns);
  std::vector<planner::PlanPoint> rest;
  for (planner::PlanPoint q : global_->plan.points) {
    if (q.t_s < elapsed_s) continue;
    q.t_s -= elapsed_s;
    rest.push_back(q);
  }
  if (rest.size() < 2 || input.obstacles.empty()) return std::nullopt;
  const planner::PathChecker clearance(
      {std::numeric_limits<double>::infinity(), std::nullopt,
       std::max(0.0, global_->margin_m - params_.global_replan_tolerance_m)});
  const planner::CheckResult check = clearance.check(rest, input.obstacles);
  if (check.ok) return std::nullopt;
  return "unsafe against the obstacles known now (" + check.violation + ")";
}

// A hold plan where the vessel is; a held global plan is not resumed (receding from here).
void GuidanceLoop::hold(const planner::ReplanInput& at, const std::string& why,
                        GuidanceOutput& out) {
  global_abandoned_ = true;
  emit(planner::hold_plan(receding_->problem_for(at), at.position_m,
                          planner::PlanStatus::kInvalidInput, why),
       false, out);
}

void GuidanceLoop::emit(planner::Plan plan, bool starts_at_publication, GuidanceOutput& out) {
  ++plan_id_;
  const std::string id = std::to_string(plan_id_);
  if (plan.colregs_relaxed) {
    out.diagnostics.push_back({"colregs_relaxed", Severity::kWarn, plan.reason});
    out.log.push_back({Severity::kWarn, "plan " + id + ": " + plan.reason});
  }
  // Rules 16-17: the course the planner holds while giving way or acting as stand-on, so an
  // operator sees why the vessel leaves its route.
  if (receding_now() && receding_) {
    if (const auto course = receding_->altered_course_rad()) {
      char text[80];
      std::snprintf(text, sizeof text, "COLREGs: reference held on course %.0f deg",
                    std::remainder(*course, 2.0 * std::numbers::pi) * 180.0 / std::numbers::pi);
      out.diagnostics.push_back({"colregs_course_altered", Severity::kOk, text});
    }
  }
  // An evasive manoeuvre is followable but means no MILP plan was found: said, like a hold.
  if (!planner::is_usable(plan.status) || plan.status == planner::PlanStatus::kEvasive) {
    const std::string status(planner::to_string(plan.status));
    out.diagnostics.push_back({"plan_" + status, Severity::kWarn, plan.reason});
    out.log.push_back({Severity::kWarn, "plan " + id + ": " + status + " (" + plan.reason + ")"});
  }
  out.plan = PlanToPublish{std::move(plan), plan_id_, receding_now(), starts_at_publication};
}

}  // namespace helmsman::guidance
