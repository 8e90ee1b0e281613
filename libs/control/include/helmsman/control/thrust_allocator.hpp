#pragma once
// Thrust allocation for Tito Neri: tau = [X, Y, N] (body frame; N, N, N m) to two stern
// azimuths (propeller speed rev/s, angle rad) and the bow tunnel thruster (PWM).
//
// Extended-thrust formulation: the unknowns are each azimuth's force vector (fx, fy) and
// the bow force, f = [fx1 fy1 fx2 fy2 fb], tau = B f. Minimum weighted-norm solution; a
// thruster that exceeds its force limit is clamped and fixed, the rest re-solved
// (redistributed pseudo-inverse). Each force vector then becomes (n, angle): the thrust
// curve F = k n|n| is odd, so a direction in the forbidden rear sector is produced by the
// opposite angle at negative n; of the admissible (angle, sign) pairs the one closest to the
// previous angle wins (no needless half turns). Angle and speed set-points move at most
// their rate limit per call, thrust is cut while the angle is still slewing towards a far
// target, and tau achieved by the commands and the residual tau - achieved are reported.

#include <Eigen/Core>
#include <vector>

#include "helmsman/vessel/actuators.hpp"
#include "helmsman/vessel/params.hpp"

namespace helmsman::control {

using Vector3 = Eigen::Vector3d;

struct ThrustAllocatorParams {
  std::vector<vessel::AzimuthParams> azimuths;  // positions, thrust curves, limits
  vessel::TunnelParams bow;
  double bow_weight = 2.0;  // cost of bow force relative to azimuth force (per N^2)
  int redistribution_passes = 3;
  double min_thrust_n = 1e-4;  // below this an azimuth keeps its angle, n = 0
};
ThrustAllocatorParams allocator_params(const vessel::VesselParams& vessel);

struct Allocation {
  vessel::ThrusterCommand command;
  Vector3 tau_requested = Vector3::Zero();
  Vector3 tau_achieved = Vector3::Zero();  // by the commanded set-points (thrust model)
  Vector3 residual = Vector3::Zero();      // requested - achieved
  bool force_saturated = false;            // a thruster was at its force limit
  bool rate_limited = false;               // a set-point was held back by a rate limit
};

class ThrustAllocator {
 public:
  explicit ThrustAllocator(const ThrustAllocatorParams& p);
  // dt_s: time since the previous command (rate limits). Never throws; a non-finite tau
  // is treated as zero and shows up in the residual.
  Allocation allocate(const Vector3& tau, double dt_s);
  // Force each actuator produces for a command (the thrust model, no dynamics).
  Vector3 tau_of(const vessel::ThrusterCommand& cmd) const;
  void reset(const vessel::ThrusterCommand& current);
  void reset();
  const vessel::ThrusterCommand& previous() const { return prev_; }
  const ThrustAllocatorParams& params() const { return p_; }

 private:
  Eigen::VectorXd solve_forces(const Vector3& tau, bool& saturated) const;
  void to_azimuth(std::size_t i, double fx, double fy, double dt, Allocation& out) const;

  ThrustAllocatorParams p_;
  Eigen::Matrix<double, 3, Eigen::Dynamic> b_;  // tau = b_ * f
  Eigen::VectorXd f_max_;
  vessel::ThrusterCommand prev_;
};

}  // namespace helmsman::control
