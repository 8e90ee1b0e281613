#pragma once
// Actuators as the boat executes them: commands are set-points; propeller speed, azimuth
// angle and PWM move towards them under rate limits. The generalised force follows from
// the actuator states and mounting positions. No thrust allocation here (the controller
// does that).

#include <cstdint>
#include <string>
#include <vector>

#include "helmsman/vessel/fossen_model.hpp"
#include "helmsman/vessel/params.hpp"

namespace helmsman::vessel {

struct AzimuthCommand {
  double speed_rps = 0.0;
  double angle_rad = 0.0;
};

struct ThrusterCommand {
  std::vector<AzimuthCommand> azimuths;  // same order as VesselParams::azimuths
  double bow_pwm = 0.0;
};

// Counted reasons a command (or one field of it) was not executed as given.
struct CommandDiagnostics {
  std::uint64_t non_finite_rejected = 0;   // NaN/inf field: previous set-point kept
  std::uint64_t out_of_range_clamped = 0;  // field clamped to its limit
  std::uint64_t wrong_size_rejected = 0;   // azimuth count mismatch: whole command ignored
  std::uint64_t total() const {
    return non_finite_rejected + out_of_range_clamped + wrong_size_rejected;
  }
};

class AzimuthThruster {
 public:
  explicit AzimuthThruster(const AzimuthParams& p) : p_(p) {}
  void step(const AzimuthCommand& setpoint, double dt_s);
  double speed_rps() const { return speed_rps_; }
  double angle_rad() const { return angle_rad_; }
  double thrust_n() const;
  Vector3 tau() const;  // body-frame X, Y, N from this thruster
  const AzimuthParams& params() const { return p_; }

 private:
  AzimuthParams p_;
  double speed_rps_ = 0.0;
  double angle_rad_ = 0.0;
};

class TunnelThruster {
 public:
  explicit TunnelThruster(const TunnelParams& p) : p_(p) {}
  void step(double pwm_setpoint, double dt_s);
  double pwm() const { return pwm_; }
  Vector3 tau() const;
  const TunnelParams& params() const { return p_; }

 private:
  TunnelParams p_;
  double pwm_ = 0.0;
};

// The vessel's thruster suite with command sanitation.
class ThrusterSet {
 public:
  explicit ThrusterSet(const VesselParams& p);
  // Validates and stores the set-point; never throws.
  void command(const ThrusterCommand& cmd);
  void step(double dt_s);
  Vector3 tau() const;
  const ThrusterCommand& setpoint() const { return setpoint_; }
  const std::vector<AzimuthThruster>& azimuths() const { return azimuths_; }
  const TunnelThruster& bow() const { return bow_; }
  const CommandDiagnostics& diagnostics() const { return diag_; }

 private:
  double sanitise(double value, double previous, double lo, double hi);
  std::vector<AzimuthThruster> azimuths_;
  TunnelThruster bow_;
  ThrusterCommand setpoint_;
  CommandDiagnostics diag_;
};

// The actuator columns of a run log of this vessel: <azimuth id>_speed_rps,
// <id>_angle_rad per azimuth, then bow_pwm (docs/run-folder.md).
std::vector<std::string> actuator_names(const VesselParams& p);

// Rate limit then saturate: the next value moving from `current` towards `target`.
double slew(double current, double target, double max_rate, double dt_s, double lo, double hi);

}  // namespace helmsman::vessel
