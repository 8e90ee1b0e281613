#pragma once
// Station keeping for HOLD: PD on the pose error in the body frame -> tau -> allocation.

#include <Eigen/Core>

#include "helmsman/control/thrust_allocator.hpp"
#include "helmsman/control/tracking_controller.hpp"
#include "helmsman/vessel/fossen_model.hpp"

namespace helmsman::control {

struct StationKeepingParams {
  Eigen::Vector3d kp = {2.0, 2.0, 1.0};       // N/m, N/m, N m/rad
  Eigen::Vector3d kd = {6.0, 6.0, 1.5};       // N s/m, N s/m, N m s/rad
  Eigen::Vector3d tau_max = {2.0, 2.0, 0.8};  // N, N, N m (symmetric)
};

struct HoldPose {
  double x_m = 0.0, y_m = 0.0, psi_rad = 0.0;
};

class StationKeeper {
 public:
  StationKeeper(const StationKeepingParams& p, const ThrustAllocatorParams& allocator);
  ControlOutput update(const HoldPose& hold, const vessel::VesselState& state, double dt_s);
  // All thrusters stopped, angles kept (a zero-thrust HOLD).
  ControlOutput zero_thrust(double dt_s);
  Eigen::Vector3d tau(const HoldPose& hold, const vessel::VesselState& state) const;

 private:
  StationKeepingParams p_;
  ThrustAllocator allocator_;
};

}  // namespace helmsman::control
