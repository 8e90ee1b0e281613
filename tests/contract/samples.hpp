#pragma once
// One sample per message type with every field set: long and non-ASCII strings, extreme
// integers and doubles, several sequence elements, nested structs, non-zero enums.
#include "helmsman/bus/types.hpp"

namespace helmsman::test {

msg::VesselState full_vessel_state();
msg::ThrusterCommand full_thruster_command();
msg::GeneralizedForce full_generalized_force();
msg::Mission full_mission();
msg::Trajectory full_trajectory();
msg::PlanStatus full_plan_status();
msg::ObstacleList full_obstacle_list();
msg::CameraFrame full_camera_frame(std::uint32_t width, std::uint32_t height);
msg::ServiceStatus full_service_status();
msg::ControlStatus full_control_status();
// The Tito Neri's ROS 2 messages (idl/ros2/).
sensor_msgs::msg::dds_::JointState_ full_joint_state();
sensor_msgs::msg::dds_::NavSatFix_ full_navsatfix();
sensor_msgs::msg::dds_::Imu_ full_imu();
std_msgs::msg::dds_::Float32_ full_float32();
std_msgs::msg::dds_::Float32MultiArray_ full_float32_multiarray();

}  // namespace helmsman::test
