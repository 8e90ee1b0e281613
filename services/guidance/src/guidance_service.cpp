#include "guidance_service.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <limits>

#include "convert.hpp"
#include "helmsman/planner/path_checker.hpp"
#include "helmsman/planner/refine.hpp"

namespace helmsman::guidance {
namespace {

double seconds_between(std::chrono::steady_clock::time_point a,
                       std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

void GuidanceService::configure(config::Reader& c) {
  auto file = c.existing_file("planner_file", "config/planner.yaml", HELMSMAN_SOURCE_DIR);
  settings_.planner = planner::load_planner_config(file);
  settings_.receding = c.choice_or("mode", "receding", {"receding", "global"}) == "receding";
  settings_.vessel_id = c.text_or("vessel_id", settings_.vessel_id);
  settings_.state_timeout_s = c.number_or("state_timeout_s", 1.0, {0.05, 60.0});
  settings_.obstacle_timeout_s = c.number_or("obstacle_timeout_s", 3.0, {0.05, 600.0});
  settings_.margin_growth_mps = c.number_or("margin_growth_mps", 0.05, {0.0, 5.0});
  settings_.static_speed_mps = c.number_or("static_speed_mps", 0.08, {0.0, 1.0});
  settings_.global_steps = static_cast<int>(c.integer_or("global_steps", 60, 10, 2000));
  settings_.global_replan_tolerance_m = c.number_or("global_replan_tolerance_m", 0.2, {0.0, 10.0});
}

void GuidanceService::activate(node::Context& ctx) {
  diagnostics_ = &ctx.diagnostics;
  trajectory_writer_.emplace(ctx.bus.writer<msg::Trajectory>("helmsman/trajectory"));
  status_writer_.emplace(ctx.bus.writer<msg::PlanStatus>("helmsman/plan_status"));
  state_reader_.emplace(ctx.bus.reader<msg::VesselState>(
      "helmsman/vessel_state", [this](const msg::VesselState& s, const bus::SampleMeta&) {
        if (s.vessel_id() != settings_.vessel_id) return;
        std::lock_guard lock(mutex_);
        inputs_.state = s;
        inputs_.state_received = Clock::now();
      }));
  mission_reader_.emplace(ctx.bus.reader<msg::Mission>(
      "helmsman/mission", [this](const msg::Mission& m, const bus::SampleMeta&) {
        if (m.vessel_id() != settings_.vessel_id) return;
        std::lock_guard lock(mutex_);
        inputs_.mission = m;
      }));
  obstacle_reader_.emplace(ctx.bus.reader<msg::ObstacleList>(
      "helmsman/obstacles", [this](const msg::ObstacleList& l, const bus::SampleMeta&) {
        std::lock_guard lock(mutex_);
        inputs_.obstacles = l;
        inputs_.obstacles_received = Clock::now();
      }));
  spdlog::info("guidance: {} mode, formulation {}, COLREGs {}",
               settings_.receding ? "receding" : "global",
               planner::to_string(settings_.planner.milp.formulation),
               settings_.receding && settings_.planner.receding.colregs ? "on" : "off");
}

GuidanceService::Inputs GuidanceService::snapshot() {
  std::lock_guard lock(mutex_);
  return inputs_;
}

double GuidanceService::seconds_now() const { return seconds_between(epoch_, Clock::now()); }

// A new mission (or its first arrival) gets a fresh planner with its speed and margin.
void GuidanceService::ensure_planner(const msg::Mission& m) {
  if (receding_ && m.mission_id() == mission_id_) return;
  mission_id_ = m.mission_id();
  auto limits = settings_.planner.limits;
  if (std::isfinite(m.nominal_speed()) && m.nominal_speed() > 0) {
    limits.nominal_speed_mps = std::min(m.nominal_speed(), limits.max_speed_mps);
  }
  if (std::isfinite(m.safety_margin()) && m.safety_margin() >= 0) {
    limits.safety_margin_m = m.safety_margin();
  }
  receding_.emplace(settings_.planner.milp, settings_.planner.receding, limits,
                    [this] { return seconds_now(); });
  global_plan_.reset();
  global_abandoned_ = false;
  spdlog::info("guidance: mission '{}' to ({:.2f}, {:.2f}) at {:.2f} m/s, margin {:.2f} m",
               m.mission_id(), m.goal().x(), m.goal().y(), limits.nominal_speed_mps,
               limits.safety_margin_m);
}

std::optional<planner::ReplanInput> GuidanceService::replan_input(const Inputs& in, double now_s) {
  const auto now = Clock::now();
  if (!in.state || seconds_between(in.state_received, now) > settings_.state_timeout_s) {
    diagnostics_->report("vessel_state_stale", node::Level::kWarn,
                         "no fresh vessel state: not replanning");
    return std::nullopt;
  }
  auto own = own_ship(*in.state);
  if (!own) {
    diagnostics_->report("vessel_state_invalid", node::Level::kWarn,
                         "vessel state without a valid finite position");
    return std::nullopt;
  }
  planner::ReplanInput r;
  r.now_s = now_s;
  r.position_m = own->position_m;
  r.velocity_mps = own->velocity_mps;
  r.goal_m = {in.mission->goal().x(), in.mission->goal().y()};
  if (in.obstacles) {
    const double age = seconds_between(in.obstacles_received, now);
    if (age > settings_.obstacle_timeout_s) {
      diagnostics_->report("obstacles_stale", node::Level::kWarn,
                           "obstacle list older than obstacle_timeout_s, predicted forward");
    }
    auto conv = obstacles_now(*in.obstacles, age, settings_.margin_growth_mps,
                              settings_.static_speed_mps, &track_ids_);
    if (conv.rejected > 0) {
      diagnostics_->report("obstacle_rejected", node::Level::kWarn,
                           std::to_string(conv.rejected) + " non-finite or degenerate");
    }
    r.obstacles = std::move(conv.obstacles);
  }
  return r;
}

planner::PlanningProblem GuidanceService::global_problem(const planner::ReplanInput& in,
                                                         const msg::Mission& m) const {
  std::vector<planner::Vec2> waypoints;
  for (const auto& w : m.waypoints()) waypoints.push_back({w.position().x(), w.position().y()});
  return planner::whole_route_problem(receding_->problem_for(in), waypoints,
                                      settings_.global_steps);
}

void GuidanceService::step(std::int64_t now_ns) {
  const Inputs in = snapshot();
  if (!in.mission) {
    diagnostics_->report("no_mission", node::Level::kOk, "waiting for helmsman/mission");
    return;
  }
  ensure_planner(*in.mission);
  auto input = replan_input(in, seconds_now());
  if (!input) return;
  if (receding_now()) {
    publish(receding_->replan(*input), now_ns);
    return;
  }
  step_global(in, *input, now_ns);
}

// One plan per mission (an unusable one is retried on the next step). Perception reports
// the far obstacles late: once one comes too near the plan, the rest of the mission is
// planned in receding horizon, which replans from the vessel under way; a global plan
// from there (seconds-long steps, a start velocity held over the first of them) was often
// infeasible near the margins.
void GuidanceService::step_global(const Inputs& in, const planner::ReplanInput& input,
                                  std::int64_t now_ns) {
  if (global_plan_) {
    const auto unsafe = global_plan_unsafe(input);
    if (!unsafe) return;
    spdlog::warn("global plan {}: {}; receding horizon for the rest of the mission", plan_id_,
                 *unsafe);
    diagnostics_->report("global_plan_abandoned", node::Level::kWarn, *unsafe);
    global_abandoned_ = true;
    publish(receding_->replan(input), now_ns);
    return;
  }
  const double started_s = seconds_now();
  planner::MilpPlanner global(settings_.planner.milp, [this] { return seconds_now(); });
  planner::PlanningProblem problem = global_problem(input, *in.mission);
  problem.start_heading_rad = own_ship(*in.state)->heading_rad;
  const planner::GlobalPlan made = planner::plan_global(global, problem, settings_.planner.refine);
  if (made.start_cone_dropped)
    spdlog::warn("global plan: none within the start cone, made without it");
  if (!made.refined.refined) spdlog::info("global plan not refined: {}", made.refined.reason);
  const planner::Plan& plan = made.refined.plan;
  // The vessel holds at rest while the plan is made (seconds): its schedule starts when it
  // is published, or the vessel would set off that far behind it.
  const double planning_s = seconds_now() - started_s;
  publish(plan, now_ns + static_cast<std::int64_t>(std::llround(planning_s * 1e9)));
  if (planner::is_usable(plan.status) && plan.verified) {
    global_plan_ = plan;
    global_start_s_ = input.now_s + planning_s;
    global_margin_m_ = problem.safety_margin_m;
  }
}

// Why the rest of the global plan is no longer safe against the obstacles known now, if so.
std::optional<std::string> GuidanceService::global_plan_unsafe(
    const planner::ReplanInput& input) const {
  const double elapsed_s = input.now_s - global_start_s_;
  std::vector<planner::PlanPoint> rest;
  for (planner::PlanPoint q : global_plan_->points) {
    if (q.t_s < elapsed_s) continue;
    q.t_s -= elapsed_s;
    rest.push_back(q);
  }
  if (rest.size() < 2 || input.obstacles.empty()) return std::nullopt;
  const planner::PathChecker clearance(
      {std::numeric_limits<double>::infinity(), std::nullopt,
       std::max(0.0, global_margin_m_ - settings_.global_replan_tolerance_m)});
  const planner::CheckResult check = clearance.check(rest, input.obstacles);
  if (check.ok) return std::nullopt;
  return "unsafe against the obstacles known now (" + check.violation + ")";
}

void GuidanceService::publish(const planner::Plan& plan, std::int64_t now_ns) {
  ++plan_id_;
  trajectory_writer_->write(
      to_trajectory(plan, settings_.vessel_id, now_ns, plan_id_, receding_now()));
  status_writer_->write(to_status(plan, settings_.vessel_id, now_ns, plan_id_));
  if (plan.colregs_relaxed) {
    diagnostics_->report("colregs_relaxed", node::Level::kWarn, plan.reason);
    spdlog::warn("plan {}: {}", plan_id_, plan.reason);
  }
  if (!planner::is_usable(plan.status)) {
    diagnostics_->report("plan_" + std::string(planner::to_string(plan.status)), node::Level::kWarn,
                         plan.reason);
    spdlog::warn("plan {}: {} ({})", plan_id_, planner::to_string(plan.status), plan.reason);
  } else {
    spdlog::debug("plan {}: {} objective {:.3f} in {:.1f} ms", plan_id_,
                  planner::to_string(plan.status), plan.objective, plan.solve_time_s * 1e3);
  }
}

void GuidanceService::deactivate() {
  state_reader_.reset();
  mission_reader_.reset();
  obstacle_reader_.reset();
  status_writer_.reset();
  trajectory_writer_.reset();
}

}  // namespace helmsman::guidance
