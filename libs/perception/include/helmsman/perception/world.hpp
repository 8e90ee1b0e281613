#pragma once
// Stage 6: camera and own-ship geometry. Frames from the simulator or the camera node
// carry the camera pose in NED already; a node that only has the own-ship state and the
// mount builds the pose here. Everything downstream of the point cloud is in NED.

#include <Eigen/Core>

#include "helmsman/camera/frame.hpp"

namespace helmsman::perception {

struct OwnShipState {
  double x_m = 0.0;      // NED north, m
  double y_m = 0.0;      // NED east, m
  double psi_rad = 0.0;  // heading, clockwise from north, rad
};

// Where the camera sits on the own ship (3-DOF ship: no roll or pitch of the hull).
struct CameraExtrinsics {
  Eigen::Vector3d position_body_m{0.30, 0.0,
                                  -0.20};  // optical centre, body x fwd, y stbd, z down, m
  double yaw_rad = 0.0;                    // about body z, clockwise seen from above, rad
  double pitch_rad = 0.0;                  // about the camera's right axis, positive looks up, rad
};

// world_from_optical and the optical centre in NED for the own ship's pose.
camera::CameraPose camera_pose_in_ned(const OwnShipState& own_ship, const CameraExtrinsics& mount);

// A body-frame heading and offset relative to the own ship, in NED.
Eigen::Vector2d ned_from_body(const OwnShipState& own_ship, const Eigen::Vector2d& body_xy_m);

}  // namespace helmsman::perception
