#include "helmsman/mission/mission.hpp"

#include <cmath>
#include <cstdio>

#include "helmsman/scenario/pieces.hpp"

namespace helmsman::mission {
namespace {

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string point(geometry::Vec2 p) { return "(" + metres(p.x) + ", " + metres(p.y) + ")"; }

// The planner's rule (planner validation): a static obstacle blocks a point nearer to it
// than the margin.
void check_clear(const std::string& what, geometry::Vec2 p, double margin_m,
                 const std::vector<scenario::StaticObstacle>& obstacles,
                 std::vector<std::string>& out) {
  for (const auto& v : scenario::margin_violations(p, margin_m, obstacles)) {
    out.push_back(what + " " + point(p) + " is " + metres(v.distance_m) + " m from obstacle '" +
                  v.obstacle->id + "', inside the " + metres(margin_m) + " m safety margin");
  }
}

}  // namespace

MissionFile read_mission_file(config::Reader& r) {
  MissionFile f;
  if (r.has("id")) {
    f.id = r.text("id");
    if (f.id->empty()) r.fail("id", "must not be empty");
  }
  f.goal = scenario::read_point(r.child("goal"));
  if (r.has("waypoints")) {
    for (auto& w : r.children("waypoints")) f.waypoints.push_back(scenario::read_point(w));
  }
  if (r.has("nominal_speed_mps")) f.nominal_speed_mps = r.number("nominal_speed_mps");
  if (r.has("safety_margin_m")) f.safety_margin_m = r.number("safety_margin_m");
  if (r.has("goal_tolerance_m")) f.goal_tolerance_m = r.number("goal_tolerance_m");
  if (r.has("obstacles")) {
    for (auto& o : r.children("obstacles")) f.obstacles.push_back(scenario::read_obstacle(o));
  }
  r.finish();
  return f;
}

MissionFile load_mission_file(const std::string& path) {
  auto r = config::Reader::load_file(path);
  return read_mission_file(r);
}

MissionContext context_of(const scenario::Scenario& s) {
  MissionContext c;
  c.nominal_speed_mps = s.nominal_speed_mps;
  c.safety_margin_m = s.safety_margin_m;
  c.obstacles = s.obstacles;
  return c;
}

Mission complete(const MissionFile& file, const MissionContext& context, std::string default_id) {
  Mission m;
  m.id = file.id.value_or(std::move(default_id));
  m.goal = file.goal;
  m.waypoints = file.waypoints;
  m.nominal_speed_mps = file.nominal_speed_mps.value_or(context.nominal_speed_mps);
  m.safety_margin_m = file.safety_margin_m.value_or(context.safety_margin_m);
  m.goal_tolerance_m = file.goal_tolerance_m.value_or(context.goal_tolerance_m);
  return m;
}

std::vector<std::string> problems(const Mission& m,
                                  const std::vector<scenario::StaticObstacle>& obstacles) {
  std::vector<std::string> out;
  if (m.id.empty()) out.push_back("the mission id is empty");
  const bool margin_ok = std::isfinite(m.safety_margin_m) && m.safety_margin_m >= 0.0;
  if (!margin_ok) out.push_back("the safety margin must be a finite number >= 0 m");
  if (!std::isfinite(m.nominal_speed_mps) || m.nominal_speed_mps <= 0.0) {
    out.push_back("the nominal speed must be a finite number > 0 m/s");
  }
  if (!std::isfinite(m.goal_tolerance_m) || m.goal_tolerance_m <= 0.0) {
    out.push_back("the goal tolerance must be a finite number > 0 m");
  }
  const bool goal_finite = geometry::is_finite(m.goal);
  if (!goal_finite) out.push_back("the goal is not finite");
  for (std::size_t i = 0; i < m.waypoints.size(); ++i) {
    if (!geometry::is_finite(m.waypoints[i])) {
      out.push_back("way-point " + std::to_string(i + 1) + " is not finite");
    } else if (margin_ok) {
      check_clear("way-point " + std::to_string(i + 1), m.waypoints[i], m.safety_margin_m,
                  obstacles, out);
    }
  }
  if (goal_finite && margin_ok) check_clear("the goal", m.goal, m.safety_margin_m, obstacles, out);
  return out;
}

}  // namespace helmsman::mission
