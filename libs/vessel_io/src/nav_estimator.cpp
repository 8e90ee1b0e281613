#include "helmsman/vessel_io/nav_estimator.hpp"

#include <cmath>
#include <numbers>

namespace helmsman::vessel_io {

double wrap_pi(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  a = std::fmod(a + std::numbers::pi, two_pi);
  if (a < 0.0) a += two_pi;
  return a - std::numbers::pi;
}

const char* to_string(ImuAxes a) { return a == ImuAxes::kZUp ? "z_up" : "z_down"; }

std::optional<ImuAxes> parse_imu_axes(std::string_view name) {
  if (name == "z_up") return ImuAxes::kZUp;
  if (name == "z_down") return ImuAxes::kZDown;
  return std::nullopt;
}

// z up -> z down: a half turn about x (y and z change sign).
std::array<double, 3> body_from_imu(const std::array<double, 3>& v, ImuAxes axes) {
  if (axes == ImuAxes::kZDown) return v;
  return {v[0], -v[1], -v[2]};
}

std::array<double, 3> imu_from_body(const std::array<double, 3>& v, ImuAxes axes) {
  return body_from_imu(v, axes);
}

std::optional<double> magnetometer_heading(double mx, double my, double offset_rad) {
  if (!std::isfinite(mx) || !std::isfinite(my) || std::hypot(mx, my) < 1e-3) return std::nullopt;
  return wrap_pi(std::atan2(-my, mx) + offset_rad);
}

void NavEstimator::on_fix(std::int64_t t_ns, double north_m, double east_m) {
  const double dt = static_cast<double>(t_ns - fix_ns_) * 1e-9;
  if (fixes_ == 0 || dt <= 0.0 || dt > p_.restart_after_s) {
    north_ = north_m;
    east_ = east_m;
    vn_ = ve_ = 0.0;
    fixes_ = 1;
    fix_ns_ = t_ns;
    return;
  }
  const double pn = north_ + vn_ * dt, pe = east_ + ve_ * dt;
  const double rn = north_m - pn, re = east_m - pe;
  if (fixes_ == 1) {  // second fix: the velocity from the difference, as a start
    vn_ = (north_m - north_) / dt;
    ve_ = (east_m - east_) / dt;
    north_ = north_m;
    east_ = east_m;
  } else {
    north_ = pn + p_.position_gain * rn;
    east_ = pe + p_.position_gain * re;
    vn_ += p_.velocity_gain * rn / dt;
    ve_ += p_.velocity_gain * re / dt;
  }
  ++fixes_;
  fix_ns_ = t_ns;
}

void NavEstimator::on_heading(std::int64_t t_ns, double psi_rad, std::optional<double> gyro_r) {
  if (gyro_r && !(std::abs(*gyro_r) <= kMaxYawRateRadps)) gyro_r.reset();  // NaN fails too
  const double dt = static_cast<double>(t_ns - heading_ns_) * 1e-9;
  if (headings_ == 0 || dt <= 0.0 || dt > p_.restart_after_s) {
    psi_ = psi_rad;
    r_ = gyro_r.value_or(0.0);
    headings_ = 1;
    heading_ns_ = t_ns;
    return;
  }
  const double predicted = psi_ + r_ * dt;
  const double residual = wrap_pi(psi_rad - predicted);
  psi_ = predicted + p_.heading_gain * residual;
  r_ = gyro_r ? *gyro_r : r_ + p_.yaw_rate_gain * residual / dt;
  ++headings_;
  heading_ns_ = t_ns;
}

}  // namespace helmsman::vessel_io
