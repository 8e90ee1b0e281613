#include "helmsman/planner/random_layouts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "helmsman/support/seeded_draw.hpp"

namespace helmsman::planner {

using geometry::ConvexPolygon;
using geometry::Vec2;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kAttemptsPerObstacle = 200;
constexpr double kEndClearance = 0.5;  // start and goal this far beyond every margin [m]
constexpr int kFirstVesselId = 100;    // vessels' ids, so reports tell them apart

using Draw = support::SeededDraw;

struct Route {
  Vec2 start, goal, along, left;
  double length = 0.0;
  Vec2 at(double s, double lateral) const { return start + (s * length) * along + lateral * left; }
};

Route draw_route(Draw& d, const LayoutParams& lp) {
  Route r;
  r.length = d.uniform(lp.min_route_m, lp.max_route_m);
  const double bearing = d.uniform(-kPi, kPi);
  r.along = {std::cos(bearing), std::sin(bearing)};
  r.left = {-r.along.y, r.along.x};
  r.goal = r.start + r.length * r.along;
  return r;
}

// 3-6 corners on a circle at sorted random angles: convex by construction, with a
// minimum spread so that no corner is a sliver.
ConvexPolygon draw_polygon(Draw& d, Vec2 centre) {
  const int corners = d.integer(3, 6);
  const double radius = d.uniform(0.4, 1.0);
  std::vector<double> angles;
  const double start = d.uniform(0.0, 2.0 * kPi);
  for (int i = 0; i < corners; ++i) {
    const double slot = 2.0 * kPi / corners;
    angles.push_back(start + slot * (i + d.uniform(0.15, 0.85)));
  }
  ConvexPolygon p;
  for (const double a : angles) {
    p.vertices.push_back(centre + radius * Vec2{std::cos(a), std::sin(a)});
  }
  return p;
}

Obstacle draw_static(Draw& d, const Route& r, const LayoutParams& lp, int id) {
  const Vec2 centre = r.at(d.uniform(0.1, 0.9), d.uniform(-lp.max_lateral_m, lp.max_lateral_m));
  if (d.chance(lp.polygon_share)) {
    Obstacle o;
    o.id = id;
    o.shape = draw_polygon(d, centre);
    return o;
  }
  // Paper: 1.6 x 0.3 m boards; here boards to small pontoons at any heading.
  const double length = d.uniform(1.0, 2.4);
  const double width = d.uniform(0.3, std::min(0.8, 0.6 * length));
  return Obstacle::rectangle(id, centre, d.uniform(0.0, kPi), length, width);
}

// A 1 x 0.3 m vessel (the receding benchmark's traffic) crossing the route at 30-150 deg
// near the time the reference passes there.
Obstacle draw_vessel(Draw& d, const Route& r, const PlanningProblem& p, int id) {
  const double s = d.uniform(0.3, 0.7);
  const double t_cross = s * r.length / p.nominal_speed_mps + d.uniform(-15.0, 15.0);
  const double side = d.chance(0.5) ? 1.0 : -1.0;
  const double angle = d.uniform(kPi / 6.0, 5.0 * kPi / 6.0);
  const Vec2 course = std::cos(angle) * r.along + (side * std::sin(angle)) * r.left;
  const double speed = d.uniform(0.1, 0.25);
  const Vec2 velocity = speed * course;
  const Vec2 crossing = r.at(s, 0.0);
  const Vec2 start = crossing - t_cross * velocity;
  return Obstacle::rectangle(id, start, std::atan2(course.y, course.x), 1.0, 0.3, velocity);
}

// Least distance of the obstacle to the point over the horizon, sampled each second.
double least_distance(const Obstacle& o, Vec2 point, double horizon_s) {
  if (!o.is_moving()) return distance(point, o.shape);
  double least = distance(point, o.shape);
  for (double t = 1.0; t <= horizon_s; t += 1.0) {
    least = std::min(least, distance(point, o.shape_at(t)));
  }
  return least;
}

bool fits(const PlanningProblem& p, const Obstacle& o, const LayoutParams& lp) {
  const double clear = p.safety_margin_m + kEndClearance;
  if (least_distance(o, p.start_m, lp.horizon_s) < clear) return false;
  if (least_distance(o, p.goal_m, lp.horizon_s) < clear) return false;
  if (o.is_moving()) return true;
  for (const Obstacle& other : p.obstacles) {
    if (!other.is_moving() && polygon_gap(o.shape, other.shape) < lp.min_footprint_gap_m) {
      return false;
    }
  }
  return true;
}

}  // namespace

