#include "convert.hpp"

#include <array>
#include <cmath>
#include <initializer_list>

#include "helmsman/bus/types.hpp"
#include "helmsman/support/enum_table.hpp"

namespace helmsman::bridge_service {
namespace {

bool finite(std::initializer_list<double> values) {
  for (const double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

// Indexed by msg::ObstacleClass.
std::string obstacle_kind(msg::ObstacleClass c) {
  constexpr std::array kKinds{"unknown", "tugboat", "offshore_vessel", "static"};
  static_assert(support::covers<msg::OBSTACLE_STATIC>(kKinds));
  return support::lookup(kKinds, c, "unknown");
}

std::optional<ObstacleShape> to_shape(const msg::Obstacle& o) {
  ObstacleShape shape{o.id(), obstacle_kind(o.obstacle_class()), {}};
  for (const auto& p : o.polygon()) {
    if (!finite({p.x(), p.y()})) return std::nullopt;
    shape.outline.push_back({p.x(), p.y()});
  }
  if (shape.outline.empty()) {  // no polygon: the rotated box
    const auto& q = o.pose();
    if (!finite({q.x(), q.y(), q.psi(), o.length(), o.width()})) return std::nullopt;
    shape.outline =
        geometry::rotated_rectangle({q.x(), q.y()}, q.psi(), o.length(), o.width()).vertices;
  }
  return shape;
}

// Indexed by msg::ControlMode.
std::string control_mode(msg::ControlMode m) {
  constexpr std::array kModes{"idle", "tracking", "hold_zero_thrust", "hold_station"};
  static_assert(support::covers<msg::CONTROL_HOLD_STATION>(kModes));
  return support::lookup(kModes, m, "idle");
}

// bus::lifecycle_name's, with a corrupted value shown as an error state.
std::string lifecycle(msg::LifecycleState s) {
  const std::string name = bus::lifecycle_name(s);
  return name == "?" ? "error" : name;
}

}  // namespace

std::optional<OwnShip> to_own_ship(const msg::VesselState& s) {
  if (s.vessel_id() != "own") return std::nullopt;
  const auto& p = s.pose();
  if (!finite({p.x(), p.y(), p.psi(), s.u(), s.v(), s.r()})) return std::nullopt;
  return OwnShip{s.header().stamp_ns(), {p.x(), p.y(), p.psi()}, s.u(), s.v(), s.r()};
}

std::optional<std::vector<ObstacleShape>> to_obstacles(const msg::ObstacleList& l) {
  std::vector<ObstacleShape> out;
  for (const auto& o : l.obstacles()) {
    auto shape = to_shape(o);
    if (!shape) return std::nullopt;
    out.push_back(std::move(*shape));
  }
  return out;
}

std::optional<MissionView> to_mission(const msg::Mission& m) {
  if (!finite({m.goal().x(), m.goal().y(), m.safety_margin(), m.goal_tolerance()})) {
    return std::nullopt;
  }
  return MissionView{{m.goal().x(), m.goal().y()}, m.safety_margin(), m.goal_tolerance()};
}

std::optional<Plan> to_plan(const msg::Trajectory& t) {
  Plan plan;
  plan.id = t.plan_id();
  plan.mode = t.mode() == msg::PlanMode::PLAN_GLOBAL     ? "global"
              : t.mode() == msg::PlanMode::PLAN_RECEDING ? "receding"
                                                         : "hold";
  for (const auto& p : t.points()) {
    if (!finite({p.position().x(), p.position().y()})) return std::nullopt;
    if (!plan.points.empty() && p.time_ns() < plan.points.back().time_ns) return std::nullopt;
    plan.points.push_back({p.time_ns(), {p.position().x(), p.position().y()}});
  }
  return plan;
}

std::optional<ControlView> to_control(const msg::ControlStatus& c) {
  if (!finite({c.cross_track_error(), c.heading_error(), c.speed_error()})) return std::nullopt;
  return ControlView{control_mode(c.mode()), c.controller(), c.cross_track_error(),
                     c.heading_error(), c.speed_error()};
}

ServiceRow to_service_row(const msg::ServiceStatus& s) {
  ServiceRow row;
  row.name = s.service_name();
  row.state = lifecycle(s.state());
  row.host = s.host();
  row.pid = s.pid();
  row.uptime_s = std::isfinite(s.uptime()) ? s.uptime() : 0.0;
  for (const auto& d : s.diagnostics()) {
    if (d.level() == msg::DiagnosticLevel::DIAG_WARN) ++row.warnings;
    if (d.level() == msg::DiagnosticLevel::DIAG_ERROR) ++row.errors;
  }
  return row;
}

std::optional<std::string> mission_verdict(const msg::ServiceStatus& s) {
  if (s.service_name() != "evaluation") return std::nullopt;
  for (const auto& d : s.diagnostics()) {
    if (d.name() == "mission") return d.message();
  }
  return std::nullopt;
}

}  // namespace helmsman::bridge_service
