#pragma once
// A fixed trajectory flown closed loop for evaluation: libs/vessel's VesselSimulator and the
// ControlLoop (what helmsman-control and the lockstep runner fly: failsafe, estimator,
// tracker, station keeping at the end) advanced together in simulated time
// (deterministic, no clock, many times faster than real time), scored with the KPI module.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "helmsman/control/control_loop.hpp"
#include "helmsman/control/kpi.hpp"
#include "helmsman/scenario/scenario.hpp"
#include "helmsman/vessel/params.hpp"
#include "helmsman/vessel/sensors.hpp"

namespace helmsman::vessel {
class VesselSimulator;
}

namespace helmsman::control {

struct TrackingCase {
  TrajectorySpec trajectory;
  std::vector<geometry::Polygon> obstacles;
  double control_rate_hz = 20.0;
  double vessel_radius_m = 0.0;  // for the clearance KPI
  scenario::Environment environment;
  // The loop sees the sensor model instead of the truth, through its state estimator
  // unless ControlLoopParams::estimator is disabled.
  bool measured_state = false;
  std::uint64_t seed = 1;
};

// Paper-like: 0.2 m/s, straight legs and 90 / 45 degree turns of 1.5 m radius past two
// box obstacles, goal held for 20 s; the vessel starts on the path at speed.
TrackingCase paper_like_case();

struct TrackingRun {
  RunLog log;
  // max_path_deviation_m: while tracking (as libs/scoring counts it); the rest over the run.
  Kpis kpis;
  double max_hold_deviation_m = 0.0;  // from the path while holding (station keeping) [m]
  double max_residual_norm = 0.0;     // largest unallocated |tau| (MPC)
  int solver_not_converged = 0;
  int steps = 0;
  int hold_steps = 0;  // control periods not tracking (no fix yet, station keeping at the end)
  // What the controller saw minus the truth, RMS over the periods with a state (position per axis
  // [m], heading [rad], sway [m/s], yaw rate [rad/s]); zero with the true state.
  double seen_position_rms_m = 0.0, seen_heading_rms_rad = 0.0, seen_sway_rms_mps = 0.0,
         seen_yaw_rate_rms_radps = 0.0;
};

// `on_step` (optional) runs around every control period, e.g. to time it. The vessel is
// loop.vessel.
using StepHook = std::function<ControlStep(const std::function<ControlStep()>&)>;
TrackingRun run_tracking_case(const TrackingCase& c, const ControlLoopParams& loop,
                              const StepHook& on_step = {});

// Vessel state as the controller sees it from the sensor model (libs/vessel).
using vessel::from_measured;
// What a controller sees of the simulated vessel: the truth, or the sensor model once it
// has a position fix and a heading (nullopt before).
std::optional<vessel::VesselState> observed_state(const vessel::VesselSimulator& sim,
                                                  bool measured);

// The actuator columns of a run log of this vessel (per azimuth speed and angle, bow PWM)
// and one sample of the simulator in that order.
using vessel::actuator_names;
RunSample run_sample(const vessel::VesselSimulator& sim, double t_s);

}  // namespace helmsman::control
