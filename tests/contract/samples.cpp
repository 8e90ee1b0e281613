#include "samples.hpp"

#include <array>
#include <cfloat>
#include <cstdint>
#include <limits>

namespace helmsman::test {
namespace {

constexpr std::int64_t kMaxI64 = std::numeric_limits<std::int64_t>::max();
constexpr std::uint64_t kMaxU64 = std::numeric_limits<std::uint64_t>::max();
// As long as the string bound allows (MAX_STRING_LENGTH bytes), ending in multi-byte UTF-8.
const std::string kTextTail = " \xc3\xa9\xc3\xa5 \xe2\x9a\x93 end";
const std::string kLongText =
    std::string(msg::MAX_STRING_LENGTH - kTextTail.size(), 'x') + kTextTail;

msg::MessageHeader header(const char* frame) {
  msg::MessageHeader h;
  h.stamp_ns(kMaxI64 - 7);
  h.frame_id(frame);
  h.seq(kMaxU64 - 3);
  return h;
}

msg::Pose2D pose(double x, double y, double psi) {
  msg::Pose2D p;
  p.x(x);
  p.y(y);
  p.psi(psi);
  return p;
}

msg::Point2D point(double x, double y) {
  msg::Point2D p;
  p.x(x);
  p.y(y);
  return p;
}

msg::Velocity2D velocity(double vx, double vy) {
  msg::Velocity2D v;
  v.vx(vx);
  v.vy(vy);
  return v;
}

}  // namespace

msg::VesselState full_vessel_state() {
  msg::VesselState s;
  s.vessel_id("own");
  s.header(header("ned"));
  s.pose(pose(DBL_MAX, -DBL_MAX, -3.141592653589793));
  s.u(DBL_MIN);
  s.v(-1e-300);
  s.r(0.123456789012345);
  s.valid_mask(msg::STATE_POSITION_VALID | msg::STATE_HEADING_VALID | 0x80000000u);
  s.position_std(0.02);
  s.heading_std(0.01);
  s.quality(1.0);
  return s;
}

msg::ThrusterCommand full_thruster_command() {
  msg::ThrusterCommand c;
  c.vessel_id("tito_neri");
  c.header(header("body"));
  c.starboard().propeller_speed(60.0);
  c.starboard().angle(-2.356194490192345);
  c.port().propeller_speed(-60.0);
  c.port().angle(2.356194490192345);
  c.bow_pwm(-1.0);
  c.hold(true);
  return c;
}

msg::GeneralizedForce full_generalized_force() {
  msg::GeneralizedForce f;
  f.vessel_id("tito_neri");
  f.header(header("body"));
  f.surge_force(5.0);
  f.sway_force(-5.0);
  f.yaw_moment(2.5);
  f.hold(true);
  return f;
}

msg::Mission full_mission() {
  msg::Mission m;
  m.vessel_id("own");
  m.header(header("ned"));
  m.mission_id(kLongText);
  m.start(pose(0.7, 0.4, 1.5));
  m.goal(point(2.2, 17.5));
  for (int i = 0; i < 5; ++i) {
    msg::Waypoint w;
    w.position(point(i * 1.5, -i * 2.25));
    w.speed(0.2 + 0.01 * i);
    m.waypoints().push_back(w);
  }
  m.nominal_speed(0.2);
  m.safety_margin(2.0);
  m.goal_tolerance(0.1);
  return m;
}

msg::Trajectory full_trajectory() {
  msg::Trajectory t;
  t.vessel_id("own");
  t.header(header("ned"));
  t.plan_id(kMaxU64);
  t.mode(msg::PLAN_RECEDING);
  for (int i = 0; i < 121; ++i) {
    msg::TrajectoryPoint p;
    p.time_ns(1'700'000'000'000'000'000LL + i * 500'000'000LL);
    p.position(point(0.7 + 0.01 * i, 0.4 + 0.14 * i));
    p.velocity(velocity(0.02, 0.28));
    p.heading(1.5 - 0.001 * i);
    t.points().push_back(p);
  }
  return t;
}

msg::PlanStatus full_plan_status() {
  msg::PlanStatus s;
  s.vessel_id("own");
  s.header(header("ned"));
  s.plan_id(42);
  s.status(msg::SOLVER_FALLBACK_HOLD);
  s.formulation("continuous");
  s.objective(12.625);
  s.gap(1e-9);
  s.solve_time(0.0375);
  s.variables(4294967295u);
  s.binaries(1234);
  s.constraints(56789);
  s.warm_start_used(true);
  s.fallback_used(true);
  s.verified(false);
  s.message(kLongText);
  return s;
}

msg::ObstacleList full_obstacle_list() {
  msg::ObstacleList l;
  l.source_id("perception");
  l.header(header("ned"));
  for (int i = 0; i < 7; ++i) {
    msg::Obstacle o;
    o.id("track-" + std::to_string(i));
    o.obstacle_class(i % 2 ? msg::OBSTACLE_OFFSHORE_VESSEL : msg::OBSTACLE_TUGBOAT);
    o.pose(pose(3.0 + i, -2.0 * i, 0.4 * i - 1.2));
    o.length(0.98 + 0.1 * i);
    o.width(0.32);
    for (int k = 0; k < i; ++k) o.polygon().push_back(point(k, -k));
    o.velocity(velocity(-0.1 * i, 0.05));
    for (std::size_t k = 0; k < 16; ++k) o.covariance()[k] = static_cast<double>(k) * 0.5 - i;
    o.confidence(0.875);
    o.source(msg::SOURCE_PERCEPTION);
    l.obstacles().push_back(o);
  }
  return l;
}

msg::CameraFrame full_camera_frame(std::uint32_t width, std::uint32_t height) {
  msg::CameraFrame f;
  f.camera_id("d435i");
  f.header(header("camera"));
  f.intrinsics().width(width);
  f.intrinsics().height(height);
  f.intrinsics().fx(612.0);
  f.intrinsics().fy(611.5);
  f.intrinsics().cx(424.0);
  f.intrinsics().cy(240.0);
  f.position({1.0, 2.0, -0.3});
  f.orientation({0.7071, 0.0, 0.0, 0.7071});
  const std::size_t n = static_cast<std::size_t>(width) * height;
  f.color_rgb8().resize(n * 3);
  f.depth_mm().resize(n);
  for (std::size_t i = 0; i < n * 3; ++i) f.color_rgb8()[i] = static_cast<std::uint8_t>(i * 31);
  for (std::size_t i = 0; i < n; ++i) f.depth_mm()[i] = static_cast<std::uint16_t>(i * 7);
  return f;
}

msg::ServiceStatus full_service_status() {
  msg::ServiceStatus s;
  s.service_name("guidance");
  s.header(header(""));
  s.host("vessel-computer-01");
  s.pid(2147483647);
  s.state(msg::LIFECYCLE_ERROR);
  s.uptime(86400.5);
  for (int i = 0; i < 3; ++i) {
    msg::Diagnostic d;
    d.level(i == 2 ? msg::DIAG_ERROR : msg::DIAG_WARN);
    d.name("deadline_missed:helmsman/vessel_state#" + std::to_string(i));
    d.message(kLongText);
    d.count(kMaxU64 - static_cast<std::uint64_t>(i));
    s.diagnostics().push_back(d);
  }
  return s;
}

msg::ControlStatus full_control_status() {
  msg::ControlStatus s;
  s.vessel_id("own");
  s.header(header("ned"));
  s.mode(msg::CONTROL_HOLD_STATION);
  s.controller("mpc");
  s.cross_track_error(-0.0175);
  s.heading_error(0.05);
  s.speed_error(-0.01);
  s.saturated(true);
  s.unallocated_force({0.5, -0.25, 0.125});
  s.solve_time(0.0021);
  s.plan_id(9);
  return s;
}

}  // namespace helmsman::test

