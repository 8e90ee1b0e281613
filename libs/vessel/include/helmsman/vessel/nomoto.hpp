#pragma once
// First-order Nomoto yaw model T*r_dot + r = K*delta, identified like the paper: steady
// surge, then a step on both azimuth angles, heading recorded by the heading sensor,
// repeated and averaged, K and T fitted by Levenberg-Marquardt on the heading response.
//
// Steering sign: delta > 0 turns the bow to starboard (r > 0). On Tito Neri that is both
// azimuth angles at -delta (stern thrust pushed to port).

#include <cstdint>
#include <vector>

#include "helmsman/scenario/scenario.hpp"
#include "helmsman/vessel/params.hpp"

namespace helmsman::vessel {

struct NomotoFitResult {
  double k_per_s = 0.0;   // K, (rad/s) of yaw rate per rad of steering
  double t_s = 0.0;       // T, time constant
  double psi0_rad = 0.0;  // fitted heading at the step
  double rms_error_rad = 0.0;
  int iterations = 0;
  bool converged = false;
};

// Fits psi(t) = psi0 + K*delta*(t - T*(1 - exp(-t/T))) (yaw rate 0 at t = 0) to samples
// taken after a step of delta_rad at t = 0. psi_rad must be unwrapped. Never throws;
// converged = false when the data do not determine a positive T (T > 5x the record).
NomotoFitResult fit_nomoto(const std::vector<double>& t_s, const std::vector<double>& psi_rad,
                           double delta_rad);

struct IdentificationSettings {
  double surge_speed_rps = 20.0;  // both azimuths, during approach and step
  double settle_s = 40.0;         // approach time to reach steady surge (~6 surge time consts)
  double step_rad = 0.785398163;  // delta, 45 degrees as in the paper
  double record_s = 10.0;         // heading recorded after the step
  int repetitions = 10;           // averaged, as in the paper
  bool sensor_noise = true;       // heading through the sensor model, else true heading
  std::uint64_t seed = 1;
  scenario::Environment environment;  // off by default
};

struct IdentificationResult {
  NomotoFitResult fit;
  double surge_speed_mps = 0.0;  // speed over ground at the step
  double final_yaw_rate_radps = 0.0;
  int repetitions = 0;
  std::vector<double> t_s;  // averaged heading trace used for the fit
  std::vector<double> psi_rad;
};

IdentificationResult identify_nomoto(const VesselParams& p, const IdentificationSettings& s);

}  // namespace helmsman::vessel
