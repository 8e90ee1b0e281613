#pragma once
// The ROS 2 std_msgs/Header of the Tito Neri's ROS 2 messages (idl/ros2/), filled and read
// in one call: ROS time is seconds + nanoseconds, Helmsman's ns since the Unix epoch.
#include <helmsman/ros2/std_msgs.h>

#include <cstdint>
#include <string>

namespace helmsman::bus {

inline std_msgs::msg::dds_::Header_ ros2_header(std::int64_t stamp_ns,
                                                const std::string& frame_id) {
  constexpr std::int64_t kNsPerS = 1'000'000'000;
  const std::int64_t sec = stamp_ns >= 0 ? stamp_ns / kNsPerS : (stamp_ns + 1) / kNsPerS - 1;
  std_msgs::msg::dds_::Header_ h;
  h.stamp_().sec_(static_cast<std::int32_t>(sec));
  h.stamp_().nanosec_(static_cast<std::uint32_t>(stamp_ns - sec * kNsPerS));
  h.frame_id_(frame_id);
  return h;
}

inline std::int64_t ros2_stamp_ns(const std_msgs::msg::dds_::Header_& h) {
  return static_cast<std::int64_t>(h.stamp_().sec_()) * 1'000'000'000 + h.stamp_().nanosec_();
}

}  // namespace helmsman::bus
