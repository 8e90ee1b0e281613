#pragma once
// What a vessel-model fit needs from a run: the vessel's pose (and, when known, its body
// velocities) over time and the thruster set-points commanded meanwhile, taken from a run
// folder's trace.csv and actuators.csv (docs/run-folder.md) whichever writer made it
// (lockstep, DDS or a gateway run).

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "helmsman/runfolder/records.hpp"
#include "helmsman/vessel/actuators.hpp"
#include "helmsman/vessel/params.hpp"

namespace helmsman::vessel_fit {

// The run cannot be fitted: files or columns missing, actuators the vessel does not have,
// too short, or no excitation. The message says which and why.
class FitInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PoseSample {
  double t_s = 0.0, x_m = 0.0, y_m = 0.0, psi_rad = 0.0;
  std::optional<double> u_mps, v_mps, r_radps;  // unknown in some runs
};

// A set-point held from t_s until the next one (the simulator's zero-order hold).
struct CommandSample {
  double t_s = 0.0;
  vessel::ThrusterCommand command;
};

struct ManoeuvreRecord {
  std::vector<PoseSample> poses;        // t_s increasing
  std::vector<CommandSample> commands;  // t_s not decreasing
  // Which thrusters were driven at all (a thrust coefficient is observable only then).
  std::vector<bool> azimuth_driven;  // VesselParams::azimuths order
  bool bow_driven = false;
};

// Builds the record. An unknown actuator value keeps the previous set-point. Throws
// FitInputError when trace or actuators are missing, an azimuth column is absent, there
// are fewer than min_samples poses, or the run has no excitation (no thrust, no change of
// set-point, no turn). Actuator columns: vessel::actuator_names.
ManoeuvreRecord record_from_run(const runfolder::RunFolder& run, const vessel::VesselParams& p,
                                std::size_t min_samples = 40);

}  // namespace helmsman::vessel_fit
