#include <algorithm>
#include <cmath>

#include "helmsman/control/tracking_controller.hpp"

namespace helmsman::control {

MpcTrackerParams mpc_tracker_params(const vessel::VesselParams& v) {
  MpcTrackerParams p;
  p.allocator = allocator_params(v);
  return p;
}

std::vector<MpcReference> mpc_references(const Trajectory& traj, std::int64_t now_ns, double step_s,
                                         int steps) {
  std::vector<MpcReference> refs;
  refs.reserve(static_cast<std::size_t>(steps));
  const double t0 = static_cast<double>(now_ns - traj.start_ns()) * 1e-9;
  for (int k = 1; k <= steps; ++k) {
    const TrajectorySample s = traj.at_s(t0 + k * step_s);
    MpcReference r;
    r.x_m = s.x_m;
    r.y_m = s.y_m;
    r.psi_rad = s.course_rad;
    // Body velocity of a vessel on the reference heading moving with the reference.
    const double c = std::cos(s.course_rad), sn = std::sin(s.course_rad);
    r.u_mps = c * s.vx_mps + sn * s.vy_mps;
    r.v_mps = -sn * s.vx_mps + c * s.vy_mps;
    r.r_radps = s.course_rate_radps;
    refs.push_back(r);
  }
  return refs;
}

MpcTracker::MpcTracker(const MpcTrackerParams& p, const vessel::HullParams& hull)
    : p_(p), mpc_(p.mpc, hull), allocator_(p.allocator) {}

void MpcTracker::reset() {
  mpc_.reset();
  allocator_.reset();
  tau_prev_.setZero();
}

ControlOutput MpcTracker::update(std::int64_t now_ns, const vessel::VesselState& s,
                                 const Trajectory& traj, double dt) {
  ControlOutput out;
  const auto& mp = p_.mpc;
  const auto refs = mpc_references(traj, now_ns, mp.step_s, mp.prediction_horizon);
  last_ = mpc_.solve(s, refs, tau_prev_);
  const Allocation alloc = allocator_.allocate(last_.tau, dt);
  // The MPC's next rate limit starts from what the thrusters will actually give.
  tau_prev_ = alloc.tau_achieved;
  out.command = alloc.command;
  out.tau_demand = last_.tau;
  out.tau_residual = alloc.residual;
  out.saturated = alloc.force_saturated || alloc.rate_limited ||
                  (last_.tau.array() >= mp.tau_max.array() - 1e-9).any() ||
                  (last_.tau.array() <= mp.tau_min.array() + 1e-9).any();
  out.solver_iterations = last_.qp_iterations;
  out.solver_converged = last_.qp_converged;
  const PathProjection pr = traj.project(s.x_m, s.y_m);
  const TrajectorySample ref = traj.at(now_ns);
  out.cross_track_m = pr.cross_m;
  out.along_track_lag_m = ref.along_m - pr.along_m;
  out.heading_error_rad = wrap_angle(ref.course_rad - s.psi_rad);
  return out;
}

}  // namespace helmsman::control
