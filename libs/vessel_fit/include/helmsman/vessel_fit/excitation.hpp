#pragma once
// An identification trial on the simulated vessel: an open-loop excitation manoeuvre
// (surge steps, zig-zag, differential thrust, bow-thruster pulses, tight and gentle turns,
// coasting) flown in
// lockstep with the simulator (libs/vessel) and recorded as a run folder (source
// "lockstep"), the state at the control rate and the commanded set-points, exactly as
// the lockstep runner records a scenario. What `helmsman-simtool excite` writes and what
// the fit tests fit.

#include <cstdint>

#include "helmsman/runfolder/records.hpp"
#include "helmsman/vessel/actuators.hpp"
#include "helmsman/vessel/params.hpp"

namespace helmsman::vessel_fit {

struct ExcitationSettings {
  double control_rate_hz = 20.0;
  double duration_s = 170.0;  // one pass of the schedule; it repeats if longer
  // Record what the sensor model measures (noise, rates, latency of the vessel file)
  // instead of the true state.
  bool measured_state = false;
  std::uint64_t seed = 1;
};

// The set-points of the manoeuvre at time t_s for a vessel with this many azimuths
// (port and starboard alike but for the differential-thrust legs).
vessel::ThrusterCommand excitation_command(const vessel::VesselParams& p, double t_s);

runfolder::RunFolder excitation_run(const vessel::VesselParams& p, const ExcitationSettings& s);

}  // namespace helmsman::vessel_fit
