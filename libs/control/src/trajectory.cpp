#include "helmsman/control/trajectory.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace helmsman::control {
namespace {

constexpr double kMinStep = 1e-9;  // m; shorter segments are stationary

}  // namespace

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

Trajectory::Trajectory(std::int64_t start_ns, std::vector<TrajectoryPoint> points)
    : start_ns_(start_ns), points_(std::move(points)) {
  along_.resize(points_.size(), 0.0);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const auto& p = points_[i];
    if (!std::isfinite(p.t_s) || !std::isfinite(p.x_m) || !std::isfinite(p.y_m)) {
      throw std::invalid_argument("trajectory point " + std::to_string(i) + " is not finite");
    }
    if (i == 0) continue;
    if (p.t_s <= points_[i - 1].t_s) {
      throw std::invalid_argument("trajectory times must increase (point " + std::to_string(i) +
                                  ")");
    }
    along_[i] = along_[i - 1] + std::hypot(p.x_m - points_[i - 1].x_m, p.y_m - points_[i - 1].y_m);
  }
  compute_tangents();
}

void Trajectory::compute_tangents() {
  tangents_.assign(segments(), 0.0);
  std::vector<bool> moving(segments(), false);
  for (std::size_t i = 0; i < segments(); ++i) {
    const double dx = points_[i + 1].x_m - points_[i].x_m, dy = points_[i + 1].y_m - points_[i].y_m;
    moving[i] = along_[i + 1] - along_[i] >= kMinStep;
    if (moving[i]) tangents_[i] = std::atan2(dy, dx);
  }
  const auto first = std::find(moving.begin(), moving.end(), true);
  if (first == moving.end()) return;
  double last = tangents_[static_cast<std::size_t>(first - moving.begin())];
  for (std::size_t i = 0; i < segments(); ++i) {
    if (moving[i]) last = tangents_[i];
    tangents_[i] = last;
  }
}

TrajectorySample Trajectory::at(std::int64_t t_ns) const {
  return at_s(static_cast<double>(t_ns - start_ns_) * 1e-9);
}

std::size_t Trajectory::segment_at(double t_s) const {
  auto it = std::upper_bound(points_.begin(), points_.end(), t_s,
                             [](double t, const TrajectoryPoint& p) { return t < p.t_s; });
  const auto i = static_cast<std::size_t>(it - points_.begin());
  return std::clamp<std::size_t>(i, 1, points_.size() - 1) - 1;
}

void Trajectory::position(double t_s, double& x, double& y, double& along) const {
  if (points_.size() == 1) {
    x = points_[0].x_m, y = points_[0].y_m, along = 0.0;
    return;
  }
  t_s = std::clamp(t_s, 0.0, duration_s());
  const std::size_t i = segment_at(t_s);
  const auto& a = points_[i];
  const auto& b = points_[i + 1];
  const double w = (t_s - a.t_s) / (b.t_s - a.t_s);
  x = a.x_m + w * (b.x_m - a.x_m);
  y = a.y_m + w * (b.y_m - a.y_m);
  along = along_[i] + w * (along_[i + 1] - along_[i]);
}

// Direction of travel near t: the chord over +-0.5 s rather than the segment, which
// smooths the corners of a coarse plan; stationary stretches keep the last direction.
double Trajectory::course_near(double t_s) const {
  double xa, ya, sa, xb, yb, sb;
  position(t_s - 0.5, xa, ya, sa);
  position(t_s + 0.5, xb, yb, sb);
  if (sb - sa > 1e-6) return std::atan2(yb - ya, xb - xa);
  return tangents_.empty() ? 0.0 : tangents_[segment_at(std::clamp(t_s, 0.0, duration_s()))];
}

TrajectorySample Trajectory::at_s(double t_s) const {
  TrajectorySample s;
  if (points_.empty()) return s;
  t_s = std::clamp(t_s, 0.0, duration_s());
  position(t_s, s.x_m, s.y_m, s.along_m);
  if (points_.size() > 1 && t_s < duration_s()) {
    const std::size_t i = segment_at(t_s);
    const double dt = points_[i + 1].t_s - points_[i].t_s;
    s.vx_mps = (points_[i + 1].x_m - points_[i].x_m) / dt;
    s.vy_mps = (points_[i + 1].y_m - points_[i].y_m) / dt;
  }
  s.course_rad = course_near(t_s);
  constexpr double h = 0.1;
  s.course_rate_radps = wrap_angle(course_near(t_s + h) - course_near(t_s - h)) / (2.0 * h);
  return s;
}

PathProjection Trajectory::project(double x, double y, std::size_t first, std::size_t last) const {
  PathProjection best;
  double best_d2 = std::numeric_limits<double>::infinity();
  if (points_.size() == 1) {
    best.cross_m = std::hypot(x - points_[0].x_m, y - points_[0].y_m);
    return best;
  }
  last = std::min(last, segments() == 0 ? 0 : segments() - 1);
  for (std::size_t i = first; i <= last && i + 1 < points_.size(); ++i) {
    const auto& a = points_[i];
    const auto& b = points_[i + 1];
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
    const double len = along_[i + 1] - along_[i];
    const double w =
        len < kMinStep ? 0.0
                       : std::clamp(((x - a.x_m) * dx + (y - a.y_m) * dy) / (len * len), 0.0, 1.0);
    const double px = a.x_m + w * dx, py = a.y_m + w * dy;
    const double d2 = (x - px) * (x - px) + (y - py) * (y - py);
    if (d2 >= best_d2) continue;
    best_d2 = d2;
    best.segment = i;
    best.along_m = along_[i] + w * len;
    best.tangent_rad = tangents_[i];
    // Starboard of a path heading gamma is (-sin gamma, cos gamma) in NED.
    const double side =
        -(x - px) * std::sin(best.tangent_rad) + (y - py) * std::cos(best.tangent_rad);
    best.cross_m = std::copysign(std::sqrt(d2), side);
  }
  return best;
}

