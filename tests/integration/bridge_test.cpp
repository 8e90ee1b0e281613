// helmsman-bridge over real DDS and a real WebSocket: an independent Foxglove client
// (@foxglove/ws-protocol's FoxgloveClient, tests/foxglove/live_view.js) connects, receives
// the advertisement of the contract topics, sends bad input, subscribes to plan_status and
// vessel_state and decodes the messages with @foxglove/omgidl-serialization from the
// advertised schema; the decoded values are the full samples the test published
// (tests/contract/samples.cpp), and the bridge answered the bad input with error statuses.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <thread>

#include "helmsman/bus/participant.hpp"
#include "http_get.hpp"
#include "process.hpp"
#include "samples.hpp"
#include "support.hpp"

namespace helmsman::test {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

const contract::Contract& contract() { return contract::embedded(); }

// A port for this test process, away from Foxglove's 8765 a running stack may hold.
int test_port(int offset) { return 30000 + static_cast<int>(getpid() % 10000) * 2 + offset; }

ChildProcess start_bridge(int domain, int port, const std::string& err) {
  return ChildProcess({HELMSMAN_BRIDGE, "--domain", std::to_string(domain), "--set",
                       "port=" + std::to_string(port)},
                      err);
}

template <class T>
bool matched(bus::Writer<T>& w) {
  const bool ok = eventually([&] { return w.matched() > 0; }, 15s);
  std::this_thread::sleep_for(1s);  // matched() may count another test's reader
  return ok;
}

std::vector<json> values_on(const json& r, const std::string& topic) {
  std::vector<json> out;
  for (const auto& m : r["messages"]) {
    if (m["topic"] == topic) out.push_back(m["value"]);
  }
  return out;
}

TEST(Bridge, AFoxgloveClientDecodesWhatWasPublishedAndBadInputGetsErrorStatuses) {
  const std::string dir = std::string(HELMSMAN_SOURCE_DIR) + "/tests/foxglove";
  ASSERT_TRUE(std::filesystem::exists(dir + "/node_modules"))
      << "tests/foxglove/node_modules missing: run ./helmsman setup (npm ci there)";
  const int domain = test_domain(0);
  const int port = test_port(0);
  const std::string bridge_err = temp_path("bridge.err");
  ChildProcess bridge = start_bridge(domain, port, bridge_err);
  bus::Participant simulator(on_domain(domain), contract(), "simulator", {});
  bus::Participant guidance(on_domain(domain), contract(), "guidance", {});
  auto state = simulator.writer<msg::VesselState>("helmsman/vessel_state");
  auto plan_status = guidance.writer<msg::PlanStatus>("helmsman/plan_status");
  ASSERT_TRUE(matched(state) && matched(plan_status)) << read_file(bridge_err);

  const std::string out = temp_path("live_view.json");
  const std::string err = temp_path("live_view.err");
  support::ChildProcess client(
      {HELMSMAN_NODE, dir + "/live_view.js", "ws://127.0.0.1:" + std::to_string(port),
       "helmsman/plan_status,helmsman/vessel_state", "--count", "3", "--timeout", "40", "--probe"},
      support::SpawnOptions{"", out, err});
  // Publish until the client has its messages (it subscribes once advertised).
  const auto start_ns = std::chrono::system_clock::now().time_since_epoch() / 1ns;
  for (int i = 0; i < 900 && !client.exited(); ++i) {
    msg::VesselState s = full_vessel_state();
    s.pose().x(static_cast<double>(i));
    state.write(s);
    msg::PlanStatus p = full_plan_status();
    p.plan_id(static_cast<std::uint64_t>(i));
    plan_status.write(p);
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_EQ(client.wait_for_exit(5s), 0) << read_file(err) << read_file(bridge_err);
  const json r = json::parse(read_file(out));

  EXPECT_EQ(r["protocol"], "foxglove.websocket.v1");
  EXPECT_EQ(r["serverInfo"]["name"], "helmsman-bridge");
  const auto offered = contract().subscribed_by("bridge");
  EXPECT_EQ(r["channels"].size(), offered.size() - 1 + 2)
      << "every topic of the bridge but camera, and /scene and /location";
  std::map<std::string, std::string> types;
  for (const auto& c : r["channels"]) {
    EXPECT_EQ(c["encoding"], "cdr");
    EXPECT_EQ(c["schemaEncoding"], "omgidl");
    types[c["topic"].get<std::string>()] = c["schemaName"].get<std::string>();
  }
  EXPECT_EQ(types["/scene"], "foxglove::SceneUpdate");
  EXPECT_EQ(types["/location"], "foxglove::LocationFix");
  for (const auto* t : offered) {
    if (t->name != "helmsman/camera_frame") {
      EXPECT_EQ(types[t->name], t->type) << t->name;
    }
  }

  ASSERT_EQ(r["statuses"].size(), 4u) << r["statuses"].dump();
  for (const auto& s : r["statuses"]) EXPECT_EQ(s["level"], 2) << s.dump();
  EXPECT_NE(r["statuses"][2]["message"].get<std::string>().find("unknown channel id 65000"),
            std::string::npos);

  const auto states = values_on(r, "helmsman/vessel_state");
  ASSERT_GE(states.size(), 3u);
  for (const auto& s : states) {
    EXPECT_EQ(s["vessel_id"], "own");
    const double x = s["pose"]["x"].get<double>();
    EXPECT_TRUE(x >= 0 && x < 900 && x == std::floor(x)) << x;
    EXPECT_EQ(s["pose"]["y"].get<double>(), -DBL_MAX);
    EXPECT_EQ(s["pose"]["psi"].get<double>(), -3.141592653589793);
    EXPECT_EQ(s["u"].get<double>(), DBL_MIN);
    EXPECT_EQ(s["v"].get<double>(), -1e-300);
    EXPECT_EQ(s["r"].get<double>(), 0.123456789012345);
    EXPECT_EQ(s["valid_mask"].get<std::uint64_t>(), 0x80000003u);
    EXPECT_EQ(s["header"]["frame_id"], "ned");
    EXPECT_EQ(s["header"]["stamp_ns"],
              std::to_string(std::numeric_limits<std::int64_t>::max() - 7));
  }
  const auto statuses = values_on(r, "helmsman/plan_status");
  ASSERT_GE(statuses.size(), 3u);
  const msg::PlanStatus expected = full_plan_status();
  std::set<std::string> plan_ids;
  for (const auto& p : statuses) {
    EXPECT_EQ(p["formulation"], "continuous");
    EXPECT_EQ(p["variables"], 4294967295u);
    EXPECT_EQ(p["objective"], 12.625);
    EXPECT_EQ(p["status"], expected.status());
    EXPECT_EQ(p["warm_start_used"], true);
    EXPECT_EQ(p["verified"], false);
    EXPECT_EQ(p["message"], expected.message()) << "long UTF-8 text";
    plan_ids.insert(p["plan_id"].get<std::string>());
  }
  EXPECT_EQ(plan_ids.size(), statuses.size()) << "reliable: each plan once";
  for (const auto& m : r["messages"]) {
    const auto t = std::stoll(m["timestamp"].get<std::string>());
    EXPECT_GE(t, start_ns - 1'000'000'000LL) << "log time: the bridge's reception time [ns]";
  }

  EXPECT_FALSE(bridge.exited()) << "bad client input must not stop the bridge";
  EXPECT_EQ(bridge.stop(), 0) << read_file(bridge_err);
}

// One run of the Foxglove client (live_view.js) on `topics`, `count` messages each.
std::optional<json> foxglove_client(int port, const std::string& topics, int count,
                                    const std::string& name) {
  const std::string dir = std::string(HELMSMAN_SOURCE_DIR) + "/tests/foxglove";
  const std::string out = temp_path(name + ".json");
  support::ChildProcess client(
      {HELMSMAN_NODE, dir + "/live_view.js", "ws://127.0.0.1:" + std::to_string(port), topics,
       "--count", std::to_string(count), "--timeout", "30"},
      support::SpawnOptions{"", out, temp_path(name + ".err")});
  if (client.wait_for_exit(60s) != 0) return std::nullopt;
  return json::parse(read_file(out));
}

// The own ship at (x, 2) heading east, a 2 m square obstacle at 10..12 m north, 0..2 m east,
// a mission with a 1.5 m margin and a straight plan, published as the stack would.
struct SceneSources {
  explicit SceneSources(int domain)
      : simulator(on_domain(domain), contract(), "simulator", {}),
        perception(on_domain(domain), contract(), "perception", {}),
        guidance(on_domain(domain), contract(), "guidance", {}),
        state(simulator.writer<msg::VesselState>("helmsman/vessel_state")),
        mission(simulator.writer<msg::Mission>("helmsman/mission")),
        obstacles(perception.writer<msg::ObstacleList>("helmsman/obstacles")),
        trajectory(guidance.writer<msg::Trajectory>("helmsman/trajectory")) {}

  void publish(int i) {
    const auto now = std::chrono::system_clock::now().time_since_epoch() / 1ns;
    msg::VesselState s;
    s.vessel_id("own");
    s.header().stamp_ns(now);
    s.pose().x(0.05 * i);
    s.pose().y(2.0);
    s.pose().psi(1.5707963267948966);
    s.u(0.5);
    state.write(s);
    msg::Mission m;
    m.vessel_id("own");
    m.goal().x(30.0);
    m.safety_margin(1.5);
    m.goal_tolerance(0.5);
    mission.write(m);
    msg::ObstacleList l;
    l.source_id("perception");
    msg::Obstacle o;
    o.id("b1");
    o.obstacle_class(msg::ObstacleClass::OBSTACLE_STATIC);
    for (const auto& [x, y] : {std::pair{10.0, 0.0}, {12.0, 0.0}, {12.0, 2.0}, {10.0, 2.0}}) {
      msg::Point2D p;
      p.x(x);
      p.y(y);
      o.polygon().push_back(p);
    }
    l.obstacles().push_back(o);
    obstacles.write(l);
    msg::Trajectory t;
    t.vessel_id("own");
    t.plan_id(static_cast<std::uint64_t>(i));
    for (int k = 0; k < 2; ++k) {
      msg::TrajectoryPoint p;
      p.time_ns(now - 10'000'000'000LL + k * 20'000'000'000LL);
      p.position().x(30.0 * k);
      p.position().y(2.0);
      t.points().push_back(p);
    }
    trajectory.write(t);
    if (i % 5 == 4) publish_bad();
  }

  // Samples the picture must refuse (counted as refused_samples, never drawn).
  void publish_bad() {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    msg::VesselState s;
    s.vessel_id("own");
    s.pose().x(nan);
    state.write(s);
    msg::ObstacleList l;
    l.source_id("perception");
    msg::Obstacle o;
    o.id("bad");
    o.length(std::numeric_limits<double>::infinity());
    l.obstacles().push_back(o);
    obstacles.write(l);
  }

  bus::Participant simulator, perception, guidance;
  bus::Writer<msg::VesselState> state;
  bus::Writer<msg::Mission> mission;
  bus::Writer<msg::ObstacleList> obstacles;
  bus::Writer<msg::Trajectory> trajectory;
};

// /scene and /location decoded by @foxglove/omgidl-serialization from the advertised schema:
// every part of the picture is in the scene, the obstacle's corner at ENU (0, 12), and the
// map fix is north-east of the datum (52 N, 4.37 E, config/bridge.yaml). Every fifth round
// also carries a NaN state and an obstacle of infinite length: never drawn.
TEST(Bridge, SceneAndLocationFixDecodeWithFoxglovesReaderAndShowThePicture) {
  const int domain = test_domain(0);
  const int port = test_port(0);
  const std::string bridge_err = temp_path("scene_bridge.err");
  ChildProcess bridge = start_bridge(domain, port, bridge_err);
  SceneSources sources(domain);
  std::atomic<bool> stop{false};
  std::thread publisher([&] {
    for (int i = 0; !stop; ++i) {
      sources.publish(i);
      std::this_thread::sleep_for(50ms);
    }
  });
  json scene, fix;
  const bool complete = eventually(  // until the bridge has discovered every writer
      [&] {
        const auto r = foxglove_client(port, "/scene,/location", 3, "scene");
        if (!r) return false;
        const auto scenes = values_on(*r, "/scene");
        const auto fixes = values_on(*r, "/location");
        if (scenes.empty() || fixes.empty()) return false;
        scene = scenes.back();
        fix = fixes.back();
        return scene["entities"].size() == 6;
      },
      90s);
  stop = true;
  publisher.join();
  ASSERT_TRUE(complete) << scene.dump() << read_file(bridge_err);

  ASSERT_EQ(scene["deletions"].size(), 1u);
  EXPECT_EQ(scene["deletions"][0]["type"], 1) << "ALL: the update replaces the scene";
  std::map<std::string, json> by_id;
  for (const auto& e : scene["entities"]) by_id[e["id"].get<std::string>()] = e;
  for (const char* id : {"own_ship", "track", "plan", "reference", "goal", "obstacle/b1"}) {
    EXPECT_TRUE(by_id.contains(id)) << id;
  }
  const json& own = by_id["own_ship"];
  EXPECT_EQ(own["frame_id"], "map");
  ASSERT_EQ(own["cubes"].size(), 1u);
  EXPECT_NEAR(own["cubes"][0]["pose"]["position"]["x"].get<double>(), 2.0, 1e-9) << "east";
  EXPECT_NEAR(own["cubes"][0]["size"]["x"].get<double>(), 0.97, 1e-12);
  const json& obstacle = by_id["obstacle/b1"];
  ASSERT_EQ(obstacle["lines"].size(), 2u) << "outline and margin ring";
  EXPECT_EQ(obstacle["lines"][0]["type"], 1) << "LINE_LOOP";
  EXPECT_EQ(obstacle["lines"][0]["points"].size(), 4u);
  EXPECT_NEAR(obstacle["lines"][0]["points"][1]["x"].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(obstacle["lines"][0]["points"][1]["y"].get<double>(), 12.0, 1e-12);
  EXPECT_EQ(obstacle["texts"][0]["text"], "b1 (static)");
  EXPECT_GE(by_id["track"]["lines"][0]["points"].size(), 2u);
  for (const auto& p : by_id["track"]["lines"][0]["points"]) {
    EXPECT_TRUE(std::isfinite(p["y"].get<double>())) << "a refused state is not in the track";
  }
  EXPECT_FALSE(by_id.contains("obstacle/bad"));

  EXPECT_GT(fix["latitude"].get<double>(), 52.0);
  EXPECT_LT(fix["latitude"].get<double>(), 52.001);
  EXPECT_NEAR(fix["longitude"].get<double>(), 4.37 + 2.0 / 68600.0, 1e-5) << "2 m east";
  EXPECT_NEAR(fix["heading"].get<double>(), 1.5707963267948966, 1e-12);
  EXPECT_NEAR(fix["velocity"]["x"].get<double>(), 0.5, 1e-9) << "ENU: 0.5 m/s east";
  EXPECT_EQ(fix["position_covariance_type"], 2);
  EXPECT_EQ(bridge.stop(), 0) << read_file(bridge_err);
}

// The same port answers plain HTTP: the dashboard's files, GET /state with the picture, 404
// for anything else, 405 for another method; the WebSocket side keeps working.
TEST(Bridge, ServesTheDashboardAndItsStateOverHttpOnTheWebSocketPort) {
  const int domain = test_domain(1);
  const int port = test_port(1);
  const std::string bridge_err = temp_path("http_bridge.err");
  ChildProcess bridge = start_bridge(domain, port, bridge_err);
  HttpAnswer index;
  ASSERT_TRUE(eventually(
      [&] {
        index = http_request(port, "GET", "/");
        return index.status == 200;
      },
      30s))
      << read_file(bridge_err);
  EXPECT_NE(index.head.find("text/html"), std::string::npos) << index.head;
  EXPECT_NE(index.body.find("dashboard.js"), std::string::npos);
  const HttpAnswer script = http_request(port, "GET", "/dashboard.js");
  EXPECT_EQ(script.status, 200);
  EXPECT_NE(script.head.find("text/javascript"), std::string::npos) << script.head;
  EXPECT_EQ(http_request(port, "GET", "/../CMakeLists.txt").status, 404);
  EXPECT_EQ(http_request(port, "GET", "/nothing").status, 404);
  EXPECT_EQ(http_request(port, "POST", "/state").status, 405);

  SceneSources sources(domain);
  json state;
  ASSERT_TRUE(eventually(
      [&] {
        sources.publish(40);
        const HttpAnswer a = http_request(port, "GET", "/state?x=1");
        if (a.status != 200) return false;
        state = json::parse(a.body, nullptr, false);
        return state.is_object() && !state["own"].is_null() && !state["obstacles"].empty() &&
               !state["mission"].is_null() && !state["plan"]["points"].empty();
      },
      60s))
      << state.dump() << read_file(bridge_err);
  EXPECT_DOUBLE_EQ(state["own"]["x"].get<double>(), 2.0);
  EXPECT_EQ(state["obstacles"][0]["outline"][1], json::array({12.0, 0.0}));
  EXPECT_EQ(state["mission"]["margin"], 1.5);
  std::set<std::string> services;
  for (const auto& s : state["services"]) services.insert(s["name"].get<std::string>());
  EXPECT_TRUE(services.contains("bridge")) << state["services"].dump();
  EXPECT_TRUE(foxglove_client(port, "/scene", 1, "after_http")) << "the WebSocket side works";
  EXPECT_EQ(bridge.stop(), 0) << read_file(bridge_err);
}

// SIGTERM with a client connected: the client gets a close frame, the bridge exits 0.
TEST(Bridge, StopsCleanlyWithAClientConnected) {
  const std::string dir = std::string(HELMSMAN_SOURCE_DIR) + "/tests/foxglove";
  const int port = test_port(0);
  const std::string bridge_err = temp_path("stopping_bridge.err");
  ChildProcess bridge = start_bridge(test_domain(1), port, bridge_err);
  const std::string err = temp_path("connected.err");
  std::optional<support::ChildProcess> client;
  ASSERT_TRUE(eventually(
      [&] {  // the bridge may not listen yet: connect again until advertised
        if (client && !client->exited())
          return read_file(err).find("advertised") != std::string::npos;
        client.emplace(std::vector<std::string>{HELMSMAN_NODE, dir + "/live_view.js",
                                                "ws://127.0.0.1:" + std::to_string(port),
                                                "helmsman/plan_status", "--count", "1000000",
                                                "--timeout", "60"},
                       support::SpawnOptions{"", temp_path("connected.json"), err});
        return false;
      },
      20s))
      << read_file(err) << read_file(bridge_err);
  bridge.signal(SIGTERM);
  EXPECT_EQ(bridge.wait_for_exit(10s), 0) << read_file(bridge_err);
  EXPECT_EQ(client->wait_for_exit(10s), 1);
  EXPECT_NE(read_file(err).find("closed the connection"), std::string::npos) << read_file(err);
}

TEST(Bridge, BadSettingsAndABusyPortExitWithAClearError) {
  const std::string err = temp_path("bad_bridge.err");
  ChildProcess bad({HELMSMAN_BRIDGE, "--set", "port=0", "--run-for", "1"}, err);
  EXPECT_EQ(bad.wait_for_exit(20s), 2);
  EXPECT_NE(read_file(err).find("port"), std::string::npos) << read_file(err);

  const int domain = test_domain(1);
  const int port = test_port(1);
  ChildProcess first = start_bridge(domain, port, temp_path("first_bridge.err"));
  std::this_thread::sleep_for(2s);
  ChildProcess second = start_bridge(domain, port, err);
  EXPECT_EQ(second.wait_for_exit(20s), 1);
  EXPECT_NE(read_file(err).find("cannot listen"), std::string::npos) << read_file(err);
  EXPECT_FALSE(first.exited());
  EXPECT_EQ(first.stop(), 0);
}

}  // namespace
}  // namespace helmsman::test
