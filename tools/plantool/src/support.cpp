#include "support.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "helmsman/lockstep/scenario_obstacles.hpp"
#include "helmsman/machine/machine.hpp"

namespace helmsman::plantool {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

nlohmann::json machine_info() {
  const auto m = machine::describe_machine();
  return {{"cpu", m.cpu_model}, {"cores", m.logical_cores}, {"load_1min", m.load_1min}};
}

planner::PlannerConfig planner_config(const std::string& file) {
  if (!file.empty()) return planner::load_planner_config(file);
  for (auto dir = std::filesystem::current_path();; dir = dir.parent_path()) {
    const auto candidate = dir / "config" / "planner.yaml";
    if (std::filesystem::exists(candidate)) return planner::load_planner_config(candidate.string());
    if (dir == dir.parent_path())
      return planner::load_planner_config(planner::shipped_planner_config());
  }
}

nlohmann::json plan_json(const planner::Plan& plan, bool with_points) {
  nlohmann::json j{{"status", planner::to_string(plan.status)},
                   {"reason", plan.reason},
                   {"formulation", plan.formulation},
                   {"objective", plan.objective},
                   {"best_bound", plan.best_bound},
                   {"gap", plan.gap},
                   {"solve_time_s", plan.solve_time_s},
                   {"variables", plan.variables},
                   {"binaries", plan.binaries},
                   {"constraints", plan.constraints},
                   {"warm_start_used", plan.warm_start_used},
                   {"verified", plan.verified},
                   {"min_clearance_m", plan.min_clearance_m}};
  if (with_points) {
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& p : plan.points) {
      pts.push_back({p.t_s, p.position_m.x, p.position_m.y, p.velocity_mps.x, p.velocity_mps.y});
    }
    j["points_t_x_y_vx_vy"] = pts;
  }
  return j;
}

void write_csv(const std::string& path, const std::vector<planner::PlanPoint>& points) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "t_s,x_m,y_m,vx_mps,vy_mps\n";
  for (const auto& p : points) {
    out << p.t_s << ',' << p.position_m.x << ',' << p.position_m.y << ',' << p.velocity_mps.x << ','
        << p.velocity_mps.y << '\n';
  }
}

std::vector<planner::Obstacle> traffic_at(const scenario::Scenario& s, double t_s) {
  return lockstep::traffic_obstacles(s, t_s, 1000, 0.02);  // prediction uncertainty [m/s]
}

planner::PlanningProblem problem_from(const scenario::Scenario& s, int steps, double horizon_s) {
  planner::PlanningProblem p;
  p.start_m = s.start.position();
  p.goal_m = s.goal;
  p.waypoints_m = s.waypoints;
  p.nominal_speed_mps = s.nominal_speed_mps;
  p.safety_margin_m = s.safety_margin_m;
  p.steps = steps;
  p.dt_s = horizon_s / steps;
  p.start_velocity_mps = geometry::Vec2{0.0, 0.0};
  p.obstacles = lockstep::static_obstacles(s, 1);
  for (auto& o : traffic_at(s, 0.0)) p.obstacles.push_back(o);
  return p;
}

}  // namespace helmsman::plantool
