// helmsman-recorder over real DDS: every contract topic published by the test (one full
// sample per type, from tests/contract/samples.cpp) lands in an MCAP file that an
// independent reader (@mcap/core + @foxglove/omgidl-serialization, tests/mcap/read_mcap.js)
// opens through its summary, checks (CRCs) and decodes to the published values. A killed
// recorder leaves every flushed chunk readable.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "helmsman/bus/participant.hpp"
#include "helmsman/recording/mcap.hpp"
#include "process.hpp"
#include "samples.hpp"
#include "support.hpp"

namespace helmsman::test {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

const contract::Contract& contract() { return contract::embedded(); }

ChildProcess start_recorder(int domain, const std::string& out, const std::string& err) {
  return ChildProcess({HELMSMAN_RECORDER, "--domain", std::to_string(domain), "--set",
                       "output=" + out, "--set", "flush_period_s=0.2", "--set", "camera=true"},
                      err);
}

// The publishers of the test: one participant per contract publisher role it needs.
struct Publishers {
  explicit Publishers(int domain)
      : simulator(on_domain(domain), contract(), "simulator", {}),
        control(on_domain(domain), contract(), "control", {}),
        guidance(on_domain(domain), contract(), "guidance", {}),
        perception(on_domain(domain), contract(), "perception", {}) {}
  bus::Participant simulator, control, guidance, perception;
};

// A matched reader, and then a second for discovery to finish: matched() also counts a
// reader of another test that drew the same domain, so it alone does not prove the recorder
// sees the writer yet.
template <class T>
bool matched(bus::Writer<T>& w) {
  const bool ok = eventually([&] { return w.matched() > 0; }, 15s);
  std::this_thread::sleep_for(1s);
  return ok;
}

json read_independently(const std::string& file) {
  const std::string out = temp_path("read_mcap.json");
  const std::string err = temp_path("read_mcap.err");
  const std::string script = std::string(HELMSMAN_SOURCE_DIR) + "/tests/mcap/read_mcap.js";
  if (!std::filesystem::exists(std::string(HELMSMAN_SOURCE_DIR) + "/tests/mcap/node_modules")) {
    ADD_FAILURE() << "tests/mcap/node_modules missing: run ./helmsman setup (npm ci there)";
    return {};
  }
  support::ChildProcess node({HELMSMAN_NODE, script, file}, support::SpawnOptions{"", out, err});
  const int code = node.wait_for_exit(60s);
  EXPECT_EQ(code, 0) << read_file(err);
  return code == 0 ? json::parse(read_file(out)) : json{};
}

std::vector<json> values_on(const json& r, const std::string& topic) {
  std::vector<json> out;
  for (const auto& m : r["messages"]) {
    if (m["topic"] == topic) out.push_back(m["value"]);
  }
  return out;
}

TEST(Recorder, EveryTopicDecodesIndependentlyToWhatWasPublished) {
  const int domain = test_domain(0);
  const std::string file = temp_path("all_topics.mcap");
  std::filesystem::remove(file);
  ChildProcess recorder = start_recorder(domain, file, temp_path("recorder.err"));
  {
    Publishers p(domain);
    auto state = p.simulator.writer<msg::VesselState>("helmsman/vessel_state");
    auto mission = p.simulator.writer<msg::Mission>("helmsman/mission");
    auto camera = p.simulator.writer<msg::CameraFrame>("helmsman/camera_frame");
    auto truth = p.simulator.writer<msg::ObstacleList>("helmsman/truth/obstacles");
    auto command = p.control.writer<msg::ThrusterCommand>("helmsman/thruster_command");
    auto force = p.control.writer<msg::GeneralizedForce>("helmsman/force_command");
    auto control_status = p.control.writer<msg::ControlStatus>("helmsman/control_status");
    auto plan = p.guidance.writer<msg::Trajectory>("helmsman/trajectory");
    auto plan_status = p.guidance.writer<msg::PlanStatus>("helmsman/plan_status");
    auto obstacles = p.perception.writer<msg::ObstacleList>("helmsman/obstacles");
    ASSERT_TRUE(matched(state) && matched(mission) && matched(camera) && matched(truth) &&
                matched(command) && matched(force) && matched(control_status) && matched(plan) &&
                matched(plan_status) && matched(obstacles))
        << read_file(temp_path("recorder.err"));
    for (int i = 0; i < 20; ++i) {
      msg::VesselState s = full_vessel_state();
      s.pose().x(static_cast<double>(i));
      state.write(s);
      std::this_thread::sleep_for(5ms);  // best effort, depth 1: give the reader time
    }
    mission.write(full_mission());
    camera.write(full_camera_frame(64, 48));
    truth.write(full_obstacle_list());
    command.write(full_thruster_command());
    force.write(full_generalized_force());
    control_status.write(full_control_status());
    plan.write(full_trajectory());
    plan_status.write(full_plan_status());
    obstacles.write(full_obstacle_list());
    std::this_thread::sleep_for(1s);
  }
  recorder.signal(SIGTERM);
  ASSERT_EQ(recorder.wait_for_exit(20s), 0) << read_file(temp_path("recorder.err"));

  const json r = read_independently(file);
  ASSERT_FALSE(r.is_null());
  EXPECT_EQ(r["header"]["library"], "helmsman");
  EXPECT_EQ(r["compressions"], json::array({"zstd"}));
  std::map<std::string, int> counts;
  for (const auto& c : r["channels"]) {
    EXPECT_EQ(c["messageEncoding"], "cdr");
    EXPECT_EQ(c["schemaEncoding"], "omgidl");
    EXPECT_EQ(c["schemaName"], contract().topic(c["topic"].get<std::string>()).type);
    counts[c["topic"]] = c["count"];
  }
  EXPECT_EQ(counts.size(), contract().subscribed_by("recorder").size())
      << "a channel per topic the contract lists the recorder on";
  EXPECT_GE(counts.size(), 12u) << "every helmsman topic";
  EXPECT_GE(counts["helmsman/vessel_state"], 1) << "best effort: some of the 20";
  for (const char* t : {"helmsman/mission", "helmsman/trajectory", "helmsman/plan_status",
                        "helmsman/obstacles", "helmsman/thruster_command"}) {
    EXPECT_EQ(counts[t], 1) << t;
  }
  const auto message_count = std::stoull(r["statistics"]["messageCount"].get<std::string>());
  EXPECT_EQ(r["streamMessages"].get<std::uint64_t>(), message_count);

  const auto states = values_on(r, "helmsman/vessel_state");
  ASSERT_FALSE(states.empty());
  const json& s = states.back();
  EXPECT_EQ(s["vessel_id"], "own");
  const double x = s["pose"]["x"].get<double>();
  EXPECT_TRUE(x >= 0 && x <= 19 && x == std::floor(x)) << x;
  EXPECT_EQ(s["pose"]["y"].get<double>(), -DBL_MAX);
  EXPECT_EQ(s["pose"]["psi"].get<double>(), -3.141592653589793);
  EXPECT_EQ(s["u"].get<double>(), DBL_MIN);
  EXPECT_EQ(s["v"].get<double>(), -1e-300);
  EXPECT_EQ(s["r"].get<double>(), 0.123456789012345);
  EXPECT_EQ(s["valid_mask"].get<std::uint64_t>(), 0x80000003u);
  EXPECT_EQ(s["header"]["frame_id"], "ned");
  EXPECT_EQ(s["header"]["stamp_ns"], std::to_string(std::numeric_limits<std::int64_t>::max() - 7));
  EXPECT_EQ(s["header"]["seq"], std::to_string(std::numeric_limits<std::uint64_t>::max() - 3));

  const json m = values_on(r, "helmsman/mission").at(0);
  EXPECT_EQ(m["mission_id"], full_mission().mission_id()) << "long UTF-8 text";
  EXPECT_EQ(m["waypoints"].size(), 5u);
  EXPECT_EQ(m["goal"]["y"], 17.5);
  const json t = values_on(r, "helmsman/trajectory").at(0);
  ASSERT_EQ(t["points"].size(), 121u);
  EXPECT_EQ(t["points"][120]["heading"].get<double>(), full_trajectory().points()[120].heading());
  const json c = values_on(r, "helmsman/thruster_command").at(0);
  EXPECT_EQ(c["port"]["propeller_speed"], -60.0);
  EXPECT_EQ(c["hold"], true);
  const json o = values_on(r, "helmsman/obstacles").at(0);
  ASSERT_EQ(o["obstacles"].size(), 7u);
  EXPECT_EQ(o["obstacles"][6]["id"], "track-6");
  EXPECT_EQ(o["obstacles"][6]["covariance"][15].get<double>(), 7.5 - 6);
  const json f = values_on(r, "helmsman/camera_frame").at(0);
  EXPECT_EQ(f["color_rgb8"].size(), 64u * 48u * 3u);
  EXPECT_EQ(f["depth_mm"][100], 700);
  const json p = values_on(r, "helmsman/plan_status").at(0);
  EXPECT_EQ(p["formulation"], "continuous");
  EXPECT_EQ(p["variables"], 4294967295u);

  // Our own reader agrees on the count and finds the file whole.
  std::ifstream in(file, std::ios::binary);
  const auto ours = recording::read_mcap(in, {});
  EXPECT_TRUE(ours.complete);
  EXPECT_EQ(ours.messages, message_count);
}

// The messages of one topic, in file order (allow_truncated: a file left by a kill).
std::vector<recording::Message> messages_on(const std::string& file, const std::string& topic,
                                            bool allow_truncated = false) {
  std::map<std::uint16_t, std::string> topics;
  std::vector<recording::Message> out;
  recording::ReadVisitor v;
  v.on_channel = [&](const recording::Channel& c) { topics[c.id] = c.topic; };
  v.on_message = [&](const recording::Message& m) {
    if (topics[m.channel_id] == topic) out.push_back(m);
  };
  std::ifstream in(file, std::ios::binary);
  recording::ReadOptions options;
  options.allow_truncated = allow_truncated;
  recording::read_mcap(in, v, options);
  return out;
}

TEST(Recorder, AKilledRecorderLeavesEveryFlushedChunkReadable) {
  const int domain = test_domain(1);
  const std::string file = temp_path("killed.mcap");
  std::filesystem::remove(file);
  ChildProcess recorder = start_recorder(domain, file, temp_path("killed.err"));
  // plan_status: reliable with depth 10, so every sample reaches the recorder.
  bus::Participant planner(on_domain(domain), contract(), "guidance", {});
  auto status = planner.writer<msg::PlanStatus>("helmsman/plan_status");
  ASSERT_TRUE(matched(status)) << read_file(temp_path("killed.err"));
  for (int i = 0; i < 10; ++i) {
    msg::PlanStatus p = full_plan_status();
    p.plan_id(static_cast<std::uint64_t>(i));
    status.write(p);
    std::this_thread::sleep_for(20ms);
  }
  std::this_thread::sleep_for(1500ms);  // several flush periods (0.2 s)
  recorder.signal(SIGKILL);
  recorder.wait_for_exit(10s);

  std::ifstream strict(file, std::ios::binary);
  EXPECT_THROW(recording::read_mcap(strict, {}), recording::McapError) << "not closed";
  std::ifstream in(file, std::ios::binary);
  recording::ReadOptions lenient;
  lenient.allow_truncated = true;
  EXPECT_FALSE(recording::read_mcap(in, {}, lenient).complete);
  EXPECT_EQ(messages_on(file, "helmsman/plan_status", true).size(), 10u)
      << "every sample sent before the last flush";
}

double span_s(const std::vector<recording::Message>& m) {
  return m.size() < 2 ? 0.0
                      : static_cast<double>(m.back().log_time_ns - m.front().log_time_ns) * 1e-9;
}

// Record, replay onto another domain, record again: the same bytes, the same spacing.
TEST(Replay, PublishesTheRecordingAgainAsItWasOnTheWire) {
  const int domain = test_domain(0);
  const std::string original = temp_path("original.mcap");
  const std::string again = temp_path("replayed.mcap");
  {
    ChildProcess recorder = start_recorder(domain, original, temp_path("original.err"));
    bus::Participant sim(on_domain(domain), contract(), "simulator", {});
    bus::Participant planner(on_domain(domain), contract(), "guidance", {});
    auto state = sim.writer<msg::VesselState>("helmsman/vessel_state");
    auto plan = planner.writer<msg::Trajectory>("helmsman/trajectory");
    ASSERT_TRUE(matched(state) && matched(plan));
    for (int i = 0; i < 25; ++i) {
      msg::VesselState s = full_vessel_state();
      s.pose().x(i);
      state.write(s);
      if (i % 5 == 0) plan.write(full_trajectory());
      std::this_thread::sleep_for(20ms);
    }
    std::this_thread::sleep_for(300ms);
    recorder.signal(SIGTERM);
    ASSERT_EQ(recorder.wait_for_exit(20s), 0);
  }
  const int other = test_domain(1);
  ChildProcess recorder = start_recorder(other, again, temp_path("replayed.err"));
  std::this_thread::sleep_for(1s);  // the recorder's readers exist before replay waits
  const std::string out = temp_path("replay.json");
  support::ChildProcess replay(
      {HELMSMAN_REPLAY, original, "--domain", std::to_string(other), "--wait", "5", "--json"},
      support::SpawnOptions{"", out, temp_path("replay.err")});
  ASSERT_EQ(replay.wait_for_exit(60s), 0) << read_file(temp_path("replay.err"));
  std::this_thread::sleep_for(500ms);
  recorder.signal(SIGTERM);
  ASSERT_EQ(recorder.wait_for_exit(20s), 0);

  const auto report = json::parse(read_file(out));
  const auto plans_before = messages_on(original, "helmsman/trajectory");
  const auto plans_after = messages_on(again, "helmsman/trajectory");
  EXPECT_EQ(report["topics"]["helmsman/trajectory"], plans_before.size());
  ASSERT_EQ(plans_after.size(), plans_before.size()) << "reliable: every plan again";
  for (std::size_t i = 0; i < plans_after.size(); ++i) {
    EXPECT_EQ(plans_after[i].data, plans_before[i].data) << "plan " << i;
  }
  const auto states_before = messages_on(original, "helmsman/vessel_state");
  const auto states_after = messages_on(again, "helmsman/vessel_state");
  ASSERT_FALSE(states_after.empty()) << "best effort: some of them";
  for (const auto& m : states_after) {
    EXPECT_NE(std::find_if(states_before.begin(), states_before.end(),
                           [&](const auto& b) { return b.data == m.data; }),
              states_before.end());
  }
  EXPECT_NEAR(span_s(plans_after), span_s(plans_before), 0.3) << "the recorded timing";
}

TEST(Recorder, BadSettingsExitWithAClearError) {
  const std::string err = temp_path("bad.err");
  ChildProcess bad({HELMSMAN_RECORDER, "--set", "compression=bz2", "--run-for", "1"}, err);
  EXPECT_EQ(bad.wait_for_exit(20s), 2);
  EXPECT_NE(read_file(err).find("compression"), std::string::npos) << read_file(err);
  ChildProcess unknown(
      {HELMSMAN_RECORDER, "--domain", std::to_string(test_domain(1)), "--set",
       "topics=[helmsman/nothing]", "--set", "output=" + temp_path("x.mcap"), "--run-for", "2"},
      err);
  EXPECT_NE(unknown.wait_for_exit(20s), 0);
  EXPECT_NE(read_file(err).find("helmsman/nothing"), std::string::npos) << read_file(err);
}

}  // namespace
}  // namespace helmsman::test
