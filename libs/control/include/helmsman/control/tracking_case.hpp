#pragma once
// Lockstep closed loop for evaluation: libs/vessel's VesselSimulator and a
// TrackingController advanced together in simulated time (deterministic, no clock, many
// times faster than real time), logged and scored with the KPI module.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "helmsman/control/kpi.hpp"
#include "helmsman/control/state_estimator.hpp"
#include "helmsman/control/tracking_controller.hpp"
#include "helmsman/scenario/scenario.hpp"
#include "helmsman/vessel/params.hpp"
#include "helmsman/vessel/sensors.hpp"

namespace helmsman::vessel {
class VesselSimulator;
}

namespace helmsman::control {

struct TrackingCase {
  TrajectorySpec trajectory;
  std::vector<Polygon> obstacles;
  double control_rate_hz = 20.0;
  double vessel_radius_m = 0.0;  // for the clearance KPI
  scenario::Environment environment;
  bool measured_state = false;  // controller sees the sensor model instead of the truth
  // With measured_state: the controller sees the StateEstimator's output (as in the
  // ControlLoop), not the raw sensor state. Parameters: nullopt = from the vessel's sensors.
  bool estimate_state = true;
  std::optional<StateEstimatorParams> estimator;
  std::uint64_t seed = 1;
};

// Paper-like: 0.2 m/s, straight legs and 90 / 45 degree turns of 1.5 m radius past two
// box obstacles, goal held for 20 s; the vessel starts on the path at speed.
TrackingCase paper_like_case();

struct TrackingRun {
  RunLog log;
  Kpis kpis;
  double max_residual_norm = 0.0;  // largest unallocated |tau| (MPC)
  int solver_not_converged = 0;
  int steps = 0;
  // What the controller saw minus the truth, RMS over the run (position per axis [m],
  // heading [rad], sway [m/s], yaw rate [rad/s]); zero with the true state.
  double seen_position_rms_m = 0.0, seen_heading_rms_rad = 0.0, seen_sway_rms_mps = 0.0,
         seen_yaw_rate_rms_radps = 0.0;
};

// `on_step` (optional) runs around every controller update, e.g. to time it.
using StepHook = std::function<ControlOutput(const std::function<ControlOutput()>&)>;
TrackingRun run_tracking_case(const TrackingCase& c, const vessel::VesselParams& vessel,
                              TrackingController& controller, const StepHook& on_step = {});

// Vessel state as the controller sees it from the sensor model (body velocity from the
// GNSS velocity over ground rotated by the heading).
vessel::VesselState from_measured(const vessel::MeasuredState& m);

// The actuator columns of a run log of this vessel (per azimuth speed and angle, bow PWM)
// and one sample of the simulator in that order.
std::vector<std::string> actuator_names(const vessel::VesselParams& vessel);
RunSample run_sample(const vessel::VesselSimulator& sim, double t_s);

}  // namespace helmsman::control
