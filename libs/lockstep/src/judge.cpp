#include "helmsman/lockstep/judge.hpp"

namespace helmsman::lockstep {

std::string failure_reason(const RunOutcome& o) {
  const double floor = o.safety_margin_m - o.clearance_tolerance_m;
  if (!o.goal_reached) {
    return "goal not reached within " + std::to_string(o.duration_s) + " s (" +
           std::to_string(o.final_goal_error_m) + " m short)";
  }
  if (o.collisions > 0) return std::to_string(o.collisions) + " collision(s)";
  if (o.min_clearance_m < floor) {
    return "clearance " + std::to_string(o.min_clearance_m) + " m below margin " +
           std::to_string(o.safety_margin_m) + " m - tolerance";
  }
  return {};
}

}  // namespace helmsman::lockstep
