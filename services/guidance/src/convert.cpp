#include "convert.hpp"

#include <cmath>

#include "helmsman/bus/bounds.hpp"
#include "helmsman/bus/header.hpp"
#include "helmsman/support/enum_table.hpp"

namespace helmsman::guidance_service {

guidance::OwnShipReport to_report(const msg::VesselState& s) {
  guidance::OwnShipReport r;
  r.x_m = s.pose().x();
  r.y_m = s.pose().y();
  r.psi_rad = s.pose().psi();
  r.u_mps = s.u();
  r.v_mps = s.v();
  r.position_valid = (s.valid_mask() & msg::STATE_POSITION_VALID) != 0;
  r.heading_valid = (s.valid_mask() & msg::STATE_HEADING_VALID) != 0;
  r.velocity_valid = (s.valid_mask() & msg::STATE_VELOCITY_VALID) != 0;
  return r;
}

std::vector<guidance::ObstacleReport> to_reports(const msg::ObstacleList& list) {
  std::vector<guidance::ObstacleReport> out;
  out.reserve(list.obstacles().size());
  for (const auto& o : list.obstacles()) {
    guidance::ObstacleReport r;
    r.track_id = o.id();
    r.x_m = o.pose().x();
    r.y_m = o.pose().y();
    r.psi_rad = o.pose().psi();
    r.length_m = o.length();
    r.width_m = o.width();
    r.velocity_mps = {o.velocity().vx(), o.velocity().vy()};
    for (const auto& q : o.polygon()) r.polygon.push_back({q.x(), q.y()});
    const auto& c = o.covariance();  // [x, y, vx, vy] row-major 4x4
    r.vx_variance = c[10];
    r.vy_variance = c[15];
    out.push_back(std::move(r));
  }
  return out;
}

guidance::MissionSpec to_mission(const msg::Mission& m) {
  guidance::MissionSpec s;
  s.id = m.mission_id();
  s.goal_m = {m.goal().x(), m.goal().y()};
  for (const auto& w : m.waypoints()) s.waypoints_m.push_back({w.position().x(), w.position().y()});
  s.nominal_speed_mps = m.nominal_speed();
  s.safety_margin_m = m.safety_margin();
  return s;
}

msg::SolverStatus to_solver_status(planner::PlanStatus s) {
  // Indexed by PlanStatus. An evasive plan is followable as a shifted one is; the
  // trajectory's message names it.
  constexpr std::array kStatuses{msg::SOLVER_OPTIMAL,
                                 msg::SOLVER_FEASIBLE_TIME_LIMIT,
                                 msg::SOLVER_INFEASIBLE,
                                 msg::SOLVER_INVALID_INPUT,
                                 msg::SOLVER_FALLBACK_SHIFTED,
                                 msg::SOLVER_FALLBACK_HOLD,
                                 msg::SOLVER_ERROR,
                                 msg::SOLVER_ERROR,
                                 msg::SOLVER_FALLBACK_SHIFTED};
  static_assert(support::covers<planner::PlanStatus::kEvasive>(kStatuses));
  return support::lookup(kStatuses, s, msg::SOLVER_ERROR);
}

msg::Trajectory to_trajectory(const planner::Plan& plan, const std::string& vessel_id,
                              std::int64_t start_ns, std::uint64_t plan_id, bool receding) {
  msg::Trajectory t;
  t.vessel_id(vessel_id);
  t.header(bus::header(start_ns, "ned", plan_id));
  t.plan_id(plan_id);
  t.mode(!planner::is_usable(plan.status) ? msg::PLAN_HOLD
         : receding                       ? msg::PLAN_RECEDING
                                          : msg::PLAN_GLOBAL);
  for (const auto& p : plan.points) {
    msg::TrajectoryPoint q;
    q.time_ns(start_ns + static_cast<std::int64_t>(std::llround(p.t_s * 1e9)));
    q.position().x(p.position_m.x);
    q.position().y(p.position_m.y);
    q.velocity().vx(p.velocity_mps.x);
    q.velocity().vy(p.velocity_mps.y);
    // A heading only where the vessel moves; the controller keeps its own otherwise.
    q.heading(geometry::norm(p.velocity_mps) > 1e-3 ? std::atan2(p.velocity_mps.y, p.velocity_mps.x)
                                                    : std::numeric_limits<double>::quiet_NaN());
    t.points().push_back(q);
  }
  return t;
}

msg::PlanStatus to_status(const planner::Plan& plan, const std::string& vessel_id,
                          std::int64_t stamp_ns, std::uint64_t plan_id) {
  msg::PlanStatus s;
  s.vessel_id(vessel_id);
  s.header(bus::header(stamp_ns, "ned", plan_id));
  s.plan_id(plan_id);
  s.status(to_solver_status(plan.status));
  s.formulation(plan.formulation);
  s.objective(plan.objective);
  s.gap(plan.gap);
  s.solve_time(plan.solve_time_s);
  s.variables(static_cast<std::uint32_t>(plan.variables));
  s.binaries(static_cast<std::uint32_t>(plan.binaries));
  s.constraints(static_cast<std::uint32_t>(plan.constraints));
  s.warm_start_used(plan.warm_start_used);
  s.fallback_used(plan.status == planner::PlanStatus::kFallbackPrevious ||
                  plan.status == planner::PlanStatus::kHold ||
                  plan.status == planner::PlanStatus::kEvasive);
  s.verified(plan.verified);
  s.message(bus::fit_string(std::string(planner::to_string(plan.status)) +
                            (plan.reason.empty() ? "" : ": " + plan.reason)));
  return s;
}

}  // namespace helmsman::guidance_service
