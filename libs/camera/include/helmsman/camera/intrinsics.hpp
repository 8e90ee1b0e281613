#pragma once
// Pinhole camera model in the optical frame convention used by RealSense/OpenCV:
// x right, y down, z forward (along the optical axis). Depth is the z coordinate of the
// point in this frame (what a D435i reports), not the Euclidean range.

#include <Eigen/Core>

namespace helmsman::camera {

struct PinholeIntrinsics {
  int width_px = 848;   // image width, pixels
  int height_px = 480;  // image height, pixels
  // Focal lengths in pixels. 612 px ~ (848/2)/tan(69.4 deg/2): the D435i colour stream,
  // to which the depth stream is aligned.
  double fx_px = 612.0;
  double fy_px = 612.0;
  double cx_px = 424.0;  // principal point, pixels from the left edge of the image
  double cy_px = 240.0;  // principal point, pixels from the top edge of the image

  int pixel_count() const { return width_px * height_px; }
};

// Pixel coordinates (u right, v down; the centre of pixel (i, j) is (i + 0.5, j + 0.5))
// of a point in the optical frame. Only meaningful for p.z() > 0.
inline Eigen::Vector2d project(const PinholeIntrinsics& k, const Eigen::Vector3d& p_optical) {
  return {k.fx_px * p_optical.x() / p_optical.z() + k.cx_px,
          k.fy_px * p_optical.y() / p_optical.z() + k.cy_px};
}

// The optical-frame point at depth depth_m (z, metres) seen at pixel coordinates (u, v).
inline Eigen::Vector3d backproject(const PinholeIntrinsics& k, double u, double v, double depth_m) {
  return {(u - k.cx_px) / k.fx_px * depth_m, (v - k.cy_px) / k.fy_px * depth_m, depth_m};
}

}  // namespace helmsman::camera
