#pragma once
// Cyclone DDS side of Helmsman: descriptors of the generated C types, contract QoS <-> Cyclone
// QoS, and a loopback-only domain configuration matching the services' Fast DDS setup.
#include <dds/dds.h>

#include <memory>
#include <string>
#include <string_view>

#include "helmsman/contract/contract.hpp"

namespace helmsman::cyclone {

// nullptr when the type name has no generated Cyclone type.
const dds_topic_descriptor_t* descriptor(std::string_view type_name);

struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

QosPtr to_cyclone(const contract::Qos& q);
// The policies DDS discovery carries (history is local and not compared).
contract::Qos from_cyclone(const dds_qos_t* q);

// Creates `domain` with unicast discovery on 127.0.0.1 (no multicast), like the services.
// Returns false with a message when Cyclone refuses.
bool create_loopback_domain(int domain, std::string& error);

std::string guid_string(const dds_guid_t& g);

}  // namespace helmsman::cyclone
