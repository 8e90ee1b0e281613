#pragma once
// Vessel parameter structs, one per component, units in every field name. Loaded from a
// vessel file such as config/vessels/tito_neri.yaml with the strict reader.

#include <string>
#include <vector>

namespace helmsman::config {
class Reader;
}

namespace helmsman::vessel {

struct MassParams {
  double m_kg = 16.9;
  double iz_kgm2 = 0.51;  // about the body z axis through the centre of gravity
};

// Positive entries of the added-mass matrix M_A (M = M_RB + M_A).
struct AddedMassParams {
  double x_udot_kg = 0.0;
  double y_vdot_kg = 0.0;
  double n_rdot_kgm2 = 0.0;
  double y_rdot_kgm = 0.0;  // sway-yaw coupling, M_A(2,3)
  double n_vdot_kgm = 0.0;  // M_A(3,2)
};

// D(nu) = D_lin + diag(X_uu|u|, Y_vv|v|, N_rr|r|); the force on the hull is -D(nu)*nu.
struct DampingParams {
  double d11_ns_per_m = 0.0;
  double d22_ns_per_m = 0.0;
  double d26_ns = 0.0;   // sway force per yaw rate, N/(rad/s)
  double d62_ns = 0.0;   // yaw moment per sway speed, N m/(m/s)
  double d66_nms = 0.0;  // yaw moment per yaw rate, N m/(rad/s)
  double x_uu_ns2_per_m2 = 0.0;
  double y_vv_ns2_per_m2 = 0.0;
  double n_rr_nms2 = 0.0;  // N m/(rad/s)^2
};

struct HullParams {
  MassParams mass;
  AddedMassParams added_mass;
  DampingParams damping;
};

// Azimuth thruster; angle 0 = thrust along body +x, positive turns the thrust towards +y.
struct AzimuthParams {
  std::string id;
  double x_m = 0.0;
  double y_m = 0.0;
  double max_speed_rps = 60.0;     // propeller speed limit, symmetric
  double speed_rate_rps2 = 120.0;  // propeller acceleration limit
  double min_angle_rad = -2.356;
  double max_angle_rad = 2.356;
  double angle_rate_radps = 2.2;              // slew rate
  double thrust_coefficient_ns2 = 0.0009752;  // F = k*n*|n| newton, n in rev/s
};

// Tunnel thruster pushing along body +y for positive PWM.
struct TunnelParams {
  bool present = true;
  double x_m = 0.0;
  double y_m = 0.0;
  double max_pwm = 1.0;
  double pwm_rate_per_s = 2.0;
  double thrust_per_pwm_n = 3.575;
};

struct GnssParams {
  double rate_hz = 5.0;
  double position_noise_m = 0.0;    // 1-sigma per axis
  double velocity_noise_mps = 0.0;  // 1-sigma per axis
  double latency_s = 0.0;
  double dropout_probability = 0.0;  // per fix
  double stale_after_s = 1.0;
};

struct HeadingSensorParams {
  double rate_hz = 16.0;
  double heading_noise_rad = 0.0;
  double yaw_rate_noise_radps = 0.0;
  double latency_s = 0.0;
  double dropout_probability = 0.0;
  double stale_after_s = 0.5;
};

struct SensorParams {
  GnssParams gnss;
  HeadingSensorParams heading;
};

struct VesselParams {
  std::string name;
  double length_m = 1.0;
  double beam_m = 0.3;
  double integration_rate_hz = 200.0;  // fixed RK4 step = 1 / rate
  HullParams hull;
  std::vector<AzimuthParams> azimuths;
  TunnelParams bow_thruster;
  SensorParams sensors;
};

// Throws helmsman::config::ConfigError naming file, key and reason.
VesselParams load_vessel_params(const std::string& path);
VesselParams parse_vessel_params(config::Reader& root);

}  // namespace helmsman::vessel
