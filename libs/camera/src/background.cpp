#include "background.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "noise.hpp"

namespace helmsman::camera::detail {
namespace {

using Colour = Eigen::Vector3d;

Colour to_colour(Rgb8 c) { return {double(c.r), double(c.g), double(c.b)}; }

std::array<int, 3> rounded(const Colour& c) {
  return {int(std::lround(c.x())), int(std::lround(c.y())), int(std::lround(c.z()))};
}

// Fixed-point texel coordinate; the uint32 wrap is the tiling (2^32 / 2^16 texels is a
// whole number of 256-texel tiles).
std::uint32_t fixed16(double texels) {
  const double wrapped = std::fmod(texels, 65536.0);
  return static_cast<std::uint32_t>(static_cast<std::int64_t>(std::llround(wrapped * 65536.0)));
}

double smooth(double t) { return t * t * (3 - 2 * t); }

// Periodic value noise with a lattice of cells_s x cells_t over the tile.
double value_noise(int s, int t, int cells_s, int cells_t, std::uint64_t salt) {
  const double fs = double(s) * cells_s / WaterTexture::kSize;
  const double ft = double(t) * cells_t / WaterTexture::kSize;
  const int i0 = int(fs), j0 = int(ft);
  const auto lattice = [&](int i, int j) {
    const std::uint64_t key = salt + std::uint64_t((j % cells_t) * cells_s + (i % cells_s));
    return double(splitmix64(key) >> 11) / double(1ULL << 53) * 2 - 1;
  };
  const double a = smooth(fs - i0), b = smooth(ft - j0);
  const double top = (1 - a) * lattice(i0, j0) + a * lattice(i0 + 1, j0);
  const double bottom = (1 - a) * lattice(i0, j0 + 1) + a * lattice(i0 + 1, j0 + 1);
  return (1 - b) * top + b * bottom;
}

RowBackground sky_row(const Appearance& look, double down_component) {
  RowBackground row;
  row.base = rounded(sky_colour(look, std::asin(std::clamp(-down_component, 0.0, 1.0))));
  return row;
}

struct WaterRowGeometry {
  double depth_m;      // along the optical axis
  double footprint_m;  // ground distance to the next row's water point
};

}  // namespace

Eigen::Vector3d sky_colour(const Appearance& look, double elevation_rad) {
  const double t = std::clamp(elevation_rad / (std::numbers::pi / 3), 0.0, 1.0);
  return (1 - t) * to_colour(look.sky_horizon) + t * to_colour(look.sky_zenith);
}

DepthResponse::DepthResponse(const DepthNoiseModel& m)
    : min_m(float(m.min_range_m)),
      max_m(float(m.max_range_m)),
      k(float(m.sigma_per_range2)),
      dropout_near(float(m.dropout_near)),
      dropout_slope(float(m.dropout_at_max_range - m.dropout_near)) {}

std::uint32_t DepthResponse::dropout_threshold(float z) const {
  const float r = z / max_m;
  const float p = std::clamp(dropout_near + dropout_slope * r * r, 0.0f, 1.0f);
  return static_cast<std::uint32_t>(p * float(kDropoutScale));
}

WaterTexture::WaterTexture() {
  std::array<double, kSize * kSize> raw{};
  double peak = 1e-9;
  for (int t = 0; t < kSize; ++t) {
    for (int s = 0; s < kSize; ++s) {
      // Ripples longer across than along (s runs north): coarse swell plus fine chop.
      const double v = 0.65 * value_noise(s, t, 8, 16, 0x5eed0001) +
                       0.35 * value_noise(s, t, 32, 64, 0x5eed0002);
      raw[std::size_t(t * kSize + s)] = v;
      peak = std::max(peak, std::abs(v));
    }
  }
  for (std::size_t i = 0; i < raw.size(); ++i) {
    texel_[i] = static_cast<std::int8_t>(std::lround(127.0 * raw[i] / peak));
  }
}

void compute_row_backgrounds(const CameraPose& pose, const RgbdRendererParams& params,
                             double time_s, std::vector<RowBackground>& rows) {
  const PinholeIntrinsics& k = params.intrinsics;
  const Appearance& look = params.appearance;
  const DepthResponse response(params.depth);
  const Eigen::Matrix3d& r = pose.world_from_optical;
  const Eigen::Vector3d& c = pose.position_ned_m;
  const double height_m = -c.z();
  const double texels_per_m = WaterTexture::kSize / look.water_texture_tile_m;
  const double ripple_m = look.water_texture_tile_m / 16.0;
  const double drift_n = look.water_drift_north_m_s * time_s;
  const double drift_e = look.water_drift_east_m_s * time_s;
  // Optical z depth of the water seen on the line y_n = (v - cy) / fy; <= 0: no water.
  const auto water_depth = [&](double y_n) {
    const double down = r(2, 1) * y_n + r(2, 2);
    return down > 1e-12 ? height_m / down : -1.0;
  };
  rows.resize(std::size_t(k.height_px));
  for (int j = 0; j < k.height_px; ++j) {
    const double y_n = (j + 0.5 - k.cy_px) / k.fy_px;
    const Eigen::Vector3d ray = r * Eigen::Vector3d(0.0, y_n, 1.0);
    const double z = water_depth(y_n);
    if (z <= 0) {
      rows[std::size_t(j)] = sky_row(look, ray.z() / ray.norm());
      continue;
    }
    RowBackground row;
    row.water = true;
    row.depth_m = float(z);
    row.depth_measurable = response.measurable(row.depth_m);
    row.sigma_m = response.sigma(row.depth_m);
    row.dropout_threshold = response.dropout_threshold(row.depth_m);
    // Schlick's Fresnel: steep views see the water body, grazing ones the reflected sky.
    const double cos_incidence = ray.z() / ray.norm();
    const double fresnel =
        std::min(look.water_max_reflection, 0.02 + 0.98 * std::pow(1 - cos_incidence, 5));
    Colour colour = (1 - fresnel) * to_colour(look.water_deep) +
                    fresnel * sky_colour(look, std::asin(cos_incidence));
    const double haze = std::min(look.max_haze, 1 - std::exp(-z / look.visibility_m));
    colour = (1 - haze) * colour + haze * to_colour(look.sky_horizon);
    row.base = rounded(colour);
    // Fade ripples out where one pixel spans more than a ripple (they would alias).
    const double next = water_depth(y_n + 1.0 / k.fy_px);
    const double footprint = next > 0 ? std::abs(z - next) : 1e9;
    const double gain =
        look.water_texture_levels * std::clamp(1.0 - 1.5 * footprint / ripple_m, 0.0, 1.0);
    row.texture_gain_q8 = int(std::lround(gain * 256.0 / 127.0));
    if (row.texture_gain_q8 > 0) {
      const double x_n0 = (0.5 - k.cx_px) / k.fx_px;
      const Eigen::Vector3d p0 = c + z * (r * Eigen::Vector3d(x_n0, y_n, 1.0));
      const Eigen::Vector3d step = z / k.fx_px * r.col(0);
      row.s0 = fixed16((p0.x() - drift_n) * texels_per_m);
      row.t0 = fixed16((p0.y() - drift_e) * texels_per_m);
      row.ds = fixed16(step.x() * texels_per_m);
      row.dt = fixed16(step.y() * texels_per_m);
    }
    rows[std::size_t(j)] = row;
  }
}

}  // namespace helmsman::camera::detail
