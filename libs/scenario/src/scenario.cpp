#include "helmsman/scenario/scenario.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "helmsman/scenario/pieces.hpp"

namespace helmsman::scenario {
namespace {

namespace fs = std::filesystem;
using config::kAny;
using config::kNonNegative;
using config::kPositive;
using config::Range;
using config::Reader;

constexpr double kPi = 3.14159265358979323846;
constexpr Range kAngle{-2.0 * kPi, 2.0 * kPi};
constexpr Range kSpeed{0.0, 20.0};

// First existing candidate: relative to the scenario file's directory, then each parent,
// then the shipped configuration (a scenario kept outside the checkout still finds the
// default vessel and class files).
std::string resolve(Reader& r, std::string_view key, const std::string& value) {
  fs::path p(value);
  if (p.is_absolute()) {
    if (!fs::exists(p)) r.fail(key, "file '" + value + "' does not exist");
    return p.string();
  }
  fs::path dir = fs::absolute(fs::path(r.file())).parent_path();
  for (fs::path d = dir;; d = d.parent_path()) {
    if (fs::exists(d / p)) return (d / p).lexically_normal().string();
    if (d == d.root_path() || d.parent_path() == d) break;
  }
  if (auto shipped = config::find_shipped(value)) return *shipped;
  r.fail(key, "file '" + value +
                  "' not found next to the scenario, in any parent directory or in the "
                  "shipped configuration " +
                  config::shipped_config_dir() + " (HELMSMAN_CONFIG_DIR)");
}

}  // namespace

geometry::Vec2 read_point(Reader r) {
  geometry::Vec2 p{r.number("x_m"), r.number("y_m")};
  r.finish();
  return p;
}

namespace {

geometry::Pose2 read_pose(Reader r) {
  geometry::Pose2 p{r.number("x_m"), r.number("y_m"), r.number("psi_rad", kAngle)};
  r.finish();
  return p;
}

std::vector<geometry::Vec2> read_points(Reader& r, std::string_view key) {
  std::vector<geometry::Vec2> out;
  for (auto& c : r.children(key)) out.push_back(read_point(c));
  return out;
}

VesselClass read_class(Reader& r, std::string_view key) {
  return r.choice(key, {"tugboat", "offshore"}) == "tugboat" ? VesselClass::kTugboat
                                                             : VesselClass::kOffshore;
}

// Stricter than geometry::is_convex: three collinear vertices are refused too.
bool is_convex(const std::vector<geometry::Vec2>& v) {
  int sign = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const geometry::Vec2 o = v[i];
    double c = geometry::cross(v[(i + 1) % v.size()] - o, v[(i + 2) % v.size()] - o);
    if (std::abs(c) < 1e-12) return false;
    int s = c > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  return true;
}

Box read_box(Reader r) {
  Box b;
  b.centre = {r.number("x_m"), r.number("y_m")};
  b.psi_rad = r.number_or("psi_rad", 0.0, kAngle);
  b.length_m = r.number("length_m", kPositive);
  b.width_m = r.number("width_m", kPositive);
  r.finish();
  return b;
}

}  // namespace

StaticObstacle read_obstacle(Reader r) {
  StaticObstacle o;
  o.id = r.text("id");
  const bool has_box = r.has("box");
  if (has_box == r.has("polygon")) r.fail("box", "give exactly one of 'box' or 'polygon'");
  if (has_box) {
    o.shape = StaticObstacle::Shape::kBox;
    o.box = read_box(r.child("box"));
    o.vertices = corners(o.box);
  } else {
    o.shape = StaticObstacle::Shape::kPolygon;
    o.vertices = read_points(r, "polygon");
    if (o.vertices.size() < 3) r.fail("polygon", "needs at least 3 vertices");
    if (!is_convex(o.vertices)) r.fail("polygon", "must be convex with distinct vertices");
  }
  o.height_m = r.number_or("height_m", 0.5, kPositive);
  if (r.has("class")) o.vessel_class = read_class(r, "class");
  r.finish();
  return o;
}

namespace {

void read_traffic_motion(Reader& r, TrafficVessel& v) {
  const bool has_wp = r.has("waypoints");
  if (has_wp == r.has("velocity")) {
    r.fail("waypoints", "give exactly one of 'waypoints' (with speed_mps) or 'velocity'");
  }
  if (has_wp) {
    v.motion = TrafficVessel::Motion::kWaypoints;
    v.waypoints = read_points(r, "waypoints");
    if (v.waypoints.empty()) r.fail("waypoints", "needs at least one way-point");
    v.speed_mps = r.number("speed_mps", kSpeed);
    v.loop = r.boolean_or("loop", false);
    return;
  }
  v.motion = TrafficVessel::Motion::kConstantVelocity;
  Reader vel = r.child("velocity");
  v.velocity_north_mps = vel.number("north_mps", {-20.0, 20.0});
  v.velocity_east_mps = vel.number("east_mps", {-20.0, 20.0});
  vel.finish();
}

TrafficVessel read_traffic(Reader r) {
  TrafficVessel v;
  v.id = r.text("id");
  v.vessel_class = read_class(r, "class");
  v.start = read_pose(r.child("start"));
  read_traffic_motion(r, v);
  r.finish();
  return v;
}

Environment read_environment(std::optional<Reader> r) {
  Environment e;
  if (!r) return e;
  if (auto c = r->child_if("current")) {
    e.current_north_mps = c->number_or("north_mps", 0.0, {-5.0, 5.0});
    e.current_east_mps = c->number_or("east_mps", 0.0, {-5.0, 5.0});
    e.current_variation_mps = c->number_or("variation_mps", 0.0, {0.0, 5.0});
    e.current_time_constant_s = c->number_or("time_constant_s", 120.0, kPositive);
    c->finish();
  }
  if (auto w = r->child_if("wind")) {
    e.wind_force_n = w->number_or("force_n", 0.0, kNonNegative);
    e.wind_direction_rad = w->number_or("direction_rad", 0.0, kAngle);
    e.wind_yaw_moment_nm = w->number_or("yaw_moment_nm", 0.0, kAny);
    w->finish();
  }
  if (auto w = r->child_if("waves")) {
    e.wave_force_amplitude_n = w->number_or("force_amplitude_n", 0.0, kNonNegative);
    e.wave_moment_amplitude_nm = w->number_or("moment_amplitude_nm", 0.0, kNonNegative);
    e.wave_time_constant_s = w->number_or("time_constant_s", 2.0, kPositive);
    w->finish();
  }
  r->finish();
  return e;
}

CameraMount read_camera(std::optional<Reader> r) {
  CameraMount c;
  if (!r) return c;
  c.x_m = r->number_or("x_m", c.x_m, {-10.0, 10.0});
  c.y_m = r->number_or("y_m", c.y_m, {-10.0, 10.0});
  c.z_m = r->number_or("z_m", c.z_m, {-10.0, 10.0});
  c.yaw_rad = r->number_or("yaw_rad", c.yaw_rad, {-kPi, kPi});
  c.pitch_rad = r->number_or("pitch_rad", c.pitch_rad, {-kPi / 2, kPi / 2});
  c.side_yaw_rad = r->number_or("side_yaw_rad", c.side_yaw_rad, {0.0, kPi});
  r->finish();
  return c;
}

std::array<std::uint8_t, 3> read_rgb(Reader& r, std::string_view key) {
  auto v = r.numbers(key, 3, {0.0, 255.0});
  return {static_cast<std::uint8_t>(v[0]), static_cast<std::uint8_t>(v[1]),
          static_cast<std::uint8_t>(v[2])};
}

ClassDimensions read_dimensions(Reader r) {
  ClassDimensions d;
  d.length_m = r.number("length_m", kPositive);
  d.beam_m = r.number("beam_m", kPositive);
  d.hull_height_m = r.number("hull_height_m", kPositive);
  d.superstructure_length_m = r.number("superstructure_length_m", kPositive);
  d.superstructure_beam_m = r.number("superstructure_beam_m", kPositive);
  d.superstructure_height_m = r.number("superstructure_height_m", kPositive);
  d.superstructure_offset_x_m = r.number("superstructure_offset_x_m");
  d.hull_rgb = read_rgb(r, "hull_rgb");
  d.superstructure_rgb = read_rgb(r, "superstructure_rgb");
  if (d.superstructure_length_m > d.length_m) r.fail("superstructure_length_m", "exceeds length");
  if (d.superstructure_beam_m > d.beam_m) r.fail("superstructure_beam_m", "exceeds beam");
  r.finish();
  return d;
}

void check_unique_ids(Reader& r, const Scenario& s) {
  std::map<std::string, int> seen;
  for (const auto& o : s.obstacles) ++seen[o.id];
  for (const auto& t : s.traffic) ++seen[t.id];
  for (const auto& [id, n] : seen) {
    if (n > 1) r.fail("obstacles", "id '" + id + "' is used more than once");
  }
}

void check_clear_of_obstacles(Reader& r, const Scenario& s) {
  const auto check = [&](const char* key, geometry::Vec2 p) {
    for (const auto& v : margin_violations(p, s.safety_margin_m, s.obstacles)) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "is %.2f m from obstacle '%s', inside the %.2f m safety margin", v.distance_m,
                    v.obstacle->id.c_str(), s.safety_margin_m);
      r.fail(key, buf);
    }
  };
  check("start", s.start.position());
  check("goal", s.goal);
}

}  // namespace

