#pragma once
// Shared pieces of the plantool commands: the wall clock, machine facts, statistics, JSON.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "helmsman/planner/params_yaml.hpp"
#include "helmsman/planner/problem.hpp"
#include "helmsman/scenario/scenario.hpp"
#include "helmsman/support/statistics.hpp"

namespace helmsman::plantool {

double now_s();                 // steady clock [s]
double thread_cpu_s();          // CPU time of the calling thread [s]
nlohmann::json machine_info();  // cpu, cores, 1-minute load average
// `file`, or when empty config/planner.yaml from the working directory or one of its
// parents, else the shipped one.
planner::PlannerConfig planner_config(const std::string& file);
using support::quantile;  // nearest-rank, q in [0, 1]
nlohmann::json plan_json(const planner::Plan& plan, bool with_points);
void write_csv(const std::string& path, const std::vector<planner::PlanPoint>& points);

// Scenario -> planning problem at t = 0: static obstacles as polygons, traffic as boxes of
// their class moving at their current velocity.
planner::PlanningProblem problem_from(const scenario::Scenario& s, int steps, double horizon_s);
std::vector<planner::Obstacle> traffic_at(const scenario::Scenario& s, double t_s);

}  // namespace helmsman::plantool
