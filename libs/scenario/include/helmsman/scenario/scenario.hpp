#pragma once
// Scenario description for simulation runs: own ship, mission, static obstacles, traffic,
// environment and camera mount. Loaded from config/scenarios/*.yaml with the strict reader
// (unknown key, wrong type or out-of-range value -> helmsman::config::ConfigError).
//
// Frames: world NED (x north, y east, psi clockwise from north, radians); body x forward,
// y starboard, z down. All lengths in metres, speeds in m/s, time in seconds.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "helmsman/config/reader.hpp"
#include "helmsman/geometry/plane.hpp"

namespace helmsman::scenario {

enum class VesselClass { kTugboat, kOffshore };

const char* to_string(VesselClass c);

// Outline and paint of one vessel class: a hull box with a superstructure box on top.
struct ClassDimensions {
  double length_m = 1.0;
  double beam_m = 0.3;
  double hull_height_m = 0.1;  // waterline to deck
  double superstructure_length_m = 0.3;
  double superstructure_beam_m = 0.2;
  double superstructure_height_m = 0.15;   // above deck
  double superstructure_offset_x_m = 0.0;  // centre, forward of hull centre
  std::array<std::uint8_t, 3> hull_rgb{0, 0, 0};
  std::array<std::uint8_t, 3> superstructure_rgb{255, 255, 255};
  double total_height_m() const { return hull_height_m + superstructure_height_m; }
};

using ClassTable = std::map<VesselClass, ClassDimensions>;

// Rectangle in the horizontal plane, `length_m` along heading psi_rad, `width_m` across.
struct Box {
  geometry::Vec2 centre;
  double psi_rad = 0.0;
  double length_m = 0.0;
  double width_m = 0.0;
};

// Corners in order around the box.
std::vector<geometry::Vec2> corners(const Box& b);

struct StaticObstacle {
  enum class Shape { kBox, kPolygon };
  std::string id;
  Shape shape = Shape::kBox;
  Box box;                                  // valid when shape == kBox
  std::vector<geometry::Vec2> vertices;     // always filled: box corners or the polygon
                                            // (counter-clockwise in the x-north/y-east plane
                                            // is not required; the loader checks convexity)
  double height_m = 0.5;                    // above the water, for rendering
  std::optional<VesselClass> vessel_class;  // set when the obstacle is a moored vessel
};

// A static obstacle a point lies nearer to than a safety margin (the planner's rule: the
// point is blocked), with that distance.
struct MarginViolation {
  const StaticObstacle* obstacle = nullptr;
  double distance_m = 0.0;
};
std::vector<MarginViolation> margin_violations(geometry::Vec2 p, double margin_m,
                                               const std::vector<StaticObstacle>& obstacles);

struct TrafficVessel {
  enum class Motion { kWaypoints, kConstantVelocity };
  std::string id;
  VesselClass vessel_class = VesselClass::kTugboat;
  geometry::Pose2 start;
  Motion motion = Motion::kConstantVelocity;
  double speed_mps = 0.0;                 // along the way-points (kWaypoints)
  std::vector<geometry::Vec2> waypoints;  // visited in order after the start, then it stops
  bool loop = false;                      // restart from the first way-point after the last
  double velocity_north_mps = 0.0;        // kConstantVelocity
  double velocity_east_mps = 0.0;
};

// True state of a traffic vessel at a time, for ground truth and prediction.
struct TrafficState {
  geometry::Pose2 pose;
  double velocity_north_mps = 0.0;
  double velocity_east_mps = 0.0;
};

// Pure kinematic playback: straight segments at constant speed, heading along the motion
// (start heading while stopped). t_s is time since scenario start.
TrafficState traffic_state_at(const TrafficVessel& v, double t_s);

struct Environment {
  double current_north_mps = 0.0;  // water velocity in NED
  double current_east_mps = 0.0;
  // Slow random variation of the current per axis (Gauss-Markov), 0 = constant current.
  double current_variation_mps = 0.0;
  double current_time_constant_s = 120.0;
  double wind_force_n = 0.0;              // steady force magnitude on the hull
  double wind_direction_rad = 0.0;        // direction the force pushes towards, NED
  double wind_yaw_moment_nm = 0.0;        // steady yaw moment from wind (positive clockwise)
  double wave_force_amplitude_n = 0.0;    // std dev of the coloured-noise surge/sway force
  double wave_moment_amplitude_nm = 0.0;  // std dev of the coloured-noise yaw moment
  double wave_time_constant_s = 2.0;      // first-order (Gauss-Markov) correlation time
};

// Camera on own ship, body frame (x forward, y starboard, z down: a camera above the water
// has negative z_m). Yaw positive to starboard, pitch positive nose up.
struct CameraMount {
  double x_m = 0.3;
  double y_m = 0.0;
  double z_m = -0.25;
  double yaw_rad = 0.0;
  double pitch_rad = 0.0;
  // > 0: two more cameras like this one, yawed this far to starboard and to port (the
  // beam sectors a bow camera does not see); 0: the one camera [rad].
  double side_yaw_rad = 0.0;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source_path;         // the scenario file as given to load()
  std::string vessel_config_path;  // resolved, existing file
  std::string classes_path;        // resolved class table file
  geometry::Pose2 start;
  geometry::Vec2 goal;
  std::vector<geometry::Vec2> waypoints;  // optional intermediate way-points, before the goal
  double nominal_speed_mps = 0.3;
  double safety_margin_m = 0.0;
  double duration_s = 60.0;
  std::vector<StaticObstacle> obstacles;
  std::vector<TrafficVessel> traffic;
  Environment environment;
  CameraMount camera;
  std::uint64_t seed = 1;
  ClassTable classes;
};

// Loads and validates a scenario; a start or goal inside a static obstacle's safety margin
// is refused (config::ConfigError naming the obstacle: no plan could leave or reach it). Relative
// file references (vessel, classes) are resolved against the scenario file's directory, then
// against each of its parent directories (so a path relative to the repository root works from
// config/scenarios/), then in the shipped configuration (config::find_shipped:
// $HELMSMAN_CONFIG_DIR, else the source tree).
Scenario load(const std::string& path);

// Loads a class table (config/vessels/classes.yaml): both classes must be present.
ClassTable load_classes(const std::string& path);

}  // namespace helmsman::scenario
