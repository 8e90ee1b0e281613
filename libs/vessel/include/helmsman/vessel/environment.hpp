#pragma once
// Environmental disturbances: a current in NED (enters the hull model through the relative
// velocity; an optional slow Gauss-Markov variation is treated as quasi-constant, i.e. its
// acceleration is neglected), a steady wind force fixed in NED, and a wave-like disturbance as
// first-order Gauss-Markov (coloured) noise on surge, sway and yaw. Seeded, so a run is
// reproducible.

#include <cstdint>
#include <random>

#include "helmsman/scenario/scenario.hpp"
#include "helmsman/vessel/fossen_model.hpp"

namespace helmsman::vessel {

class EnvironmentModel {
 public:
  EnvironmentModel(const scenario::Environment& env, std::uint64_t seed);
  // Advances the coloured noise by dt_s (exact discretisation of the first-order filter).
  void step(double dt_s);
  // Body-frame disturbance force at heading psi_rad (wind rotated into the body + waves).
  Vector3 tau_env(double psi_rad) const;
  CurrentNed current() const {
    return {env_.current_north_mps + current_dev_[0], env_.current_east_mps + current_dev_[1]};
  }
  const Vector3& wave_state() const { return wave_; }

 private:
  scenario::Environment env_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Vector3 wave_ = Vector3::Zero();
  double current_dev_[2] = {0.0, 0.0};
};

}  // namespace helmsman::vessel
