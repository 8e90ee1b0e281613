#pragma once
// Contract QoS -> Fast DDS QoS.
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "helmsman/contract/contract.hpp"

namespace helmsman::bus {

eprosima::fastdds::dds::DataWriterQos to_writer_qos(const contract::Qos& q);
eprosima::fastdds::dds::DataReaderQos to_reader_qos(const contract::Qos& q);
const char* policy_name(std::uint32_t policy_id);

}  // namespace helmsman::bus
