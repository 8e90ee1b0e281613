#pragma once
// One simulated vessel: hull model, thrusters, environment and sensors advanced together
// at the fixed internal rate, independent of any publishing rate. Time is passed in.

#include <cstdint>

#include "helmsman/scenario/scenario.hpp"
#include "helmsman/vessel/actuators.hpp"
#include "helmsman/vessel/environment.hpp"
#include "helmsman/vessel/fossen_model.hpp"
#include "helmsman/vessel/sensors.hpp"

namespace helmsman::vessel {

class VesselSimulator {
 public:
  VesselSimulator(const VesselParams& p, const scenario::Environment& env,
                  const VesselState& initial, std::uint64_t seed);

  void command(const ThrusterCommand& cmd) { thrusters_.command(cmd); }
  // Integrates whole internal steps until time_ns() reaches t_ns (never goes back).
  void advance_to(std::int64_t t_ns);
  // Exactly one internal step.
  void step();

  std::int64_t time_ns() const { return time_ns_; }
  std::int64_t step_ns() const { return step_ns_; }
  const VesselState& truth() const { return state_; }
  const MeasuredState& measured() const { return sensors_.measured(); }
  const ThrusterSet& thrusters() const { return thrusters_; }
  const CommandDiagnostics& command_diagnostics() const { return thrusters_.diagnostics(); }
  // Steps whose result was not finite and was discarded (should stay 0).
  std::uint64_t integration_faults() const { return integration_faults_; }
  const FossenModel& model() const { return model_; }

 private:
  FossenModel model_;
  ThrusterSet thrusters_;
  EnvironmentModel environment_;
  SensorModel sensors_;
  VesselState state_;
  std::int64_t time_ns_ = 0;
  std::int64_t step_ns_;
  double step_s_;
  std::uint64_t integration_faults_ = 0;
};

bool is_finite(const VesselState& s);

}  // namespace helmsman::vessel
