#pragma once
// The Tito Neri's ROS 2 interface (the lab's ROS 2 <-> Arduino bridge) as plain data and
// pure conversions, no DDS: the actuation reference's named joints and their units, the
// NavSatFix -> the fix the gateway loop judges, the telemetry Float32MultiArray <-> the
// firmware's 21 numbers. The service converts these structs to and from the generated
// ROS 2 message types (idl/ros2/).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "helmsman/vessel_io/firmware_protocol.hpp"
#include "helmsman/vessel_io/nav_estimator.hpp"
#include "helmsman/vessel_io/nmea.hpp"

namespace helmsman::vessel_io::ros2 {

// Joint names of the actuation reference (sensor_msgs/JointState).
inline constexpr std::string_view kStarboardPropeller =
    "SB_aft_thruster_propeller";                                                 // velocity, rpm
inline constexpr std::string_view kPortPropeller = "PS_aft_thruster_propeller";  // velocity, rpm
inline constexpr std::string_view kBowPropeller = "BOW_thruster_propeller";      // velocity, -1..1
inline constexpr std::string_view kStarboardAzimuth = "SB_aft_thruster_joint";   // position, rad
inline constexpr std::string_view kPortAzimuth = "PS_aft_thruster_joint";        // position, rad

// sensor_msgs/NavSatStatus.status and NavSatFix.position_covariance_type.
enum class NavSatStatus : int { kNoFix = -1, kFix = 0, kSbasFix = 1, kGbasFix = 2 };
inline constexpr int kCovarianceUnknown = 0;
inline constexpr int kCovarianceApproximated = 1;

// sensor_msgs/JointState without its header.
struct JointReference {
  std::vector<std::string> name;
  std::vector<double> position, velocity, effort;
};

// The reference as the lab's JointState: all five joints, propeller velocities in rpm, bow
// normalised, azimuth positions in rad (the whole degrees the firmware will take); NaN in
// the field a joint does not use (the bridge leaves a NaN value unchanged).
JointReference to_joint_reference(const WireReference& r);

// What the bridge makes of a JointState: each named joint's finite value replaces the held
// one (a missing name or a NaN keeps it); angles rounded to whole degrees. A position or
// velocity array neither empty nor as long as `name` makes the message ignored whole.
struct JointApplied {
  WireReference reference;    // the held reference with the message applied
  bool accepted = false;      // false: wrong array length, the message changed nothing
  int unknown_joints = 0;     // names that are not one of the five (entry ignored)
  int non_finite_values = 0;  // NaN/inf on a joint's own field (last value kept)
};
JointApplied apply_joint_reference(const JointReference& j, const WireReference& held);

// sensor_msgs/NavSatFix without the frame id.
struct NavSatFix {
  std::int64_t stamp_ns = 0;  // header.stamp [ns since the Unix epoch]
  int status = static_cast<int>(NavSatStatus::kNoFix);
  double latitude_deg = 0.0, longitude_deg = 0.0, altitude_m = 0.0;
  std::array<double, 9> position_covariance{};  // ENU [m^2], row-major
  int position_covariance_type = kCovarianceUnknown;
};

// NavSatFix -> the GGA-equivalent fix the gateway loop judges (rank, staleness, jumps):
// status FIX -> GPS, SBAS -> DGPS, GBAS -> RTK fixed when the horizontal 1-sigma from the
// covariance is at most rtk_fixed_max_std_m, else RTK float (NavSatFix has no RTK flag; the
// covariance tells them apart). HDOP is the covariance's sigma over sigma_per_hdop_m of that
// quality (1 without a covariance). nullopt: a fix status with a non-finite or out-of-range
// latitude, longitude or altitude (counted by the caller, never used).
enum class FixFault { kNone, kNonFinite };
struct DecodedFix {
  std::optional<Gga> gga;
  FixFault fault = FixFault::kNone;
};
DecodedFix to_gga(const NavSatFix& f, double rtk_fixed_max_std_m);

// What a receiver driver (nmea_navsat_driver's mapping) publishes for one fix: status from
// the GGA quality, covariance (sigma_per_hdop_m * hdop)^2 on the horizontal diagonal.
NavSatFix to_navsatfix(const FixReport& f, std::int64_t utc_ns);

// The telemetry Float32MultiArray: the firmware's 21 numbers as they come.
enum class TelemetryFault { kNone, kWrongLength, kNonFinite };
struct DecodedTelemetry {
  std::optional<Telemetry> telemetry;
  TelemetryFault fault = TelemetryFault::kNone;
};
DecodedTelemetry decode_telemetry(const std::vector<float>& data);
std::vector<float> encode_telemetry(const Telemetry& t);

// The bridge's yaw [rad] and the Imu's yaw rate [rad/s] when plausible: finite, the yaw
// within +-2 pi (either angle convention), the rate within kMaxYawRateRadps.
std::optional<double> usable_yaw(double yaw_rad);
std::optional<double> usable_yaw_rate(double yaw_rate_radps);

// Orientation quaternion (w, x, y, z) of a heading with roll = pitch = 0, as the bridge
// fills sensor_msgs/Imu from its yaw.
std::array<double, 4> yaw_quaternion(double psi_rad);

}  // namespace helmsman::vessel_io::ros2
