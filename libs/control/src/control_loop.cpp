#include "helmsman/control/control_loop.hpp"

#include <algorithm>
#include <cmath>

namespace helmsman::control {
namespace {

std::optional<Nanos> as_nanos(const std::optional<std::int64_t>& t) {
  if (!t) return std::nullopt;
  return Nanos(*t);
}

bool is_finite(const Eigen::Vector3d& v) { return v.allFinite(); }

double distance_m(double ax_m, double ay_m, double bx_m, double by_m) {
  return std::hypot(ax_m - bx_m, ay_m - by_m);
}

// Speed over the plan's last segment: a plan that ends at rest stops at its end.
double final_speed_mps(const Trajectory& t) {
  const auto& p = t.points();
  if (p.size() < 2) return 0.0;
  const auto& a = p[p.size() - 2];
  const auto& b = p.back();
  return distance_m(a.x_m, a.y_m, b.x_m, b.y_m) / (b.t_s - a.t_s);
}

}  // namespace

ControlLoopParams default_loop_params(const vessel::VesselParams& vessel) {
  ControlLoopParams p;
  p.vessel = vessel;
  // Identified by helmsman-simtool identify on the Tito Neri at 20 rev/s.
  p.pid = pid_tracker_params(vessel, {0.674, 6.01}, 5.0);
  p.mpc = mpc_tracker_params(vessel);
  p.estimator = estimator_params(vessel.sensors);
  return p;
}

std::unique_ptr<TrackingController> make_tracker(const ControlLoopParams& p) {
  if (p.controller == "mpc") return std::make_unique<MpcTracker>(p.mpc, p.vessel.hull);
  return std::make_unique<PidTracker>(p.pid, p.vessel.azimuths.size());
}

bool is_finite(const vessel::ThrusterCommand& c) {
  if (!std::isfinite(c.bow_pwm)) return false;
  for (const auto& a : c.azimuths) {
    if (!std::isfinite(a.speed_rps) || !std::isfinite(a.angle_rad)) return false;
  }
  return true;
}

ControlLoop::ControlLoop(const ControlLoopParams& p)
    : p_(p),
      failsafe_(p.failsafe),
      tracker_(make_tracker(p)),
      keeper_(p.station_keeping, allocator_params(p.vessel)),
      estimator_(p.estimator, p.vessel.hull),
      thrust_model_(allocator_params(p.vessel)) {}

ControlStep ControlLoop::safe_output(double dt_s, std::string diagnostic) {
  ControlStep s;
  s.output = keeper_.zero_thrust(dt_s);
  s.mode = ControlMode::kHoldZeroThrust;
  s.hold = true;
  s.diagnostic = std::move(diagnostic);
  previous_ = s.mode;
  was_station_keeping_ = false;
  return s;
}

ControlStep ControlLoop::step(std::int64_t now_ns, const ControlInputs& in, double dt_s) {
  const bool filtered = in.state && !in.state_is_truth && p_.estimator.enabled;
  ControlInputs used = in;
  if (filtered) used.state = estimator_.update(now_ns, *in.state);
  ControlStep out = run(now_ns, used, dt_s);
  out.tau_commanded = thrust_model_.tau_of(out.output.command);
  if (filtered) estimator_.set_tau(out.tau_commanded);
  out.state = used.state;
  return out;
}

ControlStep ControlLoop::run(std::int64_t now_ns, const ControlInputs& in, double dt_s) {
  FailsafeInputs fi;
  fi.last_state = in.state ? as_nanos(in.state_received_ns) : std::nullopt;
  fi.last_trajectory = in.trajectory ? as_nanos(in.trajectory_fresh_ns) : std::nullopt;
  const ControlMode mode = failsafe_.update(Nanos(now_ns), fi).mode;
  if (mode == ControlMode::kHoldZeroThrust) return safe_output(dt_s, "");
  const bool at_plan_end = in.trajectory && keeps_to_plan_end(now_ns, *in.trajectory, *in.state);
  ControlStep out = mode == ControlMode::kHoldStationKeeping || in.plan_hold || at_plan_end
                        ? keep_station(in, at_plan_end, dt_s)
                        : track(now_ns, in, dt_s);
  out.mode = out.station_keeping ? ControlMode::kHoldStationKeeping : ControlMode::kTracking;
  out.heading_ref_rad =
      std::remainder(in.state->psi_rad + out.output.heading_error_rad, 2.0 * M_PI);
  if (!is_finite(out.output.command)) return safe_output(dt_s, "non-finite command replaced");
  previous_ = out.mode;
  return out;
}

bool ControlLoop::plan_finished(std::int64_t now_ns, const Trajectory& t) const {
  const TrajectorySample ref = t.at(now_ns);
  const double speed = std::hypot(ref.vx_mps, ref.vy_mps);
  return t.length_m() - ref.along_m < p_.arrive_radius_m && speed < p_.rest_speed_mps;
}

// A receding planner replans from the vessel: at the goal its reference starts moving again
// on every short replan. A plan that stays within the station radius of its end, ending at
// rest, with the vessel that near, is station keeping's job: line of sight at that scale
// (and the course of its overshoot of the goal and back) points anywhere.
bool ControlLoop::arrived(std::int64_t now_ns, const Trajectory& t,
                          const vessel::VesselState& x) const {
  if (plan_finished(now_ns, t)) return true;
  const auto& end = t.points().back();
  const auto near_end = [&](double x_m, double y_m) {
    return distance_m(x_m, y_m, end.x_m, end.y_m) <= p_.station_radius_m;
  };
  return final_speed_mps(t) < p_.rest_speed_mps && near_end(x.x_m, x.y_m) &&
         std::all_of(t.points().begin(), t.points().end(),
                     [&](const TrajectoryPoint& q) { return near_end(q.x_m, q.y_m); });
}

// Station keeping at the plan's end: on arrival there, and once keeping station, for as long
// as the plans (from their reference on) stay near where it holds, ending at rest, and the
// vessel stays near too.
// Tracking the short replans at the goal instead would steer to their line of sight, which
// points anywhere. A plan that leaves (a new goal, or evading traffic) is tracked again; a
// vessel left far behind a finished plan keeps tracking (catches up along the path)
// instead of keeping station wherever it is.
bool ControlLoop::keeps_to_plan_end(std::int64_t now_ns, const Trajectory& t,
                                    const vessel::VesselState& x) const {
  if (t.empty()) return false;
  const auto& end = t.points().back();
  const double r = p_.capture_radius_m;
  if (distance_m(end.x_m, end.y_m, x.x_m, x.y_m) > r) return false;
  if (!was_station_keeping_) return arrived(now_ns, t, x);
  const auto near_hold = [&](double x_m, double y_m) {
    return distance_m(x_m, y_m, hold_pose_.x_m, hold_pose_.y_m) <= r;
  };
  const double now_s = static_cast<double>(now_ns - t.start_ns()) * 1e-9;
  const auto ahead_near_hold = [&](const TrajectoryPoint& q) {
    return q.t_s < now_s || near_hold(q.x_m, q.y_m);
  };
  return final_speed_mps(t) < p_.rest_speed_mps && near_hold(x.x_m, x.y_m) &&
         std::all_of(t.points().begin(), t.points().end(), ahead_near_hold);
}

// The course from where the plan first comes within the capture radius of its end to that
// end: a plan that overshoots the goal and comes back (a receding planner's, when the vessel
// arrives fast) still gives the course it arrived on, not that of its way back. Plans that
// begin inside the radius (the short replans at the goal) leave it as it was.
void ControlLoop::note_approach(const Trajectory& t) {
  if (t.empty()) return;
  const auto& start = t.points().front();
  const auto& end = t.points().back();
  const double r = p_.capture_radius_m;
  if (distance_m(start.x_m, start.y_m, end.x_m, end.y_m) <= r) return;
  const double entry_m = t.first_along_within_m(end.x_m, end.y_m, r);
  approach_ = Approach{t.chord_direction(entry_m, t.length_m()), end.x_m, end.y_m};
}

ControlStep ControlLoop::track(std::int64_t now_ns, const ControlInputs& in, double dt_s) {
  // Fresh start after any hold: no stale integrators or warm start.
  if (previous_ != ControlMode::kTracking) tracker_->reset();
  was_station_keeping_ = false;
  note_approach(*in.trajectory);
  ControlStep s;
  s.output = tracker_->update(now_ns, *in.state, *in.trajectory, dt_s);
  s.hold = false;
  const TrajectorySample ref = in.trajectory->at(now_ns);
  s.speed_error_mps =
      std::hypot(ref.vx_mps, ref.vy_mps) - std::hypot(in.state->u_mps, in.state->v_mps);
  if (!is_finite(s.output.tau_residual)) s.output.tau_residual.setZero();
  return s;
}

// One pose per spell of station keeping: where the hold began (the plan's end when it ends
// near), and one heading, the approach course when arriving at the end of the plan that
// gave it, else the heading the hold began with.
ControlStep ControlLoop::keep_station(const ControlInputs& in, bool at_plan_end, double dt_s) {
  const vessel::VesselState& x = *in.state;
  if (!was_station_keeping_) {
    hold_pose_ = {x.x_m, x.y_m, x.psi_rad};
    if (at_plan_end && approach_) {
      const auto& end = in.trajectory->points().back();
      if (distance_m(end.x_m, end.y_m, approach_->end_x_m, approach_->end_y_m) <=
          p_.capture_radius_m) {
        hold_pose_.psi_rad = approach_->course_rad;
      }
    }
  }
  was_station_keeping_ = true;
  // Held or finished plan: keep the plan's end point; stale plan: where the hold began ...
  // unless the end is far off (a shifted fallback plan can end away from the vessel):
  // station keeping has no path to follow there, so it holds where the hold began.
  if (in.trajectory && (in.plan_hold || at_plan_end) && !in.trajectory->empty()) {
    const auto& end = in.trajectory->points().back();
    if (distance_m(end.x_m, end.y_m, x.x_m, x.y_m) <= p_.capture_radius_m) {
      hold_pose_.x_m = end.x_m;
      hold_pose_.y_m = end.y_m;
    }
  }
  ControlStep s;
  s.output = keeper_.update(hold_pose_, x, dt_s);
  s.hold = false;
  s.station_keeping = true;
  s.speed_error_mps = -std::hypot(x.u_mps, x.v_mps);
  return s;
}

}  // namespace helmsman::control
