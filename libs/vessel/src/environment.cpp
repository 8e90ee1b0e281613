#include "helmsman/vessel/environment.hpp"

#include <cmath>

namespace helmsman::vessel {

EnvironmentModel::EnvironmentModel(const scenario::Environment& env, std::uint64_t seed)
    : env_(env), rng_(seed) {}

void EnvironmentModel::step(double dt_s) {
  // x_{k+1} = a*x_k + sigma*sqrt(1 - a^2)*w_k keeps the stationary std dev at sigma for
  // any step size, so the disturbance does not depend on the integration rate.
  const double a = std::exp(-dt_s / env_.wave_time_constant_s);
  const double g = std::sqrt(1.0 - a * a);
  const Vector3 sigma(env_.wave_force_amplitude_n, env_.wave_force_amplitude_n,
                      env_.wave_moment_amplitude_nm);
  for (int i = 0; i < 3; ++i) {
    if (sigma(i) > 0.0) wave_(i) = a * wave_(i) + sigma(i) * g * normal_(rng_);
  }
  if (env_.current_variation_mps > 0.0) {
    const double ac = std::exp(-dt_s / env_.current_time_constant_s);
    const double gc = env_.current_variation_mps * std::sqrt(1.0 - ac * ac);
    for (double& d : current_dev_) d = ac * d + gc * normal_(rng_);
  }
}

Vector3 EnvironmentModel::tau_env(double psi_rad) const {
  const double fn = env_.wind_force_n * std::cos(env_.wind_direction_rad);
  const double fe = env_.wind_force_n * std::sin(env_.wind_direction_rad);
  const double c = std::cos(psi_rad), s = std::sin(psi_rad);
  const Vector3 wind(c * fn + s * fe, -s * fn + c * fe, env_.wind_yaw_moment_nm);
  return wind + wave_;
}

}  // namespace helmsman::vessel
