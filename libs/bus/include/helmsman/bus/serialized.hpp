#pragma once
// Samples as they cross the wire: the CDR payload with its 4-byte encapsulation header,
// exactly as serialized by the writer. The recorder takes them without decoding; replay
// publishes them without encoding. Matching still goes by the contract's type name.

#include <cstdint>
#include <string_view>
#include <vector>

namespace eprosima::fastdds::dds {
class TopicDataType;
}

namespace helmsman::bus {

struct SerializedSample {
  std::vector<std::uint8_t> bytes;  // encapsulation header + CDR body
};

// The type support of a contract type by name ("helmsman::msg::VesselState"), carrying
// SerializedSample instead of the typed message; keys come from the typed support. Caller
// owns the result; nullptr for a type this build does not know.
eprosima::fastdds::dds::TopicDataType* make_serialized_type(std::string_view type_name);

// True for a type made by make_serialized_type.
bool is_serialized_type(const eprosima::fastdds::dds::TopicDataType* type);

// The IDL text of every message type (preprocessor lines removed), as an omgidl schema.
std::string_view idl_text();

}  // namespace helmsman::bus
