#include "helmsman/control/state_estimator.hpp"

#include <algorithm>
#include <cmath>

#include "helmsman/control/trajectory.hpp"

namespace helmsman::control {
namespace {

// Scalar measurement z = h' x + noise of variance `var` on a 2-state filter; returns the
// gain (the caller applies it, so both NED axes can share one covariance).
Eigen::Vector2d gain_and_update(Eigen::Matrix2d& P, const Eigen::Vector2d& h, double var) {
  const Eigen::Vector2d ph = P * h;
  const Eigen::Vector2d k = ph / (h.dot(ph) + var);
  P -= k * ph.transpose();
  P = 0.5 * (P + P.transpose());
  return k;
}

// Constant-rate model with white noise of spectral density q on the rate's derivative.
void predict_cov(Eigen::Matrix2d& P, double dt, double q) {
  Eigen::Matrix2d F;
  F << 1.0, dt, 0.0, 1.0;
  Eigen::Matrix2d Q;
  Q << dt * dt * dt / 3.0, dt * dt / 2.0, dt * dt / 2.0, dt;
  P = F * P * F.transpose() + q * Q;
}

Eigen::Vector2d rotate(const Eigen::Vector2d& v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

}  // namespace

StateEstimatorParams estimator_params(const vessel::SensorParams& s) {
  StateEstimatorParams p;
  // A noise-free sensor model still needs a positive variance for the update.
  p.position_noise_m = std::max(s.gnss.position_noise_m, 1e-4);
  p.velocity_noise_mps = std::max(s.gnss.velocity_noise_mps, 1e-4);
  p.gnss_latency_s = s.gnss.latency_s;
  p.heading_noise_rad = std::max(s.heading.heading_noise_rad, 1e-5);
  p.yaw_rate_noise_radps = std::max(s.heading.yaw_rate_noise_radps, 1e-5);
  p.heading_latency_s = s.heading.latency_s;
  return p;
}

StateEstimator::StateEstimator(const StateEstimatorParams& p,
                               const std::optional<vessel::HullParams>& hull)
    : p_(p) {
  if (hull) model_.emplace(*hull);
}

void StateEstimator::reset() {
  started_ = false;
  last_raw_.reset();
}

void StateEstimator::start(std::int64_t now_ns, const vessel::VesselState& m) {
  const double c = std::cos(m.psi_rad), s = std::sin(m.psi_rad);
  pos_ = {m.x_m, m.y_m};
  vel_ = {c * m.u_mps - s * m.v_mps, s * m.u_mps + c * m.v_mps};
  psi_ = m.psi_rad;
  r_ = m.r_radps;
  p_pos_ << p_.position_noise_m * p_.position_noise_m, 0.0, 0.0,
      p_.velocity_noise_mps * p_.velocity_noise_mps;
  p_psi_ << p_.heading_noise_rad * p_.heading_noise_rad, 0.0, 0.0,
      p_.yaw_rate_noise_radps * p_.yaw_rate_noise_radps;
  started_ = true;
  last_ns_ = last_measurement_ns_ = now_ns;
  last_raw_ = m;
}

void StateEstimator::predict(double dt) {
  if (dt <= 0.0) return;
  // Body velocity held constant (or driven by the model): the NED velocity turns with r.
  if (model_ && tau_) {
    const vessel::VesselState x = estimate();
    const Eigen::Vector3d acc = model_->acceleration({x.u_mps, x.v_mps, x.r_radps}, *tau_);
    vel_ += rotate({acc.x(), acc.y()}, psi_) * dt;
    r_ += acc.z() * dt;
  }
  const double turn = r_ * dt;
  pos_ += rotate(vel_, 0.5 * turn) * dt;
  vel_ = rotate(vel_, turn);
  psi_ = wrap_angle(psi_ + turn);
  const bool aided = model_ && tau_;
  predict_cov(p_pos_, dt, aided ? p_.model_acceleration_psd_m2ps3 : p_.acceleration_psd_m2ps3);
  predict_cov(p_psi_, dt,
              aided ? p_.model_yaw_acceleration_psd_rad2ps3 : p_.yaw_acceleration_psd_rad2ps3);
}

vessel::VesselState StateEstimator::update(std::int64_t now_ns, const vessel::VesselState& m) {
  if (!p_.enabled) return m;
  const double since_s = static_cast<double>(now_ns - last_measurement_ns_) * 1e-9;
  if (!started_ || now_ns < last_ns_ || since_s > p_.reset_after_s) {
    start(now_ns, m);
    return estimate();
  }
  predict(static_cast<double>(now_ns - last_ns_) * 1e-9);
  last_ns_ = now_ns;
  const bool new_heading = m.psi_rad != last_raw_->psi_rad || m.r_radps != last_raw_->r_radps;
  const bool new_fix = m.x_m != last_raw_->x_m || m.y_m != last_raw_->y_m;
  if (new_heading) {
    const Eigen::Vector2d hp(1.0, -p_.heading_latency_s);
    Eigen::Vector2d k = gain_and_update(p_psi_, hp, p_.heading_noise_rad * p_.heading_noise_rad);
    const double innovation = wrap_angle(m.psi_rad - (psi_ - p_.heading_latency_s * r_));
    psi_ = wrap_angle(psi_ + k.x() * innovation);
    r_ += k.y() * innovation;
    k = gain_and_update(p_psi_, {0.0, 1.0}, p_.yaw_rate_noise_radps * p_.yaw_rate_noise_radps);
    const double dr = m.r_radps - r_;
    psi_ = wrap_angle(psi_ + k.x() * dr);
    r_ += k.y() * dr;
  }
  if (new_fix) {
    // NED velocity over ground as the GNSS measured it (undo the measured-heading rotation).
    const double c = std::cos(m.psi_rad), s = std::sin(m.psi_rad);
    const Eigen::Vector2d v_meas(c * m.u_mps - s * m.v_mps, s * m.u_mps + c * m.v_mps);
    const double lat = p_.gnss_latency_s;
    // A fix from `lat` ago: position behind by the distance run, velocity not yet turned.
    Eigen::Vector2d k =
        gain_and_update(p_pos_, {1.0, -lat}, p_.position_noise_m * p_.position_noise_m);
    const Eigen::Vector2d dp = Eigen::Vector2d(m.x_m, m.y_m) - (pos_ - lat * vel_);
    pos_ += k.x() * dp;
    vel_ += k.y() * dp;
    k = gain_and_update(p_pos_, {0.0, 1.0}, p_.velocity_noise_mps * p_.velocity_noise_mps);
    const Eigen::Vector2d dv = rotate(v_meas, r_ * lat) - vel_;
    pos_ += k.x() * dv;
    vel_ += k.y() * dv;
    last_measurement_ns_ = now_ns;
  }
  last_raw_ = m;
  return estimate();
}

vessel::VesselState StateEstimator::estimate() const {
  const double c = std::cos(psi_), s = std::sin(psi_);
  return {pos_.x(), pos_.y(), psi_, c * vel_.x() + s * vel_.y(), -s * vel_.x() + c * vel_.y(), r_};
}

}  // namespace helmsman::control
