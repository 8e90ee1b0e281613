#pragma once
// An operator's mission for a running stack, as on a real boat: a new goal (and way-points,
// speed, margin) sent while the services run. The mission file has the scenario file's
// vocabulary:
//
//   id: survey-2                      # optional; default: the sender names it
//   goal: {x_m: 12.0, y_m: 3.0}       # NED [m], required
//   waypoints: [{x_m: 6.0, y_m: 1.0}] # optional, in order before the goal
//   nominal_speed_mps: 0.3            # optional; default: the scenario's
//   safety_margin_m: 1.0              # optional; default: the scenario's
//   goal_tolerance_m: 0.5             # optional; default 0.5
//   obstacles: [...]                  # optional static obstacles (the scenario's format),
//                                     # checked along with the scenario's
//
// Validation refuses what the planner cannot take: a non-finite number, a speed <= 0, a
// negative margin, and a goal or way-point inside a static obstacle's safety margin (the
// planner's own rule: nearer to the obstacle than the margin).

#include <optional>
#include <string>
#include <vector>

#include "helmsman/geometry/plane.hpp"
#include "helmsman/scenario/scenario.hpp"

namespace helmsman::mission {

struct Mission {
  std::string id;
  geometry::Vec2 goal;
  std::vector<geometry::Vec2> waypoints;
  double nominal_speed_mps = 0.3;
  double safety_margin_m = 0.0;
  double goal_tolerance_m = 0.5;
};

// A mission file as written: what it leaves out comes from the running scenario.
struct MissionFile {
  std::optional<std::string> id;
  geometry::Vec2 goal;
  std::vector<geometry::Vec2> waypoints;
  std::optional<double> nominal_speed_mps, safety_margin_m, goal_tolerance_m;
  std::vector<scenario::StaticObstacle> obstacles;
};

// Strict reader: an unknown key, a missing goal or a wrong type throws config::ConfigError.
MissionFile load_mission_file(const std::string& path);
MissionFile read_mission_file(config::Reader& r);

// What an operator's mission is completed from and checked against.
struct MissionContext {
  double nominal_speed_mps = 0.3;
  double safety_margin_m = 0.0;
  double goal_tolerance_m = 0.5;
  std::vector<scenario::StaticObstacle> obstacles;
};
MissionContext context_of(const scenario::Scenario& s);

// The file's values where it gives them, the context's otherwise. Check the result against
// the context's obstacles and the file's own (both).
Mission complete(const MissionFile& file, const MissionContext& context, std::string default_id);

// Every reason the mission cannot be sent, in words (empty: valid).
std::vector<std::string> problems(const Mission& m,
                                  const std::vector<scenario::StaticObstacle>& obstacles);

}  // namespace helmsman::mission
