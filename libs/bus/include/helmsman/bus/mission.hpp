#pragma once
// A mission sample, filled in one call by its publishers (the simulator from its scenario,
// the operator's helmsman-missiontool). The reference start pose is the caller's.
#include <helmsman/msg/guidance.h>

#include <string>

namespace helmsman::bus {

// goal and each way-point: anything with x, y (NED [m]); every way-point at the nominal
// speed.
template <class Point, class Points>
msg::Mission mission(const std::string& vessel_id, const msg::MessageHeader& h,
                     const std::string& mission_id, const Point& goal, const Points& waypoints,
                     double nominal_speed_mps, double safety_margin_m, double goal_tolerance_m) {
  msg::Mission m;
  m.vessel_id(vessel_id);
  m.header(h);
  m.mission_id(mission_id);
  m.goal().x(goal.x);
  m.goal().y(goal.y);
  for (const auto& p : waypoints) {
    msg::Waypoint w;
    w.position().x(p.x);
    w.position().y(p.y);
    w.speed(nominal_speed_mps);
    m.waypoints().push_back(w);
  }
  m.nominal_speed(nominal_speed_mps);
  m.safety_margin(safety_margin_m);
  m.goal_tolerance(goal_tolerance_m);
  return m;
}

}  // namespace helmsman::bus
