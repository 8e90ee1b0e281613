#include "helmsman/vessel/fossen_model.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <numbers>

namespace helmsman::vessel {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

Matrix3 rotation(double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  Matrix3 r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}

Vector3 current_in_body(double psi, CurrentNed c) {
  return rotation(psi).transpose() * Vector3(c.north_mps, c.east_mps, 0.0);
}

}  // namespace

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

Vector3 relative_velocity(const VesselState& s, CurrentNed current) {
  return Vector3(s.u_mps, s.v_mps, s.r_radps) - current_in_body(s.psi_rad, current);
}

FossenModel::FossenModel(const HullParams& p) {
  const auto& m = p.mass;
  const auto& a = p.added_mass;
  m_ << m.m_kg + a.x_udot_kg, 0, 0,           //
      0, m.m_kg + a.y_vdot_kg, a.y_rdot_kgm,  //
      0, a.n_vdot_kgm, m.iz_kgm2 + a.n_rdot_kgm2;
  m_inv_ = m_.inverse();
  const auto& d = p.damping;
  d_lin_ << d.d11_ns_per_m, 0, 0,   //
      0, d.d22_ns_per_m, d.d26_ns,  //
      0, d.d62_ns, d.d66_nms;
  d_quad_ << d.x_uu_ns2_per_m2, d.y_vv_ns2_per_m2, d.n_rr_nms2;
}

// C = C_RB + C_A for a body origin at the centre of gravity; the symmetric part of the
// off-diagonal mass enters as in Fossen (2011) eq. 6.43/6.99, keeping C skew-symmetric.
Matrix3 FossenModel::coriolis(const Vector3& nu) const {
  const double m11 = m_(0, 0), m22 = m_(1, 1);
  const double m23 = 0.5 * (m_(1, 2) + m_(2, 1));
  const double a = m22 * nu(1) + m23 * nu(2);
  const double b = m11 * nu(0);
  Matrix3 c;
  c << 0, 0, -a,  //
      0, 0, b,    //
      a, -b, 0;
  return c;
}

double FossenModel::sway_yaw_growth_rate(double u) const {
  // M22 * [v_dot, r_dot] = -N(u) * [v, r] from the sway and yaw rows of C(nu)*nu + D*nu.
  Eigen::Matrix2d m2 = m_.bottomRightCorner<2, 2>();
  Eigen::Matrix2d n;
  n << d_lin_(1, 1), d_lin_(1, 2) + m_(0, 0) * u,  //
      d_lin_(2, 1) + (m_(1, 1) - m_(0, 0)) * u, d_lin_(2, 2);
  const Eigen::Matrix2d a = -m2.inverse() * n;
  return Eigen::EigenSolver<Eigen::Matrix2d>(a).eigenvalues().real().maxCoeff();
}

Vector3 FossenModel::damping_force(const Vector3& nu) const {
  return d_lin_ * nu + d_quad_.cwiseProduct(nu.cwiseAbs()).cwiseProduct(nu);
}

Vector3 FossenModel::acceleration(const Vector3& nu, const Vector3& tau) const {
  return m_inv_ * (tau - coriolis(nu) * nu - damping_force(nu));
}

VesselState FossenModel::step(const VesselState& s, const Vector3& tau, CurrentNed current,
                              double dt) const {
  const Vector3 vc(current.north_mps, current.east_mps, 0.0);
  auto deriv = [&](const Vector6& x) {
    Vector6 dx;
    const Vector3 nu = x.tail<3>();
    dx.head<3>() = rotation(x(2)) * nu + vc;
    dx.tail<3>() = acceleration(nu, tau);
    return dx;
  };
  Vector6 x;
  x.head<3>() << s.x_m, s.y_m, s.psi_rad;
  x.tail<3>() = relative_velocity(s, current);
  const Vector6 k1 = deriv(x);
  const Vector6 k2 = deriv(x + 0.5 * dt * k1);
  const Vector6 k3 = deriv(x + 0.5 * dt * k2);
  const Vector6 k4 = deriv(x + dt * k3);
  x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  const Vector3 nu = x.tail<3>() + current_in_body(x(2), current);
  return {x(0), x(1), wrap_angle(x(2)), nu(0), nu(1), nu(2)};
}

}  // namespace helmsman::vessel
