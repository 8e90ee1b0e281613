#include "helmsman/vessel/simulator.hpp"

#include <cmath>

namespace helmsman::vessel {

bool is_finite(const VesselState& s) {
  return std::isfinite(s.x_m) && std::isfinite(s.y_m) && std::isfinite(s.psi_rad) &&
         std::isfinite(s.u_mps) && std::isfinite(s.v_mps) && std::isfinite(s.r_radps);
}

VesselSimulator::VesselSimulator(const VesselParams& p, const scenario::Environment& env,
                                 const VesselState& initial, std::uint64_t seed)
    : model_(p.hull),
      thrusters_(p),
      environment_(env, seed),
      sensors_(p.sensors, seed ^ 0x9e3779b97f4a7c15ULL),  // independent stream per component
      state_(initial),
      step_ns_(static_cast<std::int64_t>(std::llround(1e9 / p.integration_rate_hz))),
      step_s_(static_cast<double>(step_ns_) * 1e-9) {
  sensors_.step(time_ns_, state_);
}

void VesselSimulator::step() {
  // Actuators and environment are held over the RK4 step (zero-order hold).
  thrusters_.step(step_s_);
  environment_.step(step_s_);
  const Vector3 tau = thrusters_.tau() + environment_.tau_env(state_.psi_rad);
  VesselState next = model_.step(state_, tau, environment_.current(), step_s_);
  if (is_finite(next)) {
    state_ = next;
  } else {
    ++integration_faults_;  // keep the last good state rather than publish NaN
  }
  time_ns_ += step_ns_;
  sensors_.step(time_ns_, state_);
}

void VesselSimulator::advance_to(std::int64_t t_ns) {
  while (time_ns_ + step_ns_ <= t_ns) step();
}

}  // namespace helmsman::vessel
