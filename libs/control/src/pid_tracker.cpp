#include <algorithm>
#include <cmath>
#include <numbers>

#include "helmsman/control/tracking_controller.hpp"

namespace helmsman::control {

PidTrackerParams pid_tracker_params(const vessel::VesselParams& v, const NomotoModel& nomoto,
                                    double settling_time_s) {
  PidTrackerParams p;
  p.autopilot.design = design_heading_autopilot(nomoto, {settling_time_s, 0.0});
  p.autopilot.nomoto_k_per_s = nomoto.k_per_s;
  p.speed.surge_damping_ns_per_m = v.hull.damping.d11_ns_per_m;
  p.speed.surge_quadratic_ns2_per_m2 = v.hull.damping.x_uu_ns2_per_m2;
  if (!v.azimuths.empty()) {
    p.speed.thrust_coefficient_ns2 = v.azimuths[0].thrust_coefficient_ns2;
    p.speed.max_propeller_rps = v.azimuths[0].max_speed_rps;
  }
  p.speed.thruster_count = static_cast<int>(v.azimuths.size());
  for (const auto& a : v.azimuths) {
    p.azimuth_moment_nm_per_rad += a.thrust_coefficient_ns2 * p.design_propeller_rps *
                                   p.design_propeller_rps * std::abs(a.x_m);
  }
  if (v.bow_thruster.present) {
    p.bow_moment_nm_per_pwm = v.bow_thruster.thrust_per_pwm_n * v.bow_thruster.x_m;
    p.bow_max_pwm = v.bow_thruster.max_pwm;
  }
  return p;
}

namespace {

bool assisted(const PidTrackerParams& p) {
  return p.bow_assist && p.azimuth_moment_nm_per_rad > 0.0 && p.bow_moment_nm_per_pwm > 0.0;
}

// The autopilot's limit: the azimuths' steering limit, plus the bow's moment when assisting.
HeadingAutopilotParams autopilot_limits(const PidTrackerParams& p) {
  HeadingAutopilotParams a = p.autopilot;
  if (assisted(p))
    a.max_steering_rad += p.bow_max_pwm * p.bow_moment_nm_per_pwm / p.azimuth_moment_nm_per_rad;
  return a;
}

}  // namespace

PidTracker::PidTracker(const PidTrackerParams& p, std::size_t azimuth_count)
    : p_(p),
      azimuths_(azimuth_count),
      los_(p.los),
      autopilot_(autopilot_limits(p)),
      speed_(p.speed) {}

void PidTracker::reset() {
  los_.reset();
  autopilot_.reset();
  speed_.reset();
}

ControlOutput PidTracker::update(std::int64_t now_ns, const vessel::VesselState& s,
                                 const Trajectory& traj, double dt) {
  ControlOutput out;
  const TrajectorySample ref = traj.at(now_ns);
  const LosOutput los = los_.update(traj, s.x_m, s.y_m, s.u_mps, s.v_mps, dt);
  const double u_ref = std::hypot(ref.vx_mps, ref.vy_mps);
  const TrajectorySample soon =
      traj.at(now_ns + static_cast<std::int64_t>(p_.speed_preview_s * 1e9));
  out.along_track_lag_m = ref.along_m - los.along_m;
  double limit = 1e9;
  if (p_.corner_preview_m > 0.0) {
    double worst = 0.0;
    for (double d = 0.0; d <= p_.corner_preview_m; d += 0.1) {
      worst = std::max(worst, std::abs(wrap_angle(traj.tangent_at(los.along_m + d) - s.psi_rad)));
    }
    const double k = std::min(worst / (0.5 * std::numbers::pi), 1.0);
    const double top = speed_.params().max_speed_mps;
    limit = top - (top - p_.corner_speed_mps) * k;
  }
  const double n = speed_.update(std::hypot(soon.vx_mps, soon.vy_mps), out.along_track_lag_m,
                                 s.u_mps, dt, limit);
  out.cross_track_m = los.cross_track_m;
  out.heading_error_rad = wrap_angle(los.heading_ref_rad - s.psi_rad);
  // Feedforward on the path's turn rate at the vessel's own speed.
  const TrajectorySample ahead =
      traj.at(now_ns + static_cast<std::int64_t>(p_.feedforward_preview_s * 1e9));
  const double r_ff = u_ref > 1e-6 ? ahead.course_rate_radps * std::max(s.u_mps, 0.0) / u_ref : 0.0;
  const double delta = autopilot_.update(out.heading_error_rad, r_ff, dt);
  // Yaw moment per steering angle grows with n^2: hold the designed loop gain.
  const double ratio = p_.design_propeller_rps / std::max(std::abs(n), 1e-3);
  const double gain = std::min(ratio * ratio, p_.max_gain_schedule);
  const double steer =
      std::abs(n) < p_.min_steering_rps
          ? 0.0
          : std::clamp(delta * gain, -p_.autopilot.max_steering_rad, p_.autopilot.max_steering_rad);
  // Reversed propellers (braking) reverse the steering moment too.
  const double angle = n >= 0.0 ? -steer : steer;
  out.command.azimuths.assign(azimuths_, {n, angle});
  out.command.bow_pwm = 0.0;
  bool bow_saturated = false;
  if (assisted(p_)) {
    // The yaw moment still missing, in radians of design-speed steering.
    const double delivered = steer * (n * n) / (p_.design_propeller_rps * p_.design_propeller_rps);
    const double missing = delta - delivered;
    const double pwm = missing * p_.azimuth_moment_nm_per_rad / p_.bow_moment_nm_per_pwm;
    out.command.bow_pwm = std::clamp(pwm, -p_.bow_max_pwm, p_.bow_max_pwm);
    bow_saturated = out.command.bow_pwm != pwm;
  }
  out.saturated = autopilot_.saturated() || (assisted(p_) ? bow_saturated : steer != delta * gain);
  return out;
}

}  // namespace helmsman::control
