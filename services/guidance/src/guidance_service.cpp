#include "guidance_service.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

#include "convert.hpp"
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
  settings_.global_max_steps = static_cast<int>(c.integer_or("global_max_steps", 240, 10, 2000));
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
  global_done_ = false;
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
  planner::PlanningProblem p = receding_->problem_for(in);
  p.waypoints_m.clear();
  double length = 0.0;
  planner::Vec2 last = in.position_m;
  for (const auto& w : m.waypoints()) {
    p.waypoints_m.push_back({w.position().x(), w.position().y()});
    length += planner::norm(p.waypoints_m.back() - last);
    last = p.waypoints_m.back();
  }
  length += planner::norm(in.goal_m - last);
  // Room for detours: 40 % more than the reference needs, then the cap.
  const double needed = length / p.nominal_speed_mps / p.dt_s;
  p.steps =
      std::clamp(static_cast<int>(std::ceil(needed * 1.4)) + 10, 10, settings_.global_max_steps);
  return p;
}

void GuidanceService::step(std::int64_t now_ns) {
  const Inputs in = snapshot();
  if (!in.mission) {
    diagnostics_->report("no_mission", node::Level::kOk, "waiting for helmsman/mission");
    return;
  }
  ensure_planner(*in.mission);
  if (!settings_.receding && global_done_) return;
  auto input = replan_input(in, seconds_now());
  if (!input) return;
  if (settings_.receding) {
    publish(receding_->replan(*input), now_ns);
    return;
  }
  planner::MilpPlanner global(settings_.planner.milp, [this] { return seconds_now(); });
  planner::PlanningProblem problem = global_problem(*input, *in.mission);
  problem.start_heading_rad = own_ship(*in.state)->heading_rad;
  const planner::GlobalPlan made = planner::plan_global(global, problem, settings_.planner.refine);
  if (made.start_cone_dropped)
    spdlog::warn("global plan: none within the start cone, made without it");
  if (!made.refined.refined) spdlog::info("global plan not refined: {}", made.refined.reason);
  const planner::Plan& plan = made.refined.plan;
  publish(plan, now_ns);
  // One plan per mission, once it is usable; an unusable one (e.g. made from the first
  // few obstacle tracks) is retried on the next step.
  global_done_ = planner::is_usable(plan.status) && plan.verified;
}

void GuidanceService::publish(const planner::Plan& plan, std::int64_t now_ns) {
  ++plan_id_;
  trajectory_writer_->write(
      to_trajectory(plan, settings_.vessel_id, now_ns, plan_id_, settings_.receding));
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
