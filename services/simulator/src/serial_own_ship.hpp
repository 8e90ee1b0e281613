#pragma once
// The simulated Tito Neri behind its real wire protocols (own_ship_io: serial):
// - a pseudo-terminal (posix_openpt) with the Arduino firmware's behaviour
//   (vessel_io::FirmwareEmulator): `r...` references drive the simulated thrusters, bad
//   lines get `[Error]` answers, 4 s watchdog, dead bands, whole degrees, and 25 Hz `t;...`
//   telemetry with IMU (gyro, accelerometer) and magnetometer from the sensor model;
// - an NMEA 0183 TCP server: GGA, RMC and VTG for every released GNSS fix (5 Hz for the
//   Tito Neri) about the configured datum.
// Everything runs in the simulator's step (non-blocking fds), no thread.
#include <cstdint>
#include <string>
#include <vector>

#include "boat_sensors.hpp"
#include "conversions.hpp"
#include "helmsman/vessel/simulator.hpp"
#include "helmsman/vessel_io/firmware_emulator.hpp"
#include "helmsman/vessel_io/local_frame.hpp"
#include "helmsman/vessel_io/nmea.hpp"
#include "own_ship_io.hpp"

namespace helmsman::simulator_service {

class SerialOwnShip {
 public:
  // Throws std::runtime_error when the pty or the TCP server cannot be made.
  SerialOwnShip(const SerialOwnShipSettings& s, const AzimuthLayout& layout, std::int64_t epoch_ns);
  ~SerialOwnShip();
  SerialOwnShip(const SerialOwnShip&) = delete;
  SerialOwnShip& operator=(const SerialOwnShip&) = delete;

  // At simulation time t_ns: takes the host's lines, answers them, sends telemetry when due
  // and NMEA for a new fix; returns what the firmware drives the thrusters with now.
  vessel::ThrusterCommand exchange(std::int64_t t_ns, const vessel::VesselSimulator& v);
  const std::string& device() const { return device_; }
  const vessel_io::FirmwareEmulator& firmware() const { return firmware_; }
  std::uint64_t nmea_clients() const { return clients_accepted_; }

 private:
  void read_host(std::int64_t t_ns);
  void send_telemetry(std::int64_t t_ns, const vessel::VesselSimulator& v);
  void serve_nmea(const vessel::VesselSimulator& v);
  void send_to_clients(const std::string& bytes);
  void write_host(const std::string& bytes);

  SerialOwnShipSettings s_;
  AzimuthLayout layout_;
  std::int64_t epoch_ns_;
  vessel_io::FirmwareEmulator firmware_;
  vessel_io::LineAssembler lines_;
  vessel_io::LocalFrame frame_;
  int master_ = -1, slave_ = -1, listen_ = -1;
  std::vector<int> clients_;
  std::uint64_t clients_accepted_ = 0;
  std::string device_;
  std::int64_t next_telemetry_ns_ = 0;
  std::int64_t telemetry_period_ns_;
  std::uint64_t last_fix_seq_ = 0;
  BoatSensors sensors_;
};

}  // namespace helmsman::simulator_service
