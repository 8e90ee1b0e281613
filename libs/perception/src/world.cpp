#include "helmsman/perception/world.hpp"

#include <cmath>

namespace helmsman::perception {

camera::CameraPose camera_pose_in_ned(const OwnShipState& own_ship, const CameraExtrinsics& m) {
  // Optical axes in a level, north-looking camera: x right = east, y down, z forward = north.
  Eigen::Matrix3d level_from_optical;
  level_from_optical << 0, 0, 1,  //
      1, 0, 0,                    //
      0, 1, 0;
  const Eigen::Matrix3d pitch_up =
      Eigen::AngleAxisd(m.pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d yaw =
      Eigen::AngleAxisd(own_ship.psi_rad + m.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  camera::CameraPose pose;
  pose.world_from_optical = yaw * pitch_up * level_from_optical;
  const Eigen::Vector2d offset = ned_from_body(own_ship, m.position_body_m.head<2>());
  pose.position_ned_m = {offset.x(), offset.y(), m.position_body_m.z()};
  return pose;
}

Eigen::Vector2d ned_from_body(const OwnShipState& s, const Eigen::Vector2d& b) {
  const double c = std::cos(s.psi_rad), sn = std::sin(s.psi_rad);
  return {s.x_m + c * b.x() - sn * b.y(), s.y_m + sn * b.x() + c * b.y()};
}

}  // namespace helmsman::perception
