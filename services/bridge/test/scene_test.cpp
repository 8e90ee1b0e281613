// The live view's pure parts: the LivePicture (track, reference), the 3D scene and map fix
// built from it, their CDR bytes, the dashboard's /state JSON, and the message conversions
// that refuse non-finite samples. (The CDR is decoded by an independent reader,
// @foxglove/omgidl-serialization, in tests/integration/bridge_test.cpp.)
#include "scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>

#include "convert.hpp"
#include "dashboard.hpp"
#include "foxglove_cdr.hpp"
#include "helmsman/bus/serialized.hpp"
#include "settings.hpp"

namespace helmsman::bridge_service {
namespace {

using nlohmann::json;
constexpr std::int64_t kS = 1'000'000'000;

OwnShip own_at(double x, double y, double psi, std::int64_t t_ns) {
  return OwnShip{t_ns, {x, y, psi}, 0.5, 0.0, 0.0};
}

LivePicture sample_picture() {
  LivePicture p(100, 0.1);
  p.set_own_ship(own_at(0, 0, 0, 0));
  p.set_own_ship(own_at(1, 2, std::numbers::pi / 2, 10 * kS));
  p.set_obstacles({{"box1", "static", {{10, 0}, {12, 0}, {12, 2}, {10, 2}}}});
  p.set_mission({{20, 5}, 2.0, 0.5});
  p.set_plan({7, "receding", {{0, {0, 0}}, {20 * kS, {20, 4}}}});
  p.set_control({"tracking", "mpc", 0.25, 0.01, -0.02});
  p.set_service({"guidance", "active", "host", 42, 3.5, 1, 0, 5 * kS});
  p.set_verdict("running");
  p.sample_plots(9 * kS);
  p.sample_plots(10 * kS);
  return p;
}

TEST(LivePicture, TrackKeepsAPointPerSpacingAndDropsTheOldest) {
  LivePicture p(3, 0.5);
  for (int i = 0; i < 10; ++i) p.set_own_ship(own_at(0.1 * i, 0, 0, i));
  ASSERT_EQ(p.track().size(), 2u) << "0.9 m travelled: points at 0 and 0.5 m";
  for (int i = 10; i < 40; ++i) p.set_own_ship(own_at(0.1 * i, 0, 0, i));
  ASSERT_EQ(p.track().size(), 3u);
  EXPECT_NEAR(p.track().back().x, 3.5, 1e-9);
  EXPECT_NEAR(p.own_ship()->pose.x, 3.9, 1e-9) << "the state itself is always the latest";
}

TEST(LivePicture, PlotsKeepTheirWindowAndStartWithTheFirstState) {
  LivePicture p(100, 0.1, 10.0);
  p.sample_plots(0);
  EXPECT_TRUE(p.plots().empty()) << "no state yet";
  p.set_own_ship(own_at(0, 0, 0.5, 0));
  for (int i = 0; i <= 30; ++i) p.sample_plots(i * kS);
  p.sample_plots(30 * kS);  // the same tick twice: one row
  ASSERT_EQ(p.plots().size(), 11u) << "20..30 s";
  EXPECT_EQ(p.plots().front().stamp_ns, 20 * kS);
  EXPECT_DOUBLE_EQ(p.plots().back().heading_rad, 0.5);
  EXPECT_FALSE(p.plots().back().cross_track_m) << "no control status yet";
}

TEST(LivePicture, ReferenceIsThePlanAtTheStateStampClampedToItsEnds) {
  const std::vector<PlanPoint> plan{{10, {0, 0}}, {20, {10, -10}}};
  EXPECT_NEAR(plan_position_at(plan, 15)->x, 5.0, 1e-12);
  EXPECT_NEAR(plan_position_at(plan, 15)->y, -5.0, 1e-12);
  EXPECT_NEAR(plan_position_at(plan, 0)->x, 0.0, 1e-12);
  EXPECT_NEAR(plan_position_at(plan, 99)->x, 10.0, 1e-12);
  EXPECT_FALSE(plan_position_at({}, 5));
  EXPECT_NEAR(sample_picture().reference()->x, 10.0, 1e-9) << "t = 10 s of a 20 s plan";
}

TEST(MarginRing, EveryVertexIsTheMarginAwayFromTheOutline) {
  const geometry::Polygon square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const auto ring = margin_ring(square, 1.5);
  ASSERT_GE(ring.size(), 8u);
  for (const auto& v : ring) {
    EXPECT_NEAR(geometry::signed_distance(square, v), 1.5, 1e-9) << v.x << " " << v.y;
  }
}

TEST(Scene, HoldsOwnShipTrackPlanReferenceGoalAndObstaclesInEnu) {
  const LivePicture p = sample_picture();
  const auto scene = build_scene(p, HullSize{}, 99);
  std::vector<std::string> ids;
  for (const auto& e : scene.entities) ids.push_back(e.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"own_ship", "track", "plan", "reference", "goal",
                                           "obstacle/box1"}));
  const auto& own = scene.entities[0];
  ASSERT_EQ(own.cubes.size(), 1u);
  EXPECT_DOUBLE_EQ(own.cubes[0].pose.position.x, 2.0) << "ENU x is NED east";
  EXPECT_DOUBLE_EQ(own.cubes[0].pose.position.y, 1.0) << "ENU y is NED north";
  EXPECT_NEAR(own.cubes[0].pose.orientation.w, 1.0, 1e-12) << "heading east is ENU yaw 0";
  EXPECT_DOUBLE_EQ(own.cubes[0].size.x, 0.97);
  const auto& obstacle = scene.entities[5];
  ASSERT_EQ(obstacle.lines.size(), 2u) << "outline and margin ring";
  EXPECT_EQ(obstacle.lines[0].type, foxglove::LineType::kLineLoop);
  EXPECT_DOUBLE_EQ(obstacle.lines[0].points[1].x, 0.0);
  EXPECT_DOUBLE_EQ(obstacle.lines[0].points[1].y, 12.0);
  EXPECT_EQ(scene.entities[1].lines[0].points.size(), 2u) << "track";
  EXPECT_TRUE(build_scene(LivePicture(), HullSize{}, 1).entities.empty());
}

