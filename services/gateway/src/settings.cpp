#include "settings.hpp"

#include <numbers>

#include "helmsman/contract/contract.hpp"
#include "helmsman/vessel_io/datum_config.hpp"

namespace helmsman::gateway_service {
namespace {

using config::Range;

LinkSettings read_link(config::Reader& r, LinkSettings l) {
  l.reconnect_initial_s = r.number_or("reconnect_initial_s", l.reconnect_initial_s, {0.01, 60.0});
  l.reconnect_max_s = r.number_or("reconnect_max_s", l.reconnect_max_s, {0.01, 600.0});
  if (l.reconnect_max_s < l.reconnect_initial_s) {
    r.fail("reconnect_max_s", "must not be below reconnect_initial_s");
  }
  l.silence_timeout_s = r.number_or("silence_timeout_s", l.silence_timeout_s, {0.1, 60.0});
  return l;
}

void read_serial(std::optional<config::Reader> r, SerialSettings& s, vessel_io::GatewayParams& p) {
  if (!r) return;
  s.device = r->text_or("device", s.device);
  if (s.device.empty()) r->fail("device", "must name the serial device");
  s.baud = static_cast<int>(r->integer_or("baud", s.baud, 9600, 115200));
  if (s.baud != 9600 && s.baud != 19200 && s.baud != 38400 && s.baud != 57600 && s.baud != 115200) {
    r->fail("baud", "must be 9600, 19200, 38400, 57600 or 115200 (the firmware: 115200)");
  }
  const auto order = r->choice_or("field_order", "port_first", {"port_first", "starboard_first"});
  p.field_order = *vessel_io::parse_field_order(order);
  s.link = read_link(*r, s.link);
  r->finish();
}

void read_nmea(std::optional<config::Reader> r, NmeaSettings& s) {
  if (!r) return;
  s.host = r->text_or("host", s.host);
  if (s.host.empty()) r->fail("host", "must name the receiver's host");
  s.port = static_cast<int>(r->integer_or("port", s.port, 1, 65535));
  s.link = read_link(*r, s.link);
  r->finish();
}

void read_reference(std::optional<config::Reader> r, vessel_io::GatewayParams& p) {
  if (!r) return;
  p.reference_period_s = r->number_or("period_s", p.reference_period_s, {0.01, 1.0});
  p.command_timeout_s = r->number_or("command_timeout_s", p.command_timeout_s, {0.02, 3.5});
  p.limits.max_rpm = r->number_or("max_rpm", p.limits.max_rpm, {1.0, 10000.0});
  p.limits.max_angle_deg =
      static_cast<int>(r->integer_or("max_angle_deg", p.limits.max_angle_deg, 0, 180));
  p.limits.max_bow = r->number_or("max_bow", p.limits.max_bow, {0.0, 1.0});
  p.dead_bands.propeller_rpm =
      r->number_or("dead_band_rpm", p.dead_bands.propeller_rpm, {0.0, 10000.0});
  p.dead_bands.bow = r->number_or("dead_band_bow", p.dead_bands.bow, {0.0, 1.0});
  r->finish();
}

void read_gnss(std::optional<config::Reader> r, vessel_io::GatewayParams& p) {
  if (!r) return;
  const auto rank =
      r->choice_or("min_fix", to_string(p.min_fix), {"gps", "dgps", "rtk_float", "rtk_fixed"});
  p.min_fix = *vessel_io::parse_fix_rank(rank);
  p.max_hdop = r->number_or("max_hdop", p.max_hdop, {0.1, 99.0});
  p.fix_timeout_s = r->number_or("fix_timeout_s", p.fix_timeout_s, {0.1, 10.0});
  p.max_fix_age_s = r->number_or("max_fix_age_s", p.max_fix_age_s, {0.0, 3600.0});
  p.max_speed_mps = r->number_or("max_speed_mps", p.max_speed_mps, {0.1, 50.0});
  p.jump_floor_m = r->number_or("jump_floor_m", p.jump_floor_m, {0.0, 1000.0});
  r->finish();
}

void read_ros2(std::optional<config::Reader> r, Ros2Settings& s) {
  if (!r) return;
  s.vessel_id = r->text_or("vessel_id", s.vessel_id);
  if (!contract::valid_vessel_id(s.vessel_id)) {
    r->fail("vessel_id", "must be a ROS 2 name segment (letters, digits, '_'; not a digit first)");
  }
  s.rtk_fixed_max_std_m = r->number_or("rtk_fixed_max_std_m", s.rtk_fixed_max_std_m, {0.001, 10.0});
  r->finish();
}

void read_heading(std::optional<config::Reader> r, vessel_io::GatewayParams& p, bool ros2) {
  if (!r) return;
  const auto source = r->choice_or("source", "magnetometer", {"magnetometer", "yaw"});
  if (source == "yaw" && !ros2) r->fail("source", "yaw is the ros2 backend's state/yaw topic");
  p.heading_source = *vessel_io::parse_heading_source(source);
  p.imu_axes = *vessel_io::parse_imu_axes(
      r->choice_or("imu_axes", vessel_io::to_string(p.imu_axes), {"z_up", "z_down"}));
  p.heading_offset_rad =
      r->number_or("offset_rad", p.heading_offset_rad, {-std::numbers::pi, std::numbers::pi});
  p.heading_std_rad = r->number_or("std_rad", p.heading_std_rad, {0.0, 1.0});
  p.telemetry_timeout_s = r->number_or("telemetry_timeout_s", p.telemetry_timeout_s, {0.05, 10.0});
  r->finish();
}

void read_estimator(std::optional<config::Reader> r, vessel_io::NavEstimatorParams& e) {
  if (!r) return;
  e.position_gain = r->number_or("position_gain", e.position_gain, {0.01, 1.0});
  e.velocity_gain = r->number_or("velocity_gain", e.velocity_gain, {0.001, 1.9});
  e.heading_gain = r->number_or("heading_gain", e.heading_gain, {0.01, 1.0});
  e.yaw_rate_gain = r->number_or("yaw_rate_gain", e.yaw_rate_gain, {0.001, 1.9});
  e.restart_after_s = r->number_or("restart_after_s", e.restart_after_s, {0.05, 60.0});
  r->finish();
}

}  // namespace

GatewaySettings read_settings(config::Reader& c, double contract_command_deadline_s) {
  GatewaySettings s;
  s.backend = c.choice_or("backend", s.backend, {"serial", "ros2"});
  s.vessel_id = c.text_or("vessel_id", s.vessel_id);
  if (s.vessel_id.empty()) c.fail("vessel_id", "must not be empty");
  s.realtime_priority =
      static_cast<int>(c.integer_or("realtime_priority", s.realtime_priority, 0, 99));
  s.loop.command_timeout_s = contract_command_deadline_s;
  read_serial(c.child_if("serial"), s.serial, s.loop);
  read_nmea(c.child_if("nmea"), s.nmea);
  read_reference(c.child_if("reference"), s.loop);
  s.loop.datum = vessel_io::read_datum(c.child_if("datum"), s.loop.datum);
  read_gnss(c.child_if("gnss"), s.loop);
  read_ros2(c.child_if("ros2"), s.ros2);
  read_heading(c.child_if("heading"), s.loop, s.backend == "ros2");
  read_estimator(c.child_if("estimator"), s.loop.estimator);
  if (s.loop.command_timeout_s + s.loop.reference_period_s >= 4.0) {
    c.fail("reference", "command_timeout_s + period_s must stay below the firmware's 4 s watchdog");
  }
  return s;
}

}  // namespace helmsman::gateway_service
