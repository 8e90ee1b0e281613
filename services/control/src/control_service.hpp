#pragma once
// The control node: trajectory + vessel state in, thruster commands, the force they
// produce + control status out
// at a steady rate. All control is libs/control via control::ControlLoop (the loop the
// lockstep runner flies too); this class owns the DDS endpoints, the clock, input
// validation, and turns any failure into a zero-thrust hold plus a diagnostic.
#include <memory>
#include <mutex>
#include <optional>

#include "convert.hpp"
#include "helmsman/control/control_config.hpp"
#include "helmsman/node/service.hpp"

namespace helmsman::control_service {

class ControlService final : public node::Service {
 public:
  std::string_view name() const override { return "control"; }
  void configure(config::Reader& config) override;
  void activate(node::Context& context) override;
  double step_period_s() const override { return 1.0 / config_.rate_hz; }
  void step(std::int64_t now_ns) override;
  void deactivate() override;

 private:
  struct Plan {
    std::shared_ptr<const control::Trajectory> trajectory;  // null: none or rejected
    msg::PlanMode mode = msg::PLAN_HOLD;
    std::uint64_t plan_id = 0;
    std::int64_t received_ns = 0;  // steady clock
  };
  struct Inputs {
    std::optional<vessel::VesselState> state;  // nullopt after an invalid sample
    std::int64_t state_received_ns = 0;        // steady clock
    std::optional<Plan> plan;
    // Last heartbeat of an active guidance (steady clock): what keeps a global plan fresh.
    std::optional<std::int64_t> guidance_alive_ns;
  };
  void on_state(const msg::VesselState& s);
  void on_trajectory(const msg::Trajectory& t);
  void on_service_status(const msg::ServiceStatus& s);
  Inputs snapshot();
  control::ControlInputs loop_inputs(const Inputs& in, std::int64_t now_ns) const;
  void publish(const control::ControlStep& step, const Inputs& in, std::int64_t now_ns,
               double solve_s);
  void publish_hold(std::int64_t now_ns, const std::string& why);

  control::ControlConfig config_;
  AzimuthLayout layout_;
  std::unique_ptr<control::ControlLoop> loop_;
  node::Diagnostics* diagnostics_ = nullptr;
  const support::Clock* clock_ = nullptr;
  std::mutex mutex_;
  Inputs inputs_;
  std::int64_t last_step_ns_ = 0;  // steady clock
  std::uint64_t seq_ = 0;
  control::ControlMode last_mode_ = control::ControlMode::kHoldZeroThrust;
  std::optional<bus::Writer<msg::ThrusterCommand>> command_writer_;
  std::optional<bus::Writer<msg::GeneralizedForce>> force_writer_;
  std::optional<bus::Writer<msg::ControlStatus>> status_writer_;
  std::optional<bus::Reader<msg::VesselState>> state_reader_;
  std::optional<bus::Reader<msg::Trajectory>> trajectory_reader_;
  std::optional<bus::Reader<msg::ServiceStatus>> status_reader_;
};

}  // namespace helmsman::control_service
