// Source of the situations (targets' courses relative to the own ship's heading; the own
// ship heads north): Imazu, H. (1987), as tabulated in Sawada, Sato and Majima (2021),
// "Automatic ship collision avoidance using deep reinforcement learning with LSTM in
// continuous action spaces", J. Mar. Sci. Technol. 26; read here from two public
// reimplementations (the TUD-RL Imazu environments and an IR-SIM Imazu generator's
// "Table 4"), which agree on every situation except 12 and 22, where the first repeats
// situation 15 as 22; we follow the table. Situations 5 and 8 are the same in both
// (head-on plus crossing from starboard). Overtaken targets sail at 0.7 of the own ship's
// speed in both; here at 0.5 (ImazuParams::overtaken_ratio), the others at the own ship's
// speed (speed_ratio 1).
#include "helmsman/scenario/imazu.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace helmsman::scenario {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

geometry::Vec2 along(double d, double h_rad) { return {d * std::cos(h_rad), d * std::sin(h_rad)}; }

}  // namespace

const std::vector<std::vector<ImazuTarget>>& imazu_situations() {
  static const std::vector<std::vector<ImazuTarget>> s{
      {{180}},                    // 1 head-on
      {{-90}},                    // 2 crossing from starboard
      {{0, true}},                // 3 overtaking
      {{45}},                     // 4 crossing from port
      {{180}, {-90}},             // 5
      {{-10}, {-45}},             // 6
      {{0, true}, {-45}},         // 7
      {{180}, {-90}},             // 8 (as 5 in the source)
      {{-90}, {-30}},             // 9
      {{-90}, {15}},              // 10
      {{90}, {-30}},              // 11
      {{180}, {10}, {-45}},       // 12
      {{180}, {10}, {45}},        // 13
      {{-90}, {-10}, {-45}},      // 14
      {{0, true}, {-90}, {-45}},  // 15
      {{90}, {-90}, {45}},        // 16
      {{0, true}, {10}, {-45}},   // 17
      {{-135}, {-15}, {-30}},     // 18
      {{-135}, {15}, {-15}},      // 19
      {{0, true}, {-90}, {-15}},  // 20
      {{-90}, {15}, {-15}},       // 21
      {{0, true}, {-90}, {-30}},  // 22
  };
  return s;
}

TrafficVessel imazu_target(const ImazuTarget& t, const ImazuParams& p, geometry::Vec2 meeting_m,
                           std::string id) {
  const double course = p.heading_deg * kDeg + t.course_deg * kDeg;
  const double speed = p.own_speed_mps * (t.overtaken ? p.overtaken_ratio : p.speed_ratio);
  // Back along its course from the meeting point, then to its starboard: (-sin c, cos c).
  geometry::Vec2 start = along(-speed * p.meet_s, course);
  start.x += meeting_m.x - p.offset_m * std::sin(course);
  start.y += meeting_m.y + p.offset_m * std::cos(course);
  TrafficVessel v;
  v.id = std::move(id);
  v.vessel_class = VesselClass::kTugboat;
  v.start = {start.x, start.y, std::remainder(course, 2.0 * std::numbers::pi)};
  v.motion = TrafficVessel::Motion::kConstantVelocity;
  v.velocity_north_mps = speed * std::cos(course);
  v.velocity_east_mps = speed * std::sin(course);
  return v;
}

// When a constant-velocity target last leaves the circle of `radius_m` about `p` (0 when its
// track never enters it).
double leaves_circle_s(const TrafficVessel& v, geometry::Vec2 p, double radius_m) {
  const double vx = v.velocity_north_mps, vy = v.velocity_east_mps;
  const double speed2 = vx * vx + vy * vy;
  if (speed2 <= 0.0) return 0.0;
  const double rx = p.x - v.start.x, ry = p.y - v.start.y;
  const double t_closest = (rx * vx + ry * vy) / speed2;
  const double miss2 = rx * rx + ry * ry - t_closest * t_closest * speed2;
  if (miss2 >= radius_m * radius_m) return 0.0;
  return std::max(0.0, t_closest + std::sqrt((radius_m * radius_m - miss2) / speed2));
}

ImazuEncounter imazu_encounter(int situation, const ImazuParams& p) {
  const auto& targets = imazu_situations().at(static_cast<std::size_t>(situation - 1));
  const double own_heading = p.heading_deg * kDeg;
  const double run_m = p.own_speed_mps * p.meet_s;  // start to meeting point
  ImazuEncounter e;
  char name[64];
  std::snprintf(name, sizeof name, "imazu_%02d%s", situation, p.suffix.c_str());
  e.name = name;
  e.start = {0.0, 0.0, own_heading};
  e.meeting_m = along(run_m, own_heading);
  e.goal_m = along(2.0 * run_m, own_heading);
  double duration_s = 2.0 * run_m / p.own_speed_mps + 60.0;
  for (const auto& t : targets) {
    e.traffic.push_back(
        imazu_target(t, p, e.meeting_m, "target" + std::to_string(e.traffic.size() + 1)));
    // A target crossing the goal (an overtaken one on the own ship's track) holds it until
    // it has passed: time to arrive after it clears the margin and both hulls.
    const double clear_s = leaves_circle_s(e.traffic.back(), e.goal_m, p.margin_m + 2.0);
    duration_s = std::max(duration_s, clear_s + 30.0);
  }
  e.duration_s = std::ceil(duration_s / 10.0) * 10.0;
  return e;
}

}  // namespace helmsman::scenario
