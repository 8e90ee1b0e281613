#include "ros2_own_ship.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

#include "helmsman/bus/ros2_header.hpp"
#include "helmsman/contract/contract.hpp"

namespace helmsman::simulator_service {
namespace {

namespace ros2 = vessel_io::ros2;
using Float32 = std_msgs::msg::dds_::Float32_;
using Float32MultiArray = std_msgs::msg::dds_::Float32MultiArray_;
using Imu = sensor_msgs::msg::dds_::Imu_;
using JointState = sensor_msgs::msg::dds_::JointState_;
using NavSatFix = sensor_msgs::msg::dds_::NavSatFix_;

constexpr const char* kActuation = "rt/{vessel_id}/reference/actuation";
constexpr const char* kPriority = "rt/{vessel_id}/reference/actuation_prio";
constexpr const char* kTelemetry = "rt/{vessel_id}/telemetry";
constexpr const char* kYaw = "rt/{vessel_id}/state/yaw";
constexpr const char* kImu = "rt/{vessel_id}/telemetry/imu";
constexpr const char* kFix = "rt/{vessel_id}/telemetry/gnss/fix";

// DDS events of the bridge's participant, in the simulator's heartbeat like its own.
bus::EventHandler report_events(node::Diagnostics& d) {
  return [&d](const bus::Event& e) {
    if (!bus::is_fault(e.kind)) return;
    d.report(std::string(bus::to_string(e.kind)) + ":" + e.topic, node::Level::kWarn, e.detail);
  };
}

vessel_io::BridgeParams bridge_params(const Ros2OwnShipSettings& s) {
  vessel_io::BridgeParams p;
  p.firmware = s.boat.firmware;
  p.priority_hold_s = s.priority_hold_s;
  return p;
}

ros2::JointReference to_joints(const JointState& m) {
  return {m.name_(), m.position_(), m.velocity_(), m.effort_()};
}

Imu imu_message(const vessel_io::Telemetry& t, double yaw_rad, std::int64_t stamp_ns) {
  Imu m;
  m.header_(bus::ros2_header(stamp_ns, "world"));
  const auto q = ros2::yaw_quaternion(yaw_rad);
  m.orientation_().w_(q[0]);
  m.orientation_().x_(q[1]);
  m.orientation_().y_(q[2]);
  m.orientation_().z_(q[3]);
  m.angular_velocity_().x_(t.gyro_radps[0]);
  m.angular_velocity_().y_(t.gyro_radps[1]);
  m.angular_velocity_().z_(t.gyro_radps[2]);
  m.linear_acceleration_().x_(t.accelerometer_mps2[0]);
  m.linear_acceleration_().y_(t.accelerometer_mps2[1]);
  m.linear_acceleration_().z_(t.accelerometer_mps2[2]);
  return m;
}

NavSatFix fix_message(const ros2::NavSatFix& f) {
  NavSatFix m;
  m.header_(bus::ros2_header(f.stamp_ns, "gnss"));
  m.status_().status_(static_cast<std::uint8_t>(static_cast<std::int8_t>(f.status)));
  m.status_().service_(1);  // GPS
  m.latitude_(f.latitude_deg);
  m.longitude_(f.longitude_deg);
  m.altitude_(f.altitude_m);
  m.position_covariance_(f.position_covariance);
  m.position_covariance_type_(static_cast<std::uint8_t>(f.position_covariance_type));
  return m;
}

}  // namespace

Ros2OwnShip::Ros2OwnShip(const Ros2OwnShipSettings& s, const AzimuthLayout& layout,
                         std::int64_t epoch_ns, const bus::Participant& node_bus,
                         node::Diagnostics& diagnostics)
    : s_(s),
      layout_(layout),
      epoch_ns_(epoch_ns),
      bridge_(bridge_params(s), 0),  // the Arduino boots with the simulation
      sensors_(s.boat, layout),
      frame_(s.boat.datum),
      telemetry_period_ns_(static_cast<std::int64_t>(std::llround(1e9 / s.boat.telemetry_rate_hz))),
      participant_(node_bus.config(), node_bus.contract(), "tito_neri", report_events(diagnostics)),
      telemetry_(participant_.writer<Float32MultiArray>(
          kTelemetry, contract::resolve_name(kTelemetry, s.vessel_id))),
      yaw_(participant_.writer<Float32>(kYaw, contract::resolve_name(kYaw, s.vessel_id))),
      imu_(participant_.writer<Imu>(kImu, contract::resolve_name(kImu, s.vessel_id))),
      fix_(participant_.writer<NavSatFix>(kFix, contract::resolve_name(kFix, s.vessel_id))) {
  actuation_.emplace(participant_.reader<JointState>(
      kActuation, contract::resolve_name(kActuation, s.vessel_id),
      [this](const JointState& m, const bus::SampleMeta&) { on_reference(m, false); }));
  priority_.emplace(participant_.reader<JointState>(
      kPriority, contract::resolve_name(kPriority, s.vessel_id),
      [this](const JointState& m, const bus::SampleMeta&) { on_reference(m, true); }));
  spdlog::info("own ship behind the lab's ROS 2 bridge: rt/{}/... (firmware {}, watchdog {} s)",
               s.vessel_id, vessel_io::to_string(s.boat.firmware.field_order),
               s.boat.firmware.watchdog_s);
}

// DDS thread: queued for the next step (the bridge runs on simulation time).
void Ros2OwnShip::on_reference(const JointState& m, bool priority) {
  std::lock_guard lock(m_);
  received_.push_back({to_joints(m), priority});
}

vessel::ThrusterCommand Ros2OwnShip::exchange(std::int64_t t_ns, const vessel::VesselSimulator& v) {
  std::vector<Received> received;
  {
    std::lock_guard lock(m_);
    received.swap(received_);
  }
  for (const auto& r : received) bridge_.on_reference(t_ns, r.joints, r.priority);
  if (t_ns >= next_telemetry_ns_) {
    publish_telemetry(t_ns, v);
    next_telemetry_ns_ = t_ns + telemetry_period_ns_;
  }
  publish_fix(v);
  return thruster_command(bridge_.output(t_ns), layout_);
}

void Ros2OwnShip::publish_telemetry(std::int64_t t_ns, const vessel::VesselSimulator& v) {
  const auto t = bridge_.telemetry(t_ns, sensors_.sample(t_ns, v));
  const std::int64_t stamp_ns = epoch_ns_ + t_ns;
  Float32MultiArray numbers;
  numbers.data_(ros2::encode_telemetry(t.telemetry));
  telemetry_.write(numbers);
  if (!t.yaw_rad) return;  // IMU disabled: no heading, nothing to publish it from
  Float32 yaw;
  yaw.data_(static_cast<float>(*t.yaw_rad));
  yaw_.write(yaw);
  imu_.write(imu_message(t.telemetry, *t.yaw_rad, stamp_ns));
}

void Ros2OwnShip::publish_fix(const vessel::VesselSimulator& v) {
  const auto& m = v.measured();
  if (m.position_seq == last_fix_seq_) return;
  last_fix_seq_ = m.position_seq;
  const std::int64_t utc_ns = epoch_ns_ + m.position_stamp_ns;
  fix_.write(fix_message(ros2::to_navsatfix(fix_report(m, frame_, utc_ns, s_.boat), utc_ns)));
}

}  // namespace helmsman::simulator_service
