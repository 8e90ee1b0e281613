#pragma once
// A sample as serialized on the wire (a recording's message, a SerializedSample's bytes)
// decoded into its typed message, with the type's own Fast DDS support.

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <span>

#include "helmsman/bus/types.hpp"

namespace helmsman::bus {

// nullopt when the bytes are not a valid encapsulated CDR sample of T.
template <class T>
std::optional<T> decode(std::span<const std::byte> bytes) {
  if (bytes.size() < 4) return std::nullopt;
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> type(MessageTraits<T>::make_type());
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  T out;
  try {
    if (!type->deserialize(&payload, &out)) return std::nullopt;
  } catch (const std::exception&) {  // fastcdr throws on a truncated buffer
    return std::nullopt;
  }
  return out;
}

}  // namespace helmsman::bus
