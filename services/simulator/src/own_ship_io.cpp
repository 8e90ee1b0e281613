#include "own_ship_io.hpp"

#include "helmsman/contract/contract.hpp"
#include "helmsman/vessel_io/datum_config.hpp"

namespace helmsman::simulator_service {
namespace {

// The boat keys, the same under serial_own_ship and ros2_own_ship.
void read_boat(config::Reader& r, BoatSettings& b) {
  b.telemetry_rate_hz = r.number_or("telemetry_rate_hz", b.telemetry_rate_hz, {1.0, 100.0});
  b.fix_quality = static_cast<int>(r.integer_or("fix_quality", b.fix_quality, 0, 8));
  b.hdop = r.number_or("hdop", b.hdop, {0.1, 99.0});
  const auto order = r.choice_or("field_order", "port_first", {"port_first", "starboard_first"});
  b.firmware.field_order = *vessel_io::parse_field_order(order);
  b.firmware.watchdog_s = r.number_or("watchdog_s", b.firmware.watchdog_s, {0.1, 60.0});
  b.datum = vessel_io::read_datum(r.child_if("datum"), b.datum);
}

void read_serial(std::optional<config::Reader> r, SerialOwnShipSettings& s) {
  if (!r) return;
  s.device_link = r->text_or("device_link", s.device_link);
  s.nmea_host = r->text_or("nmea_host", s.nmea_host);
  s.nmea_port = static_cast<int>(r->integer_or("nmea_port", s.nmea_port, 1, 65535));
  read_boat(*r, s.boat);
  r->finish();
}

void read_ros2(std::optional<config::Reader> r, Ros2OwnShipSettings& s) {
  if (!r) return;
  s.vessel_id = r->text_or("vessel_id", s.vessel_id);
  if (!contract::valid_vessel_id(s.vessel_id)) {
    r->fail("vessel_id", "must be a ROS 2 name segment (letters, digits, '_'; not a digit first)");
  }
  s.priority_hold_s = r->number_or("priority_hold_s", s.priority_hold_s, {0.1, 60.0});
  read_boat(*r, s.boat);
  r->finish();
}

}  // namespace

OwnShipIo read_own_ship_io(config::Reader& c) {
  OwnShipIo io;
  io.mode = c.choice_or("own_ship_io", io.mode, {"dds", "serial", "ros2"});
  read_serial(c.child_if("serial_own_ship"), io.serial);
  read_ros2(c.child_if("ros2_own_ship"), io.ros2);
  return io;
}

}  // namespace helmsman::simulator_service
