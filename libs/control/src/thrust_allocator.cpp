#include "helmsman/control/thrust_allocator.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace helmsman::control {
namespace {

constexpr double kPi = std::numbers::pi;

double wrap(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

double step_towards(double from, double to, double max_step) {
  return from + std::clamp(to - from, -max_step, max_step);
}

}  // namespace

ThrustAllocatorParams allocator_params(const vessel::VesselParams& v) {
  ThrustAllocatorParams p;
  p.azimuths = v.azimuths;
  p.bow = v.bow_thruster;
  return p;
}

ThrustAllocator::ThrustAllocator(const ThrustAllocatorParams& p) : p_(p) {
  if (p.azimuths.empty()) throw std::invalid_argument("thrust allocator: no azimuth thrusters");
  const auto na = p.azimuths.size();
  const auto cols = static_cast<Eigen::Index>(2 * na + (p.bow.present ? 1 : 0));
  b_.resize(3, cols);
  f_max_.resize(cols);
  for (std::size_t i = 0; i < na; ++i) {
    const auto& a = p.azimuths[i];
    const auto c = static_cast<Eigen::Index>(2 * i);
    b_.col(c) << 1.0, 0.0, -a.y_m;
    b_.col(c + 1) << 0.0, 1.0, a.x_m;
    f_max_(c) = f_max_(c + 1) = a.thrust_coefficient_ns2 * a.max_speed_rps * a.max_speed_rps;
  }
  if (p.bow.present) {
    b_.col(cols - 1) << 0.0, 1.0, p.bow.x_m;
    f_max_(cols - 1) = p.bow.thrust_per_pwm_n * p.bow.max_pwm;
  }
  reset();
}

void ThrustAllocator::reset() {
  prev_ = {};
  prev_.azimuths.resize(p_.azimuths.size());
}

void ThrustAllocator::reset(const vessel::ThrusterCommand& current) {
  reset();
  if (current.azimuths.size() == prev_.azimuths.size()) prev_ = current;
}

// Minimum weighted norm f with B f = tau over the thrusters still free; a thruster beyond
// its limit is scaled back onto it and removed from the free set.
Eigen::VectorXd ThrustAllocator::solve_forces(const Vector3& tau, bool& saturated) const {
  const auto n = b_.cols();
  const auto na = static_cast<Eigen::Index>(p_.azimuths.size());
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n), w_inv = Eigen::VectorXd::Ones(n);
  if (p_.bow.present) w_inv(n - 1) = 1.0 / p_.bow_weight;
  std::vector<bool> fixed(static_cast<std::size_t>(n), false);
  for (int pass = 0; pass <= p_.redistribution_passes; ++pass) {
    Eigen::VectorXd wf = w_inv;
    for (Eigen::Index j = 0; j < n; ++j)
      wf(j) = fixed[static_cast<std::size_t>(j)] ? 0.0 : w_inv(j);
    const Vector3 rest = tau - b_ * f;
    const Eigen::Matrix3d g = b_ * wf.asDiagonal() * b_.transpose();
    const Vector3 lambda = g.completeOrthogonalDecomposition().solve(rest);
    f += wf.asDiagonal() * b_.transpose() * lambda;
    bool clipped = false;
    for (Eigen::Index i = 0; i < na; ++i) {
      const double mag = f.segment<2>(2 * i).norm();
      if (mag > f_max_(2 * i) * (1.0 + 1e-9)) {
        f.segment<2>(2 * i) *= f_max_(2 * i) / mag;
        fixed[static_cast<std::size_t>(2 * i)] = fixed[static_cast<std::size_t>(2 * i + 1)] = true;
        clipped = true;
      }
    }
    if (p_.bow.present && std::abs(f(n - 1)) > f_max_(n - 1) * (1.0 + 1e-9)) {
      f(n - 1) = std::copysign(f_max_(n - 1), f(n - 1));
      fixed[static_cast<std::size_t>(n - 1)] = true;
      clipped = true;
    }
    saturated = saturated || clipped;
    if (!clipped) break;
  }
  return f;
}

