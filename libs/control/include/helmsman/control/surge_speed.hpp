#pragma once
// Surge-speed loop that keeps the trajectory's timing: the speed set-point is the
// reference speed plus a correction proportional to how far the vessel lags the
// reference along the path. The loop works on surge force (model feedforward: steady
// thrust balances the hull's surge damping, plus PI on the speed error) and inverts the
// thrust curve F = k n|n| last, so its gain does not vanish near zero propeller speed.

namespace helmsman::control {

struct SurgeSpeedParams {
  double along_track_gain_per_s = 0.4;  // speed correction per metre of lag
  double max_speed_correction_mps = 0.15;
  double min_speed_mps = -0.1;  // set-point limits (small reverse to stop)
  double max_speed_mps = 0.5;
  double kp_n_per_mps = 15.0;  // surge force per speed error
  double ki_n_per_m = 4.0;     // surge force per integrated speed error
  double max_integral_n = 1.0;
  double surge_damping_ns_per_m = 2.6416;     // d11, feedforward model
  double surge_quadratic_ns2_per_m2 = 0.0;    // X_uu
  double thrust_coefficient_ns2 = 0.0009752;  // per thruster, F = k n |n|
  int thruster_count = 2;
  double max_propeller_rps = 60.0;
};

class SurgeSpeedController {
 public:
  explicit SurgeSpeedController(const SurgeSpeedParams& p);
  // Propeller speed (rev/s) for every stern thruster.
  // speed_limit_mps caps the set-point after the lag correction (corners).
  double update(double u_ref_mps, double along_lag_m, double u_mps, double dt_s,
                double speed_limit_mps = 1e9);
  const SurgeSpeedParams& params() const { return p_; }
  void reset() { integral_n_ = 0.0; }
  double speed_setpoint_mps() const { return setpoint_mps_; }
  double feedforward_n(double u_mps) const;  // steady surge force at u

 private:
  SurgeSpeedParams p_;
  double integral_n_ = 0.0;
  double setpoint_mps_ = 0.0;
};

}  // namespace helmsman::control
