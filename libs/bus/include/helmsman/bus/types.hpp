#pragma once
// Maps each generated message type to its Fast DDS type support.

#include <helmsman/msg/guidance.h>
#include <helmsman/msg/guidancePubSubTypes.h>
#include <helmsman/msg/perception.h>
#include <helmsman/msg/perceptionPubSubTypes.h>
#include <helmsman/msg/system.h>
#include <helmsman/msg/systemPubSubTypes.h>
#include <helmsman/msg/vessel.h>
#include <helmsman/msg/vesselPubSubTypes.h>
#include <helmsman/ros2/sensor_msgs.h>
#include <helmsman/ros2/sensor_msgsPubSubTypes.h>
#include <helmsman/ros2/std_msgs.h>
#include <helmsman/ros2/std_msgsPubSubTypes.h>

#include "helmsman/support/enum_table.hpp"

namespace helmsman::bus {

template <class T>
struct MessageTraits;

#define HELMSMAN_BUS_MESSAGE(T)                                 \
  template <>                                                   \
  struct MessageTraits<helmsman::msg::T> {                      \
    static eprosima::fastdds::dds::TopicDataType* make_type() { \
      return new helmsman::msg::T##PubSubType();                \
    }                                                           \
  };

HELMSMAN_BUS_MESSAGE(VesselState)
HELMSMAN_BUS_MESSAGE(ThrusterCommand)
HELMSMAN_BUS_MESSAGE(GeneralizedForce)
HELMSMAN_BUS_MESSAGE(Mission)
HELMSMAN_BUS_MESSAGE(Trajectory)
HELMSMAN_BUS_MESSAGE(PlanStatus)
HELMSMAN_BUS_MESSAGE(ObstacleList)
HELMSMAN_BUS_MESSAGE(CameraFrame)
HELMSMAN_BUS_MESSAGE(ServiceStatus)
HELMSMAN_BUS_MESSAGE(ControlStatus)

#undef HELMSMAN_BUS_MESSAGE

// The Tito Neri's ROS 2 messages (idl/ros2/), DDS type pkg::msg::dds_::Name_.
#define HELMSMAN_BUS_ROS2_MESSAGE(PKG, T)                       \
  template <>                                                   \
  struct MessageTraits<PKG::msg::dds_::T> {                     \
    static eprosima::fastdds::dds::TopicDataType* make_type() { \
      return new PKG::msg::dds_::T##PubSubType();               \
    }                                                           \
  };

HELMSMAN_BUS_ROS2_MESSAGE(sensor_msgs, JointState_)
HELMSMAN_BUS_ROS2_MESSAGE(sensor_msgs, NavSatFix_)
HELMSMAN_BUS_ROS2_MESSAGE(sensor_msgs, Imu_)
HELMSMAN_BUS_ROS2_MESSAGE(std_msgs, Float32_)
HELMSMAN_BUS_ROS2_MESSAGE(std_msgs, Float32MultiArray_)

#undef HELMSMAN_BUS_ROS2_MESSAGE

// Lower-case name of a lifecycle state, as logs and tools print it.
inline const char* lifecycle_name(msg::LifecycleState s) {
  constexpr std::array kNames{"unconfigured", "inactive", "active", "finalized", "error"};
  static_assert(support::covers<msg::LIFECYCLE_ERROR>(kNames));
  return support::lookup(kNames, s, "?");
}

}  // namespace helmsman::bus
