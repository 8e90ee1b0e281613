#pragma once
// The lab's ROS 2 bridge in front of the Arduino firmware, for the simulator's `ros2`
// own-ship I/O: JointState actuation references (normal and priority channel) become
// reference lines for the firmware (vessel_io::FirmwareEmulator: 4 s watchdog, dead bands,
// whole degrees), and the firmware's telemetry becomes the bridge's topics (telemetry
// numbers, yaw from the magnetometer, Imu). Pure: time and sensor values are passed in.

#include <cstdint>
#include <optional>

#include "helmsman/vessel_io/firmware_emulator.hpp"
#include "helmsman/vessel_io/ros2_interface.hpp"

namespace helmsman::vessel_io {

struct BridgeParams {
  FirmwareParams firmware;
  // While a priority reference was heard this recently, the normal channel is ignored [s].
  double priority_hold_s = 3.0;
};

// What the bridge publishes for one telemetry period.
struct BridgeTelemetry {
  Telemetry telemetry;            // -> telemetry (Float32MultiArray)
  std::optional<double> yaw_rad;  // -> state/yaw; nullopt without IMU (no field)
};

class BridgeEmulator {
 public:
  // The Arduino behind it boots at boot_ns (its telemetry clock counts from there).
  BridgeEmulator(const BridgeParams& p, std::int64_t boot_ns) : p_(p), firmware_(p.firmware) {
    firmware_.reset(boot_ns);
  }
  // A JointState on reference/actuation (priority: reference/actuation_prio). False when it
  // was ignored (wrong array lengths, or the normal channel while the priority one holds).
  bool on_reference(std::int64_t now_ns, const ros2::JointReference& j, bool priority);
  // What drives the actuators now (the firmware's output: watchdog, dead bands).
  WireReference output(std::int64_t now_ns) const { return firmware_.output(now_ns); }
  BridgeTelemetry telemetry(std::int64_t now_ns, const FirmwareSensors& s) const;
  const FirmwareEmulator& firmware() const { return firmware_; }
  std::uint64_t rejected() const { return rejected_; }
  std::uint64_t overridden() const { return overridden_; }
  std::uint64_t unknown_joints() const { return unknown_joints_; }
  std::uint64_t non_finite_values() const { return non_finite_; }

 private:
  BridgeParams p_;
  FirmwareEmulator firmware_;
  WireReference held_;
  std::optional<std::int64_t> priority_ns_;
  std::uint64_t rejected_ = 0, overridden_ = 0, unknown_joints_ = 0, non_finite_ = 0;
};

}  // namespace helmsman::vessel_io
