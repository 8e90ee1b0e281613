#include "helmsman/vessel_io/bridge_emulator.hpp"

#include <cmath>

#include "helmsman/vessel_io/nav_estimator.hpp"

namespace helmsman::vessel_io {

bool BridgeEmulator::on_reference(std::int64_t now_ns, const ros2::JointReference& j,
                                  bool priority) {
  const auto hold_ns = static_cast<std::int64_t>(std::llround(p_.priority_hold_s * 1e9));
  if (!priority && priority_ns_ && now_ns - *priority_ns_ <= hold_ns) {
    ++overridden_;
    return false;
  }
  const auto applied = ros2::apply_joint_reference(j, held_);
  unknown_joints_ += static_cast<std::uint64_t>(applied.unknown_joints);
  non_finite_ += static_cast<std::uint64_t>(applied.non_finite_values);
  if (!applied.accepted) {
    ++rejected_;
    return false;
  }
  if (priority) priority_ns_ = now_ns;
  held_ = applied.reference;
  // The bridge writes every reference it takes to the Arduino; the firmware's own rules
  // (watchdog, dead bands, limits) apply from there.
  std::string line = format_reference(held_, p_.firmware.field_order);
  line.pop_back();  // the '\n'
  firmware_.on_host_line(now_ns, line);
  return true;
}

BridgeTelemetry BridgeEmulator::telemetry(std::int64_t now_ns, const FirmwareSensors& s) const {
  BridgeTelemetry out;
  out.telemetry = firmware_.telemetry(now_ns, s);
  if (out.telemetry.imu_present()) {
    // The firmware's vectors are in the BNO055's frame (z up); the heading is taken in the
    // body frame. (The lab's bridge itself adds pi for its board: gateway heading.offset_rad.)
    const auto m = body_from_imu(out.telemetry.magnetometer_ut, ImuAxes::kZUp);
    out.yaw_rad = magnetometer_heading(m[0], m[1], 0.0);
  }
  return out;
}

}  // namespace helmsman::vessel_io
