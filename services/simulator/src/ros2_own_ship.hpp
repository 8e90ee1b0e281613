#pragma once
// The simulated Tito Neri behind the lab's ROS 2 bridge (own_ship_io: ros2), on its own DDS
// participant in the contract's tito_neri role, as the boat's bridge is its own node:
// - subscribes rt/<VESSEL_ID>/reference/actuation and .../actuation_prio (JointState); the
//   bridge (vessel_io::BridgeEmulator) hands each reference to the emulated firmware (4 s
//   watchdog, dead bands, whole degrees) whose output drives the simulated thrusters;
// - publishes at the telemetry rate rt/<VESSEL_ID>/telemetry (the firmware's 21 numbers),
//   .../state/yaw (magnetometer heading) and .../telemetry/imu, and for every released GNSS
//   fix .../telemetry/gnss/fix (NavSatFix about the datum), all from the sensor model.
// Samples arrive on DDS threads and are applied in the simulator's step at simulation time.
#include <cstdint>
#include <mutex>
#include <optional>
#include <vector>

#include "boat_sensors.hpp"
#include "helmsman/bus/participant.hpp"
#include "helmsman/node/service.hpp"
#include "helmsman/vessel_io/bridge_emulator.hpp"

namespace helmsman::simulator_service {

class Ros2OwnShip {
 public:
  // node_bus: the simulator's participant, whose configuration (domain, peers) the bridge's
  // participant copies. Throws std::runtime_error when DDS refuses.
  Ros2OwnShip(const Ros2OwnShipSettings& s, const AzimuthLayout& layout, std::int64_t epoch_ns,
              const bus::Participant& node_bus, node::Diagnostics& diagnostics);

  // At simulation time t_ns: applies the references received, publishes telemetry when due
  // and a fix when the sensor model released one; what the firmware drives now.
  vessel::ThrusterCommand exchange(std::int64_t t_ns, const vessel::VesselSimulator& v);
  const vessel_io::BridgeEmulator& bridge() const { return bridge_; }

 private:
  struct Received {
    vessel_io::ros2::JointReference joints;
    bool priority = false;
  };
  void on_reference(const sensor_msgs::msg::dds_::JointState_& m, bool priority);
  void publish_telemetry(std::int64_t t_ns, const vessel::VesselSimulator& v);
  void publish_fix(const vessel::VesselSimulator& v);

  Ros2OwnShipSettings s_;
  AzimuthLayout layout_;
  std::int64_t epoch_ns_;
  vessel_io::BridgeEmulator bridge_;
  BoatSensors sensors_;
  vessel_io::LocalFrame frame_;
  std::int64_t telemetry_period_ns_;
  std::int64_t next_telemetry_ns_ = 0;
  std::uint64_t last_fix_seq_ = 0;

  std::mutex m_;
  std::vector<Received> received_;

  bus::Participant participant_;
  bus::Writer<std_msgs::msg::dds_::Float32MultiArray_> telemetry_;
  bus::Writer<std_msgs::msg::dds_::Float32_> yaw_;
  bus::Writer<sensor_msgs::msg::dds_::Imu_> imu_;
  bus::Writer<sensor_msgs::msg::dds_::NavSatFix_> fix_;
  std::optional<bus::Reader<sensor_msgs::msg::dds_::JointState_>> actuation_, priority_;
};

}  // namespace helmsman::simulator_service
