#pragma once
// 3-DOF (surge, sway, yaw) manoeuvring model after Fossen:
//   M*nu_r_dot + C(nu_r)*nu_r + D(nu_r)*nu_r = tau,   eta_dot = R(psi)*nu_r + V_current
// with nu_r the velocity relative to the water. For an irrotational current constant in
// NED this relative-velocity form is exact for the 3-DOF rigid-body model with the centre
// of gravity at the body origin (Fossen 2011, property 8.1), so one state serves both.
// C = C_RB + C_A is skew-symmetric, hence with tau = 0 the kinetic energy only decays.

#include <Eigen/Core>

#include "helmsman/vessel/params.hpp"

namespace helmsman::vessel {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

// Pose in NED and body-frame velocity over ground.
struct VesselState {
  double x_m = 0.0;      // north
  double y_m = 0.0;      // east
  double psi_rad = 0.0;  // heading, clockwise from north, wrapped to (-pi, pi]
  double u_mps = 0.0;    // surge, body x
  double v_mps = 0.0;    // sway, body y
  double r_radps = 0.0;  // yaw rate
};

struct CurrentNed {
  double north_mps = 0.0;
  double east_mps = 0.0;
};

class FossenModel {
 public:
  explicit FossenModel(const HullParams& p);

  const Matrix3& mass() const { return m_; }
  Matrix3 coriolis(const Vector3& nu_r) const;
  Vector3 damping_force(const Vector3& nu_r) const;  // D(nu_r)*nu_r
  Vector3 acceleration(const Vector3& nu_r, const Vector3& tau) const;
  double kinetic_energy_j(const Vector3& nu_r) const { return 0.5 * nu_r.dot(m_ * nu_r); }
  // Largest real part of the sway-yaw eigenvalues linearised about straight motion at
  // surge speed u_mps (1/s): > 0 means directionally unstable (the Munk moment wins).
  double sway_yaw_growth_rate(double u_mps) const;

  // One classical RK4 step with tau (body frame, N, N, N m) held constant over dt_s.
  VesselState step(const VesselState& s, const Vector3& tau, CurrentNed current, double dt_s) const;

 private:
  Matrix3 m_;
  Matrix3 m_inv_;
  Matrix3 d_lin_;
  Vector3 d_quad_;
};

double wrap_angle(double a_rad);
// Body velocity over ground minus the current seen in the body frame.
Vector3 relative_velocity(const VesselState& s, CurrentNed current);

}  // namespace helmsman::vessel