double Trajectory::tangent_at(double along) const {
  if (tangents_.empty()) return 0.0;
  auto it = std::upper_bound(along_.begin(), along_.end(), along);
  const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - along_.begin(), 1)) - 1;
  return tangents_[std::min(i, tangents_.size() - 1)];
}

void Trajectory::point_at(double along, double& x, double& y) const {
  along = std::clamp(along, 0.0, length_m());
  auto it = std::upper_bound(along_.begin(), along_.end(), along);
  const auto i =
      std::min(static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - along_.begin(), 1)) - 1,
               points_.size() - 1);
  x = points_[i].x_m, y = points_[i].y_m;
  if (i + 1 >= points_.size() || along_[i + 1] - along_[i] < kMinStep) return;
  const double w = (along - along_[i]) / (along_[i + 1] - along_[i]);
  x += w * (points_[i + 1].x_m - x), y += w * (points_[i + 1].y_m - y);
}

double Trajectory::chord_direction(double from, double to) const {
  if (points_.empty()) return 0.0;
  double xa, ya, xb, yb;
  point_at(from, xa, ya);
  point_at(to, xb, yb);
  if (std::hypot(xb - xa, yb - ya) < 1e-6) return tangent_at(from);
  return std::atan2(yb - ya, xb - xa);
}

double Trajectory::first_along_within_m(double x, double y, double radius_m) const {
  const auto gap = [&](std::size_t i) {
    return std::hypot(points_[i].x_m - x, points_[i].y_m - y) - radius_m;
  };
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (gap(i) > 0.0) continue;
    if (i == 0) return 0.0;
    // Linear in the gap along the segment: close enough at the planner's point spacing.
    const double w = gap(i - 1) / (gap(i - 1) - gap(i));
    return along_[i - 1] + w * (along_[i] - along_[i - 1]);
  }
  return length_m();
}

double Trajectory::distance_to_path_m(double x, double y) const {
  return std::abs(project(x, y).cross_m);
}

namespace {

// The geometric path of the spec: positions every ~ds along straight legs and arcs.
std::vector<std::array<double, 2>> spec_path(const TrajectorySpec& spec, double ds) {
  std::vector<std::array<double, 2>> pts{{spec.start_x_m, spec.start_y_m}};
  double x = spec.start_x_m, y = spec.start_y_m, course = spec.start_course_rad;
  for (const auto& leg : spec.legs) {
    const auto n_straight = static_cast<int>(std::ceil(leg.straight_m / ds));
    for (int k = 0; k < n_straight; ++k) {
      x += leg.straight_m / n_straight * std::cos(course);
      y += leg.straight_m / n_straight * std::sin(course);
      pts.push_back({x, y});
    }
    const double arc = std::abs(leg.turn_rad) * spec.turn_radius_m;
    const auto n_arc = static_cast<int>(std::ceil(arc / ds));
    for (int k = 0; k < n_arc; ++k) {
      // Chords of the arc: exact points on the circle.
      const double dpsi = leg.turn_rad / n_arc;
      const double chord = 2.0 * spec.turn_radius_m * std::sin(std::abs(dpsi) / 2.0);
      course += dpsi / 2.0;
      x += chord * std::cos(course), y += chord * std::sin(course);
      course += dpsi / 2.0;
      pts.push_back({x, y});
    }
  }
  return pts;
}

}  // namespace

Trajectory make_trajectory(const TrajectorySpec& spec, std::int64_t start_ns) {
  const auto path = spec_path(spec, spec.speed_mps * spec.dt_s);
  std::vector<double> along(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) {
    along[i] = along[i - 1] + std::hypot(path[i][0] - path[i - 1][0], path[i][1] - path[i - 1][1]);
  }
  // Speed profile: cruise, then a constant deceleration to rest at the goal.
  auto speed = [&](double s) {
    const double left = std::max(0.0, along.back() - s);
    return spec.decel_mps2 > 0.0 ? std::min(spec.speed_mps, std::sqrt(2.0 * spec.decel_mps2 * left))
                                 : spec.speed_mps;
  };
  std::vector<TrajectoryPoint> pts{{0.0, path[0][0], path[0][1]}};
  double t = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double v = std::max(speed(0.5 * (along[i] + along[i - 1])), 0.05 * spec.speed_mps);
    t += (along[i] - along[i - 1]) / v;
    pts.push_back({t, path[i][0], path[i][1]});
  }
  const double t_end = t;
  for (t = t_end + spec.dt_s; t <= t_end + spec.hold_s + 1e-9; t += spec.dt_s) {
    pts.push_back({t, path.back()[0], path.back()[1]});
  }
  return Trajectory(start_ns, std::move(pts));
}

}  // namespace helmsman::control
