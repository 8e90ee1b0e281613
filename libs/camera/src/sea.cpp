#include "sea.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "background.hpp"

namespace helmsman::camera::detail {
namespace {

constexpr double kGravity = 9.81;  // m/s^2

// Optical depth t of the surface along ray (optical z = 1 per unit t) from c: damped
// fixed-point iterations on the flat hit (grazing rays over steep crests do not converge
// exactly; the damped estimate is within the crest's shadow, which is what a camera sees).
double surface_depth(const SeaState& sea, const Eigen::Vector3d& c, const Eigen::Vector3d& ray,
                     double time_s) {
  double t = -c.z() / ray.z();
  for (int it = 0; it < 3; ++it) {
    const double h = sample_sea(sea, c.x() + t * ray.x(), c.y() + t * ray.y(), time_s).height_m;
    const double next = (-h - c.z()) / ray.z();
    t = std::max(0.05, 0.5 * t + 0.5 * next);
  }
  return t;
}

}  // namespace

SeaSample sample_sea(const SeaState& sea, double x_m, double y_m, double time_s,
                     double response_length_m) {
  SeaSample s;
  for (const WaveTrain& w : sea.waves) {
    if (w.amplitude_m == 0.0) continue;
    const double k = 2 * std::numbers::pi / w.wavelength_m;
    const double omega = std::sqrt(kGravity * k);
    const double dn = std::cos(w.direction_rad), de = std::sin(w.direction_rad);
    const double l = response_length_m / w.wavelength_m;
    const double a = w.amplitude_m / (1 + l * l);
    const double phase = k * (dn * x_m + de * y_m) - omega * time_s + w.phase_rad;
    s.height_m += a * std::sin(phase);
    const double slope = a * k * std::cos(phase);
    s.slope_north += slope * dn;
    s.slope_east += slope * de;
  }
  return s;
}

void compute_sea_background(const CameraPose& pose, const RgbdRendererParams& params, double time_s,
                            std::vector<SeaPixel>& pixels) {
  const PinholeIntrinsics& k = params.intrinsics;
  const Appearance& look = params.appearance;
  const SeaState& sea = params.sea;
  const Eigen::Vector3d sun =
      Eigen::Vector3d(look.sun_north, look.sun_east, look.sun_down).normalized();
  const double glint_cos = std::cos(sea.glint_half_angle_rad);
  const Eigen::Vector3d deep(look.water_deep.r, look.water_deep.g, look.water_deep.b);
  const Eigen::Matrix3d& r = pose.world_from_optical;
  const Eigen::Vector3d& c = pose.position_ned_m;
  pixels.resize(std::size_t(k.pixel_count()));
  for (int j = 0; j < k.height_px; ++j) {
    const double y_n = (j + 0.5 - k.cy_px) / k.fy_px;
    for (int i = 0; i < k.width_px; ++i) {
      SeaPixel& px = pixels[std::size_t(j) * std::size_t(k.width_px) + std::size_t(i)];
      px = SeaPixel{};
      const Eigen::Vector3d ray = r * Eigen::Vector3d((i + 0.5 - k.cx_px) / k.fx_px, y_n, 1.0);
      const Eigen::Vector3d u = ray.normalized();
      if (ray.z() <= 1e-4 || -c.z() / ray.z() > 400.0) {  // sky (or water beyond the horizon)
        const Eigen::Vector3d s = sky_colour(look, std::asin(std::clamp(-u.z(), 0.0, 1.0)));
        px.mirrored_sky = {float(s.x()), float(s.y()), float(s.z())};
        px.fresnel = 1.0f;  // all "mirrored sky": the sky itself
        continue;
      }
      const double t = surface_depth(sea, c, ray, time_s);
      const Eigen::Vector3d hit = c + t * ray;
      const SeaSample s = sample_sea(sea, hit.x(), hit.y(), time_s);
      const Eigen::Vector3d up = Eigen::Vector3d(-s.slope_north, -s.slope_east, -1.0).normalized();
      const double cos_incidence = std::max(0.0, -u.dot(up));
      const Eigen::Vector3d mirrored = u + 2 * cos_incidence * up;
      const double fresnel =
          std::min(look.water_max_reflection, 0.02 + 0.98 * std::pow(1 - cos_incidence, 5));
      const Eigen::Vector3d sky = sky_colour(look, std::asin(std::clamp(-mirrored.z(), 0.0, 1.0)));
      const Eigen::Vector3d body = (1 - fresnel) * deep;
      const double along = std::hypot(u.x(), u.y());
      const double view_slope =
          along > 1e-9 ? (s.slope_north * u.x() + s.slope_east * u.y()) / along : 0.0;
      px.depth_m = float(t);
      px.fresnel = float(fresnel);
      px.haze = float(std::min(look.max_haze, 1 - std::exp(-t / look.visibility_m)));
      px.reflect_dv =
          std::int8_t(std::clamp(std::lround(sea.reflection_slope_px * view_slope), -12L, 12L));
      px.glint = mirrored.dot(sun) > glint_cos;
      px.body_colour = {float(body.x()), float(body.y()), float(body.z())};
      px.mirrored_sky = {float(sky.x()), float(sky.y()), float(sky.z())};
    }
  }
}

}  // namespace helmsman::camera::detail

namespace helmsman::camera {

double sea_surface_m(const SeaState& sea, double x_m, double y_m, double time_s) {
  return detail::sample_sea(sea, x_m, y_m, time_s).height_m;
}

CameraPose sea_camera_pose(const SeaState& sea, const CameraPose& nominal,
                           const OwnShipPose& own_ship, double time_s) {
  if (!sea.enabled) return nominal;
  constexpr double kHullLengthM = 0.97;  // the own ship (Tito Neri) filters short waves
  const detail::SeaSample s =
      detail::sample_sea(sea, own_ship.x_m, own_ship.y_m, time_s, kHullLengthM);
  const double c = std::cos(own_ship.psi_rad), sn = std::sin(own_ship.psi_rad);
  const double along = s.slope_north * c + s.slope_east * sn;
  const double across = -s.slope_north * sn + s.slope_east * c;
  // The deck follows the surface: bow up on a rising slope ahead, starboard up on one to
  // starboard (body x forward, y starboard, z down).
  const double pitch = std::atan(sea.roll_pitch_gain * along);
  const double roll = -std::atan(sea.roll_pitch_gain * across);
  const Eigen::Matrix3d ship =
      Eigen::AngleAxisd(own_ship.psi_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d tilt_body = (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                     Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                        .toRotationMatrix();
  const Eigen::Matrix3d tilt = ship * tilt_body * ship.transpose();
  const Eigen::Vector3d origin(own_ship.x_m, own_ship.y_m, 0.0);
  CameraPose pose;
  pose.world_from_optical = tilt * nominal.world_from_optical;
  pose.position_ned_m =
      origin + tilt * (nominal.position_ned_m - origin) + Eigen::Vector3d(0.0, 0.0, -s.height_m);
  return pose;
}

RgbdRendererParams hard_world_params() {
  RgbdRendererParams p;
  p.sea.enabled = true;
  p.depth.max_range_m = 16.0;
  p.depth.dropout_at_max_range = 0.35;
  // A low sun ahead of some headings: glints on the wave faces come into view.
  const double elevation = 0.21, azimuth = 0.6;
  p.appearance.sun_north = std::cos(elevation) * std::cos(azimuth);
  p.appearance.sun_east = std::cos(elevation) * std::sin(azimuth);
  p.appearance.sun_down = -std::sin(elevation);
  p.appearance.visibility_m = 60.0;
  return p;
}

}  // namespace helmsman::camera
