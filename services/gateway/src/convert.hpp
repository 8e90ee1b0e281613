#pragma once
// Messages <-> the gateway core's types. Pure functions (no DDS entities, no clock).
#include <cstdint>
#include <optional>
#include <string>

#include "helmsman/bus/types.hpp"
#include "helmsman/vessel_io/gateway_loop.hpp"
#include "helmsman/vessel_io/ros2_interface.hpp"

namespace helmsman::gateway_service {

vessel_io::ActuatorSetpoint to_setpoint(const msg::ThrusterCommand& c);

// stamp_ns: UTC [ns since the Unix epoch] of the step that made the estimate.
msg::VesselState to_message(const vessel_io::StateEstimate& s, const std::string& vessel_id,
                            std::int64_t stamp_ns, std::uint64_t seq);

// The lab's ROS 2 messages (ros2 backend).
sensor_msgs::msg::dds_::JointState_ to_joint_state(const vessel_io::ros2::JointReference& j,
                                                   std::int64_t stamp_ns);
vessel_io::ros2::NavSatFix to_navsatfix(const sensor_msgs::msg::dds_::NavSatFix_& m);
// The Imu's yaw rate (angular_velocity.z, as the firmware's gyro reports it); nullopt when
// not plausible (ros2::usable_yaw_rate).
std::optional<double> yaw_rate_radps(const sensor_msgs::msg::dds_::Imu_& m);

}  // namespace helmsman::gateway_service