TEST(Scene, LocationFixIsTheDatumAtTheOriginAndMovesNorthWithTheShip) {
  const vessel_io::LocalFrame frame(vessel_io::Datum{52.0, 4.37, 0.0});
  LivePicture p;
  EXPECT_FALSE(location_fix(p, frame, 0.1));
  p.set_own_ship(own_at(0, 0, 0.3, 5));
  const auto origin = location_fix(p, frame, 0.1);
  ASSERT_TRUE(origin);
  EXPECT_NEAR(origin->latitude_deg, 52.0, 1e-9);
  EXPECT_NEAR(origin->longitude_deg, 4.37, 1e-9);
  EXPECT_DOUBLE_EQ(origin->heading_rad, 0.3);
  EXPECT_NEAR(origin->position_variance_m2, 0.01, 1e-12);
  p.set_own_ship(own_at(111.25, 0, 0, 6));
  EXPECT_NEAR(location_fix(p, frame, 0.1)->latitude_deg, 52.001, 1e-5) << "about 111 km/deg";
}

template <class T>
T read_at(const std::vector<std::uint8_t>& b, std::size_t offset) {
  T v;
  std::memcpy(&v, b.data() + offset, sizeof v);  // the test host is little-endian
  return v;
}

TEST(FoxgloveCdr, LocationFixIsPlainLittleEndianCdrWithAlignedDoubles) {
  foxglove::LocationFix fix;
  fix.stamp_ns = 3 * kS + 7;
  fix.frame_id = "own";  // 4 + 4 bytes: latitude starts at body offset 16
  fix.latitude_deg = 52.5;
  const auto b = encode(fix);
  EXPECT_EQ((std::vector<std::uint8_t>{b[0], b[1], b[2], b[3]}),
            (std::vector<std::uint8_t>{0, 1, 0, 0}));
  EXPECT_EQ(read_at<std::uint32_t>(b, 4), 3u);
  EXPECT_EQ(read_at<std::uint32_t>(b, 8), 7u);
  EXPECT_EQ(read_at<std::uint32_t>(b, 12), 4u) << "string length with its NUL";
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(b.data() + 16)), "own");
  EXPECT_EQ(read_at<double>(b, 4 + 16), 52.5);
}

TEST(FoxgloveCdr, SceneUpdateStartsWithOneDeleteAllThenItsEntities) {
  const auto b = encode(build_scene(sample_picture(), HullSize{}, 2 * kS));
  EXPECT_EQ(read_at<std::uint32_t>(b, 4), 1u) << "one deletion";
  EXPECT_EQ(read_at<std::uint32_t>(b, 8), 2u) << "at the update's stamp [s]";
  EXPECT_EQ(read_at<std::uint32_t>(b, 16), 1u) << "type ALL";
  EXPECT_EQ(read_at<std::uint32_t>(b, 20), 1u) << "the empty id: its NUL";
  EXPECT_EQ(read_at<std::uint32_t>(b, 28), 6u) << "aligned after the id: the entity count";
  EXPECT_LT(b.size(), 20000u);
}

TEST(FoxgloveCdr, TheSchemaHoldsEveryTypeOnceWithoutIncludes) {
  const std::string_view idl = foxglove_idl_text();
  for (const char* type : {"struct SceneUpdate {", "struct SceneEntity {", "struct LocationFix {",
                           "struct Time {", "enum LineType {"}) {
    const auto at = idl.find(type);
    EXPECT_NE(at, std::string::npos) << type;
    EXPECT_EQ(idl.find(type, at + 1), std::string::npos) << type;
  }
  EXPECT_EQ(idl.find("#include"), std::string::npos);
  EXPECT_LT(idl.find("struct Pose {"), idl.find("struct CubePrimitive")) << "dependency order";
}

