#include "helmsman/bus/bounds.hpp"

#include <initializer_list>
#include <string_view>

namespace helmsman::bus {
namespace {

// The first of the (field, length, bound) triples with length > bound, described.
struct Check {
  std::string_view field;
  std::size_t length;
  std::size_t bound;
};
std::string first_over(std::initializer_list<Check> checks) {
  for (const auto& c : checks) {
    if (c.length > c.bound) {
      return std::string(c.field) + ": " + std::to_string(c.length) + " > " +
             std::to_string(c.bound);
    }
  }
  return {};
}

constexpr std::size_t kString = msg::MAX_STRING_LENGTH;

// A keyed message with a header: its key string and the header's frame.
template <class M>
std::string keyed(const M& m, const std::string& key, std::string_view key_name) {
  return first_over({{key_name, key.size(), kString},
                     {"header.frame_id", m.header().frame_id().size(), kString}});
}

}  // namespace

std::string bound_violation(const msg::VesselState& m) {
  return keyed(m, m.vessel_id(), "vessel_id");
}
std::string bound_violation(const msg::ThrusterCommand& m) {
  return keyed(m, m.vessel_id(), "vessel_id");
}
std::string bound_violation(const msg::GeneralizedForce& m) {
  return keyed(m, m.vessel_id(), "vessel_id");
}
std::string bound_violation(const msg::Mission& m) {
  if (auto why = keyed(m, m.vessel_id(), "vessel_id"); !why.empty()) return why;
  return first_over({{"mission_id", m.mission_id().size(), kString},
                     {"waypoints", m.waypoints().size(), msg::MAX_WAYPOINTS}});
}
std::string bound_violation(const msg::Trajectory& m) {
  if (auto why = keyed(m, m.vessel_id(), "vessel_id"); !why.empty()) return why;
  return first_over({{"points", m.points().size(), msg::MAX_TRAJECTORY_POINTS}});
}
std::string bound_violation(const msg::PlanStatus& m) {
  if (auto why = keyed(m, m.vessel_id(), "vessel_id"); !why.empty()) return why;
  return first_over(
      {{"formulation", m.formulation().size(), kString}, {"message", m.message().size(), kString}});
}
std::string bound_violation(const msg::ObstacleList& m) {
  if (auto why = keyed(m, m.source_id(), "source_id"); !why.empty()) return why;
  if (auto why = first_over({{"obstacles", m.obstacles().size(), msg::MAX_OBSTACLES}});
      !why.empty()) {
    return why;
  }
  for (const auto& o : m.obstacles()) {
    if (auto why =
            first_over({{"obstacles[].id", o.id().size(), kString},
                        {"obstacles[].polygon", o.polygon().size(), msg::MAX_POLYGON_VERTICES}});
        !why.empty()) {
      return why;
    }
  }
  return {};
}
std::string bound_violation(const msg::CameraFrame& m) {
  if (auto why = keyed(m, m.camera_id(), "camera_id"); !why.empty()) return why;
  return first_over({{"color_rgb8", m.color_rgb8().size(), msg::MAX_COLOR_BYTES},
                     {"depth_mm", m.depth_mm().size(), msg::MAX_IMAGE_PIXELS}});
}
std::string bound_violation(const msg::ServiceStatus& m) {
  if (auto why = keyed(m, m.service_name(), "service_name"); !why.empty()) return why;
  if (auto why = first_over({{"host", m.host().size(), kString},
                             {"diagnostics", m.diagnostics().size(), msg::MAX_DIAGNOSTICS}});
      !why.empty()) {
    return why;
  }
  for (const auto& d : m.diagnostics()) {
    if (auto why = first_over({{"diagnostics[].name", d.name().size(), kString},
                               {"diagnostics[].message", d.message().size(), kString}});
        !why.empty()) {
      return why;
    }
  }
  return {};
}
std::string bound_violation(const msg::ControlStatus& m) {
  if (auto why = keyed(m, m.vessel_id(), "vessel_id"); !why.empty()) return why;
  return first_over({{"controller", m.controller().size(), kString}});
}

}  // namespace helmsman::bus
