#include "helmsman/bus/serialized.hpp"

#include <cstring>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <memory>
#include <string>

#include "helmsman/bus/types.hpp"

namespace helmsman::bus {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

template <class T>
std::unique_ptr<dds::TopicDataType> make_typed() {
  return std::unique_ptr<dds::TopicDataType>(MessageTraits<T>::make_type());
}

std::unique_ptr<dds::TopicDataType> typed_support(std::string_view name) {
  using Maker = std::unique_ptr<dds::TopicDataType> (*)();
  struct Entry {
    std::string_view name;
    Maker make;
  };
  static constexpr Entry kTypes[] = {
      {"helmsman::msg::VesselState", make_typed<msg::VesselState>},
      {"helmsman::msg::ThrusterCommand", make_typed<msg::ThrusterCommand>},
      {"helmsman::msg::GeneralizedForce", make_typed<msg::GeneralizedForce>},
      {"helmsman::msg::Mission", make_typed<msg::Mission>},
      {"helmsman::msg::Trajectory", make_typed<msg::Trajectory>},
      {"helmsman::msg::PlanStatus", make_typed<msg::PlanStatus>},
      {"helmsman::msg::ObstacleList", make_typed<msg::ObstacleList>},
      {"helmsman::msg::CameraFrame", make_typed<msg::CameraFrame>},
      {"helmsman::msg::ServiceStatus", make_typed<msg::ServiceStatus>},
      {"helmsman::msg::ControlStatus", make_typed<msg::ControlStatus>},
  };
  for (const auto& e : kTypes) {
    if (e.name == name) return e.make();
  }
  return nullptr;
}

// Copies payloads in and out; the typed support gives name, size bound and keys.
class SerializedType final : public dds::TopicDataType {
 public:
  explicit SerializedType(std::unique_ptr<dds::TopicDataType> typed) : typed_(std::move(typed)) {
    setName(typed_->getName());
    m_typeSize = typed_->m_typeSize;
    m_isGetKeyDefined = typed_->m_isGetKeyDefined;
  }

  bool serialize(void* data, rtps::SerializedPayload_t* payload) override {
    const auto& bytes = static_cast<SerializedSample*>(data)->bytes;
    if (bytes.size() < 4 || bytes.size() > payload->max_size) return false;
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<std::uint32_t>(bytes.size());
    payload->encapsulation = (bytes[1] & 1) != 0 ? CDR_LE : CDR_BE;
    return true;
  }
  bool deserialize(rtps::SerializedPayload_t* payload, void* data) override {
    auto& bytes = static_cast<SerializedSample*>(data)->bytes;
    bytes.assign(payload->data, payload->data + payload->length);
    return true;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    const auto* sample = static_cast<SerializedSample*>(data);
    return [sample] { return static_cast<std::uint32_t>(sample->bytes.size()); };
  }
  void* createData() override { return new SerializedSample(); }
  void deleteData(void* data) override { delete static_cast<SerializedSample*>(data); }
  bool getKey(void* data, rtps::InstanceHandle_t* handle, bool force_md5) override {
    if (!m_isGetKeyDefined) return false;
    const auto& bytes = static_cast<SerializedSample*>(data)->bytes;
    rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
    std::memcpy(payload.data, bytes.data(), bytes.size());
    payload.length = static_cast<std::uint32_t>(bytes.size());
    void* typed = typed_->createData();
    const bool ok =
        typed_->deserialize(&payload, typed) && typed_->getKey(typed, handle, force_md5);
    typed_->deleteData(typed);
    return ok;
  }

 private:
  std::unique_ptr<dds::TopicDataType> typed_;
};

}  // namespace

bool is_serialized_type(const dds::TopicDataType* type) {
  return dynamic_cast<const SerializedType*>(type) != nullptr;
}

dds::TopicDataType* make_serialized_type(std::string_view type_name) {
  auto typed = typed_support(type_name);
  return typed ? new SerializedType(std::move(typed)) : nullptr;
}

}  // namespace helmsman::bus
