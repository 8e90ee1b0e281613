#pragma once
// Vessel model identification by simulation-error minimisation: the 3-DOF model
// (libs/vessel) is flown through the recorded thruster set-points, from the recorded state
// at the start of each window (multiple shooting: short windows keep a model that is still
// far off from drifting into another part of the state space), and the weighted squared
// difference between simulated and recorded pose and velocity is minimised over the
// hull's damping, the thrust coefficients and optionally the added mass with NLopt's
// bounded derivative-free BOBYQA; then once more from there on longer windows, which see
// more of the slow surge and yaw decay and weigh each window's noisy start state less.
// Pure: simulated time only, no clock, no I/O.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "helmsman/vessel/params.hpp"
#include "helmsman/vessel_fit/record.hpp"

namespace helmsman::vessel_fit {

struct FitSettings {
  double window_s = 8.0;          // simulation window (multiple shooting)
  double window_overlap = 0.5;    // the share of a window the next one starts inside
  double refine_window_s = 16.0;  // second stage's window; 0 (or <= window_s): none
  // The hull's RK4 step (a whole number of the vessel's integration steps; the actuators
  // run at the vessel's rate and their force is averaged over it). The hull's time
  // constants are seconds; 25 ms is four times faster than the simulator's 5 ms and
  // changes the fitted values by far less than the noise does.
  double step_s = 0.025;
  // Residual scales (typical measurement noise): each residual is divided by its scale.
  double position_scale_m = 0.1;
  double heading_scale_rad = 0.02;
  double speed_scale_mps = 0.02;
  double yaw_rate_scale_radps = 0.005;
  bool use_velocities = true;  // include u, v, r residuals where the trace has them
  bool fit_added_mass = false;
  // Bounds of every parameter as a multiple of its start value (scale, see FitParameter).
  double lower_factor = 0.1;
  double upper_factor = 10.0;
  double initial_step = 0.1;  // first trust-region radius, relative
  double xtol_rel = 1e-6;
  int max_evaluations = 4000;
};

// One fitted value, keyed as in the vessel file: d11_ns_per_m, n_rr_nms2, ...; a per-azimuth
// key is prefixed by the azimuth id: starboard.thrust_coefficient_ns2.
struct FittedValue {
  std::string key;
  double start = 0.0;
  double fitted = 0.0;
};

struct FitErrors {
  double cost = 0.0;  // mean weighted squared residual per sample
  double rms_position_m = 0.0;
  double rms_heading_rad = 0.0;
  double rms_speed_mps = 0.0;  // u and v, over the samples that have them (0 without)
  double rms_yaw_rate_radps = 0.0;
};

struct FitResult {
  vessel::VesselParams fitted;
  std::vector<FittedValue> values;
  std::vector<std::string> held;  // keys left at the start value: their thruster never ran
  FitErrors start_errors, errors;
  int evaluations = 0;
  int improvements = 0;     // evaluations that lowered the best cost
  std::string stop_reason;  // NLopt's result, e.g. "xtol_reached"
  bool converged = false;   // NLopt stopped on a tolerance (not on the evaluation limit)
  std::size_t windows = 0, samples = 0;
};

struct FitProgress {
  int evaluations = 0;
  double best_cost = 0.0;
};
using ProgressSink = std::function<void(const FitProgress&)>;

// Throws FitInputError when no window holds enough samples.
FitResult fit_vessel(const ManoeuvreRecord& record, const vessel::VesselParams& start,
                     const FitSettings& settings = {}, const ProgressSink& progress = {});

// The errors of a given model on a record (the same windows and weights as the fit).
FitErrors simulation_errors(const ManoeuvreRecord& record, const vessel::VesselParams& p,
                            const FitSettings& settings = {});

}  // namespace helmsman::vessel_fit
