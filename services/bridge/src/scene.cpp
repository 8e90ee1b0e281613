#include "scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace helmsman::bridge_service {
namespace foxglove {

Vector3 to_enu(geometry::Vec2 ned, double up_m) { return {ned.y, ned.x, up_m}; }

Quaternion yaw_of_heading(double psi_rad) {
  const double yaw = std::numbers::pi / 2 - psi_rad;  // ENU yaw, counter-clockwise from east
  return {0.0, 0.0, std::sin(yaw / 2), std::cos(yaw / 2)};
}

}  // namespace foxglove
namespace {

using foxglove::Color;
using foxglove::Entity;
using foxglove::Line;
using foxglove::LineType;

constexpr Color kOwnShip{0.10, 0.45, 0.95, 1.0};
constexpr Color kTrack{0.10, 0.45, 0.95, 0.6};
constexpr Color kPlan{0.10, 0.75, 0.30, 1.0};
constexpr Color kReference{1.00, 0.85, 0.10, 1.0};
constexpr Color kGoal{0.10, 0.75, 0.30, 0.8};
constexpr Color kObstacle{0.90, 0.25, 0.20, 1.0};
constexpr Color kMargin{0.90, 0.55, 0.20, 0.7};

Line line(LineType type, double thickness_m, Color color) {
  Line l;
  l.type = type;
  l.thickness = thickness_m;
  l.color = color;
  return l;
}

Line polyline(const std::vector<geometry::Vec2>& ned, LineType type, double thickness_m,
              Color color) {
  Line l = line(type, thickness_m, color);
  for (const auto& p : ned) l.points.push_back(foxglove::to_enu(p, 0.01));
  return l;
}

Entity entity(std::string id, std::int64_t stamp_ns) {
  Entity e;
  e.id = std::move(id);
  e.stamp_ns = stamp_ns;
  return e;
}

// Hull as a cube at the ship's pose, plus its outline as a closed line (visible from far).
Entity own_ship_entity(const OwnShip& own, const HullSize& hull, std::int64_t stamp_ns) {
  Entity e = entity("own_ship", stamp_ns);
  foxglove::Cube cube;
  cube.pose.position = foxglove::to_enu(own.pose.position(), hull.height_m / 2);
  cube.pose.orientation = foxglove::yaw_of_heading(own.pose.psi);
  cube.size = {hull.length_m, hull.beam_m, hull.height_m};
  cube.color = kOwnShip;
  e.cubes.push_back(cube);
  const auto box =
      geometry::rotated_rectangle(own.pose.position(), own.pose.psi, hull.length_m, hull.beam_m);
  e.lines.push_back(polyline(box.vertices, LineType::kLineLoop, 0.03, kOwnShip));
  return e;
}

void add_obstacles(const LivePicture& picture, std::int64_t stamp_ns, std::vector<Entity>& out) {
  const double margin = picture.mission() ? picture.mission()->margin_m : 0.0;
  for (const auto& o : picture.obstacles()) {
    if (o.outline.size() < 2) continue;
    Entity e = entity("obstacle/" + o.id, stamp_ns);
    e.lines.push_back(polyline(o.outline, LineType::kLineLoop, 0.06, kObstacle));
    if (margin > 0) {
      e.lines.push_back(
          polyline(margin_ring(o.outline, margin), LineType::kLineLoop, 0.03, kMargin));
    }
    foxglove::Text label;
    geometry::Vec2 centre;
    for (const auto& p : o.outline)
      centre = centre + (1.0 / static_cast<double>(o.outline.size())) * p;
    label.pose.position = foxglove::to_enu(centre, 0.5);
    label.color = kObstacle;
    label.text = o.id + " (" + o.kind + ")";
    e.texts.push_back(label);
    out.push_back(std::move(e));
  }
}

void add_plan_and_goal(const LivePicture& picture, std::int64_t stamp_ns,
                       std::vector<Entity>& out) {
  if (!picture.plan().points.empty()) {
    std::vector<geometry::Vec2> ned;
    for (const auto& p : picture.plan().points) ned.push_back(p.position);
    Entity e = entity("plan", stamp_ns);
    e.lines.push_back(polyline(ned, LineType::kLineStrip, 0.04, kPlan));
    out.push_back(std::move(e));
  }
  if (const auto ref = picture.reference()) {
    Entity e = entity("reference", stamp_ns);
    foxglove::Cube marker;
    marker.pose.position = foxglove::to_enu(*ref, 0.1);
    marker.size = {0.2, 0.2, 0.2};
    marker.color = kReference;
    e.cubes.push_back(marker);
    out.push_back(std::move(e));
  }
  if (const auto& m = picture.mission()) {
    Entity e = entity("goal", stamp_ns);
    const double r = std::max(m->goal_tolerance_m, 0.1);
    e.lines.push_back(polyline(margin_ring({m->goal}, r, 8), LineType::kLineLoop, 0.03, kGoal));
    out.push_back(std::move(e));
  }
}

}  // namespace

