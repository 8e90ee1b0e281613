#include "ros2_link.hpp"

#include <cmath>

#include "convert.hpp"
#include "helmsman/contract/contract.hpp"
#include "helmsman/vessel_io/ros2_interface.hpp"

namespace helmsman::gateway_service {
namespace {

namespace ros2 = vessel_io::ros2;
using vessel_io::GatewayEvent;
using Float32 = std_msgs::msg::dds_::Float32_;
using Float32MultiArray = std_msgs::msg::dds_::Float32MultiArray_;
using Imu = sensor_msgs::msg::dds_::Imu_;
using JointState = sensor_msgs::msg::dds_::JointState_;
using NavSatFix = sensor_msgs::msg::dds_::NavSatFix_;

constexpr const char* kActuation = "rt/{vessel_id}/reference/actuation";
constexpr const char* kActuationPrio = "rt/{vessel_id}/reference/actuation_prio";
constexpr const char* kTelemetry = "rt/{vessel_id}/telemetry";
constexpr const char* kYaw = "rt/{vessel_id}/state/yaw";
constexpr const char* kImu = "rt/{vessel_id}/telemetry/imu";
constexpr const char* kFix = "rt/{vessel_id}/telemetry/gnss/fix";

GatewayEvent telemetry_event(ros2::TelemetryFault f) {
  return f == ros2::TelemetryFault::kWrongLength ? GatewayEvent::kTelemetryWrongLength
                                                 : GatewayEvent::kTelemetryNonFinite;
}

}  // namespace

Ros2Link::Ros2Link(bus::Participant& bus, const Ros2Settings& s, const support::Clock& clock,
                   std::function<void()> wake)
    : s_(s),
      clock_(clock),
      wake_(std::move(wake)),
      actuation_(
          bus.writer<JointState>(kActuation, contract::resolve_name(kActuation, s.vessel_id))) {
  auto name = [&](const char* topic) { return contract::resolve_name(topic, s_.vessel_id); };
  telemetry_.emplace(bus.reader<Float32MultiArray>(
      kTelemetry, name(kTelemetry), [this](const Float32MultiArray& m, const bus::SampleMeta&) {
        const auto d = ros2::decode_telemetry(m.data_());
        queue([&](vessel_io::GatewayInputs& in, std::int64_t now) {
          if (d.telemetry) {
            in.telemetry.push_back({now, *d.telemetry});
          } else {
            in.link_events.push_back(telemetry_event(d.fault));
          }
        });
      }));
  yaw_.emplace(
      bus.reader<Float32>(kYaw, name(kYaw), [this](const Float32& m, const bus::SampleMeta&) {
        queue([&](vessel_io::GatewayInputs& in, std::int64_t now) {
          if (std::isfinite(m.data_())) {
            in.yaw_rad.push_back({now, m.data_()});
          } else {
            in.link_events.push_back(GatewayEvent::kYawInvalid);
          }
        });
      }));
  imu_.emplace(bus.reader<Imu>(kImu, name(kImu), [this](const Imu& m, const bus::SampleMeta&) {
    const auto r = yaw_rate_radps(m);
    queue([&](vessel_io::GatewayInputs& in, std::int64_t now) {
      if (r) {
        in.yaw_rate_radps.push_back({now, *r});
      } else {
        in.link_events.push_back(GatewayEvent::kImuInvalid);
      }
    });
  }));
  // Not decoded: that it arrives is what counts (the boat now follows someone else).
  priority_.emplace(bus.reader<JointState>(
      kActuationPrio, name(kActuationPrio), [this](const JointState&, const bus::SampleMeta&) {
        queue([](vessel_io::GatewayInputs& in, std::int64_t) {
          in.link_events.push_back(GatewayEvent::kOperatorOverride);
        });
      }));
  fix_.emplace(
      bus.reader<NavSatFix>(kFix, name(kFix), [this](const NavSatFix& m, const bus::SampleMeta&) {
        const auto d = ros2::to_gga(to_navsatfix(m), s_.rtk_fixed_max_std_m);
        queue([&](vessel_io::GatewayInputs& in, std::int64_t now) {
          if (d.gga) {
            in.fixes.push_back({now, *d.gga});
          } else {
            in.link_events.push_back(GatewayEvent::kNavSatFixNonFinite);
          }
        });
      }));
}

// DDS thread: stamp with the steady clock, hand over, wake the I/O thread.
template <class Add>
void Ros2Link::queue(Add add) {
  {
    std::lock_guard lock(m_);
    add(pending_, clock_.steady_ns());
  }
  wake_();
}

void Ros2Link::take(vessel_io::GatewayInputs& in) {
  std::lock_guard lock(m_);
  auto move_into = [](auto& to, auto& from) {
    to.insert(to.end(), std::make_move_iterator(from.begin()), std::make_move_iterator(from.end()));
    from.clear();
  };
  move_into(in.telemetry, pending_.telemetry);
  move_into(in.fixes, pending_.fixes);
  move_into(in.yaw_rad, pending_.yaw_rad);
  move_into(in.yaw_rate_radps, pending_.yaw_rate_radps);
  move_into(in.link_events, pending_.link_events);
}

void Ros2Link::publish(const vessel_io::WireReference& r, std::int64_t utc_ns) {
  actuation_.write(to_joint_state(ros2::to_joint_reference(r), utc_ns));
}

}  // namespace helmsman::gateway_service