namespace helmsman::test {
namespace {

std_msgs::msg::dds_::Header_ ros2_header(const char* frame) {
  std_msgs::msg::dds_::Header_ h;
  h.stamp_().sec_(std::numeric_limits<std::int32_t>::min() + 5);
  h.stamp_().nanosec_(999'999'999u);
  h.frame_id_(frame);
  return h;
}

std::array<double, 9> covariance(double first) {
  std::array<double, 9> c{};
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = first * static_cast<double>(i + 1);
  c[8] = -DBL_MAX;
  return c;
}

}  // namespace

sensor_msgs::msg::dds_::JointState_ full_joint_state() {
  sensor_msgs::msg::dds_::JointState_ j;
  j.header_(ros2_header(""));
  j.name_({"SB_aft_thruster_propeller", "PS_aft_thruster_propeller", "BOW_thruster_propeller",
           "SB_aft_thruster_joint", kLongText});
  j.position_({1.0, -DBL_MAX, DBL_MIN, 0.7854, -2.356194490192345});
  j.velocity_({3600.0, -3600.0, -1.0, 1e-300, 0.0});
  j.effort_({42.0});
  return j;
}

sensor_msgs::msg::dds_::NavSatFix_ full_navsatfix() {
  sensor_msgs::msg::dds_::NavSatFix_ f;
  f.header_(ros2_header("gnss"));
  f.status_().status_(static_cast<std::uint8_t>(-1));  // STATUS_NO_FIX, a negative int8
  f.status_().service_(0xffff);
  f.latitude_(52.00123456789);
  f.longitude_(-179.999999999);
  f.altitude_(-DBL_MAX);
  f.position_covariance_(covariance(0.0004));
  f.position_covariance_type_(3);
  return f;
}

sensor_msgs::msg::dds_::Imu_ full_imu() {
  sensor_msgs::msg::dds_::Imu_ m;
  m.header_(ros2_header("world"));
  m.orientation_().x_(0.1);
  m.orientation_().y_(-0.2);
  m.orientation_().z_(0.3);
  m.orientation_().w_(0.927);
  m.orientation_covariance_(covariance(-1.0));
  m.angular_velocity_().x_(DBL_MIN);
  m.angular_velocity_().y_(-1e-300);
  m.angular_velocity_().z_(0.5);
  m.angular_velocity_covariance_(covariance(2.0));
  m.linear_acceleration_().x_(0.01);
  m.linear_acceleration_().y_(-0.02);
  m.linear_acceleration_().z_(-9.81);
  m.linear_acceleration_covariance_(covariance(3.0));
  return m;
}

std_msgs::msg::dds_::Float32_ full_float32() {
  std_msgs::msg::dds_::Float32_ f;
  f.data_(-FLT_MAX);
  return f;
}

std_msgs::msg::dds_::Float32MultiArray_ full_float32_multiarray() {
  std_msgs::msg::dds_::Float32MultiArray_ a;
  std_msgs::msg::dds_::MultiArrayDimension_ d;
  d.label_(kLongText);
  d.size_(21);
  d.stride_(0xffffffffu);
  a.layout_().dim_({d, d});
  a.layout_().data_offset_(7);
  std::vector<float> data(21);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = 1.5f * static_cast<float>(i) - 9.81f;
  data[20] = FLT_MIN;
  a.data_(data);
  return a;
}

}  // namespace helmsman::test
