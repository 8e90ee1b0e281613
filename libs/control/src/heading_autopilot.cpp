#include "helmsman/control/heading_autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace helmsman::control {

double damping_for_overshoot(double mp) {
  if (mp <= 0.0) return 1.0;
  const double l = std::log(mp);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

double overshoot_for_damping(double zeta) {
  if (zeta >= 1.0) return 0.0;
  return std::exp(-std::numbers::pi * zeta / std::sqrt(1.0 - zeta * zeta));
}

AutopilotDesign analyse_heading_autopilot(const NomotoModel& plant, double kc, double a) {
  AutopilotDesign d;
  d.kc_per_s = kc;
  d.a_radps = a;
  d.zero_radps = 1.0 / plant.t_s;
  d.wn_radps = std::sqrt(plant.k_per_s * kc);
  d.zeta = a / (2.0 * d.wn_radps);
  d.rise_time_s = 1.8 / d.wn_radps;
  d.settling_time_s = 4.6 / (d.zeta * d.wn_radps);
  d.overshoot = overshoot_for_damping(d.zeta);
  return d;
}

AutopilotDesign design_heading_autopilot(const NomotoModel& plant, const AutopilotRequirements& r) {
  if (!(plant.k_per_s > 0.0) || !(plant.t_s > 0.0)) {
    throw std::invalid_argument("Nomoto K and T must be positive");
  }
  if (!(r.settling_time_s > 0.0)) throw std::invalid_argument("settling time must be positive");
  if (!(r.max_overshoot >= 0.0 && r.max_overshoot < 1.0)) {
    throw std::invalid_argument("overshoot must be in [0, 1)");
  }
  const double zeta = damping_for_overshoot(r.max_overshoot);
  const double wn = 4.6 / (zeta * r.settling_time_s);  // not the paper's misprinted 4.6 zeta / wn
  return analyse_heading_autopilot(plant, wn * wn / plant.k_per_s, 2.0 * zeta * wn);
}

HeadingAutopilot::HeadingAutopilot(const HeadingAutopilotParams& p) : p_(p) {
  if (!(p.design.kc_per_s > 0.0) || !(p.design.a_radps > 0.0) || !(p.design.zero_radps > 0.0)) {
    throw std::invalid_argument("heading autopilot: design gains must be positive");
  }
  if (!(p.max_steering_rad > 0.0)) throw std::invalid_argument("max_steering_rad must be > 0");
}

void HeadingAutopilot::reset() {
  prev_error_ = prev_lead_ = integral_ = 0.0;
  primed_ = saturated_ = false;
}

double HeadingAutopilot::update(double e, double r_ref, double h) {
  const auto& d = p_.design;
  if (!primed_) {
    // Start as if the error had been constant: the lead filter at its steady state.
    prev_error_ = e;
    prev_lead_ = d.kc_per_s / d.a_radps * e;
    primed_ = true;
  }
  // Tustin, s = (2/h)(z - 1)/(z + 1), of Kc (T s + 1) / (s + a).
  const double t = 1.0 / d.zero_radps, w = 2.0 / h, e_before = prev_error_;
  const double lead = (d.kc_per_s * ((t * w + 1.0) * e + (1.0 - t * w) * prev_error_) -
                       (d.a_radps - w) * prev_lead_) /
                      (w + d.a_radps);
  const double ff = p_.yaw_rate_feedforward ? r_ref / p_.nomoto_k_per_s : 0.0;
  const double raw = lead + integral_ + ff;
  const double out = std::clamp(raw, -p_.max_steering_rad, p_.max_steering_rad);
  saturated_ = out != raw;
  prev_lead_ = out - ff - integral_;  // the lead filter remembers what was applied
  prev_error_ = e;
  // Conditional integration (trapezoidal), frozen while saturated in the error's direction.
  if (!saturated_ || (raw > out) != (e > 0.0)) {
    integral_ = std::clamp(integral_ + p_.integral_gain_per_s2 * 0.5 * h * (e + e_before),
                           -p_.max_integral_rad, p_.max_integral_rad);
  }
  return out;
}

}  // namespace helmsman::control
