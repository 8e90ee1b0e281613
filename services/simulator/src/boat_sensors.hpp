#pragma once
// What the simulated Tito Neri's own instruments report, for both wire-protocol own-ship
// I/Os (serial and ros2): the firmware's IMU, magnetometer and measured rpm, one GNSS epoch
// as the receiver reports it, and what the firmware's output drives.
#include <cstdint>

#include "conversions.hpp"
#include "helmsman/vessel/simulator.hpp"
#include "helmsman/vessel_io/firmware_emulator.hpp"
#include "helmsman/vessel_io/local_frame.hpp"
#include "helmsman/vessel_io/nmea.hpp"
#include "own_ship_io.hpp"

namespace helmsman::simulator_service {

// The IMU from the truth (accelerations by differencing successive samples) and the
// heading unit of the sensor model (heading and yaw rate, with its noise); body x forward,
// y starboard, z down; the accelerometer measures specific force (at rest: z = -g).
class BoatSensors {
 public:
  BoatSensors(const BoatSettings& s, const AzimuthLayout& layout) : s_(s), layout_(layout) {}
  vessel_io::FirmwareSensors sample(std::int64_t t_ns, const vessel::VesselSimulator& v);

 private:
  BoatSettings s_;
  AzimuthLayout layout_;
  vessel::VesselState previous_truth_;
  std::int64_t previous_truth_ns_ = -1;
};

// The receiver's report of the sensor model's last GNSS fix (stamped utc_ns).
vessel_io::FixReport fix_report(const vessel::MeasuredState& m, const vessel_io::LocalFrame& frame,
                                std::int64_t utc_ns, const BoatSettings& s);

// The firmware's output as the simulated thrusters' command.
vessel::ThrusterCommand thruster_command(const vessel_io::WireReference& o,
                                         const AzimuthLayout& layout);

}  // namespace helmsman::simulator_service