double polygon_gap(const ConvexPolygon& a, const ConvexPolygon& b) {
  const auto edges_apart = [](const ConvexPolygon& from, const ConvexPolygon& to) {
    double least = INFINITY;
    const std::size_t n = to.vertices.size();
    for (const Vec2& v : from.vertices) {
      if (contains(to, v)) return 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        if (segment_crosses(from, to.vertices[i], to.vertices[(i + 1) % n])) return 0.0;
        least = std::min(least, distance_to_segment(v, to.vertices[i], to.vertices[(i + 1) % n]));
      }
    }
    return least;
  };
  return std::min(edges_apart(a, b), edges_apart(b, a));
}

PlanningProblem random_layout(std::uint64_t seed, const LayoutParams& lp) {
  Draw d(seed);
  const Route r = draw_route(d, lp);
  PlanningProblem p;
  p.start_m = r.start;
  p.goal_m = r.goal;
  p.start_velocity_mps = Vec2{0.0, 0.0};
  p.nominal_speed_mps = 0.3;
  p.max_speed_mps = 0.5;
  p.max_accel_mps2 = 0.1;
  p.steps = lp.steps;
  p.dt_s = lp.horizon_s / lp.steps;
  p.safety_margin_m = d.uniform(lp.min_margin_m, lp.max_margin_m);
  const int count = d.integer(lp.min_obstacles, lp.max_obstacles);
  const int vessels = d.chance(lp.traffic_share) ? std::min(count, d.integer(1, 2)) : 0;
  for (int i = 0; i < count; ++i) {
    const bool vessel = i >= count - vessels;
    for (int attempt = 0; attempt < kAttemptsPerObstacle; ++attempt) {
      Obstacle o = vessel ? draw_vessel(d, r, p, kFirstVesselId + i) : draw_static(d, r, lp, i + 1);
      if (fits(p, o, lp)) {
        p.obstacles.push_back(std::move(o));
        break;
      }
    }
  }
  return p;
}

LayoutSummary summarize_layout(const PlanningProblem& p) {
  LayoutSummary s;
  s.route_m = norm(p.goal_m - p.start_m);
  s.margin_m = p.safety_margin_m;
  for (const Obstacle& o : p.obstacles) {
    if (o.is_moving()) {
      ++s.vessels;
    } else if (o.shape.vertices.size() == 4 && o.id < kFirstVesselId &&
               std::abs(dot(o.shape.vertices[1] - o.shape.vertices[0],
                            o.shape.vertices[2] - o.shape.vertices[1])) < 1e-9) {
      ++s.boxes;
    } else {
      ++s.polygons;
    }
  }
  return s;
}

std::string describe(const LayoutSummary& s) {
  char text[160];
  std::snprintf(text, sizeof text, "%d boxes, %d polygons, %d vessels, route %.1f m, margin %.2f m",
                s.boxes, s.polygons, s.vessels, s.route_m, s.margin_m);
  return text;
}

std::string layout_defect(const PlanningProblem& p, const LayoutParams& lp) {
  const int n = static_cast<int>(p.obstacles.size());
  if (n < lp.min_obstacles || n > lp.max_obstacles) return "obstacle count out of range";
  if (p.safety_margin_m < lp.min_margin_m || p.safety_margin_m > lp.max_margin_m) {
    return "margin out of range";
  }
  for (int i = 0; i < n; ++i) {
    const Obstacle& o = p.obstacles[i];
    if (!is_convex(o.shape)) return "obstacle " + std::to_string(o.id) + " is not convex";
    const double clear = p.safety_margin_m + kEndClearance;
    if (least_distance(o, p.start_m, lp.horizon_s) < clear ||
        least_distance(o, p.goal_m, lp.horizon_s) < clear) {
      return "obstacle " + std::to_string(o.id) + " comes within the margin of start or goal";
    }
    for (int j = i + 1; j < n; ++j) {
      const Obstacle& other = p.obstacles[j];
      if (!o.is_moving() && !other.is_moving() &&
          polygon_gap(o.shape, other.shape) < lp.min_footprint_gap_m) {
        return "obstacles " + std::to_string(o.id) + " and " + std::to_string(other.id) +
               " overlap";
      }
    }
  }
  return {};
}

}  // namespace helmsman::planner
