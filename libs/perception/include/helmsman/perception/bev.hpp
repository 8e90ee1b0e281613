#pragma once
// Stage 5a: bird's-eye view of a cluster, height colour-coded (the input the paper's
// BearingNet took). Image right is east, image up is north; a BEV yaw is anticlockwise
// from the image's x axis (the paper's convention).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "helmsman/perception/point_cloud.hpp"

namespace helmsman::perception {

struct BevParams {
  int size_px = 96;             // square image side, pixels
  double resolution_m = 0.025;  // metres per pixel
  double max_height_m = 0.5;    // height mapped to full channel intensity, m
};

struct BevImage {
  int size_px = 0;
  double resolution_m = 0.0;
  Eigen::Vector2d centre_ne_m = Eigen::Vector2d::Zero();  // NED north/east of the image centre, m
  // RGB per pixel, row-major, top row north: R = highest point, G = lowest point,
  // B = point count (saturating); all zero where the cell is empty.
  std::vector<std::uint8_t> rgb;

  // Pixel (column, row) of an NED north/east position; may be outside the image.
  Eigen::Vector2d pixel_of(const Eigen::Vector2d& ne_m) const;
  Eigen::Vector2d ne_of(const Eigen::Vector2d& pixel) const;
};

// Centred on centre_ne_m. Reuses out's buffer.
void make_bev_image(const std::vector<CloudPoint>& points, const Eigen::Vector2d& centre_ne_m,
                    const BevParams& params, BevImage& out);

// NED heading (clockwise from north) of a BEV yaw (anticlockwise from east), both [-pi, pi].
double ned_heading_from_bev_yaw(double bev_yaw_rad);
double bev_yaw_from_ned_heading(double heading_rad);

}  // namespace helmsman::perception
