#include "control_service.hpp"

#include <spdlog/spdlog.h>

namespace helmsman::control_service {

void ControlService::configure(config::Reader& c) {
  const auto file =
      c.existing_file("vessel_file", "config/vessels/tito_neri.yaml", HELMSMAN_SOURCE_DIR);
  const auto vessel = vessel::load_vessel_params(file);
  const auto layout = azimuth_layout(vessel);
  if (!layout) c.fail("vessel_file", "needs two azimuths with ids starboard and port");
  layout_ = *layout;
  config_ = control::read_control_config(c, vessel);
  loop_ = std::make_unique<control::ControlLoop>(config_.loop);
}

void ControlService::activate(node::Context& ctx) {
  diagnostics_ = &ctx.diagnostics;
  clock_ = &ctx.clock;
  command_writer_.emplace(ctx.bus.writer<msg::ThrusterCommand>("helmsman/thruster_command"));
  force_writer_.emplace(ctx.bus.writer<msg::GeneralizedForce>("helmsman/force_command"));
  status_writer_.emplace(ctx.bus.writer<msg::ControlStatus>("helmsman/control_status"));
  state_reader_.emplace(ctx.bus.reader<msg::VesselState>(
      "helmsman/vessel_state",
      [this](const msg::VesselState& s, const bus::SampleMeta&) { on_state(s); }));
  trajectory_reader_.emplace(ctx.bus.reader<msg::Trajectory>(
      "helmsman/trajectory",
      [this](const msg::Trajectory& t, const bus::SampleMeta&) { on_trajectory(t); }));
  status_reader_.emplace(ctx.bus.reader<msg::ServiceStatus>(
      "helmsman/service_status",
      [this](const msg::ServiceStatus& s, const bus::SampleMeta&) { on_service_status(s); }));
  spdlog::info("control: {} at {:.0f} Hz for '{}'", config_.loop.controller, config_.rate_hz,
               config_.vessel_id);
}

// A bad sample invalidates the state at once (hold in the next period), it is not just
// skipped: the last good state would otherwise be flown on for a whole deadline.
void ControlService::on_state(const msg::VesselState& s) {
  if (s.vessel_id() != config_.vessel_id) return;
  auto x = to_core_state(s);
  if (!x) {
    diagnostics_->report("vessel_state_invalid", node::Level::kWarn,
                         "vessel state not finite or without position/heading/velocity");
  }
  std::lock_guard lock(mutex_);
  inputs_.state = x;
  inputs_.state_received_ns = clock_->steady_ns();
}

void ControlService::on_trajectory(const msg::Trajectory& t) {
  if (t.vessel_id() != config_.vessel_id) return;
  std::string why;
  auto core = to_core_trajectory(t, why);
  if (!core) diagnostics_->report("trajectory_rejected", node::Level::kWarn, why);
  Plan p;
  if (core) p.trajectory = std::make_shared<const control::Trajectory>(std::move(*core));
  p.mode = t.mode();
  p.plan_id = t.plan_id();
  p.received_ns = clock_->steady_ns();
  std::lock_guard lock(mutex_);
  inputs_.plan = std::move(p);
}

void ControlService::on_service_status(const msg::ServiceStatus& s) {
  if (s.service_name() != "guidance" || s.state() != msg::LIFECYCLE_ACTIVE) return;
  const std::int64_t now = clock_->steady_ns();
  std::lock_guard lock(mutex_);
  inputs_.guidance_alive_ns = now;
}

ControlService::Inputs ControlService::snapshot() {
  std::lock_guard lock(mutex_);
  return inputs_;
}

control::ControlInputs ControlService::loop_inputs(const Inputs& in, std::int64_t now_ns) const {
  // Reception times are steady; the loop's clock is now_ns (system, the trajectory's time
  // base). Handing it now_ns minus the steady age keeps the failsafe's staleness checks on
  // the steady clock, whatever the wall clock does.
  const std::int64_t steady_now_ns = clock_->steady_ns();
  const auto loop_time = [&](std::int64_t steady_ns) {
    return now_ns - (steady_now_ns - steady_ns);
  };
  control::ControlInputs li;
  if (in.state) {
    li.state = in.state;
    li.state_received_ns = loop_time(in.state_received_ns);
  }
  if (in.plan && in.plan->trajectory) {
    li.trajectory = in.plan->trajectory.get();
    // A receding plan is fresh while refreshed. A global plan is published once: it is
    // fresh while guidance, which would replace or withdraw it, is alive (its heartbeat),
    // so a dead guidance makes the plan stale after trajectory_deadline_s and control holds.
    const bool global = in.plan->mode == msg::PLAN_GLOBAL;
    const std::int64_t fresh_ns =
        global ? std::max(in.plan->received_ns, in.guidance_alive_ns.value_or(0))
               : in.plan->received_ns;
    li.trajectory_fresh_ns = loop_time(fresh_ns);
    li.plan_hold = in.plan->mode == msg::PLAN_HOLD;
  }
  return li;
}

void ControlService::step(std::int64_t now_ns) {
  const std::int64_t steady_ns = clock_->steady_ns();
  const double dt = last_step_ns_ > 0 ? static_cast<double>(steady_ns - last_step_ns_) * 1e-9
                                      : 1.0 / config_.rate_hz;
  last_step_ns_ = steady_ns;
  const Inputs in = snapshot();
  control::ControlStep out;
  const std::int64_t t0_ns = clock_->steady_ns();
  try {
    out = loop_->step(now_ns, loop_inputs(in, now_ns), std::clamp(dt, 1e-3, 1.0));
  } catch (const std::exception& e) {
    out = loop_->safe_output(1.0 / config_.rate_hz, std::string("controller failed: ") + e.what());
  }
  const double solve_s = static_cast<double>(clock_->steady_ns() - t0_ns) * 1e-9;
  if (!out.diagnostic.empty()) {
    diagnostics_->report("control_safe_output", node::Level::kError, out.diagnostic);
  }
  if (out.mode != last_mode_) {
    spdlog::info("control: mode {} -> {}", control::to_string(last_mode_),
                 control::to_string(out.mode));
    diagnostics_->report(std::string("mode_") + control::to_string(out.mode), node::Level::kOk,
                         "entered");
    last_mode_ = out.mode;
  }
  publish(out, in, now_ns, solve_s);
}

void ControlService::publish(const control::ControlStep& step, const Inputs& in,
                             std::int64_t now_ns, double solve_s) {
  ++seq_;
  command_writer_->write(
      to_message(step.output.command, layout_, config_.vessel_id, now_ns, seq_, step.hold));
  force_writer_->write(to_force_message(step, config_.vessel_id, now_ns, seq_));
  StatusFields f;
  f.vessel_id = config_.vessel_id;
  f.controller = config_.loop.controller;
  f.stamp_ns = now_ns;
  f.seq = seq_;
  f.plan_id = in.plan ? in.plan->plan_id : 0;
  f.solve_time_s = solve_s;
  f.idle = !in.plan;
  status_writer_->write(to_status(step, f));
}

void ControlService::publish_hold(std::int64_t now_ns, const std::string& why) {
  const auto step = loop_->safe_output(1.0 / config_.rate_hz, why);
  publish(step, snapshot(), now_ns, 0.0);
}

void ControlService::deactivate() {
  state_reader_.reset();
  trajectory_reader_.reset();
  status_reader_.reset();  // before the node's participant goes
  // Leave the thrusters stopped, not at the last set-point.
  if (command_writer_ && loop_) publish_hold(clock_->system_ns(), "service stopping");
  status_writer_.reset();
  force_writer_.reset();
  command_writer_.reset();
}

}  // namespace helmsman::control_service
