#pragma once
// Builds the MILP of one planning problem. Both formulations share the variables
// (positions x_k, y_k and L1 slacks per step) and differ in the constraint families.

#include <optional>
#include <string>
#include <vector>

#include "helmsman/planner/params.hpp"
#include "helmsman/planner/problem.hpp"
#include "linear_model.hpp"

namespace helmsman::planner::detail {

// Axis-aligned bounds of the vessel position at one step [m].
struct StepBox {
  double x_lo = -kInf, x_hi = kInf, y_lo = -kInf, y_hi = kInf;
};

// One disjunction: the vessel at `endpoints` (a sample, or both ends of a segment) must be
// outside one of `faces` of one obstacle. faces[f][e] is face f at endpoint e.
struct ObstacleUnit {
  int obstacle = 0;
  std::vector<int> endpoints;               // step indices
  std::vector<std::vector<HalfPlane>> faces;
  std::vector<int> binaries;                // column per face, -1 for a forced face
};

struct Formulated {
  LinearModel model;
  std::vector<int> x, y;  // position columns per step
  std::vector<ObstacleUnit> units;
  std::optional<std::string> infeasible;  // set when pruning proves no plan exists
};

struct ModelOptions {
  bool segments = true;       // segment k -> k+1 safe (else only the samples)
  bool boxes = false;         // obstacles as their axis-aligned bounding box
  bool polygon_speed = true;  // |v| <= v_max by an inscribed polygon (else per axis)
  bool accel = true;          // apply max_accel_mps2 when the problem has one
  bool tight = true;          // step boxes, per-row M, pruned faces (else one uniform M)
  double big_m = 100.0;
  double buffer = 1e-3;
  int speed_sides = 16;
  int accel_sides = 8;
};

ModelOptions options_for(const PlannerParams& params);

// cost_bound: an incumbent's objective; tightens the step boxes (ours only).
Formulated formulate(const PlanningProblem& problem, const PlannerParams& params,
                     const ModelOptions& options, std::optional<double> cost_bound);

// Binary values for a path (tight formulation, where 1 enforces a face): per unit the face
// the path clears by the most.
std::vector<double> assignment_for(const Formulated& f, const std::vector<Vec2>& path);
// Fix every binary to the given assignment (turns the MILP into an LP).
void fix_binaries(Formulated& f, const std::vector<double>& values);
std::vector<Vec2> positions_of(const Formulated& f, const std::vector<double>& values);

}  // namespace helmsman::planner::detail
