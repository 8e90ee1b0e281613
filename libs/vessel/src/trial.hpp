#pragma once
// Shared pieces of the offline sea trials (identification, manoeuvres). Internal header.

#include <cmath>
#include <cstdint>

#include "helmsman/vessel/simulator.hpp"

namespace helmsman::vessel::trial {

// Steering delta > 0 turns the bow to starboard: all azimuths at -delta.
inline ThrusterCommand steering_command(const VesselParams& p, double speed_rps, double delta_rad) {
  ThrusterCommand c;
  c.azimuths.assign(p.azimuths.size(), AzimuthCommand{speed_rps, -delta_rad});
  return c;
}

inline std::int64_t seconds_to_ns(double s) {
  return static_cast<std::int64_t>(std::llround(s * 1e9));
}

// Vessel at rest heading north at the origin, then run straight until steady surge.
inline VesselSimulator approach(const VesselParams& p, const scenario::Environment& env,
                                double speed_rps, double settle_s, std::uint64_t seed) {
  VesselSimulator sim(p, env, VesselState{}, seed);
  sim.command(steering_command(p, speed_rps, 0.0));
  sim.advance_to(seconds_to_ns(settle_s));
  return sim;
}

inline double speed_over_ground(const VesselState& s) { return std::hypot(s.u_mps, s.v_mps); }

// Continuous heading from wrapped samples.
class HeadingUnwrapper {
 public:
  explicit HeadingUnwrapper(double psi0) : last_(psi0), total_(psi0) {}
  double operator()(double psi) {
    total_ += wrap_angle(psi - last_);
    last_ = psi;
    return total_;
  }

 private:
  double last_, total_;
};

}  // namespace helmsman::vessel::trial
