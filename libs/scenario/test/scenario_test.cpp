#include "helmsman/scenario/scenario.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "../../config/test/scoped_env.hpp"

namespace fs = std::filesystem;
using helmsman::config::ConfigError;
using helmsman::config::test::ScopedEnv;
namespace sc = helmsman::scenario;

namespace {

const fs::path kRoot = HELMSMAN_SOURCE_DIR;

std::string scenario_path(const std::string& name) {
  return (kRoot / "config" / "scenarios" / (name + ".yaml")).string();
}

// Writes a scenario into config/scenarios-like temp dir whose parent has config/vessels.
std::string write_temp(const std::string& name, const std::string& yaml) {
  // One folder per process: parallel ctest runs (and other checkouts) write bad.yaml too.
  fs::path dir =
      fs::temp_directory_path() / ("helmsman_scenario_test_" + std::to_string(::getpid()));
  fs::path p = dir / name;
  fs::create_directories(p.parent_path());
  std::ofstream(p) << yaml;
  return p.string();
}

std::string minimal(const std::string& extra) {
  return "name: t\nvessel: " + (kRoot / "config/vessels/tito_neri.yaml").string() +
         "\nclasses: " + (kRoot / "config/vessels/classes.yaml").string() +
         "\nstart: {x_m: 0, y_m: 0, psi_rad: 0}\ngoal: {x_m: 1, y_m: 1}\n"
         "nominal_speed_mps: 0.3\nduration_s: 10\n" +
         extra;
}

ConfigError load_error(const std::string& yaml) {
  try {
    sc::load(write_temp("bad.yaml", yaml));
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ConfigError";
  return ConfigError("", "", "");
}

struct AxisBox {
  double xmin, xmax, ymin, ymax;
};

AxisBox inflated(const sc::StaticObstacle& o, double margin) {
  AxisBox b{1e9, -1e9, 1e9, -1e9};
  for (const auto& v : o.vertices) {
    b.xmin = std::min(b.xmin, v.x - margin);
    b.xmax = std::max(b.xmax, v.x + margin);
    b.ymin = std::min(b.ymin, v.y - margin);
    b.ymax = std::max(b.ymax, v.y + margin);
  }
  return b;
}

// Samples the segment every millimetre; true if any sample is strictly inside the box.
bool segment_hits(helmsman::geometry::Vec2 a, helmsman::geometry::Vec2 b, const AxisBox& box) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const int n = static_cast<int>(len / 1e-3) + 1;
  for (int i = 0; i <= n; ++i) {
    const double f = static_cast<double>(i) / n;
    const double x = a.x + f * (b.x - a.x), y = a.y + f * (b.y - a.y);
    if (x > box.xmin && x < box.xmax && y > box.ymin && y < box.ymax) return true;
  }
  return false;
}

}  // namespace

class ShippedScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScenario, Loads) {
  sc::Scenario s = sc::load(scenario_path(GetParam()));
  EXPECT_EQ(s.name, GetParam());
  EXPECT_TRUE(fs::exists(s.vessel_config_path));
  EXPECT_EQ(s.classes.size(), 2u);
  EXPECT_GT(s.duration_s, 0.0);
  for (const auto& o : s.obstacles) EXPECT_GE(o.vertices.size(), 3u) << o.id;
}

