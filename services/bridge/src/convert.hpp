#pragma once
// DDS messages -> the live view's core types (live_picture.hpp). Pure. A sample with a
// NaN/inf field it needs is refused whole (nullopt) and counted by the bridge, never drawn.
#include <optional>
#include <string>

#include "helmsman/bus/types.hpp"
#include "live_picture.hpp"

namespace helmsman::bridge_service {

std::optional<OwnShip> to_own_ship(const msg::VesselState& s);
std::optional<std::vector<ObstacleShape>> to_obstacles(const msg::ObstacleList& l);
std::optional<MissionView> to_mission(const msg::Mission& m);
std::optional<Plan> to_plan(const msg::Trajectory& t);
std::optional<ControlView> to_control(const msg::ControlStatus& c);
// row.received_steady_ns is left for the caller (the reception time).
ServiceRow to_service_row(const msg::ServiceStatus& s);
// The message of evaluation's `mission` diagnostic ("running", "succeeded", "failed: ...");
// nullopt for another service or without that diagnostic.
std::optional<std::string> mission_verdict(const msg::ServiceStatus& s);

}  // namespace helmsman::bridge_service
