#include "helmsman/mission/mission.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "helmsman/config/reader.hpp"

namespace helmsman::mission {
namespace {

const scenario::Scenario& paper() {
  static const auto s = scenario::load(HELMSMAN_SOURCE_DIR "/config/scenarios/paper.yaml");
  return s;
}

Mission with_goal(double x, double y, double margin = 2.0) {
  Mission m;
  m.id = "operator-1";
  m.goal = {x, y};
  m.safety_margin_m = margin;
  return m;
}

bool mentions(const std::vector<std::string>& problems, const std::string& word) {
  for (const auto& p : problems) {
    if (p.find(word) != std::string::npos) return true;
  }
  return false;
}

TEST(Mission, TheScenariosOwnGoalIsValid) {
  const auto c = context_of(paper());
  EXPECT_TRUE(problems(with_goal(2.2, 17.5, c.safety_margin_m), c.obstacles).empty());
}

TEST(Mission, AGoalInsideAnObstaclesMarginIsRefusedNamingIt) {
  const auto& obstacles = paper().obstacles;
  // o1 is the box x [-0.3, 1.3], y [3.25, 3.55]: its centre, then 1 m east of its side.
  auto p = problems(with_goal(0.5, 3.4), obstacles);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("'o1'"), std::string::npos) << p[0];
  EXPECT_NE(p[0].find("0.00 m from"), std::string::npos) << p[0];
  p = problems(with_goal(0.5, 4.55), obstacles);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("1.00 m from obstacle 'o1', inside the 2.00 m"), std::string::npos) << p[0];
  // The same point with a 0.5 m margin is clear; just outside a 2 m margin too.
  EXPECT_TRUE(problems(with_goal(0.5, 4.55, 0.5), obstacles).empty());
  EXPECT_TRUE(problems(with_goal(0.5, 5.56), obstacles).empty());
}

TEST(Mission, WaypointsAreCheckedToo) {
  auto m = with_goal(2.2, 17.5);
  m.waypoints = {{0.0, 0.0}, {2.1, 8.95}};  // the second is o2's centre
  const auto p = problems(m, paper().obstacles);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("way-point 2"), std::string::npos) << p[0];
}

TEST(Mission, NonFiniteOrNegativeNumbersAreRefused) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(mentions(problems(with_goal(nan, 1.0), {}), "goal is not finite"));
  EXPECT_TRUE(mentions(problems(with_goal(1.0, inf), {}), "goal is not finite"));
  EXPECT_TRUE(mentions(problems(with_goal(1.0, 1.0, -1.0), {}), "safety margin"));
  EXPECT_TRUE(mentions(problems(with_goal(1.0, 1.0, nan), {}), "safety margin"));
  auto m = with_goal(1.0, 1.0);
  m.nominal_speed_mps = 0.0;
  m.goal_tolerance_m = nan;
  m.waypoints = {{nan, 0.0}};
  m.id.clear();
  const auto p = problems(m, {});
  EXPECT_TRUE(mentions(p, "nominal speed"));
  EXPECT_TRUE(mentions(p, "goal tolerance"));
  EXPECT_TRUE(mentions(p, "way-point 1 is not finite"));
  EXPECT_TRUE(mentions(p, "id is empty"));
}

config::Reader yaml(const std::string& text) { return config::Reader::from_string(text, "m.yaml"); }

TEST(MissionFile, CompletedFromTheScenarioWhereItIsSilent) {
  auto r = yaml(
      "goal: {x_m: 12.0, y_m: 3.0}\nsafety_margin_m: 1.0\n"
      "obstacles:\n  - {id: buoy, box: {x_m: 12.0, y_m: 4.0, length_m: 0.4, "
      "width_m: 0.4}}\n");
  const auto f = read_mission_file(r);
  const auto m = complete(f, context_of(paper()), "operator-7");
  EXPECT_EQ(m.id, "operator-7");
  EXPECT_DOUBLE_EQ(m.goal.x, 12.0);
  EXPECT_DOUBLE_EQ(m.safety_margin_m, 1.0);                          // the file's
  EXPECT_DOUBLE_EQ(m.nominal_speed_mps, paper().nominal_speed_mps);  // the scenario's
  EXPECT_DOUBLE_EQ(m.goal_tolerance_m, 0.5);
  ASSERT_EQ(f.obstacles.size(), 1u);
  // 0.8 m from the file's own buoy, inside its 1 m margin.
  EXPECT_TRUE(mentions(problems(m, f.obstacles), "'buoy'"));
  EXPECT_TRUE(problems(m, paper().obstacles).empty());
}

TEST(MissionFile, MalformedFilesThrowNamingTheKey) {
  auto missing = yaml("waypoints: []\n");
  EXPECT_THROW(read_mission_file(missing), config::ConfigError);
  auto typo = yaml("goal: {x_m: 1.0, y_m: 2.0}\nsafety_margine_m: 1.0\n");
  try {
    read_mission_file(typo);
    ADD_FAILURE() << "the typo was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("safety_margine_m"), std::string::npos) << e.what();
  }
  auto not_a_number = yaml("goal: {x_m: north, y_m: 2.0}\n");
  EXPECT_THROW(read_mission_file(not_a_number), config::ConfigError);
  EXPECT_THROW(load_mission_file("/nonexistent/mission.yaml"), config::ConfigError);
}

}  // namespace
}  // namespace helmsman::mission
