#include "helmsman/control/station_keeping.hpp"

#include <cmath>

namespace helmsman::control {

StationKeeper::StationKeeper(const StationKeepingParams& p, const ThrustAllocatorParams& a)
    : p_(p), allocator_(a) {}

Eigen::Vector3d StationKeeper::tau(const HoldPose& h, const vessel::VesselState& s) const {
  const double c = std::cos(s.psi_rad), sn = std::sin(s.psi_rad);
  const double ex = h.x_m - s.x_m, ey = h.y_m - s.y_m;
  const Eigen::Vector3d e(c * ex + sn * ey, -sn * ex + c * ey, wrap_angle(h.psi_rad - s.psi_rad));
  const Eigen::Vector3d nu(s.u_mps, s.v_mps, s.r_radps);
  const Eigen::Vector3d t = p_.kp.cwiseProduct(e) - p_.kd.cwiseProduct(nu);
  return t.cwiseMax(-p_.tau_max).cwiseMin(p_.tau_max);
}

ControlOutput StationKeeper::update(const HoldPose& h, const vessel::VesselState& s, double dt) {
  ControlOutput out;
  out.tau_demand = tau(h, s);
  const Allocation a = allocator_.allocate(out.tau_demand, dt);
  out.command = a.command;
  out.tau_residual = a.residual;
  out.saturated = a.force_saturated;
  out.heading_error_rad = wrap_angle(h.psi_rad - s.psi_rad);
  return out;
}

ControlOutput StationKeeper::zero_thrust(double dt) {
  ControlOutput out;
  const Allocation a = allocator_.allocate(Eigen::Vector3d::Zero(), dt);
  out.command = a.command;
  // Stopping is never rate limited on purpose: cut thrust at once.
  for (auto& az : out.command.azimuths) az.speed_rps = 0.0;
  out.command.bow_pwm = 0.0;
  allocator_.reset(out.command);
  return out;
}

}  // namespace helmsman::control
