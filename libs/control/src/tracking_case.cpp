#include "helmsman/control/tracking_case.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "helmsman/vessel/simulator.hpp"

namespace helmsman::control {
namespace {

geometry::Polygon box(double x0, double x1, double y0, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// What the controller saw minus the truth, summed in squares.
struct SeenErrors {
  double pos = 0.0, psi = 0.0, v = 0.0, r = 0.0;
  int n = 0;
  void add(const vessel::VesselState& seen, const vessel::VesselState& truth) {
    pos += 0.5 * (std::pow(seen.x_m - truth.x_m, 2) + std::pow(seen.y_m - truth.y_m, 2));
    psi += std::pow(wrap_angle(seen.psi_rad - truth.psi_rad), 2);
    v += std::pow(seen.v_mps - truth.v_mps, 2);
    r += std::pow(seen.r_radps - truth.r_radps, 2);
    ++n;
  }
  void write_rms(TrackingRun& run) const {
    const double k = std::max(n, 1);
    run.seen_position_rms_m = std::sqrt(pos / k);
    run.seen_heading_rms_rad = std::sqrt(psi / k);
    run.seen_sway_rms_mps = std::sqrt(v / k);
    run.seen_yaw_rate_rms_radps = std::sqrt(r / k);
  }
};

}  // namespace

TrackingCase paper_like_case() {
  TrackingCase c;
  c.trajectory.legs = {{3.0, std::numbers::pi / 2.0}, {3.0, -std::numbers::pi / 4.0}, {2.0, 0.0}};
  c.trajectory.speed_mps = 0.2;
  c.trajectory.turn_radius_m = 1.5;
  c.trajectory.hold_s = 20.0;
  c.obstacles = {box(1.0, 2.0, -1.3, -0.7), box(5.3, 5.9, 2.0, 3.5)};
  c.vessel_radius_m = 0.49;  // half the hull length
  return c;
}

std::optional<vessel::VesselState> observed_state(const vessel::VesselSimulator& sim,
                                                  bool measured) {
  if (!measured) return sim.truth();
  const auto& m = sim.measured();
  if (!m.position_valid || !m.heading_valid) return std::nullopt;
  return from_measured(m);
}

TrackingRun run_tracking_case(const TrackingCase& c, const ControlLoopParams& lp,
                              const StepHook& hook) {
  const Trajectory traj = make_trajectory(c.trajectory, 0);
  const auto& spec = c.trajectory;
  vessel::VesselState init{
      spec.start_x_m, spec.start_y_m, spec.start_course_rad, spec.speed_mps, 0.0, 0.0};
  vessel::VesselSimulator sim(lp.vessel, c.environment, init, c.seed);
  ControlLoop loop(lp);
  TrackingRun run;
  run.log.actuator_names = actuator_names(lp.vessel);
  const auto period_ns = static_cast<std::int64_t>(std::llround(1e9 / c.control_rate_hz));
  const double dt = static_cast<double>(period_ns) * 1e-9;
  const auto end_ns = static_cast<std::int64_t>(std::llround(traj.duration_s() * 1e9));
  SeenErrors seen;
  double tracked_m = 0.0;  // max deviation while tracking
  for (std::int64_t t = 0; t <= end_ns; t += period_ns) {
    sim.advance_to(t);
    ControlInputs in;
    in.state = observed_state(sim, c.measured_state);
    in.state_received_ns = t;
    in.trajectory = &traj;
    in.trajectory_fresh_ns = t;  // one plan for the whole run, as a global plan
    in.state_is_truth = !c.measured_state;
    auto step = [&] { return loop.step(t, in, dt); };
    const ControlStep out = hook ? hook(step) : step();
    sim.command(out.output.command);
    if (out.state) seen.add(*out.state, sim.truth());
    run.max_residual_norm = std::max(run.max_residual_norm, out.output.tau_residual.norm());
    run.solver_not_converged += out.output.solver_converged ? 0 : 1;
    const bool tracking = out.mode == ControlMode::kTracking;
    run.hold_steps += tracking ? 0 : 1;
    double& worst = tracking ? tracked_m : run.max_hold_deviation_m;
    worst = std::max(worst, traj.distance_to_path_m(sim.truth().x_m, sim.truth().y_m));
    ++run.steps;
    run.log.samples.push_back(run_sample(sim, static_cast<double>(t) * 1e-9));
  }
  seen.write_rms(run);
  run.kpis = compute_kpis(run.log, traj, c.obstacles, {5.0, c.vessel_radius_m});
  run.kpis.max_path_deviation_m = tracked_m;  // while tracking, as the scorer counts it
  return run;
}

RunSample run_sample(const vessel::VesselSimulator& sim, double t_s) {
  RunSample s;
  s.t_s = t_s;
  const auto& x = sim.truth();
  s.x_m = x.x_m, s.y_m = x.y_m, s.psi_rad = x.psi_rad;
  for (const auto& a : sim.thrusters().azimuths()) {
    s.actuators.push_back(a.speed_rps());
    s.actuators.push_back(a.angle_rad());
  }
  s.actuators.push_back(sim.thrusters().bow().pwm());
  return s;
}

}  // namespace helmsman::control
