#pragma once
// What the live view shows, in core types: the latest own-ship state and its track, the
// obstacle list, the mission's goal and margin, the plan, control's errors, the service
// table and the mission verdict. Pure (no DDS, no clock): the bridge feeds it the samples
// it converted (convert.hpp) with the steady time of reception, and reads it at the scene
// rate (scene.hpp, dashboard.hpp).
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "helmsman/geometry/plane.hpp"

namespace helmsman::bridge_service {

struct OwnShip {
  std::int64_t stamp_ns = 0;  // the state's time of validity [ns]
  geometry::Pose2 pose;       // NED [m], heading [rad]
  double u = 0.0;             // surge [m/s]
  double v = 0.0;             // sway [m/s]
  double r = 0.0;             // yaw rate [rad/s]
  double speed() const;       // over ground [m/s]
};

struct ObstacleShape {
  std::string id;
  std::string kind;           // "tugboat", "offshore_vessel", "static", "unknown"
  geometry::Polygon outline;  // NED [m]: the polygon, or the rotated box's corners
};

struct PlanPoint {
  std::int64_t time_ns = 0;
  geometry::Vec2 position;  // NED [m]
};

struct Plan {
  std::uint64_t id = 0;
  std::string mode;  // "global", "receding", "hold"
  std::vector<PlanPoint> points;
};

struct ControlView {
  std::string mode;        // "tracking", "idle", "hold_zero_thrust", "hold_station"
  std::string controller;  // "pid", "mpc"
  double cross_track_m = 0.0;
  double heading_error_rad = 0.0;
  double speed_error_mps = 0.0;
};

struct ServiceRow {
  std::string name;
  std::string state;  // "active", "inactive", "finalized", ...
  std::string host;
  std::int64_t pid = 0;
  double uptime_s = 0.0;
  int warnings = 0;  // diagnostics at warn level
  int errors = 0;    // diagnostics at error level
  std::int64_t received_steady_ns = 0;
};

// One row of the dashboard's plots, taken at the scene rate.
struct PlotSample {
  std::int64_t stamp_ns = 0;
  double heading_rad = 0.0;
  double speed_mps = 0.0;
  std::optional<double> cross_track_m;  // without a control status: none
};

struct MissionView {
  geometry::Vec2 goal;    // NED [m]
  double margin_m = 0.0;  // the safety margin the planner keeps [m]
  double goal_tolerance_m = 0.0;
};

class LivePicture {
 public:
  // The track keeps a point every track_spacing_m of travel, at most track_capacity points;
  // the plots keep plot_window_s of samples.
  explicit LivePicture(std::size_t track_capacity = 2000, double track_spacing_m = 0.1,
                       double plot_window_s = 120.0);

  void set_own_ship(const OwnShip& own);
  void set_obstacles(std::vector<ObstacleShape> obstacles) { obstacles_ = std::move(obstacles); }
  void set_mission(const MissionView& mission) { mission_ = mission; }
  void set_plan(Plan plan) { plan_ = std::move(plan); }
  void set_control(const ControlView& control) { control_ = control; }
  void set_service(const ServiceRow& row) { services_[row.name] = row; }
  void set_verdict(std::string verdict) { verdict_ = std::move(verdict); }
  // Appends the latest own-ship heading and speed and control's cross-track error at
  // stamp_ns (nothing without an own-ship state) and forgets samples older than the window.
  void sample_plots(std::int64_t stamp_ns);

  const std::optional<OwnShip>& own_ship() const { return own_; }
  const std::deque<geometry::Vec2>& track() const { return track_; }
  const std::vector<ObstacleShape>& obstacles() const { return obstacles_; }
  const std::optional<MissionView>& mission() const { return mission_; }
  const Plan& plan() const { return plan_; }
  const std::optional<ControlView>& control() const { return control_; }
  const std::map<std::string, ServiceRow>& services() const { return services_; }
  const std::string& verdict() const { return verdict_; }  // evaluation's "mission" diagnostic
  const std::deque<PlotSample>& plots() const { return plots_; }

  // The plan's point at the own ship's stamp (linear between samples, clamped to the ends):
  // what control tracks now. Empty without a plan or an own-ship state.
  std::optional<geometry::Vec2> reference() const;

 private:
  std::size_t track_capacity_;
  double track_spacing_m_;
  std::int64_t plot_window_ns_;
  std::deque<PlotSample> plots_;
  std::optional<OwnShip> own_;
  std::deque<geometry::Vec2> track_;
  std::vector<ObstacleShape> obstacles_;
  std::optional<MissionView> mission_;
  Plan plan_;
  std::optional<ControlView> control_;
  std::map<std::string, ServiceRow> services_;
  std::string verdict_;
};

// The reference of a plan at time t_ns (see LivePicture::reference).
std::optional<geometry::Vec2> plan_position_at(const std::vector<PlanPoint>& plan,
                                               std::int64_t t_ns);

}  // namespace helmsman::bridge_service
