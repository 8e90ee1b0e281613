#include "qos.hpp"

#include <fastdds/dds/core/policy/QosPolicies.hpp>
#include <utility>

#include "helmsman/support/enum_table.hpp"

namespace helmsman::bus {
namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;

namespace {

constexpr int kMaxInstances = 64;

// 0 in the contract means infinite.
Duration_t duration(double seconds) {
  return seconds == 0.0 ? eprosima::fastrtps::c_TimeInfinite
                        : Duration_t(static_cast<long double>(seconds));
}

dds::LivelinessQosPolicyKind liveliness_kind(contract::Liveliness l) {
  constexpr std::array kKinds{dds::AUTOMATIC_LIVELINESS_QOS,
                              dds::MANUAL_BY_PARTICIPANT_LIVELINESS_QOS,
                              dds::MANUAL_BY_TOPIC_LIVELINESS_QOS};
  static_assert(support::covers<contract::Liveliness::kManualByTopic>(kKinds));
  return support::lookup(kKinds, l, dds::AUTOMATIC_LIVELINESS_QOS);
}

// Writer or reader alike: the contract's policies, and a memory policy under which large
// samples (camera frames) are not bounded by the generated size estimate.
template <class EndpointQos>
EndpointQos endpoint_qos(const contract::Qos& q, EndpointQos out) {
  out.reliability().kind = q.reliability == contract::Reliability::kReliable
                               ? dds::RELIABLE_RELIABILITY_QOS
                               : dds::BEST_EFFORT_RELIABILITY_QOS;
  out.durability().kind = q.durability == contract::Durability::kTransientLocal
                              ? dds::TRANSIENT_LOCAL_DURABILITY_QOS
                              : dds::VOLATILE_DURABILITY_QOS;
  out.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  out.history().depth = q.history_depth;
  out.deadline().period = duration(q.deadline_s);
  out.liveliness().kind = liveliness_kind(q.liveliness);
  out.liveliness().lease_duration = duration(q.liveliness_lease_s);
  if (q.liveliness_lease_s > 0.0) {
    // Assert three times per lease so one lost announcement does not drop liveliness.
    out.liveliness().announcement_period = duration(q.liveliness_lease_s / 3.0);
  }
  out.lifespan().duration = duration(q.lifespan_s);
  out.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  // Bounded history: the keep-last depth per instance, at most kMaxInstances instances (the
  // keys are vessel, service, camera and source ids), and only `depth` samples allocated up
  // front, since each reserves the bounded type's maximum size (a camera frame's 3.7 MB).
  out.resource_limits().max_samples_per_instance = q.history_depth;
  out.resource_limits().max_instances = kMaxInstances;
  out.resource_limits().max_samples = q.history_depth * kMaxInstances;
  out.resource_limits().allocated_samples = q.history_depth;
  return out;
}

}  // namespace

dds::DataWriterQos to_writer_qos(const contract::Qos& q) {
  return endpoint_qos(q, dds::DATAWRITER_QOS_DEFAULT);
}

dds::DataReaderQos to_reader_qos(const contract::Qos& q) {
  return endpoint_qos(q, dds::DATAREADER_QOS_DEFAULT);
}

const char* policy_name(std::uint32_t id) {
  constexpr std::array<std::pair<std::uint32_t, const char*>, 7> kNames{
      {{dds::RELIABILITY_QOS_POLICY_ID, "reliability"},
       {dds::DURABILITY_QOS_POLICY_ID, "durability"},
       {dds::DEADLINE_QOS_POLICY_ID, "deadline"},
       {dds::LIVELINESS_QOS_POLICY_ID, "liveliness"},
       {dds::OWNERSHIP_QOS_POLICY_ID, "ownership"},
       {dds::HISTORY_QOS_POLICY_ID, "history"},
       {dds::DATAREPRESENTATION_QOS_POLICY_ID, "data_representation"}}};
  for (const auto& [policy, name] : kNames) {
    if (policy == id) return name;
  }
  return "other";
}

}  // namespace helmsman::bus
