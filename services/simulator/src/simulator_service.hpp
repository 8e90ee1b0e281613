#pragma once
// helmsman-simulator: stands in for the boat. Executes thruster commands on the simulated
// Tito Neri (libs/vessel), lock-stepped to the wall clock, and publishes what the boat's
// sensors and camera would, plus ground truth for evaluation and the scenario's mission.

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "camera_worker.hpp"
#include "command_watchdog.hpp"
#include "conversions.hpp"
#include "helmsman/node/service.hpp"
#include "helmsman/scenario/scenario.hpp"
#include "helmsman/vessel/simulator.hpp"
#include "ros2_own_ship.hpp"
#include "serial_own_ship.hpp"
#include "settings.hpp"

namespace helmsman::simulator_service {

class SimulatorService final : public node::Service {
 public:
  std::string_view name() const override { return "simulator"; }
  void configure(config::Reader& config) override;
  void activate(node::Context& context) override;
  double step_period_s() const override { return 1.0 / settings_.step_rate_hz; }
  void step(std::int64_t now_ns) override;
  void deactivate() override;

 private:
  void on_command(const msg::ThrusterCommand& c);
  void apply_commands(std::int64_t now_ns);
  void apply_watchdog(std::int64_t now_ns, bool received);
  void report_command_diagnostics();
  void report_bridge_diagnostics();
  void publish_measurement();
  void publish_truth(std::int64_t stamp_ns);
  void post_camera_frame(std::int64_t stamp_ns);
  std::int64_t sim_time_ns() const { return vessel_->time_ns(); }

  SimulatorSettings settings_;
  scenario::Scenario scenario_;
  vessel::VesselParams vessel_params_;
  AzimuthLayout layout_;
  struct Camera {
    std::string id;
    camera::RgbdRendererParams params;
  };
  std::vector<Camera> camera_setups_;  // the bow camera, then the side cameras if any

  node::Diagnostics* diagnostics_ = nullptr;
  const support::Clock* clock_ = nullptr;
  std::int64_t epoch_ns_ = 0;         // system time at simulation time 0 [ns since epoch]
  std::int64_t steady_epoch_ns_ = 0;  // steady time at simulation time 0 [ns]
  std::optional<vessel::VesselSimulator> vessel_;
  std::optional<CommandWatchdog> watchdog_;
  vessel::ThrusterCommand last_command_;
  vessel::CommandDiagnostics reported_;  // lib counters already mirrored to diagnostics
  std::uint64_t reported_integration_faults_ = 0;
  std::uint64_t last_position_seq_ = 0, last_heading_seq_ = 0;
  std::uint64_t state_seq_ = 0, truth_seq_ = 0;
  std::int64_t next_truth_ns_ = 0, next_camera_ns_ = 0;  // simulation time

  std::optional<bus::Writer<msg::VesselState>> state_writer_;
  std::optional<bus::Writer<msg::VesselState>> truth_vessels_writer_;
  std::optional<bus::Writer<msg::ObstacleList>> truth_obstacles_writer_;
  std::optional<bus::Writer<msg::Mission>> mission_writer_;
  std::vector<std::unique_ptr<CameraWorker>> cameras_;
  std::unique_ptr<SerialOwnShip> serial_own_ship_;  // own_ship_io: serial
  std::unique_ptr<Ros2OwnShip> ros2_own_ship_;      // own_ship_io: ros2
  // The bridge's counters already mirrored to diagnostics.
  std::uint64_t reported_rejected_ = 0, reported_overridden_ = 0, reported_unknown_ = 0,
                reported_nan_ = 0;

  // Written by the DDS thread, taken by step(): the latest valid command.
  std::mutex command_mutex_;
  std::optional<msg::ThrusterCommand> pending_command_;
  std::optional<bus::Reader<msg::ThrusterCommand>> command_reader_;  // last: stops first
};

}  // namespace helmsman::simulator_service
