#pragma once
// One synthetic RGB-D frame: colour and depth aligned pixel for pixel (like a D435i with
// depth aligned to colour), the pose it was taken from, and an optional ground-truth mask.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "helmsman/camera/intrinsics.hpp"

namespace helmsman::camera {

inline constexpr std::uint32_t kNoBody = 0;  // mask value where no body is seen

struct CameraPose {
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();  // optical centre in NED, m
  // Maps optical-frame vectors (x right, y down, z forward) to NED vectors.
  Eigen::Matrix3d world_from_optical = Eigen::Matrix3d::Identity();

  Eigen::Vector3d to_world(const Eigen::Vector3d& p_optical) const {
    return position_ned_m + world_from_optical * p_optical;
  }
  Eigen::Vector3d to_optical(const Eigen::Vector3d& p_ned) const {
    return world_from_optical.transpose() * (p_ned - position_ned_m);
  }
  // world_from_optical as a unit quaternion [w, x, y, z] (the CameraFrame message layout).
  std::array<double, 4> orientation_wxyz() const {
    const Eigen::Quaterniond q(world_from_optical);
    return {q.w(), q.x(), q.y(), q.z()};
  }
};

struct Frame {
  std::int64_t stamp_ns = 0;  // time the frame shows, ns (passed in by the caller)
  PinholeIntrinsics intrinsics;
  CameraPose camera_pose;
  double depth_scale_m = 0.001;  // metres per depth unit (the RealSense convention)
  // Row-major, top row first; rgb has 3 bytes per pixel in R, G, B order.
  std::vector<std::uint8_t> rgb;
  // Depth along the optical axis in depth_scale_m units; 0 = no measurement.
  std::vector<std::uint16_t> depth_mm;
  // Ground truth for evaluation: Body::id of the body seen at each pixel, kNoBody for
  // water or sky. Empty unless the renderer was asked for it.
  std::vector<std::uint32_t> body_mask;

  int width() const { return intrinsics.width_px; }
  int height() const { return intrinsics.height_px; }
  std::size_t index(int u, int v) const {
    return static_cast<std::size_t>(v) * static_cast<std::size_t>(intrinsics.width_px) +
           static_cast<std::size_t>(u);
  }
};

}  // namespace helmsman::camera
