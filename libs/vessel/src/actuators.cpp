#include "helmsman/vessel/actuators.hpp"

#include <algorithm>
#include <cmath>

namespace helmsman::vessel {

double slew(double current, double target, double max_rate, double dt_s, double lo, double hi) {
  const double max_delta = max_rate * dt_s;
  const double next = current + std::clamp(target - current, -max_delta, max_delta);
  return std::clamp(next, lo, hi);
}

void AzimuthThruster::step(const AzimuthCommand& sp, double dt_s) {
  speed_rps_ =
      slew(speed_rps_, sp.speed_rps, p_.speed_rate_rps2, dt_s, -p_.max_speed_rps, p_.max_speed_rps);
  angle_rad_ =
      slew(angle_rad_, sp.angle_rad, p_.angle_rate_radps, dt_s, p_.min_angle_rad, p_.max_angle_rad);
}

double AzimuthThruster::thrust_n() const {
  return p_.thrust_coefficient_ns2 * speed_rps_ * std::abs(speed_rps_);
}

Vector3 AzimuthThruster::tau() const {
  const double f = thrust_n();
  const double fx = f * std::cos(angle_rad_), fy = f * std::sin(angle_rad_);
  return {fx, fy, p_.x_m * fy - p_.y_m * fx};
}

void TunnelThruster::step(double sp, double dt_s) {
  pwm_ = slew(pwm_, sp, p_.pwm_rate_per_s, dt_s, -p_.max_pwm, p_.max_pwm);
}

Vector3 TunnelThruster::tau() const {
  const double fy = p_.thrust_per_pwm_n * pwm_;
  return {0.0, fy, p_.x_m * fy};
}

ThrusterSet::ThrusterSet(const VesselParams& p) : bow_(p.bow_thruster) {
  for (const auto& a : p.azimuths) azimuths_.emplace_back(a);
  setpoint_.azimuths.resize(azimuths_.size());
}

double ThrusterSet::sanitise(double value, double previous, double lo, double hi) {
  if (!std::isfinite(value)) {
    ++diag_.non_finite_rejected;
    return previous;
  }
  if (value < lo || value > hi) {
    ++diag_.out_of_range_clamped;
    return std::clamp(value, lo, hi);
  }
  return value;
}

void ThrusterSet::command(const ThrusterCommand& cmd) {
  if (cmd.azimuths.size() != azimuths_.size()) {
    ++diag_.wrong_size_rejected;
    return;
  }
  for (std::size_t i = 0; i < azimuths_.size(); ++i) {
    const auto& p = azimuths_[i].params();
    auto& sp = setpoint_.azimuths[i];
    sp.speed_rps =
        sanitise(cmd.azimuths[i].speed_rps, sp.speed_rps, -p.max_speed_rps, p.max_speed_rps);
    sp.angle_rad =
        sanitise(cmd.azimuths[i].angle_rad, sp.angle_rad, p.min_angle_rad, p.max_angle_rad);
  }
  const double max_pwm = bow_.params().present ? bow_.params().max_pwm : 0.0;
  setpoint_.bow_pwm = sanitise(cmd.bow_pwm, setpoint_.bow_pwm, -max_pwm, max_pwm);
}

void ThrusterSet::step(double dt_s) {
  for (std::size_t i = 0; i < azimuths_.size(); ++i) azimuths_[i].step(setpoint_.azimuths[i], dt_s);
  if (bow_.params().present) bow_.step(setpoint_.bow_pwm, dt_s);
}

std::vector<std::string> actuator_names(const VesselParams& p) {
  std::vector<std::string> names;
  for (const auto& a : p.azimuths) {
    names.push_back(a.id + "_speed_rps");
    names.push_back(a.id + "_angle_rad");
  }
  names.push_back("bow_pwm");
  return names;
}

Vector3 ThrusterSet::tau() const {
  Vector3 t = bow_.params().present ? bow_.tau() : Vector3::Zero();
  for (const auto& a : azimuths_) t += a.tau();
  return t;
}

}  // namespace helmsman::vessel
