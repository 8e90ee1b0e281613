#include "convert.hpp"

#include <cmath>
#include <initializer_list>

namespace helmsman::bridge_service {
namespace {

bool finite(std::initializer_list<double> values) {
  for (const double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

std::string obstacle_kind(msg::ObstacleClass c) {
  switch (c) {
    case msg::ObstacleClass::OBSTACLE_TUGBOAT:
      return "tugboat";
    case msg::ObstacleClass::OBSTACLE_OFFSHORE_VESSEL:
      return "offshore_vessel";
    case msg::ObstacleClass::OBSTACLE_STATIC:
      return "static";
    default:
      return "unknown";
  }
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

std::string control_mode(msg::ControlMode m) {
  switch (m) {
    case msg::ControlMode::CONTROL_TRACKING:
      return "tracking";
    case msg::ControlMode::CONTROL_HOLD_ZERO_THRUST:
      return "hold_zero_thrust";
    case msg::ControlMode::CONTROL_HOLD_STATION:
      return "hold_station";
    default:
      return "idle";
  }
}

std::string lifecycle(msg::LifecycleState s) {
  switch (s) {
    case msg::LifecycleState::LIFECYCLE_UNCONFIGURED:
      return "unconfigured";
    case msg::LifecycleState::LIFECYCLE_INACTIVE:
      return "inactive";
    case msg::LifecycleState::LIFECYCLE_ACTIVE:
      return "active";
    case msg::LifecycleState::LIFECYCLE_FINALIZED:
      return "finalized";
    default:
      return "error";
  }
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
