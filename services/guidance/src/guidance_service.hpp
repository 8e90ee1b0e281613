#pragma once
// The guidance node: vessel state + mission + obstacles in, trajectory + plan status out.
// All planning is libs/planner; this class owns the DDS endpoints, the clock and the
// conversion of bad or missing input into a status and a safe output.
#include <chrono>
#include <mutex>
#include <optional>

#include "convert.hpp"
#include "helmsman/node/service.hpp"
#include "helmsman/planner/params_yaml.hpp"
#include "helmsman/planner/receding_planner.hpp"

namespace helmsman::guidance {

struct GuidanceSettings {
  planner::PlannerConfig planner;
  bool receding = true;  // mode: receding (replan at replan_period_s) | global
  std::string vessel_id = "own";
  double state_timeout_s = 1.0;     // older vessel state is not planned from [s]
  double obstacle_timeout_s = 3.0;  // older obstacle lists are reported stale [s]
  double margin_growth_mps = 0.05;  // prediction uncertainty growth of moving obstacles [m/s]
  double static_speed_mps = 0.08;   // slower obstacles are planned as moored [m/s]
  int global_steps = 60;            // N of a global plan (over twice the route's duration) [-]
  // Global mode gives way to receding horizon once its plan comes nearer than the margin
  // less this to an obstacle known now (perception sees the far ones late) [m].
  double global_replan_tolerance_m = 0.2;
};

class GuidanceService final : public node::Service {
 public:
  std::string_view name() const override { return "guidance"; }
  void configure(config::Reader& config) override;
  void activate(node::Context& context) override;
  double step_period_s() const override { return settings_.planner.receding.replan_period_s; }
  void step(std::int64_t now_ns) override;
  void deactivate() override;

 private:
  using Clock = std::chrono::steady_clock;
  struct Inputs {
    std::optional<msg::VesselState> state;
    Clock::time_point state_received;
    std::optional<msg::Mission> mission;
    std::optional<msg::ObstacleList> obstacles;
    Clock::time_point obstacles_received;
  };
  Inputs snapshot();
  std::optional<planner::ReplanInput> replan_input(const Inputs& in, double now_s);
  void ensure_planner(const msg::Mission& mission);
  planner::PlanningProblem global_problem(const planner::ReplanInput& in,
                                          const msg::Mission& mission) const;
  void step_global(const Inputs& in, const planner::ReplanInput& input, std::int64_t now_ns);
  std::optional<std::string> global_plan_unsafe(const planner::ReplanInput& input) const;
  void publish(const planner::Plan& plan, std::int64_t now_ns);
  double seconds_now() const;

  GuidanceSettings settings_;
  node::Diagnostics* diagnostics_ = nullptr;
  std::mutex mutex_;
  Inputs inputs_;
  std::string mission_id_;
  std::optional<planner::RecedingHorizonPlanner> receding_;
  TrackIds track_ids_;  // stable obstacle ids across obstacle lists
  // Global mode: the usable plan being followed, its times from global_start_s_ (seconds_now).
  std::optional<planner::Plan> global_plan_;
  double global_start_s_ = 0.0;
  double global_margin_m_ = 0.0;   // the margin it was planned with [m]
  bool global_abandoned_ = false;  // an obstacle reported later blocked it: receding since
  bool receding_now() const { return settings_.receding || global_abandoned_; }
  std::uint64_t plan_id_ = 0;
  Clock::time_point epoch_ = Clock::now();
  std::optional<bus::Writer<msg::Trajectory>> trajectory_writer_;
  std::optional<bus::Writer<msg::PlanStatus>> status_writer_;
  std::optional<bus::Reader<msg::VesselState>> state_reader_;
  std::optional<bus::Reader<msg::Mission>> mission_reader_;
  std::optional<bus::Reader<msg::ObstacleList>> obstacle_reader_;
};

}  // namespace helmsman::guidance