// Every file in config/scenarios/, so a new scenario is loaded here without a list to edit.
std::vector<std::string> shipped_scenarios() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kRoot / "config" / "scenarios")) {
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(All, ShippedScenario, ::testing::ValuesIn(shipped_scenarios()));

TEST(Scenario, EveryShippedScenarioIsTested) {
  EXPECT_GE(shipped_scenarios().size(), 7u);  // the directory is found and read
}

TEST(Scenario, PipelineBenchScenarioLoads) {  // config/bench/, helmsman-pipebench's default
  const sc::Scenario s = sc::load((kRoot / "config/bench/pipeline.yaml").string());
  EXPECT_TRUE(fs::exists(s.vessel_config_path));
  EXPECT_FALSE(s.traffic.empty());
}

TEST(Scenario, EncountersHaveOneMovingVessel) {
  for (const char* n : {"head_on", "crossing_starboard", "crossing_port", "overtaking"}) {
    EXPECT_EQ(sc::load(scenario_path(n)).traffic.size(), 1u) << n;
  }
  EXPECT_EQ(sc::load(scenario_path("crowded")).traffic.size(), 5u);
}

TEST(Scenario, PaperRouteIsBlockedButFeasible) {
  sc::Scenario s = sc::load(scenario_path("paper"));
  ASSERT_EQ(s.obstacles.size(), 3u);
  EXPECT_NEAR(s.start.x, 0.7, 1e-12);
  EXPECT_NEAR(s.goal.y, 17.5, 1e-12);
  EXPECT_NEAR(s.safety_margin_m, 2.0, 1e-12);
  const helmsman::geometry::Vec2 start = s.start.position();
  for (const auto& o : s.obstacles) {
    EXPECT_TRUE(segment_hits(start, s.goal, inflated(o, 0.0))) << o.id << " does not block";
  }
  const std::vector<helmsman::geometry::Vec2> route{{0.7, 0.4},  {3.5, 1.1},   {3.5, 5.8},
                                                    {-0.9, 6.5}, {-0.9, 11.3}, {4.4, 12.1},
                                                    {4.4, 16.8}, {2.2, 17.5}};
  for (std::size_t i = 1; i < route.size(); ++i) {
    for (const auto& o : s.obstacles) {
      EXPECT_FALSE(segment_hits(route[i - 1], route[i], inflated(o, s.safety_margin_m)))
          << "leg " << i << " enters the margin of " << o.id;
    }
  }
}

TEST(Scenario, BoxCornersFollowHeading) {
  sc::Box b{{1.0, 2.0}, M_PI / 2, 2.0, 1.0};  // heading east: length along y
  auto c = sc::corners(b);
  double ymax = -1e9, xmax = -1e9;
  for (auto p : c) {
    ymax = std::max(ymax, p.y);
    xmax = std::max(xmax, p.x);
  }
  EXPECT_NEAR(ymax, 3.0, 1e-12);
  EXPECT_NEAR(xmax, 1.5, 1e-12);
}

TEST(Scenario, TrafficFollowsWaypointsThenStops) {
  sc::TrafficVessel v;
  v.start = {0, 0, 0};
  v.motion = sc::TrafficVessel::Motion::kWaypoints;
  v.speed_mps = 0.5;
  v.waypoints = {{0, 2}, {2, 2}};
  auto a = sc::traffic_state_at(v, 2.0);  // 1 m along the first leg, heading east
  EXPECT_NEAR(a.pose.y, 1.0, 1e-12);
  EXPECT_NEAR(a.pose.psi, M_PI / 2, 1e-12);
  EXPECT_NEAR(a.velocity_east_mps, 0.5, 1e-12);
  auto b = sc::traffic_state_at(v, 6.0);  // 1 m along the second leg, heading north
  EXPECT_NEAR(b.pose.x, 1.0, 1e-12);
  EXPECT_NEAR(b.pose.psi, 0.0, 1e-12);
  auto c = sc::traffic_state_at(v, 100.0);
  EXPECT_NEAR(c.pose.x, 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.velocity_north_mps, 0.0);
}

TEST(Scenario, LoopingTrafficReturnsToFirstWaypoint) {
  sc::TrafficVessel v;
  v.motion = sc::TrafficVessel::Motion::kWaypoints;
  v.speed_mps = 1.0;
  v.loop = true;
  v.waypoints = {{1, 0}, {1, 1}, {0, 1}, {0, 0}};  // start (0,0) -> square of perimeter 4
  auto a = sc::traffic_state_at(v, 1.0 + 4.0 * 3 + 0.5);
  EXPECT_NEAR(a.pose.x, 1.0, 1e-9);
  EXPECT_NEAR(a.pose.y, 0.5, 1e-9);
}

TEST(Scenario, ConstantVelocityTraffic) {
  sc::Scenario s = sc::load(scenario_path("overtaking"));
  auto st = sc::traffic_state_at(s.traffic[0], 10.0);
  EXPECT_NEAR(st.pose.y, 5.0, 1e-12);
  EXPECT_NEAR(st.pose.psi, M_PI / 2, 1e-12);
}

TEST(Scenario, MinimalHasDefaultsOff) {
  sc::Scenario s = sc::load(write_temp("min.yaml", minimal("")));
  EXPECT_DOUBLE_EQ(s.environment.current_north_mps, 0.0);
  EXPECT_DOUBLE_EQ(s.environment.wave_force_amplitude_n, 0.0);
  EXPECT_DOUBLE_EQ(s.environment.wind_force_n, 0.0);
  EXPECT_TRUE(s.obstacles.empty());
  EXPECT_EQ(s.seed, 1u);
}

TEST(Scenario, RepoRelativeVesselPathResolvesFromScenarioDir) {
  sc::Scenario s = sc::load(scenario_path("paper"));
  EXPECT_EQ(fs::path(s.vessel_config_path).filename(), "tito_neri.yaml");
}

TEST(ScenarioErrors, UnknownKeyIsNamed) {
  auto e = load_error(minimal("durration_s: 3\n"));
  EXPECT_EQ(e.key(), "durration_s");
  EXPECT_EQ(e.reason(), "unknown key");
}

TEST(ScenarioErrors, NestedBadValueIsNamed) {
  auto e = load_error(
      minimal("obstacles:\n  - id: a\n    box: {x_m: 0, y_m: 0, length_m: -1, width_m: 1}\n"));
  EXPECT_EQ(e.key(), "obstacles[0].box.length_m");
}

// No plan can leave a start, or reach a goal, inside an obstacle's safety margin: refused
// at load, naming the point and the obstacle, instead of running until the duration.
TEST(ScenarioErrors, StartOrGoalInsideAnObstaclesMarginIsRefused) {
  const std::string box =
      "obstacles:\n  - id: quay\n    box: {x_m: 1.5, y_m: 1.0, length_m: 0.4, "
      "width_m: 0.4}\n";
  auto goal = load_error(minimal("safety_margin_m: 0.5\n" + box));
  EXPECT_EQ(goal.key(), "goal");
  EXPECT_NE(goal.reason().find("'quay'"), std::string::npos) << goal.reason();
  auto start = load_error(minimal("safety_margin_m: 1.7\n" + box));
  EXPECT_EQ(start.key(), "start");
  // Outside the margin (0.3 m from the box's side): loads.
  EXPECT_NO_THROW(sc::load(write_temp("clear.yaml", minimal("safety_margin_m: 0.25\n" + box))));
}

TEST(ScenarioErrors, MissingRequiredKey) {
  auto e = load_error("name: t\nstart: {x_m: 0, y_m: 0, psi_rad: 0}\n");
  EXPECT_EQ(e.key(), "goal");
  EXPECT_EQ(e.reason(), "missing required value");
}

const char* kNoFiles =
    "name: t\nstart: {x_m: 0, y_m: 0, psi_rad: 0}\ngoal: {x_m: 1, y_m: 1}\n"
    "nominal_speed_mps: 0.3\nduration_s: 10\n";

TEST(Scenario, OutsideTheCheckoutFindsTheShippedVesselAndClassFiles) {
  ScopedEnv unset("HELMSMAN_CONFIG_DIR", "");
  const std::string path = write_temp("outside.yaml", kNoFiles);
  // Neither the temp dir nor its parents hold config/: only the shipped fallback can serve.
  ASSERT_FALSE(fs::exists(fs::path(path).parent_path() / "config"));
  ASSERT_NE(fs::weakly_canonical(path).string().rfind(fs::weakly_canonical(kRoot).string(), 0), 0u);
  const sc::Scenario s = sc::load(path);
  EXPECT_EQ(fs::weakly_canonical(s.vessel_config_path),
            fs::weakly_canonical(kRoot / "config/vessels/tito_neri.yaml"));
  EXPECT_EQ(fs::weakly_canonical(s.classes_path),
            fs::weakly_canonical(kRoot / "config/vessels/classes.yaml"));
  EXPECT_EQ(s.classes.size(), 2u);
}

TEST(ScenarioErrors, MissingShippedFileNamesEveryPlaceLookedIn) {
  const fs::path empty = fs::path(write_temp("empty_config/.keep", "")).parent_path();
  ScopedEnv set("HELMSMAN_CONFIG_DIR", empty.string());
  auto e = load_error(kNoFiles);
  EXPECT_EQ(e.key(), "vessel");
  EXPECT_NE(e.reason().find("shipped configuration " + empty.string()), std::string::npos)
      << e.reason();
}

TEST(ScenarioErrors, WrongTypeInTraffic) {
  auto e = load_error(
      minimal("traffic:\n  - id: a\n    class: tugboat\n    start: {x_m: 0, y_m: 0, psi_rad: 0}\n"
              "    speed_mps: fast\n    waypoints: [{x_m: 1, y_m: 1}]\n"));
  EXPECT_EQ(e.key(), "traffic[0].speed_mps");
}

TEST(ScenarioErrors, BadClassAndNonConvexPolygon) {
  auto e = load_error(
      minimal("traffic:\n  - id: a\n    class: yacht\n    start: {x_m: 0, y_m: 0, psi_rad: 0}\n"
              "    velocity: {north_mps: 0, east_mps: 0}\n"));
  EXPECT_EQ(e.key(), "traffic[0].class");
  auto p =
      load_error(minimal("obstacles:\n  - id: q\n    polygon: [{x_m: 0, y_m: 0}, {x_m: 2, y_m: 0}, "
                         "{x_m: 1, y_m: 0.2}, {x_m: 2, y_m: 2}, {x_m: 0, y_m: 2}]\n"));
  EXPECT_EQ(p.key(), "obstacles[0].polygon");
}

TEST(ScenarioErrors, DuplicateIdsAndBothMotions) {
  auto e =
      load_error(minimal("obstacles:\n  - {id: a, box: {x_m: 0, y_m: 0, length_m: 1, width_m: 1}}\n"
                         "  - {id: a, box: {x_m: 5, y_m: 0, length_m: 1, width_m: 1}}\n"));
  EXPECT_NE(e.reason().find("more than once"), std::string::npos);
  auto m = load_error(
      minimal("traffic:\n  - id: a\n    class: tugboat\n    start: {x_m: 0, y_m: 0, psi_rad: 0}\n"
              "    velocity: {north_mps: 0, east_mps: 0}\n    waypoints: [{x_m: 1, y_m: 1}]\n"));
  EXPECT_EQ(m.key(), "traffic[0].waypoints");
}

TEST(Scenario, HarbourHasEnvironmentAndMooredVessels) {
  sc::Scenario s = sc::load(scenario_path("harbour"));
  EXPECT_DOUBLE_EQ(s.environment.current_east_mps, 0.02);
  EXPECT_DOUBLE_EQ(s.environment.current_variation_mps, 0.005);
  EXPECT_GT(s.environment.wind_force_n, 0.0);
  int moored = 0;
  for (const auto& o : s.obstacles) moored += o.vessel_class.has_value() ? 1 : 0;
  EXPECT_GE(moored, 3);
}