foxglove::SceneUpdate build_scene(const LivePicture& picture, const HullSize& hull,
                                  std::int64_t stamp_ns) {
  foxglove::SceneUpdate update;
  update.stamp_ns = stamp_ns;
  if (const auto& own = picture.own_ship()) {
    update.entities.push_back(own_ship_entity(*own, hull, stamp_ns));
  }
  if (picture.track().size() >= 2) {
    Entity e = entity("track", stamp_ns);
    const std::vector<geometry::Vec2> track(picture.track().begin(), picture.track().end());
    e.lines.push_back(polyline(track, LineType::kLineStrip, 0.03, kTrack));
    update.entities.push_back(std::move(e));
  }
  add_plan_and_goal(picture, stamp_ns, update.entities);
  add_obstacles(picture, stamp_ns, update.entities);
  return update;
}

std::optional<foxglove::LocationFix> location_fix(const LivePicture& picture,
                                                  const vessel_io::LocalFrame& frame,
                                                  double position_std_m) {
  const auto& own = picture.own_ship();
  if (!own) return std::nullopt;
  const auto g = frame.to_geodetic({own->pose.x, own->pose.y, 0.0});
  foxglove::LocationFix fix;
  fix.stamp_ns = own->stamp_ns;
  fix.latitude_deg = g.latitude_deg;
  fix.longitude_deg = g.longitude_deg;
  fix.altitude_m = g.height_m;
  fix.position_variance_m2 = position_std_m * position_std_m;
  fix.heading_rad = own->pose.psi;
  const double c = std::cos(own->pose.psi);
  const double s = std::sin(own->pose.psi);
  const geometry::Vec2 ned_velocity{own->u * c - own->v * s, own->u * s + own->v * c};
  fix.velocity = foxglove::to_enu(ned_velocity);
  return fix;
}

geometry::Polygon margin_ring(const geometry::Polygon& outline, double margin_m,
                              int segments_per_quarter) {
  std::vector<geometry::Vec2> cloud;
  const int n = 4 * std::max(segments_per_quarter, 1);
  for (const auto& p : outline) {
    for (int k = 0; k < n; ++k) {
      const double a = 2 * std::numbers::pi * k / n;
      cloud.push_back({p.x + margin_m * std::cos(a), p.y + margin_m * std::sin(a)});
    }
  }
  // Andrew's monotone chain.
  std::sort(cloud.begin(), cloud.end(),
            [](auto a, auto b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (cloud.size() < 3) return cloud;
  std::vector<geometry::Vec2> hull(2 * cloud.size());
  std::size_t k = 0;
  auto turn = [](auto o, auto a, auto b) { return geometry::cross(a - o, b - o); };
  for (const auto& p : cloud) {
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = cloud.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && turn(hull[k - 2], hull[k - 1], cloud[i]) <= 0) --k;
    hull[k++] = cloud[i];
  }
  hull.resize(k - 1);
  return hull;
}

}  // namespace helmsman::bridge_service