std::vector<MarginViolation> margin_violations(geometry::Vec2 p, double margin_m,
                                               const std::vector<StaticObstacle>& obstacles) {
  std::vector<MarginViolation> out;
  for (const auto& o : obstacles) {
    const double d = geometry::distance(p, geometry::ConvexPolygon{o.vertices});
    if (d < margin_m) out.push_back({&o, d});
  }
  return out;
}

const char* to_string(VesselClass c) { return c == VesselClass::kTugboat ? "tugboat" : "offshore"; }

std::vector<geometry::Vec2> corners(const Box& b) {
  return geometry::rotated_rectangle(b.centre, b.psi_rad, b.length_m, b.width_m).vertices;
}

ClassTable load_classes(const std::string& path) {
  Reader r = Reader::load_file(path);
  ClassTable t;
  t[VesselClass::kTugboat] = read_dimensions(r.child("tugboat"));
  t[VesselClass::kOffshore] = read_dimensions(r.child("offshore"));
  r.finish();
  return t;
}

Scenario load(const std::string& path) {
  Reader r = Reader::load_file(path);
  Scenario s;
  s.source_path = path;
  s.name = r.text("name");
  s.description = r.text_or("description", "");
  s.vessel_config_path = resolve(r, "vessel", r.text_or("vessel", "config/vessels/tito_neri.yaml"));
  s.classes_path = resolve(r, "classes", r.text_or("classes", "config/vessels/classes.yaml"));
  s.start = read_pose(r.child("start"));
  s.goal = read_point(r.child("goal"));
  if (r.has("waypoints")) s.waypoints = read_points(r, "waypoints");
  s.nominal_speed_mps = r.number("nominal_speed_mps", {1e-3, 20.0});
  s.safety_margin_m = r.number_or("safety_margin_m", 0.0, kNonNegative);
  s.duration_s = r.number("duration_s", {1e-3, 1e6});
  if (r.has("obstacles")) {
    for (auto& o : r.children("obstacles")) s.obstacles.push_back(read_obstacle(o));
  }
  if (r.has("traffic")) {
    for (auto& t : r.children("traffic")) s.traffic.push_back(read_traffic(t));
  }
  s.environment = read_environment(r.child_if("environment"));
  s.camera = read_camera(r.child_if("camera"));
  s.seed = static_cast<std::uint64_t>(r.integer_or("seed", 1, 0, INT64_MAX));
  check_unique_ids(r, s);
  check_clear_of_obstacles(r, s);
  r.finish();
  s.classes = load_classes(s.classes_path);
  return s;
}

}  // namespace helmsman::scenario
