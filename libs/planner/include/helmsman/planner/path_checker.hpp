#pragma once
// Independent continuous-time verification of a plan: every straight segment between
// consecutive samples against every obstacle's footprint grown by the demanded clearance
// (true Euclidean distance, obstacle moving along its prediction), and the speed and
// acceleration limits. Shares no code with the MILP formulation.

#include <optional>
#include <string>
#include <vector>

#include "helmsman/planner/problem.hpp"

namespace helmsman::planner {

struct CheckResult {
  bool ok = true;
  std::string violation;  // first violation found, empty if ok
  int segment = -1;       // index k of the offending segment k -> k+1
  int obstacle_id = -1;
  double min_clearance_m = 1e300;  // smallest (distance - demanded clearance) seen
  double max_speed_mps = 0.0;
  double max_accel_mps2 = 0.0;
};

struct CheckerLimits {
  double max_speed_mps = 0.0;
  std::optional<double> max_accel_mps2;
  double safety_margin_m = 0.0;
  double tolerance_m = 1e-6;  // distances and per-step displacements [m]
};

class PathChecker {
 public:
  explicit PathChecker(CheckerLimits limits);
  static PathChecker for_problem(const PlanningProblem& problem);

  CheckResult check(const std::vector<PlanPoint>& points,
                    const std::vector<Obstacle>& obstacles) const;

 private:
  void check_kinematics(const std::vector<PlanPoint>& points, CheckResult& result) const;
  void check_segment(const PlanPoint& a, const PlanPoint& b, int k, const Obstacle& obstacle,
                     CheckResult& result) const;
  CheckerLimits limits_;
};

}  // namespace helmsman::planner