TEST(Dashboard, StateJsonCarriesWhatThePageDraws) {
  const json j = json::parse(dashboard_state(sample_picture(), 99, 7 * kS));
  EXPECT_EQ(j["own"]["x"], 1.0);
  EXPECT_EQ(j["own"]["speed"], 0.5);
  EXPECT_EQ(j["track"].size(), 2u);
  EXPECT_EQ(j["obstacles"][0]["id"], "box1");
  EXPECT_EQ(j["obstacles"][0]["outline"][2], json::array({12.0, 2.0}));
  EXPECT_GE(j["obstacles"][0]["margin"].size(), 8u);
  EXPECT_EQ(j["plan"]["id"], 7);
  EXPECT_EQ(j["reference"][0], 10.0);
  EXPECT_EQ(j["mission"]["margin"], 2.0);
  EXPECT_EQ(j["control"]["cross_track"], 0.25);
  ASSERT_EQ(j["services"].size(), 1u);
  EXPECT_EQ(j["services"][0]["name"], "guidance");
  EXPECT_EQ(j["services"][0]["warnings"], 1);
  EXPECT_DOUBLE_EQ(j["services"][0]["age"].get<double>(), 2.0);
  EXPECT_EQ(j["verdict"], "running");
  ASSERT_EQ(j["plots"].size(), 2u);
  EXPECT_EQ(j["plots"][0], json::array({-1.0, std::numbers::pi / 2, 0.5, 0.25}));
  EXPECT_EQ(j["plots"][1][0], 0.0) << "times relative to the newest row";
  const json empty = json::parse(dashboard_state(LivePicture(), 1, 1));
  EXPECT_TRUE(empty["own"].is_null() && empty["reference"].is_null());
}

TEST(Convert, NonFiniteSamplesAreRefusedAndABoxObstacleGetsItsCorners) {
  msg::VesselState s;
  s.vessel_id("own");
  s.pose().x(std::numeric_limits<double>::quiet_NaN());
  EXPECT_FALSE(to_own_ship(s));
  s.pose().x(1.0);
  EXPECT_TRUE(to_own_ship(s));
  s.vessel_id("tug1");
  EXPECT_FALSE(to_own_ship(s)) << "traffic is not the own ship";

  msg::ObstacleList l;
  msg::Obstacle o;
  o.id("t1");
  o.obstacle_class(msg::ObstacleClass::OBSTACLE_TUGBOAT);
  o.length(4);
  o.width(2);
  l.obstacles().push_back(o);
  const auto shapes = to_obstacles(l);
  ASSERT_TRUE(shapes);
  EXPECT_EQ((*shapes)[0].kind, "tugboat");
  ASSERT_EQ((*shapes)[0].outline.size(), 4u);
  EXPECT_DOUBLE_EQ((*shapes)[0].outline[0].x, 2.0);
  l.obstacles()[0].width(std::numeric_limits<double>::infinity());
  EXPECT_FALSE(to_obstacles(l));

  msg::Trajectory t;
  t.points().resize(2);
  t.points()[0].time_ns(10);
  t.points()[1].time_ns(5);
  EXPECT_FALSE(to_plan(t)) << "time going backwards";

  msg::ServiceStatus status;
  status.service_name("evaluation");
  msg::Diagnostic d;
  d.name("mission");
  d.message("failed: collision");
  status.diagnostics().push_back(d);
  EXPECT_EQ(mission_verdict(status), "failed: collision");
  status.service_name("guidance");
  EXPECT_FALSE(mission_verdict(status));
}

// The shipped Foxglove layout shows what the bridge offers: its 3D panel the /scene
// channel, its map the /location channel, its plots fields of the advertised types.
TEST(FoxgloveLayout, PanelsNameTheBridgesChannelsAndExistingFields) {
  std::ifstream in(std::string(HELMSMAN_SOURCE_DIR) + "/deploy/foxglove/helmsman-layout.json");
  const json layout = json::parse(in);
  const json& panels = layout["configById"];
  EXPECT_TRUE(panels["3D!helmsman"]["topics"]["/scene"]["visible"].get<bool>());
  EXPECT_EQ(panels["map!helmsman"]["followTopic"], kLocationTopic);
  auto channels = select_channels(contract::embedded(), BridgeSettings{}, "");
  for (auto& c : scene_channels(100)) channels.push_back(c);
  int plotted = 0;
  for (const auto& [id, panel] : panels.items()) {
    if (id.rfind("Plot!", 0) != 0) continue;
    for (const auto& p : panel["paths"]) {
      const std::string path = p["value"];
      // "topic".field or /topic.field
      const bool quoted = path.front() == '"';
      const auto end = quoted ? path.find('"', 1) : path.find('.');
      const std::string topic = quoted ? path.substr(1, end - 1) : path.substr(0, end);
      const std::string field = path.substr(path.rfind('.') + 1);
      const auto c = std::find_if(channels.begin(), channels.end(),
                                  [&](const Channel& ch) { return ch.topic == topic; });
      ASSERT_NE(c, channels.end()) << path;
      const std::string_view idl =
          c->schema_name.rfind("foxglove::", 0) == 0 ? foxglove_idl_text() : bus::idl_text();
      EXPECT_NE(idl.find(" " + field + ";"), std::string::npos) << path;
      ++plotted;
    }
  }
  EXPECT_EQ(plotted, 4) << "heading, surge, sway, cross-track";
}

}  // namespace
}  // namespace helmsman::bridge_service
