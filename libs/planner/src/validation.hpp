#pragma once

#include <optional>
#include <string>

#include "helmsman/planner/problem.hpp"

namespace helmsman::planner::detail {

inline constexpr int kMaxSteps = 2000;

// Why the problem cannot be planned (NaN, non-positive limits, start or goal blocked...),
// or nullopt if it is well formed.
std::optional<std::string> invalid_reason(const PlanningProblem& problem);

}  // namespace helmsman::planner::detail
