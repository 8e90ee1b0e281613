#pragma once
// The world behind the bodies: sky above the horizon, the water plane below it. The camera
// never rolls (3-DOF ship, mount with yaw and pitch only), so every image row is a line of
// constant elevation: depth, noise level and base colour of the water are computed once
// per row, and only the ripple texture varies along a row.

#include <array>
#include <cstdint>
#include <vector>

#include "helmsman/camera/frame.hpp"
#include "helmsman/camera/rgbd_renderer.hpp"

namespace helmsman::camera::detail {

// Depth noise and dropout as functions of the true depth z (m).
struct DepthResponse {
  explicit DepthResponse(const DepthNoiseModel& m);
  bool measurable(float z) const { return z >= min_m && z <= max_m; }
  float sigma(float z) const { return k * z * z; }
  // A pixel loses its depth if its 20-bit dropout draw is below this.
  std::uint32_t dropout_threshold(float z) const;

  float min_m, max_m, k, dropout_near, dropout_slope;  // slope per (z / max_m)^2
};

// 256 x 256 tileable ripple brightness pattern, values -127..127.
class WaterTexture {
 public:
  WaterTexture();
  // s, t: texel coordinates in 16.16 fixed point; wrap-around is the tiling.
  int at(std::uint32_t s, std::uint32_t t) const {
    return texel_[(((t >> 16) & 0xffu) << 8) | ((s >> 16) & 0xffu)];
  }
  static constexpr int kSize = 256;

 private:
  std::array<std::int8_t, kSize * kSize> texel_;
};

struct RowBackground {
  bool water = false;
  bool depth_measurable = false;
  float depth_m = 0;  // water depth along the optical axis, m
  float sigma_m = 0;
  std::uint32_t dropout_threshold = 0;
  std::array<int, 3> base{};  // R, G, B before ripples and noise, 8-bit levels
  int texture_gain_q8 = 0;    // ripple amplitude * 256 / 127; 0 = no ripples on this row
  // Texel coordinates (16.16) of column 0 and their step per column.
  std::uint32_t s0 = 0, ds = 0, t0 = 0, dt = 0;
};

// Sky brightness from the horizon (elevation 0) to 60 degrees up, 8-bit levels.
Eigen::Vector3d sky_colour(const Appearance& look, double elevation_rad);

void compute_row_backgrounds(const CameraPose& pose, const RgbdRendererParams& params,
                             double time_s, std::vector<RowBackground>& rows);

}  // namespace helmsman::camera::detail
