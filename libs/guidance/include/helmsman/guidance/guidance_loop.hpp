#pragma once
// Guidance's decisions as one pure loop, run by the guidance service and by the lockstep
// runner alike: mission, own-ship state, obstacle reports and time in; the plan to publish
// (if any), heartbeat diagnostics and log lines out. The policy it holds: which state and
// obstacles are fresh enough to plan from, obstacle prediction and the moored rule, a
// fresh planner per mission with its speed and margin, receding replans, and global mode
// (one plan per mission, given up for receding horizon once an obstacle reported later
// comes too near it). Reads no clock: times come in; the planner's solver time limit runs
// on the clock given at construction.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "helmsman/guidance/observations.hpp"
#include "helmsman/planner/params_yaml.hpp"
#include "helmsman/planner/receding_planner.hpp"

namespace helmsman::config {
class Reader;
}

namespace helmsman::guidance {

struct GuidanceParams {
  planner::PlannerConfig planner;
  bool receding = true;             // mode: receding (replan every step) | global
  double state_timeout_s = 1.0;     // older vessel state is not planned from [s]
  double obstacle_timeout_s = 3.0;  // older obstacle lists: hold (the source is gone) [s]
  double margin_growth_mps = 0.05;  // prediction uncertainty growth of moving obstacles [m/s]
  double static_speed_mps = 0.08;   // slower obstacles are planned as moored [m/s]
  int global_steps = 60;            // N of a global plan (over twice the route's duration) [-]
  // Global mode gives way to receding horizon once its plan comes nearer than the margin
  // less this to an obstacle known now (perception sees the far ones late) [m].
  double global_replan_tolerance_m = 0.2;
  // A mission waits for the first obstacle list (an obstacle source alive) unless this is
  // set: planning with no obstacle source would plan through whatever is there.
  bool plan_without_obstacle_source = false;
};

// The loop's keys of config/guidance.yaml (planner_file, mode, the timeouts, ...); the
// planner file is resolved as the config reader resolves files, with source_dir last.
GuidanceParams load_guidance_params(config::Reader& config, const std::string& source_dir);

// Everything the loop knows at one step; times in the caller's clock [ns].
struct GuidanceInputs {
  std::optional<MissionSpec> mission;
  std::optional<OwnShipReport> state;
  std::int64_t state_received_ns = 0;
  std::optional<std::vector<ObstacleReport>> obstacles;  // nullopt: none reported yet
  std::int64_t obstacles_received_ns = 0;
};

enum class Severity { kOk, kWarn };

// A heartbeat diagnostic: a name (counted by the node), its severity and the latest text.
struct Diagnostic {
  std::string name;
  Severity severity = Severity::kOk;
  std::string message;
};

struct LogLine {
  Severity severity = Severity::kOk;  // kOk: info
  std::string text;
};

// A plan to publish: its points' times are seconds after its schedule start, which is the
// step's time, or for a global plan the time the caller publishes it (it takes seconds to
// make while the vessel waits at rest; see GuidanceLoop::plan_started).
struct PlanToPublish {
  planner::Plan plan;
  std::uint64_t plan_id = 0;
  bool receding = true;                // PLAN_RECEDING, else PLAN_GLOBAL (unless a hold)
  bool starts_at_publication = false;  // global plans: stamp with the publication time
};

struct GuidanceOutput {
  std::optional<PlanToPublish> plan;
  std::vector<Diagnostic> diagnostics;
  std::vector<LogLine> log;
};

class GuidanceLoop {
 public:
  GuidanceLoop(GuidanceParams params, planner::SecondsClock solver_clock);
  GuidanceOutput step(std::int64_t now_ns, const GuidanceInputs& in);
  // The caller published plan_id with its schedule starting at start_ns (caller's clock);
  // a global plan's progress is measured from there.
  void plan_started(std::uint64_t plan_id, std::int64_t start_ns);
  bool receding_now() const { return params_.receding || global_abandoned_; }
  const GuidanceParams& params() const { return params_; }

 private:
  double seconds_at(std::int64_t t_ns) const;
  std::optional<planner::ReplanInput> replan_input(std::int64_t now_ns, const GuidanceInputs& in,
                                                   GuidanceOutput& out);
  void ensure_planner(const MissionSpec& mission, GuidanceOutput& out);
  void step_global(const GuidanceInputs& in, const planner::ReplanInput& input,
                   GuidanceOutput& out);
  void make_global_plan(const GuidanceInputs& in, const planner::ReplanInput& input,
                        GuidanceOutput& out);
  std::optional<std::string> global_plan_unsafe(const planner::ReplanInput& input) const;
  void emit(planner::Plan plan, bool starts_at_publication, GuidanceOutput& out);
  void hold(const planner::ReplanInput& at, const std::string& why, GuidanceOutput& out);

  GuidanceParams params_;
  planner::SecondsClock solver_clock_;
  std::optional<std::int64_t> epoch_ns_;  // the first step: planner times are seconds after
  std::string mission_id_;
  std::optional<planner::RecedingHorizonPlanner> receding_;
  TrackIds track_ids_;  // stable obstacle ids across obstacle lists
  // Global mode: the usable, verified plan made for this mission; followed once the
  // caller has published it (start_ns, caller's clock).
  struct GlobalRoute {
    planner::Plan plan;
    std::uint64_t plan_id = 0;
    double margin_m = 0.0;  // the margin it was planned with [m]
    std::optional<std::int64_t> start_ns;
  };
  std::optional<GlobalRoute> global_;
  bool global_abandoned_ = false;  // an obstacle reported later blocked it: receding since
  std::uint64_t plan_id_ = 0;
};

}  // namespace helmsman::guidance
