#include "simulator_service.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <utility>

#include "helmsman/contract/contract.hpp"
#include "scene_builder.hpp"

namespace helmsman::simulator_service {
namespace {

constexpr const char* kCommandTopic = "helmsman/thruster_command";

std::int64_t period_ns(double rate_hz) {
  return static_cast<std::int64_t>(std::llround(1e9 / rate_hz));
}

// Reports `name` once per new count, so the heartbeat count equals the library's counter.
void mirror(node::Diagnostics& d, const char* name, std::uint64_t now, std::uint64_t& reported,
            node::Level level, const char* message) {
  for (; reported < now; ++reported) d.report(name, level, message);
}

}  // namespace

void SimulatorService::configure(config::Reader& config) {
  const double deadline_s = contract::embedded().reader_qos(kCommandTopic, "simulator").deadline_s;
  settings_ = read_settings(config, HELMSMAN_SOURCE_DIR, deadline_s);
  scenario_ = scenario::load(settings_.scenario_path);
  vessel_params_ = vessel::load_vessel_params(scenario_.vessel_config_path);
  const auto layout = azimuth_layout(vessel_params_);
  if (!layout) {
    config.fail("scenario", "vessel '" + scenario_.vessel_config_path +
                                "' is not a starboard/port twin-azimuth layout, which "
                                "ThrusterCommand assumes");
  }
  layout_ = *layout;
  camera::RgbdRendererParams bow;
  bow.mount = to_camera_mount(scenario_.camera);
  bow.depth.max_range_m = settings_.camera.max_range_m;
  camera_setups_ = {{settings_.camera.camera_id, bow}};
  if (const double side = scenario_.camera.side_yaw_rad; side > 0.0) {
    for (const auto& [suffix, yaw] : {std::pair{"_starboard", side}, std::pair{"_port", -side}}) {
      camera::RgbdRendererParams p = bow;
      p.mount.yaw_rad = std::remainder(bow.mount.yaw_rad + yaw, 2.0 * std::numbers::pi);
      camera_setups_.push_back({settings_.camera.camera_id + suffix, p});
    }
  }
  try {
    for (const auto& c : camera_setups_) camera::validate(c.params);
  } catch (const std::invalid_argument& e) {
    config.fail("camera", std::string("scenario camera mount or camera settings: ") + e.what());
  }
}

void SimulatorService::activate(node::Context& ctx) {
  diagnostics_ = &ctx.diagnostics;
  clock_ = &ctx.clock;
  epoch_ns_ = clock_->system_ns();
  steady_epoch_ns_ = clock_->steady_ns();
  const auto& start = scenario_.start;
  vessel_.emplace(vessel_params_, scenario_.environment,
                  vessel::VesselState{start.x, start.y, start.psi, 0.0, 0.0, 0.0}, scenario_.seed);
  watchdog_.emplace(static_cast<std::int64_t>(std::llround(settings_.command_timeout_s * 1e9)));
  last_command_.azimuths.resize(layout_.count);

  const auto& io = settings_.own_ship_io;
  // With own_ship_io serial or ros2 the vessel gateway publishes the state and takes the
  // commands.
  const bool dds = io.mode == "dds";
  if (io.mode == "serial") {
    serial_own_ship_ = std::make_unique<SerialOwnShip>(io.serial, layout_, epoch_ns_);
  } else if (io.mode == "ros2") {
    ros2_own_ship_ =
        std::make_unique<Ros2OwnShip>(io.ros2, layout_, epoch_ns_, ctx.bus, ctx.diagnostics);
  } else {
    state_writer_.emplace(ctx.bus.writer<msg::VesselState>("helmsman/vessel_state"));
  }
  truth_vessels_writer_.emplace(ctx.bus.writer<msg::VesselState>("helmsman/truth/vessels"));
  truth_obstacles_writer_.emplace(ctx.bus.writer<msg::ObstacleList>("helmsman/truth/obstacles"));
  // Reliable + transient local: a guidance started later still gets it; written once.
  mission_writer_.emplace(ctx.bus.writer<msg::Mission>("helmsman/mission"));
  mission_writer_->write(mission(scenario_, settings_.goal_tolerance_m, epoch_ns_));
  for (std::size_t i = 0; settings_.camera.enabled && i < camera_setups_.size(); ++i) {
    // Each camera its own noise (seed), writer and render thread.
    cameras_.push_back(std::make_unique<CameraWorker>(
        camera_setups_[i].params, scenario_.seed + i, camera_setups_[i].id,
        ctx.bus.writer<msg::CameraFrame>("helmsman/camera_frame"), ctx.diagnostics));
  }
  if (dds) {
    command_reader_.emplace(ctx.bus.reader<msg::ThrusterCommand>(
        kCommandTopic,
        [this](const msg::ThrusterCommand& c, const bus::SampleMeta&) { on_command(c); }));
  }
  spdlog::info("scenario '{}' ({}), vessel {}, {} obstacles, {} traffic; camera {}", scenario_.name,
               settings_.scenario_path, vessel_params_.name, scenario_.obstacles.size(),
               scenario_.traffic.size(),
               settings_.camera.enabled
                   ? fmt::format("{} Hz, {} camera(s)", settings_.camera.rate_hz, cameras_.size())
                   : "off");
}

// DDS thread: validate and hand over; the simulator itself is only touched by step().
void SimulatorService::on_command(const msg::ThrusterCommand& c) {
  if (c.vessel_id() != kOwnShipId) {
    diagnostics_->report("thruster_command_other_vessel", node::Level::kWarn,
                         "ignored a command for vessel '" + c.vessel_id() + "'");
    return;
  }
  if (!is_finite(c)) {
    // A corrupt command is dropped whole (no field of it is trusted) and does not count as
    // a live command for the watchdog.
    diagnostics_->report("thruster_command_non_finite", node::Level::kWarn,
                         "rejected a command with NaN/inf fields");
    return;
  }
  std::lock_guard lock(command_mutex_);
  pending_command_ = c;
}

// Simulation time and the command watchdog run on the steady clock (a wall-clock step
// neither jumps the vessel nor fires or masks the watchdog); stamps are epoch_ns_ + sim time.
void SimulatorService::step(std::int64_t /*now_ns*/) {
  const std::int64_t steady_ns = clock_->steady_ns();
  if (serial_own_ship_) {
    vessel_->command(serial_own_ship_->exchange(sim_time_ns(), *vessel_));
  } else if (ros2_own_ship_) {
    vessel_->command(ros2_own_ship_->exchange(sim_time_ns(), *vessel_));
    report_bridge_diagnostics();
  } else {
    apply_commands(steady_ns);
  }
  vessel_->advance_to(steady_ns - steady_epoch_ns_);
  report_command_diagnostics();
  if (state_writer_) publish_measurement();
  const std::int64_t t = sim_time_ns();
  if (t >= next_truth_ns_) {
    publish_truth(epoch_ns_ + t);
    next_truth_ns_ = t + period_ns(settings_.truth_rate_hz);
  }
  if (!cameras_.empty() && t >= next_camera_ns_) {
    post_camera_frame(epoch_ns_ + t);
    next_camera_ns_ = t + period_ns(settings_.camera.rate_hz);
  }
}

void SimulatorService::apply_commands(std::int64_t now_ns) {
  std::optional<msg::ThrusterCommand> received;
  {
    std::lock_guard lock(command_mutex_);
    received.swap(pending_command_);
  }
  if (received) {
    watchdog_->on_command(now_ns);
    last_command_ = to_vessel_command(*received, layout_);
  }
  apply_watchdog(now_ns, received.has_value());
}

void SimulatorService::apply_watchdog(std::int64_t now_ns, bool received) {
  switch (watchdog_->update(now_ns)) {
    case CommandWatchdog::Transition::kTimedOut:
      spdlog::warn("no thruster command for {} s: propellers stopped", settings_.command_timeout_s);
      diagnostics_->report("thruster_command_timeout", node::Level::kWarn,
                           "no command within the deadline: zero thrust");
      vessel_->command(zero_thrust(vessel_->thrusters().setpoint()));
      return;
    case CommandWatchdog::Transition::kResumed:
      spdlog::info("thruster commands resumed");
      diagnostics_->report("thruster_command_resumed", node::Level::kOk, "commands back");
      break;
    case CommandWatchdog::Transition::kNone:
      break;
  }
  if (received && watchdog_->state() == CommandWatchdog::State::kFresh) {
    vessel_->command(last_command_);
  }
}

void SimulatorService::report_command_diagnostics() {
  const auto& d = vessel_->command_diagnostics();
  mirror(*diagnostics_, "thruster_command_clamped", d.out_of_range_clamped,
         reported_.out_of_range_clamped, node::Level::kWarn,
         "command field out of range: clamped to the actuator limit");
  mirror(*diagnostics_, "thruster_command_wrong_size", d.wrong_size_rejected,
         reported_.wrong_size_rejected, node::Level::kWarn, "azimuth count mismatch: ignored");
  mirror(*diagnostics_, "thruster_command_non_finite", d.non_finite_rejected,
         reported_.non_finite_rejected, node::Level::kWarn, "NaN/inf field: set-point kept");
  mirror(*diagnostics_, "integration_fault", vessel_->integration_faults(),
         reported_integration_faults_, node::Level::kError,
         "non-finite model step discarded (last good state kept)");
}

// The bridge's refusals (own_ship_io ros2): what a ROS 2 node sending bad references sees.
void SimulatorService::report_bridge_diagnostics() {
  const auto& b = ros2_own_ship_->bridge();
  mirror(*diagnostics_, "actuation_rejected", b.rejected(), reported_rejected_, node::Level::kWarn,
         "JointState with position/velocity not as long as name: ignored");
  mirror(*diagnostics_, "actuation_overridden", b.overridden(), reported_overridden_,
         node::Level::kOk, "normal reference ignored while the priority channel holds");
  mirror(*diagnostics_, "actuation_unknown_joint", b.unknown_joints(), reported_unknown_,
         node::Level::kWarn, "JointState names a joint the boat does not have: entry ignored");
  mirror(*diagnostics_, "actuation_non_finite", b.non_finite_values(), reported_nan_,
         node::Level::kWarn, "NaN/inf joint value: that actuator's last reference kept");
}

// One sample per released sensor measurement: the topic runs at the sensors' rates.
void SimulatorService::publish_measurement() {
  const auto& m = vessel_->measured();
  if (m.position_seq == last_position_seq_ && m.heading_seq == last_heading_seq_) return;
  last_position_seq_ = m.position_seq;
  last_heading_seq_ = m.heading_seq;
  state_writer_->write(measured_state(m, vessel_params_.sensors, epoch_ns_, state_seq_++));
}

void SimulatorService::publish_truth(std::int64_t stamp_ns) {
  const double t_s = static_cast<double>(sim_time_ns()) * 1e-9;
  const std::uint64_t seq = truth_seq_++;
  truth_vessels_writer_->write(own_truth(vessel_->truth(), stamp_ns, seq));
  for (const auto& v : scenario_.traffic) {
    truth_vessels_writer_->write(
        traffic_truth(v, scenario::traffic_state_at(v, t_s), stamp_ns, seq));
  }
  truth_obstacles_writer_->write(truth_obstacles(scenario_, t_s, stamp_ns, seq));
}

void SimulatorService::post_camera_frame(std::int64_t stamp_ns) {
  const auto& s = vessel_->truth();
  const double t_s = static_cast<double>(sim_time_ns()) * 1e-9;
  const camera::Scene scene = build_scene(scenario_, {s.x_m, s.y_m, s.psi_rad}, t_s);
  for (auto& c : cameras_) c->post(scene, stamp_ns);
}

void SimulatorService::deactivate() {
  command_reader_.reset();  // no more callbacks into this object
  cameras_.clear();         // joins the render threads
  serial_own_ship_.reset();
  ros2_own_ship_.reset();
  mission_writer_.reset();
  truth_obstacles_writer_.reset();
  truth_vessels_writer_.reset();
  state_writer_.reset();
}

}  // namespace helmsman::simulator_service
