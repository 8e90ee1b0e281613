#pragma once
// Line-of-sight path following: heading reference towards a point one look-ahead distance
// down the path from the closest point, optionally with integral action on the cross-track
// error (ILOS, rejects a steady drift) and compensated for the measured sideslip.

#include <cstddef>

#include "helmsman/control/trajectory.hpp"

namespace helmsman::control {

struct LosParams {
  double lookahead_m = 0.5;  // look-ahead distance Delta (the least)
  // Delta grows with the speed to at least lookahead_time_s * u: the cross-track error
  // then decays with the same time constant at any speed (a fixed 0.5 m made the loop
  // weave at 0.45 m/s, 0.25 m off the path); 0 = fixed distance.
  double lookahead_time_s = 3.0;
  // Turn anticipation: the path direction is taken ahead of the closest point, at least
  // tangent_preview_m and tangent_preview_time_s at the vessel's speed (the yaw lag is a
  // time, so the distance it needs grows with the speed; a fixed 0.2 m left the vessel
  // 0.13 m outside a turn at 0.45 m/s, and steering back to the path swung the heading 5 %
  // past the new course). 0 s = a fixed distance.
  double tangent_preview_m = 0.2;
  double tangent_preview_time_s = 1.5;
  // ... and averaged over +- tangent_chord_m about that point (the chord's direction): a
  // refined plan has centimetre kinks (on one paper incumbent a 3.5 cm segment ran 80
  // degrees off the path, and the heading reference swung with it for a second). 0 = the
  // segment's own direction.
  double tangent_chord_m = 0.2;
  double integral_gain_per_s = 0.0;          // ILOS: cross-track integral rate, 0 = plain LOS
  double max_integral_m = 0.5;               // clamp of the integrated cross-track term
  double min_speed_for_sideslip_mps = 0.05;  // below this the sideslip is not compensated
  std::size_t search_back_segments = 5;      // closest-point search window around the
  std::size_t search_ahead_segments = 80;    // previous one (no jumps across the path)
};

struct LosOutput {
  double heading_ref_rad = 0.0;
  double course_ref_rad = 0.0;  // before sideslip compensation
  double cross_track_m = 0.0;   // > 0 to starboard of the path
  double along_m = 0.0;
  double path_tangent_rad = 0.0;
};

class LosGuidance {
 public:
  explicit LosGuidance(const LosParams& p);
  // Position in NED, body velocity (u, v) for the sideslip; dt_s for the integral.
  LosOutput update(const Trajectory& path, double x_m, double y_m, double u_mps, double v_mps,
                   double dt_s);
  void reset();

 private:
  LosParams p_;
  std::size_t segment_ = 0;
  double integral_m_ = 0.0;
  bool primed_ = false;
};

}  // namespace helmsman::control
