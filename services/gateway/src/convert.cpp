#include "convert.hpp"

#include <cmath>

#include "helmsman/bus/header.hpp"
#include "helmsman/bus/ros2_header.hpp"
#include "helmsman/bus/vessel_state.hpp"

namespace helmsman::gateway_service {

vessel_io::ActuatorSetpoint to_setpoint(const msg::ThrusterCommand& c) {
  vessel_io::ActuatorSetpoint s;
  s.starboard_rps = c.starboard().propeller_speed();
  s.starboard_angle_rad = c.starboard().angle();
  s.port_rps = c.port().propeller_speed();
  s.port_angle_rad = c.port().angle();
  s.bow = c.bow_pwm();
  return s;
}

msg::VesselState to_message(const vessel_io::StateEstimate& e, const std::string& vessel_id,
                            std::int64_t stamp_ns, std::uint64_t seq) {
  msg::VesselState s = bus::vessel_state(vessel_id, bus::header(stamp_ns, "ned", seq), e.north_m,
                                         e.east_m, e.psi_rad, e.u_mps, e.v_mps, e.r_radps);
  s.valid_mask(
      bus::valid_mask(e.position_valid, e.heading_valid, e.velocity_valid, e.yaw_rate_valid));
  s.position_std(e.position_std_m);
  s.heading_std(e.heading_std_rad);
  s.quality(e.quality);
  return s;
}

}  // namespace helmsman::gateway_service

namespace helmsman::gateway_service {

sensor_msgs::msg::dds_::JointState_ to_joint_state(const vessel_io::ros2::JointReference& j,
                                                   std::int64_t stamp_ns) {
  sensor_msgs::msg::dds_::JointState_ m;
  m.header_(bus::ros2_header(stamp_ns, ""));
  m.name_(j.name);
  m.position_(j.position);
  m.velocity_(j.velocity);
  m.effort_(j.effort);
  return m;
}

vessel_io::ros2::NavSatFix to_navsatfix(const sensor_msgs::msg::dds_::NavSatFix_& m) {
  vessel_io::ros2::NavSatFix f;
  f.stamp_ns = bus::ros2_stamp_ns(m.header_());
  f.status = static_cast<std::int8_t>(m.status_().status_());  // ROS int8 on an IDL octet
  f.latitude_deg = m.latitude_();
  f.longitude_deg = m.longitude_();
  f.altitude_m = m.altitude_();
  f.position_covariance = m.position_covariance_();
  f.position_covariance_type = m.position_covariance_type_();
  return f;
}

std::optional<double> yaw_rate_radps(const sensor_msgs::msg::dds_::Imu_& m) {
  return vessel_io::ros2::usable_yaw_rate(m.angular_velocity_().z_());
}

}  // namespace helmsman::gateway_service
