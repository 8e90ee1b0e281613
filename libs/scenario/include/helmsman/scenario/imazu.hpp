#pragma once
// The 22 Imazu (1987) encounter situations, scaled to model-basin speeds: own ship and one
// to three targets on straight courses at constant speed that would all meet at one point
// at the same time. The geometry only; helmsman-scenario writes it as scenario files and
// plantool's receding benchmark plans through it.
#include <string>
#include <vector>

#include "helmsman/geometry/plane.hpp"
#include "helmsman/scenario/scenario.hpp"

namespace helmsman::scenario {

// One target of a situation: its course relative to the own ship's heading, and whether it
// is the slower vessel the own ship overtakes.
struct ImazuTarget {
  double course_deg = 0.0;  // clockwise from the own ship's heading
  bool overtaken = false;
};

// Situations 1-22, index 0 is situation 1.
const std::vector<std::vector<ImazuTarget>>& imazu_situations();

struct ImazuParams {
  double own_speed_mps = 0.3;    // the own ship's nominal speed
  double speed_ratio = 1.0;      // target speed / own speed
  double overtaken_ratio = 0.5;  // overtaken target's speed / own speed
  double meet_s = 40.0;          // every vessel reaches the meeting point at this time [s]
  double margin_m = 1.0;         // the scenario's safety margin
  double offset_m = 0.0;         // each target's track shifted this far to its starboard
  double heading_deg = 0.0;      // own ship's heading (the whole picture turns with it)
  std::string suffix;            // appended to every scenario name, e.g. "_fast"
};

// One situation laid out: the own ship sails from start through the meeting point to the
// goal (twice as far), the targets as constant-velocity traffic (ids target1, ...).
struct ImazuEncounter {
  std::string name;  // imazu_NN + suffix
  geometry::Pose2 start;
  geometry::Vec2 meeting_m;
  geometry::Vec2 goal_m;
  // The own ship's nominal passage plus 60 s, or 30 s after the last target crossing the
  // goal has left it (margin plus 2 m of hulls), in whole tens.
  double duration_s = 0.0;
  std::vector<TrafficVessel> traffic;
};

// Situation 1..22 (std::out_of_range otherwise).
ImazuEncounter imazu_encounter(int situation, const ImazuParams& p);

// A target on course `t` (relative to the own heading) that reaches `meeting_m` at p.meet_s.
TrafficVessel imazu_target(const ImazuTarget& t, const ImazuParams& p, geometry::Vec2 meeting_m,
                           std::string id);

}  // namespace helmsman::scenario
