// helmsman-bridge over real DDS and a real WebSocket: an independent Foxglove client
// (@foxglove/ws-protocol's FoxgloveClient, tests/foxglove/live_view.js) connects, receives
// the advertisement of the contract topics, sends bad input, subscribes to plan_status and
// vessel_state and decodes the messages with @foxglove/omgidl-serialization from the
// advertised schema; the decoded values are the full samples the test published
// (tests/contract/samples.cpp), and the bridge answered the bad input with error statuses.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cfloat>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "helmsman/bus/participant.hpp"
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
  EXPECT_EQ(r["channels"].size(), offered.size() - 1) << "every topic of the bridge but camera";
  for (const auto& c : r["channels"]) {
    EXPECT_EQ(c["encoding"], "cdr");
    EXPECT_EQ(c["schemaEncoding"], "omgidl");
    EXPECT_EQ(c["schemaName"], contract().topic(c["topic"].get<std::string>()).type);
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
