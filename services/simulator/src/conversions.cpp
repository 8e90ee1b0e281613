#include "conversions.hpp"

#include <algorithm>
#include <cmath>

#include "helmsman/bus/header.hpp"
#include "helmsman/bus/mission.hpp"
#include "helmsman/bus/vessel_state.hpp"

namespace helmsman::simulator_service {
namespace {

msg::ObstacleClass obstacle_class(scenario::VesselClass c) {
  return c == scenario::VesselClass::kTugboat ? msg::OBSTACLE_TUGBOAT
                                              : msg::OBSTACLE_OFFSHORE_VESSEL;
}

msg::Obstacle truth_obstacle(const std::string& id, msg::ObstacleClass c,
                             const geometry::Pose2& pose, double length_m, double width_m) {
  msg::Obstacle o;
  o.id(id);
  o.obstacle_class(c);
  o.pose().x(pose.x);
  o.pose().y(pose.y);
  o.pose().psi(pose.psi);
  o.length(length_m);
  o.width(width_m);
  o.covariance().fill(0.0);  // exact
  o.confidence(1.0);
  o.source(msg::SOURCE_GROUND_TRUTH);
  return o;
}

msg::Obstacle static_obstacle(const scenario::StaticObstacle& s) {
  const bool box = s.shape == scenario::StaticObstacle::Shape::kBox;
  const auto c = s.vessel_class ? obstacle_class(*s.vessel_class) : msg::OBSTACLE_STATIC;
  geometry::Pose2 pose{s.box.centre.x, s.box.centre.y, s.box.psi_rad};
  if (!box) {  // polygon: centre at the vertex mean, size left 0, the outline is what counts
    pose = {};
    for (const auto& v : s.vertices) {
      pose.x += v.x / static_cast<double>(s.vertices.size());
      pose.y += v.y / static_cast<double>(s.vertices.size());
    }
  }
  msg::Obstacle o =
      truth_obstacle(s.id, c, pose, box ? s.box.length_m : 0.0, box ? s.box.width_m : 0.0);
  for (const auto& v : s.vertices) {
    msg::Point2D p;
    p.x(v.x);
    p.y(v.y);
    o.polygon().push_back(p);
  }
  return o;
}

}  // namespace

std::optional<AzimuthLayout> azimuth_layout(const vessel::VesselParams& p) {
  if (p.azimuths.size() != 2) return std::nullopt;
  AzimuthLayout l;
  if (p.azimuths[0].id == "starboard" && p.azimuths[1].id == "port") return l;
  if (p.azimuths[0].id == "port" && p.azimuths[1].id == "starboard") {
    l.starboard = 1;
    l.port = 0;
    return l;
  }
  return std::nullopt;
}

bool is_finite(const msg::ThrusterCommand& c) {
  return std::isfinite(c.starboard().propeller_speed()) && std::isfinite(c.starboard().angle()) &&
         std::isfinite(c.port().propeller_speed()) && std::isfinite(c.port().angle()) &&
         std::isfinite(c.bow_pwm());
}

vessel::ThrusterCommand to_vessel_command(const msg::ThrusterCommand& c, const AzimuthLayout& l) {
  vessel::ThrusterCommand v;
  v.azimuths.resize(l.count);
  v.azimuths[l.starboard] = {c.starboard().propeller_speed(), c.starboard().angle()};
  v.azimuths[l.port] = {c.port().propeller_speed(), c.port().angle()};
  v.bow_pwm = c.bow_pwm();
  return v;
}

vessel::ThrusterCommand zero_thrust(const vessel::ThrusterCommand& current) {
  vessel::ThrusterCommand z = current;
  for (auto& a : z.azimuths) a.speed_rps = 0.0;
  z.bow_pwm = 0.0;
  return z;
}

msg::VesselState measured_state(const vessel::MeasuredState& m, const vessel::SensorParams& p,
                                std::int64_t epoch_ns, std::uint64_t seq) {
  const std::int64_t stamp = std::max(m.position_stamp_ns, m.heading_stamp_ns);
  // GNSS gives velocity over ground in NED; the body components need the heading.
  const double c = std::cos(m.psi_rad), sn = std::sin(m.psi_rad);
  msg::VesselState s =
      bus::vessel_state(kOwnShipId, bus::header(epoch_ns + stamp, "ned", seq), m.x_m, m.y_m,
                        m.psi_rad, c * m.velocity_north_mps + sn * m.velocity_east_mps,
                        -sn * m.velocity_north_mps + c * m.velocity_east_mps, m.r_radps);
  s.valid_mask(bus::valid_mask(m.position_valid, m.heading_valid,
                               m.position_valid && m.heading_valid, m.heading_valid));
  s.position_std(p.gnss.position_noise_m);
  s.heading_std(p.heading.heading_noise_rad);
  s.quality(0.5 * (m.position_valid ? 1.0 : 0.0) + 0.5 * (m.heading_valid ? 1.0 : 0.0));
  return s;
}

msg::VesselState own_truth(const vessel::VesselState& t, std::int64_t stamp_ns, std::uint64_t seq) {
  msg::VesselState s = bus::vessel_state(kOwnShipId, bus::header(stamp_ns, "ned", seq), t.x_m,
                                         t.y_m, t.psi_rad, t.u_mps, t.v_mps, t.r_radps);
  s.valid_mask(bus::valid_mask(true, true, true, true));
  s.quality(1.0);
  return s;
}

msg::VesselState traffic_truth(const scenario::TrafficVessel& v, const scenario::TrafficState& t,
                               std::int64_t stamp_ns, std::uint64_t seq) {
  const double c = std::cos(t.pose.psi), sn = std::sin(t.pose.psi);
  // Playback turns instantly at way-points: no yaw rate between them.
  msg::VesselState s =
      bus::vessel_state(v.id, bus::header(stamp_ns, "ned", seq), t.pose.x, t.pose.y, t.pose.psi,
                        c * t.velocity_north_mps + sn * t.velocity_east_mps,
                        -sn * t.velocity_north_mps + c * t.velocity_east_mps, 0.0);
  s.valid_mask(bus::valid_mask(true, true, true, true));
  s.quality(1.0);
  return s;
}

msg::ObstacleList truth_obstacles(const scenario::Scenario& s, double scenario_time_s,
                                  std::int64_t stamp_ns, std::uint64_t seq) {
  msg::ObstacleList list;
  list.source_id("truth");
  list.header(bus::header(stamp_ns, "ned", seq));
  for (const auto& o : s.obstacles) list.obstacles().push_back(static_obstacle(o));
  for (const auto& v : s.traffic) {
    const auto t = scenario::traffic_state_at(v, scenario_time_s);
    const auto dims = s.classes.find(v.vessel_class);
    const double length = dims == s.classes.end() ? 0.0 : dims->second.length_m;
    const double beam = dims == s.classes.end() ? 0.0 : dims->second.beam_m;
    msg::Obstacle o = truth_obstacle(v.id, obstacle_class(v.vessel_class), t.pose, length, beam);
    o.velocity().vx(t.velocity_north_mps);
    o.velocity().vy(t.velocity_east_mps);
    list.obstacles().push_back(o);
  }
  return list;
}

msg::Mission mission(const scenario::Scenario& s, double goal_tolerance_m, std::int64_t stamp_ns) {
  msg::Mission m =
      bus::mission(kOwnShipId, bus::header(stamp_ns, "ned", 0), s.name, s.goal, s.waypoints,
                   s.nominal_speed_mps, s.safety_margin_m, goal_tolerance_m);
  m.start().x(s.start.x);
  m.start().y(s.start.y);
  m.start().psi(s.start.psi);
  return m;
}

void camera_frame(const camera::Frame& f, const std::string& camera_id, std::int64_t stamp_ns,
                  std::uint64_t seq, msg::CameraFrame& out) {
  out.camera_id(camera_id);
  out.header(bus::header(stamp_ns, "camera", seq));
  auto& k = out.intrinsics();
  k.width(static_cast<std::uint32_t>(f.intrinsics.width_px));
  k.height(static_cast<std::uint32_t>(f.intrinsics.height_px));
  k.fx(f.intrinsics.fx_px);
  k.fy(f.intrinsics.fy_px);
  k.cx(f.intrinsics.cx_px);
  k.cy(f.intrinsics.cy_px);
  const auto& p = f.camera_pose.position_ned_m;
  out.position({p.x(), p.y(), p.z()});
  out.orientation(f.camera_pose.orientation_wxyz());
  out.color_rgb8().assign(f.rgb.begin(), f.rgb.end());
  // The renderer's depth unit is depth_scale_m (1 mm by default), the message's is 1 mm.
  if (f.depth_scale_m == 0.001) {
    out.depth_mm().assign(f.depth_mm.begin(), f.depth_mm.end());
  } else {
    out.depth_mm().resize(f.depth_mm.size());
    for (std::size_t i = 0; i < f.depth_mm.size(); ++i) {
      const double mm = std::round(f.depth_mm[i] * f.depth_scale_m * 1000.0);
      out.depth_mm()[i] = static_cast<std::uint16_t>(std::min(mm, 65535.0));
    }
  }
}

}  // namespace helmsman::simulator_service
