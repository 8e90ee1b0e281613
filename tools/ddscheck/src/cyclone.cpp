#include "cyclone.hpp"

#include <helmsman/msg_c/guidance.h>
#include <helmsman/msg_c/perception.h>
#include <helmsman/msg_c/system.h>
#include <helmsman/msg_c/vessel.h>
#include <helmsman/ros2_c/sensor_msgs.h>
#include <helmsman/ros2_c/std_msgs.h>

#include <cstdio>
#include <map>

namespace helmsman::cyclone {
namespace {

dds_duration_t duration(double s) {
  return s == 0.0 ? DDS_INFINITY : static_cast<dds_duration_t>(s * 1e9);
}
double seconds(dds_duration_t d) { return d == DDS_INFINITY ? 0.0 : static_cast<double>(d) / 1e9; }

}  // namespace

const dds_topic_descriptor_t* descriptor(std::string_view type_name) {
  static const std::map<std::string_view, const dds_topic_descriptor_t*> table = {
      {"helmsman::msg::VesselState", &helmsman_msg_VesselState_desc},
      {"helmsman::msg::ThrusterCommand", &helmsman_msg_ThrusterCommand_desc},
      {"helmsman::msg::GeneralizedForce", &helmsman_msg_GeneralizedForce_desc},
      {"helmsman::msg::Mission", &helmsman_msg_Mission_desc},
      {"helmsman::msg::Trajectory", &helmsman_msg_Trajectory_desc},
      {"helmsman::msg::PlanStatus", &helmsman_msg_PlanStatus_desc},
      {"helmsman::msg::ObstacleList", &helmsman_msg_ObstacleList_desc},
      {"helmsman::msg::CameraFrame", &helmsman_msg_CameraFrame_desc},
      {"helmsman::msg::ServiceStatus", &helmsman_msg_ServiceStatus_desc},
      {"helmsman::msg::ControlStatus", &helmsman_msg_ControlStatus_desc},
      // The Tito Neri's ROS 2 interface (idl/ros2/).
      {"sensor_msgs::msg::dds_::JointState_", &sensor_msgs_msg_dds__JointState__desc},
      {"sensor_msgs::msg::dds_::NavSatFix_", &sensor_msgs_msg_dds__NavSatFix__desc},
      {"sensor_msgs::msg::dds_::Imu_", &sensor_msgs_msg_dds__Imu__desc},
      {"std_msgs::msg::dds_::Float32_", &std_msgs_msg_dds__Float32__desc},
      {"std_msgs::msg::dds_::Float32MultiArray_", &std_msgs_msg_dds__Float32MultiArray__desc},
  };
  auto it = table.find(type_name);
  return it == table.end() ? nullptr : it->second;
}

QosPtr to_cyclone(const contract::Qos& q) {
  QosPtr out(dds_create_qos());
  dds_qset_reliability(out.get(),
                       q.reliability == contract::Reliability::kReliable
                           ? DDS_RELIABILITY_RELIABLE
                           : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_MSECS(100));
  dds_qset_durability(out.get(), q.durability == contract::Durability::kTransientLocal
                                     ? DDS_DURABILITY_TRANSIENT_LOCAL
                                     : DDS_DURABILITY_VOLATILE);
  dds_qset_history(out.get(), DDS_HISTORY_KEEP_LAST, q.history_depth);
  dds_qset_deadline(out.get(), duration(q.deadline_s));
  dds_qset_lifespan(out.get(), duration(q.lifespan_s));
  const dds_liveliness_kind_t kind = q.liveliness == contract::Liveliness::kAutomatic
                                         ? DDS_LIVELINESS_AUTOMATIC
                                     : q.liveliness == contract::Liveliness::kManualByParticipant
                                         ? DDS_LIVELINESS_MANUAL_BY_PARTICIPANT
                                         : DDS_LIVELINESS_MANUAL_BY_TOPIC;
  dds_qset_liveliness(out.get(), kind, duration(q.liveliness_lease_s));
  return out;
}

contract::Qos from_cyclone(const dds_qos_t* q) {
  contract::Qos out;
  dds_reliability_kind_t rel = DDS_RELIABILITY_BEST_EFFORT;
  dds_duration_t blocking = 0;
  if (dds_qget_reliability(q, &rel, &blocking)) {
    out.reliability = rel == DDS_RELIABILITY_RELIABLE ? contract::Reliability::kReliable
                                                      : contract::Reliability::kBestEffort;
  }
  dds_durability_kind_t dur = DDS_DURABILITY_VOLATILE;
  if (dds_qget_durability(q, &dur)) {
    out.durability = dur == DDS_DURABILITY_TRANSIENT_LOCAL ? contract::Durability::kTransientLocal
                                                           : contract::Durability::kVolatile;
  }
  dds_duration_t d = DDS_INFINITY;
  if (dds_qget_deadline(q, &d)) out.deadline_s = seconds(d);
  d = DDS_INFINITY;
  if (dds_qget_lifespan(q, &d)) out.lifespan_s = seconds(d);
  dds_liveliness_kind_t lk = DDS_LIVELINESS_AUTOMATIC;
  d = DDS_INFINITY;
  if (dds_qget_liveliness(q, &lk, &d)) {
    out.liveliness = lk == DDS_LIVELINESS_AUTOMATIC ? contract::Liveliness::kAutomatic
                     : lk == DDS_LIVELINESS_MANUAL_BY_PARTICIPANT
                         ? contract::Liveliness::kManualByParticipant
                         : contract::Liveliness::kManualByTopic;
    out.liveliness_lease_s = seconds(d);
  }
  return out;
}

bool create_loopback_domain(int domain, std::string& error) {
  const std::string xml =
      "<CycloneDDS><Domain><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/>"
      "</Interfaces><AllowMulticast>false</AllowMulticast>"
      "<MaxMessageSize>65500B</MaxMessageSize></General>"
      "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
      "<MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>"
      "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";
  dds_entity_t d = dds_create_domain(static_cast<dds_domainid_t>(domain), xml.c_str());
  if (d < 0) {
    error = std::string("cannot create Cyclone domain: ") + dds_strretcode(d);
    return false;
  }
  return true;
}

std::string guid_string(const dds_guid_t& g) {
  std::string s;
  char buf[4];
  for (unsigned char b : g.v) {
    std::snprintf(buf, sizeof buf, "%02x", b);
    s += buf;
  }
  return s;
}

}  // namespace helmsman::cyclone
