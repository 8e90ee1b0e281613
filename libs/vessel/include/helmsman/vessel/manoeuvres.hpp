#pragma once
// Standard manoeuvres (IMO MSC.137(76) style) on the simulated vessel: turning circle and
// zig-zag. Steering as in nomoto.hpp: delta > 0 = bow to starboard = azimuths at -delta.

#include <cstdint>

#include "helmsman/vessel/params.hpp"

namespace helmsman::vessel {

struct ApproachSettings {
  double surge_speed_rps = 20.0;  // both azimuths
  double settle_s = 40.0;         // straight run before the manoeuvre
};

struct TurningCircleSettings {
  ApproachSettings approach;
  double steering_rad = 0.610865238;  // 35 degrees
  double max_time_s = 300.0;
};

struct TurningCircleResult {
  bool completed = false;  // heading changed by 540 degrees within max_time_s
  double approach_speed_mps = 0.0;
  double advance_m = 0.0;            // along the approach course, execute -> 90 deg change
  double transfer_m = 0.0;           // across the approach course at 90 deg change
  double tactical_diameter_m = 0.0;  // across the approach course at 180 deg change
  double steady_diameter_m = 0.0;    // distance between the 360 and 540 deg positions
  double steady_speed_mps = 0.0;
  double steady_yaw_rate_radps = 0.0;
  double time_to_90_s = 0.0;
  double time_to_180_s = 0.0;
};

struct ZigZagSettings {
  ApproachSettings approach;
  double steering_rad = 0.174532925;        // 10 degrees
  double switch_heading_rad = 0.174532925;  // 10 degrees
  double max_time_s = 200.0;
};

struct ZigZagResult {
  bool completed = false;  // both overshoots observed
  double approach_speed_mps = 0.0;
  double first_overshoot_rad = 0.0;  // peak heading change beyond the first switch angle
  double second_overshoot_rad = 0.0;
  double time_to_first_switch_s = 0.0;  // initial turning time
  double first_overshoot_time_s = 0.0;  // first switch -> first heading peak
  int switches = 0;
};

TurningCircleResult turning_circle(const VesselParams& p, const TurningCircleSettings& s);
ZigZagResult zigzag(const VesselParams& p, const ZigZagSettings& s);

}  // namespace helmsman::vessel
