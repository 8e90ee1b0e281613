#pragma once
// A cheap collision-free path used only to pick the initial incumbent's obstacle faces:
// the shortest path in the visibility graph of the inflated static obstacles, walked at
// the nominal speed.

#include <optional>
#include <vector>

#include "helmsman/planner/problem.hpp"

namespace helmsman::planner::detail {

// Corners of the polygon pushed outwards by margin_m (sharp offset).
ConvexPolygon offset_polygon(const ConvexPolygon& polygon, double margin_m);

// Which side of each obstacle the seed must take (relative to the route start -> goal).
enum class PassSide { any, left, right };

// Samples k = 0..N of the seed path, or nullopt if the graph has no path. sides (one per
// obstacle, or empty) forces a homotopy: a wall from the obstacle to far away on the other
// side blocks the graph there.
std::optional<std::vector<Vec2>> geometric_seed(const PlanningProblem& problem,
                                                double extra_margin_m,
                                                const std::vector<PassSide>& sides = {});

// Corners of the shortest route start -> goal round the static obstacles inflated by the
// safety margin plus extra_margin_m (start and goal excluded; empty if the line is free or
// no route exists). Near the start or goal an obstacle is inflated less, so they stay out.
std::vector<Vec2> route_corners(const PlanningProblem& problem, double extra_margin_m);

}  // namespace helmsman::planner::detail
