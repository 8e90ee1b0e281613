#pragma once
// A timed reference trajectory as the planner hands it over: positions in NED at times
// relative to a start stamp. Time samples give the timing (speed loop, MPC); the polyline
// through them gives the path (LOS guidance, path deviation KPI).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace helmsman::control {

struct TrajectoryPoint {
  double t_s = 0.0;  // since Trajectory::start_ns
  double x_m = 0.0;  // north
  double y_m = 0.0;  // east
};

// Reference at one instant.
struct TrajectorySample {
  double x_m = 0.0, y_m = 0.0;
  double vx_mps = 0.0, vy_mps = 0.0;  // NED velocity
  double course_rad = 0.0;            // direction of travel (last valid one when stopped)
  double course_rate_radps = 0.0;
  double along_m = 0.0;  // arc length of the reference position along the path
};

// Closest point of the path to a position.
struct PathProjection {
  double along_m = 0.0;  // arc length of the closest point
  double cross_m = 0.0;  // signed distance, > 0 when the position is to starboard of the path
  double tangent_rad = 0.0;
  std::size_t segment = 0;  // index into the path's segments
};

class Trajectory {
 public:
  Trajectory() = default;
  // Throws std::invalid_argument when times do not increase or a value is not finite.
  Trajectory(std::int64_t start_ns, std::vector<TrajectoryPoint> points);

  bool empty() const { return points_.empty(); }
  std::int64_t start_ns() const { return start_ns_; }
  double duration_s() const { return points_.empty() ? 0.0 : points_.back().t_s; }
  double length_m() const { return along_.empty() ? 0.0 : along_.back(); }
  const std::vector<TrajectoryPoint>& points() const { return points_; }

  TrajectorySample at(std::int64_t t_ns) const;
  TrajectorySample at_s(double t_s) const;  // clamped to [0, duration]
  // Closest point over segments [first, last] (clipped); the whole path by default.
  PathProjection project(double x_m, double y_m, std::size_t first = 0,
                         std::size_t last = static_cast<std::size_t>(-1)) const;
  double distance_to_path_m(double x_m, double y_m) const;
  double tangent_at(double along_m) const;  // path direction at an arc length (clamped)
  // Direction of the chord between the path's points at two arc lengths (clamped to the
  // path): the mean direction over that stretch; tangent_at(from) when they coincide.
  double chord_direction(double from_m, double to_m) const;
  // Arc length at which the path first comes within a radius of a point (its length when
  // it never does).
  double first_along_within_m(double x_m, double y_m, double radius_m) const;
  std::size_t segments() const { return points_.size() < 2 ? 0 : points_.size() - 1; }

 private:
  void compute_tangents();
  std::size_t segment_at(double t_s) const;
  void position(double t_s, double& x_m, double& y_m, double& along_m) const;
  double course_near(double t_s) const;
  void point_at(double along_m, double& x_m, double& y_m) const;

  std::int64_t start_ns_ = 0;
  std::vector<TrajectoryPoint> points_;
  std::vector<double> along_;     // cumulative arc length at each point
  std::vector<double> tangents_;  // per segment; stationary ones inherit a neighbour's
};

// A paper-like test trajectory at constant speed: straight legs joined by circular arcs
// (turn_rad > 0 to starboard), points about speed * dt_s apart, slowing down to rest at the
// goal, which is then held for hold_s.
struct Leg {
  double straight_m = 0.0;  // then
  double turn_rad = 0.0;    // arc of radius turn_radius_m
};
struct TrajectorySpec {
  double start_x_m = 0.0, start_y_m = 0.0, start_course_rad = 0.0;
  std::vector<Leg> legs;
  double speed_mps = 0.2;
  double decel_mps2 = 0.02;  // to rest at the goal (0 = stop at once)
  double turn_radius_m = 1.5;
  double dt_s = 0.1;
  double hold_s = 10.0;
};
Trajectory make_trajectory(const TrajectorySpec& spec, std::int64_t start_ns = 0);

double wrap_angle(double a_rad);

}  // namespace helmsman::control
