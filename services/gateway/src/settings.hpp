#pragma once
// helmsman-gateway's own configuration keys (config/gateway.yaml documents each with its
// unit). Read with the strict reader: a bad value is a ConfigError (exit 2).
#include <string>

#include "helmsman/config/reader.hpp"
#include "helmsman/vessel_io/gateway_loop.hpp"

namespace helmsman::gateway_service {

struct LinkSettings {
  double reconnect_initial_s = 0.5;  // first retry after a lost link [s]
  double reconnect_max_s = 8.0;      // retry delay doubles up to this [s]
  double silence_timeout_s = 2.0;    // no byte for this long: the link counts as lost [s]
};

struct SerialSettings {
  std::string device = "/dev/ttyACM0";
  int baud = 115200;
  LinkSettings link;
};

struct NmeaSettings {
  std::string host = "192.168.42.1";  // the Emlid Reach's address
  int port = 9001;
  LinkSettings link;
};

// The lab's ROS 2 interface (backend ros2): topics rt/<vessel_id>/... (idl/topics.yaml).
struct Ros2Settings {
  std::string vessel_id = "RAS_TN_DB";  // the lab's VESSEL_ID
  // A GBAS (RTK) NavSatFix with a horizontal 1-sigma up to this is RTK fixed, else float [m].
  double rtk_fixed_max_std_m = 0.05;
};

struct GatewaySettings {
  std::string backend = "serial";  // serial | ros2
  std::string vessel_id = "own";
  // SCHED_FIFO priority of the gateway's threads (1..99), 0 = the normal scheduler. For a
  // boat computer shared with heavy loads; on the bench machine it made no measurable
  // difference to the command-to-wire tail (docs/benchmarks.md), hence off by default.
  int realtime_priority = 0;
  SerialSettings serial;
  NmeaSettings nmea;
  Ros2Settings ros2;
  vessel_io::GatewayParams loop;
};

// `contract_command_deadline_s`: default of command_timeout_s (thruster_command's deadline).
GatewaySettings read_settings(config::Reader& config, double contract_command_deadline_s);

}  // namespace helmsman::gateway_service
