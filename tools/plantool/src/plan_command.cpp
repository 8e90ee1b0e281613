// `plan`: one scenario, global (one MILP) or receding (closed loop on ideal tracking).
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "helmsman/planner/milp_planner.hpp"
#include "helmsman/planner/path_checker.hpp"
#include "support.hpp"

namespace helmsman::plantool {
namespace {

using nlohmann::json;
using namespace helmsman::planner;

double route_length(const PlanningProblem& p) {
  double length = 0.0;
  geometry::Vec2 from = p.start_m;
  for (const geometry::Vec2& w : p.waypoints_m) length += norm(w - from), from = w;
  return length + norm(p.goal_m - from);
}

void apply_limits(PlanningProblem& p, const VesselLimits& limits) {
  p.max_speed_mps = limits.max_speed_mps;
  p.max_accel_mps2 = limits.max_accel_mps2;
}

int plan_global(const scenario::Scenario& s, const PlannerConfig& cfg, const PlanArgs& args,
                json& out) {
  const int steps = args.steps;
  // Twice the time the reference needs: room to go round and catch up.
  PlanningProblem probe = problem_from(s, steps, 1.0);
  const double horizon = 2.0 * route_length(probe) / s.nominal_speed_mps;
  PlanningProblem problem = problem_from(s, steps, horizon);
  apply_limits(problem, cfg.limits);
  const Plan plan = MilpPlanner(cfg.milp, now_s).plan(problem);
  std::fprintf(stderr,
               "%s: %s (%s) objective %.4f gap %.2g, %.3f s, %d vars / %d binaries / %d rows\n",
               s.name.c_str(), to_string(plan.status), plan.formulation.c_str(), plan.objective,
               plan.gap, plan.solve_time_s, plan.variables, plan.binaries, plan.constraints);
  if (!plan.reason.empty()) std::fprintf(stderr, "  reason: %s\n", plan.reason.c_str());
  for (const auto& p : plan.points) {
    std::fprintf(stderr, "  t %7.2f  x %8.3f  y %8.3f\n", p.t_s, p.position_m.x, p.position_m.y);
  }
  out["plan"] = plan_json(plan, true);
  if (!args.csv.empty()) write_csv(args.csv, plan.points);
  return is_usable(plan.status) && plan.verified ? kExitOk : kExitFailed;
}

int plan_receding(const scenario::Scenario& s, const PlannerConfig& cfg, const PlanArgs& args,
                  json& out) {
  RecedingHorizonPlanner planner(cfg.milp, cfg.receding, cfg.limits, now_s);
  ReplanInput in;
  in.position_m = s.start.position();
  in.velocity_mps = geometry::Vec2{0.0, 0.0};
  in.goal_m = s.goal;
  const PlanningProblem statics = problem_from(s, 1, 1.0);
  std::vector<PlanPoint> executed{{0.0, in.position_m, {}}};
  std::vector<double> ms;
  int unusable = 0;
  const double period = cfg.receding.replan_period_s;
  for (double t = 0.0; t < s.duration_s && norm(in.goal_m - in.position_m) > 0.3; t += period) {
    in.now_s = t;
    in.obstacles.clear();
    for (const auto& o : statics.obstacles) {
      if (!o.is_moving()) in.obstacles.push_back(o);
    }
    for (auto& o : traffic_at(s, t)) in.obstacles.push_back(o);
    const Plan plan = planner.replan(in);
    ms.push_back(1e3 * plan.solve_time_s);
    unusable += is_usable(plan.status) ? 0 : 1;
    const PlanPoint& a = plan.points.front();
    in.position_m = a.position_m + period * a.velocity_mps;
    in.velocity_mps = a.velocity_mps;
    executed.push_back({t + period, in.position_m, a.velocity_mps});
  }
  const bool reached = norm(in.goal_m - in.position_m) <= 0.3;
  std::fprintf(stderr, "%s receding: %zu replans, p50 %.1f ms, p99 %.1f ms, %d holds, goal %s\n",
               s.name.c_str(), ms.size(), quantile(ms, 0.5), quantile(ms, 0.99), unusable,
               reached ? "reached" : "not reached");
  out["receding"] = {{"replans", ms.size()},
                     {"p50_ms", quantile(ms, 0.5)},
                     {"p99_ms", quantile(ms, 0.99)},
                     {"holds", unusable},
                     {"goal_reached", reached}};
  if (!args.csv.empty()) write_csv(args.csv, executed);
  return reached ? kExitOk : kExitFailed;
}

}  // namespace

int run_plan(const PlanArgs& args) {
  const std::string& mode = args.mode;
  const std::string& formulation = args.formulation;
  PlannerConfig cfg = planner_config(args.config);
  if (!formulation.empty()) {
    cfg.milp.formulation = formulation == "paper" ? Formulation::kPaper : Formulation::kContinuous;
  }
  const scenario::Scenario s = scenario::load(args.scenario);
  json out{{"scenario", s.name}, {"mode", mode}, {"machine", machine_info()}};
  const int rc =
      mode == "global" ? plan_global(s, cfg, args, out) : plan_receding(s, cfg, args, out);
  out["ok"] = rc == kExitOk;
  if (args.json) std::cout << out.dump() << std::endl;
  return rc;
}

}  // namespace helmsman::plantool
