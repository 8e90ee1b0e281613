#include "helmsman/perception/bev.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "helmsman/perception/types.hpp"

namespace helmsman::perception {

Eigen::Vector2d BevImage::pixel_of(const Eigen::Vector2d& ne_m) const {
  const double half = 0.5 * size_px;
  return {half + (ne_m.y() - centre_ne_m.y()) / resolution_m,
          half - (ne_m.x() - centre_ne_m.x()) / resolution_m};
}

Eigen::Vector2d BevImage::ne_of(const Eigen::Vector2d& pixel) const {
  const double half = 0.5 * size_px;
  return {centre_ne_m.x() - (pixel.y() - half) * resolution_m,
          centre_ne_m.y() + (pixel.x() - half) * resolution_m};
}

void make_bev_image(const std::vector<CloudPoint>& points, const Eigen::Vector2d& centre_ne_m,
                    const BevParams& params, BevImage& out) {
  out.size_px = params.size_px;
  out.resolution_m = params.resolution_m;
  out.centre_ne_m = centre_ne_m;
  out.rgb.assign(std::size_t(3 * params.size_px * params.size_px), 0);
  const double to_level = 254.0 / params.max_height_m;
  for (const CloudPoint& p : points) {
    const Eigen::Vector2d px = out.pixel_of(p.ned_m.head<2>());
    const int c = int(std::floor(px.x())), r = int(std::floor(px.y()));
    if (c < 0 || r < 0 || c >= out.size_px || r >= out.size_px) continue;
    std::uint8_t* cell = &out.rgb[std::size_t(3 * (r * out.size_px + c))];
    // Level 1..255 so that a point at the waterline still marks the cell as occupied.
    const auto level = std::uint8_t(1 + std::clamp(p.height_m * to_level, 0.0, 254.0));
    const bool empty = cell[2] == 0;
    cell[0] = empty ? level : std::max(cell[0], level);
    cell[1] = empty ? level : std::min(cell[1], level);
    cell[2] = std::uint8_t(std::min(255, cell[2] + 16));
  }
}

double ned_heading_from_bev_yaw(double bev_yaw_rad) {
  return wrap_angle(std::numbers::pi / 2 - bev_yaw_rad);
}

double bev_yaw_from_ned_heading(double heading_rad) {
  return wrap_angle(std::numbers::pi / 2 - heading_rad);
}

}  // namespace helmsman::perception
