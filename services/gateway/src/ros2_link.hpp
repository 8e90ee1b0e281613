#pragma once
// The ros2 backend's DDS side: the lab's ROS 2 topics rt/<VESSEL_ID>/... (idl/topics.yaml),
// each sample decoded on the DDS thread by the pure vessel_io::ros2 conversions into the
// gateway loop's inputs (a bad sample becomes a counted refusal), and the reference
// published as the lab's JointState. Messages <-> plain data live in convert.hpp.
#include <functional>
#include <mutex>
#include <optional>

#include "helmsman/bus/participant.hpp"
#include "helmsman/support/clock.hpp"
#include "helmsman/vessel_io/gateway_loop.hpp"
#include "settings.hpp"

namespace helmsman::gateway_service {

class Ros2Link {
 public:
  // wake: called after a sample was queued (the I/O thread steps at once).
  Ros2Link(bus::Participant& bus, const Ros2Settings& s, const support::Clock& clock,
           std::function<void()> wake);
  // Moves what arrived since the last call into `in`.
  void take(vessel_io::GatewayInputs& in);
  void publish(const vessel_io::WireReference& r, std::int64_t utc_ns);
  // Waits up to timeout_s for the bridge to acknowledge what was published (shutdown).
  void flush(double timeout_s) { actuation_.flush(timeout_s); }

 private:
  template <class Add>
  void queue(Add add);

  Ros2Settings s_;
  const support::Clock& clock_;
  std::function<void()> wake_;
  std::mutex m_;
  vessel_io::GatewayInputs pending_;
  bus::Writer<sensor_msgs::msg::dds_::JointState_> actuation_;
  std::optional<bus::Reader<sensor_msgs::msg::dds_::JointState_>> priority_;
  std::optional<bus::Reader<std_msgs::msg::dds_::Float32MultiArray_>> telemetry_;
  std::optional<bus::Reader<std_msgs::msg::dds_::Float32_>> yaw_;
  std::optional<bus::Reader<sensor_msgs::msg::dds_::Imu_>> imu_;
  std::optional<bus::Reader<sensor_msgs::msg::dds_::NavSatFix_>> fix_;
};

}  // namespace helmsman::gateway_service