void ThrustAllocator::to_azimuth(std::size_t i, double fx, double fy, double dt,
                                 Allocation& out) const {
  const auto& a = p_.azimuths[i];
  const auto& prev = prev_.azimuths[i];
  const double mag = std::hypot(fx, fy);
  double angle = prev.angle_rad, n = 0.0;
  if (mag >= p_.min_thrust_n) {
    const double phi = std::atan2(fy, fx);
    const double speed = std::sqrt(mag / a.thrust_coefficient_ns2);
    double best = 1e9;
    for (const auto& [cand, sign] : {std::pair{phi, 1.0}, std::pair{wrap(phi + kPi), -1.0}}) {
      if (cand < a.min_angle_rad || cand > a.max_angle_rad) continue;
      if (std::abs(cand - prev.angle_rad) < best) {
        best = std::abs(cand - prev.angle_rad);
        angle = cand;
        n = sign * speed;
      }
    }
  }
  auto& cmd = out.command.azimuths[i];
  cmd.angle_rad = step_towards(prev.angle_rad, angle, a.angle_rate_radps * dt);
  // Thrust only the share that points the right way while the angle is still slewing.
  const double aligned = std::max(0.0, std::cos(angle - cmd.angle_rad));
  const double n_target = std::clamp(n * std::sqrt(aligned), -a.max_speed_rps, a.max_speed_rps);
  cmd.speed_rps = step_towards(prev.speed_rps, n_target, a.speed_rate_rps2 * dt);
  out.rate_limited = out.rate_limited || cmd.angle_rad != angle || cmd.speed_rps != n_target;
}

Allocation ThrustAllocator::allocate(const Vector3& tau_in, double dt) {
  Allocation out;
  out.tau_requested = tau_in;
  const Vector3 tau = tau_in.allFinite() ? tau_in : Vector3::Zero();
  dt = std::isfinite(dt) && dt > 0.0 ? dt : 0.0;
  const Eigen::VectorXd f = solve_forces(tau, out.force_saturated);
  out.command.azimuths.resize(p_.azimuths.size());
  for (std::size_t i = 0; i < p_.azimuths.size(); ++i) {
    const auto c = static_cast<Eigen::Index>(2 * i);
    to_azimuth(i, f(c), f(c + 1), dt, out);
  }
  if (p_.bow.present) {
    const double pwm =
        std::clamp(f(f.size() - 1) / p_.bow.thrust_per_pwm_n, -p_.bow.max_pwm, p_.bow.max_pwm);
    out.command.bow_pwm = step_towards(prev_.bow_pwm, pwm, p_.bow.pwm_rate_per_s * dt);
    out.rate_limited = out.rate_limited || out.command.bow_pwm != pwm;
  }
  out.tau_achieved = tau_of(out.command);
  out.residual = tau_in - out.tau_achieved;
  prev_ = out.command;
  return out;
}

Vector3 ThrustAllocator::tau_of(const vessel::ThrusterCommand& cmd) const {
  Vector3 t = Vector3::Zero();
  for (std::size_t i = 0; i < p_.azimuths.size() && i < cmd.azimuths.size(); ++i) {
    const auto& a = p_.azimuths[i];
    const double n = cmd.azimuths[i].speed_rps, ang = cmd.azimuths[i].angle_rad;
    const double f = a.thrust_coefficient_ns2 * n * std::abs(n);
    const double fx = f * std::cos(ang), fy = f * std::sin(ang);
    t += Vector3(fx, fy, a.x_m * fy - a.y_m * fx);
  }
  if (p_.bow.present) {
    const double fy = p_.bow.thrust_per_pwm_n * cmd.bow_pwm;
    t += Vector3(0.0, fy, p_.bow.x_m * fy);
  }
  return t;
}

}  // namespace helmsman::control
