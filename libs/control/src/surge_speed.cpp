#include "helmsman/control/surge_speed.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace helmsman::control {

SurgeSpeedController::SurgeSpeedController(const SurgeSpeedParams& p) : p_(p) {
  if (!(p.thrust_coefficient_ns2 > 0.0) || p.thruster_count < 1 || !(p.max_propeller_rps > 0.0)) {
    throw std::invalid_argument("surge speed: thrust model must be positive");
  }
}

double SurgeSpeedController::feedforward_n(double u) const {
  return p_.surge_damping_ns_per_m * u + p_.surge_quadratic_ns2_per_m2 * u * std::abs(u);
}

double SurgeSpeedController::update(double u_ref, double lag_m, double u, double dt, double limit) {
  const double corr = std::clamp(p_.along_track_gain_per_s * lag_m, -p_.max_speed_correction_mps,
                                 p_.max_speed_correction_mps);
  setpoint_mps_ = std::clamp(std::min(u_ref + corr, limit), p_.min_speed_mps, p_.max_speed_mps);
  const double err = setpoint_mps_ - u;
  const double k = p_.thrust_coefficient_ns2 * p_.thruster_count;
  const double f_max = k * p_.max_propeller_rps * p_.max_propeller_rps;
  const double raw = feedforward_n(setpoint_mps_) + p_.kp_n_per_mps * err + integral_n_;
  const double force = std::clamp(raw, -f_max, f_max);
  if (force == raw || (raw > force) != (err > 0.0)) {
    integral_n_ =
        std::clamp(integral_n_ + p_.ki_n_per_m * err * dt, -p_.max_integral_n, p_.max_integral_n);
  }
  return std::copysign(std::sqrt(std::abs(force) / k), force);
}

}  // namespace helmsman::control
