#include "boat_sensors.hpp"

#include "helmsman/vessel_io/nav_estimator.hpp"

#include <cmath>
#include <ctime>
#include <numbers>

namespace helmsman::simulator_service {

vessel_io::FirmwareSensors BoatSensors::sample(std::int64_t t_ns,
                                               const vessel::VesselSimulator& v) {
  const auto& now = v.truth();
  const auto& before = previous_truth_ns_ < 0 ? now : previous_truth_;
  const double dt_s =
      previous_truth_ns_ < 0 ? 0.0 : static_cast<double>(t_ns - previous_truth_ns_) * 1e-9;
  const auto& m = v.measured();
  vessel_io::FirmwareSensors f;
  const double du = dt_s > 0.0 ? (now.u_mps - before.u_mps) / dt_s : 0.0;
  const double dv = dt_s > 0.0 ? (now.v_mps - before.v_mps) / dt_s : 0.0;
  // Computed in the body frame (x forward, y starboard, z down; the accelerometer measures
  // specific force, at rest z = -g), sent in the BNO055's own axes as the firmware does (board
  // flat, x forward: z up).
  constexpr auto kAxes = vessel_io::ImuAxes::kZUp;
  f.accelerometer_mps2 = vessel_io::imu_from_body(
      {du - now.r_radps * now.v_mps, dv + now.r_radps * now.u_mps, -9.81}, kAxes);
  f.gyro_radps = vessel_io::imu_from_body({0.0, 0.0, m.r_radps}, kAxes);
  const double b = s_.magnetic_field_horizontal_ut;
  f.magnetometer_ut = vessel_io::imu_from_body(
      {b * std::cos(m.psi_rad), -b * std::sin(m.psi_rad), s_.magnetic_field_vertical_ut}, kAxes);
  const auto& az = v.thrusters().azimuths();
  f.measured_rpm_port = vessel_io::rps_to_rpm(az[layout_.port].speed_rps());
  f.measured_rpm_starboard = vessel_io::rps_to_rpm(az[layout_.starboard].speed_rps());
  previous_truth_ = now;
  previous_truth_ns_ = t_ns;
  return f;
}

vessel_io::FixReport fix_report(const vessel::MeasuredState& m, const vessel_io::LocalFrame& frame,
                                std::int64_t utc_ns, const BoatSettings& s) {
  const auto g = frame.to_geodetic({m.x_m, m.y_m, 0.0});
  vessel_io::FixReport f;
  f.utc_s_of_day = std::fmod(static_cast<double>(utc_ns) * 1e-9, 86400.0);
  f.latitude_deg = g.latitude_deg;
  f.longitude_deg = g.longitude_deg;
  f.altitude_m = g.height_m;
  f.quality = s.fix_quality;
  f.hdop = s.hdop;
  f.speed_mps = std::hypot(m.velocity_north_mps, m.velocity_east_mps);
  const double course = std::atan2(m.velocity_east_mps, m.velocity_north_mps);
  f.course_rad = course < 0.0 ? course + 2.0 * std::numbers::pi : course;
  const std::time_t seconds = static_cast<std::time_t>(utc_ns / 1'000'000'000);
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  f.day = tm.tm_mday;
  f.month = tm.tm_mon + 1;
  f.year = tm.tm_year + 1900;
  return f;
}

vessel::ThrusterCommand thruster_command(const vessel_io::WireReference& o,
                                         const AzimuthLayout& layout) {
  vessel::ThrusterCommand c;
  c.azimuths.resize(layout.count);
  c.azimuths[layout.port] = {vessel_io::rpm_to_rps(o.port_rpm),
                             vessel_io::degrees_to_rad(o.port_angle_deg)};
  c.azimuths[layout.starboard] = {vessel_io::rpm_to_rps(o.starboard_rpm),
                                  vessel_io::degrees_to_rad(o.starboard_angle_deg)};
  c.bow_pwm = o.bow;
  return c;
}

}  // namespace helmsman::simulator_service
