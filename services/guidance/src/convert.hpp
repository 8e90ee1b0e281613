#pragma once
// Messages <-> planner core types for the guidance node. Pure functions (no DDS entities,
// no clock): every time is passed in.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "helmsman/bus/types.hpp"
#include "helmsman/planner/problem.hpp"

namespace helmsman::guidance {

struct OwnShip {
  planner::Vec2 position_m;
  std::optional<planner::Vec2> velocity_mps;  // NED, when the state says it is valid
  std::optional<double> heading_rad;          // when valid and finite
};

// Own-ship position/velocity from a state sample; nullopt when the position is not valid
// or not finite (the planner never sees NaN).
std::optional<OwnShip> own_ship(const msg::VesselState& s);

struct ObstacleConversion {
  std::vector<planner::Obstacle> obstacles;
  int rejected = 0;  // non-finite or degenerate entries dropped
};

// Stable planner ids for perception's track ids, so what the planner keeps per vessel (its
// COLREGs encounter) follows the track, not its place in the list.
class TrackIds {
 public:
  // The id of a known track, else a new one; an empty track id gets a new one every time.
  int id_for(const std::string& track);

 private:
  std::map<std::string, int> ids_;
  int next_ = 0;
};

// Obstacles observed age_s ago, moved forward along their velocity to now. The
// uncertainty growth is margin_growth_mps plus the velocity's 1-sigma from the covariance.
// One estimated slower than static_speed_mps is taken as moored: no velocity, no growth
// (its position error is within the safety margin; a growing margin on every moored
// vessel would close the gaps the route runs through within one horizon). Ids: from
// track_ids when given, else the place in the list.
ObstacleConversion obstacles_now(const msg::ObstacleList& list, double age_s,
                                 double margin_growth_mps, double static_speed_mps = 0.0,
                                 TrackIds* track_ids = nullptr);

// Timed trajectory message: plan times are seconds after start_ns.
msg::Trajectory to_trajectory(const planner::Plan& plan, const std::string& vessel_id,
                              std::int64_t start_ns, std::uint64_t plan_id, bool receding);

msg::PlanStatus to_status(const planner::Plan& plan, const std::string& vessel_id,
                          std::int64_t stamp_ns, std::uint64_t plan_id);

msg::SolverStatus to_solver_status(planner::PlanStatus s);

}  // namespace helmsman::guidance
