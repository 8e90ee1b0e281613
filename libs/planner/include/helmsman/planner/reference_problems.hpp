#pragma once
// Built-in problems for tests, benchmarks and the plantool when no scenario file is given.

#include "helmsman/planner/problem.hpp"

namespace helmsman::planner {

// Garofano et al. 2022 test: start (0.7, 0.4) m, goal (2.2, 17.5) m, three axis-aligned
// tug-sized rectangles (1.0 x 0.3 m) on the straight line, safety margin two ship lengths.
// The obstacle positions are read off the paper's figure, not published numbers.
PlanningProblem paper_problem(int steps = 60);

// Receding-horizon benchmark: a patrol leg with `count` vessels crossing and meeting it.
std::vector<Obstacle> moving_traffic(int count, double t_s);

}  // namespace helmsman::planner
