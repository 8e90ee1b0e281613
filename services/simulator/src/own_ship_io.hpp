#pragma once
// The simulator's own-ship I/O setting. `dds` (default): thruster_command in, vessel_state
// out, as a service on the bus. `serial`: the boat behind its own wire protocols, as the
// real Tito Neri is, for the vessel gateway: a pseudo-terminal with the Arduino firmware's
// behaviour and an NMEA 0183 TCP server (see serial_own_ship.hpp). `ros2`: the boat behind
// the lab's ROS 2 bridge (see ros2_own_ship.hpp). The world (traffic, camera, truth topics,
// mission) is the same either way.
#include <string>

#include "helmsman/config/reader.hpp"
#include "helmsman/vessel_io/firmware_emulator.hpp"
#include "helmsman/vessel_io/local_frame.hpp"

namespace helmsman::simulator_service {

// The boat under either wire-protocol I/O: its firmware, IMU and GNSS receiver.
struct BoatSettings {
  double telemetry_rate_hz = 25.0;             // the firmware's telemetry [Hz]
  int fix_quality = 4;                         // GGA quality reported (4 = RTK fixed)
  double hdop = 0.6;                           // GGA HDOP reported
  vessel_io::Datum datum;                      // NED origin of the scenario, WGS84
  vessel_io::FirmwareParams firmware;          // field order, 4 s watchdog, dead bands
  double magnetic_field_horizontal_ut = 18.5;  // Delft [uT]
  double magnetic_field_vertical_ut = 45.5;    // Delft, down [uT]
};

struct SerialOwnShipSettings {
  // Symlink made to the pseudo-terminal (e.g. what the gateway opens as its device); empty:
  // none, the pts path is only logged.
  std::string device_link;
  std::string nmea_host = "127.0.0.1";  // address the NMEA server listens on
  int nmea_port = 9001;                 // the Emlid Reach's NMEA port
  BoatSettings boat;
};

struct Ros2OwnShipSettings {
  std::string vessel_id = "RAS_TN_DB";  // the lab's VESSEL_ID: topics rt/<vessel_id>/...
  double priority_hold_s = 3.0;         // the priority channel holds the normal one off [s]
  BoatSettings boat;
};

struct OwnShipIo {
  std::string mode = "dds";  // dds | serial | ros2
  SerialOwnShipSettings serial;
  Ros2OwnShipSettings ros2;
};

// Keys `own_ship_io`, `serial_own_ship` and `ros2_own_ship` of config/simulator.yaml.
OwnShipIo read_own_ship_io(config::Reader& config);

}  // namespace helmsman::simulator_service
