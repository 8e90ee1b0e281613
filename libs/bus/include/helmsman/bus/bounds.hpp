#pragma once
// The message bounds of idl/helmsman/common.idl (MAX_*): every sequence and string of a
// helmsman message. Typed writers refuse a sample that breaks them and typed readers drop
// one (event kOversized), so no service builds on an unbounded list from the bus.
#include <string>

#include "helmsman/bus/serialized.hpp"
#include "helmsman/bus/types.hpp"

namespace helmsman::bus {

// `text` cut to MAX_STRING_LENGTH (the cut marked "..."), for free text a service builds
// (diagnostic and plan messages) that must not make its sample refused.
inline std::string fit_string(std::string text) {
  constexpr std::size_t kMax = msg::MAX_STRING_LENGTH;
  if (text.size() > kMax) text = text.substr(0, kMax - 3) + "...";
  return text;
}

// The first field out of bounds ("obstacles: 65 > 64"), or empty when all hold.
std::string bound_violation(const msg::VesselState&);
std::string bound_violation(const msg::ThrusterCommand&);
std::string bound_violation(const msg::GeneralizedForce&);
std::string bound_violation(const msg::Mission&);
std::string bound_violation(const msg::Trajectory&);
std::string bound_violation(const msg::PlanStatus&);
std::string bound_violation(const msg::ObstacleList&);
std::string bound_violation(const msg::CameraFrame&);
std::string bound_violation(const msg::ServiceStatus&);
std::string bound_violation(const msg::ControlStatus&);
// Serialized samples are passed on as bytes (recorder, replay); the typed readers on the
// far side check them. The Tito Neri's ROS 2 messages keep ROS 2's unbounded interface.
inline std::string bound_violation(const SerializedSample&) { return {}; }
template <class Ros2Message>
std::string bound_violation(const Ros2Message&) {
  return {};
}

}  // namespace helmsman::bus
