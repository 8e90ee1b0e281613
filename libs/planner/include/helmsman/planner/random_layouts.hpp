#pragma once
// Seeded random global-planning layouts for the planner benchmark and tests: a route like
// the paper scenario's with 1-8 rotated boxes and convex polygons near it, some of them
// vessels crossing the route. The same seed gives the same layout on every platform (own
// integer-to-real mapping, no std:: distributions).

#include <cstdint>
#include <string>
#include <vector>

#include "helmsman/planner/problem.hpp"

namespace helmsman::planner {

struct LayoutParams {
  int min_obstacles = 1;
  int max_obstacles = 8;
  double min_route_m = 16.0;  // start -> goal [m]; the paper's is 17.2 m
  double max_route_m = 20.0;
  double min_margin_m = 1.0;  // safety margin, drawn per layout [m]; the paper's is 2 m
  double max_margin_m = 2.0;
  // An obstacle's centre lies this far or nearer to the straight route [m] (paper: 0.7 m).
  double max_lateral_m = 1.2;
  double polygon_share = 0.35;       // static obstacles drawn as convex polygons, not boxes [-]
  double traffic_share = 0.3;        // layouts where one or two of the obstacles are vessels [-]
  double min_footprint_gap_m = 0.3;  // between static footprints [m]
  int steps = 60;                    // N; the horizon is 120 s as in the paper
  double horizon_s = 120.0;
};

// What the generator made, for reports.
struct LayoutSummary {
  int boxes = 0;
  int polygons = 0;
  int vessels = 0;
  double route_m = 0.0;
  double margin_m = 0.0;
};

// The layout of `seed`: start (0, 0) at rest, goal at the drawn route length and bearing,
// the paper's speeds (nominal 0.3, max 0.5 m/s, 0.1 m/s^2), N = 60 steps of 2 s.
PlanningProblem random_layout(std::uint64_t seed, const LayoutParams& params = {});
LayoutSummary summarize_layout(const PlanningProblem& problem);
std::string describe(const LayoutSummary& summary);

// Why a layout breaks the generator's promises (start or goal within a margin of an
// obstacle at any time of the horizon, overlapping static footprints, non-convex shapes,
// too few or many obstacles), or empty if it keeps them.
std::string layout_defect(const PlanningProblem& problem, const LayoutParams& params = {});

// Distance between two convex polygons (0 if they touch or overlap) [m].
double polygon_gap(const geometry::ConvexPolygon& a, const geometry::ConvexPolygon& b);

}  // namespace helmsman::planner
