// Contract test 4: the vessel gateway's ROS 2 output (backend ros2), read by Cyclone DDS with
// its own generated C types from idl/ros2/ on the DDS name ROS 2 gives the topic
// (rt/RAS_TN_DB/reference/actuation): a known thruster_command arrives as the lab's
// JointState (five named joints; propellers in rpm, bow normalised, azimuths in rad of whole
// degrees; NaN where a joint has no such field), and when the commands stop the gateway
// sends explicit zeros (angles held) within command_timeout_s plus one period. Prints the
// command -> JointState latency (figures come from runs, not from timed assertions).
#include <gtest/gtest.h>
#include <helmsman/ros2_c/sensor_msgs.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cyclone.hpp"
#include "helmsman/bus/participant.hpp"
#include "process.hpp"
#include "support.hpp"

namespace helmsman::test {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// One JointState as Cyclone decoded it, copied out of the loan.
struct Joints {
  std::vector<std::string> name;
  std::vector<double> position, velocity;
  Clock::time_point at;         // taken by the test
  std::int64_t written_ns = 0;  // the gateway's write (source timestamp, system clock)
};

class CycloneJointReader {
 public:
  explicit CycloneJointReader(int domain) {
    std::string error;
    if (!cyclone::create_loopback_domain(domain, error)) throw std::runtime_error(error);
    participant_ = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
    const auto& t = contract::embedded().topic("rt/{vessel_id}/reference/actuation");
    const std::string name = contract::resolve_name(t.name, "RAS_TN_DB");
    const auto* desc = cyclone::descriptor(t.type);
    if (desc == nullptr) throw std::runtime_error("no Cyclone type for " + t.type);
    topic_ = dds_create_topic(participant_, desc, name.c_str(), nullptr, nullptr);
    auto qos = cyclone::to_cyclone(t.subscribers.front().qos);
    reader_ = dds_create_reader(participant_, topic_, qos.get(), nullptr);
    if (participant_ < 0 || topic_ < 0 || reader_ < 0) {
      throw std::runtime_error("cannot create the Cyclone reader");
    }
  }
  ~CycloneJointReader() { dds_delete(participant_); }

  std::vector<Joints> take() {
    std::vector<Joints> out;
    void* samples[16] = {};
    dds_sample_info_t infos[16];
    const int n = dds_take(reader_, samples, infos, 16, 16);
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* j = static_cast<const sensor_msgs_msg_dds__JointState_*>(samples[i]);
      Joints c;
      for (std::uint32_t k = 0; k < j->name_._length; ++k) c.name.emplace_back(j->name_._buffer[k]);
      c.position.assign(j->position_._buffer, j->position_._buffer + j->position_._length);
      c.velocity.assign(j->velocity_._buffer, j->velocity_._buffer + j->velocity_._length);
      c.at = Clock::now();
      c.written_ns = infos[i].source_timestamp;
      out.push_back(std::move(c));
    }
    if (n > 0) dds_return_loan(reader_, samples, n);
    return out;
  }

 private:
  dds_entity_t participant_ = 0, topic_ = 0, reader_ = 0;
};

std::optional<std::size_t> joint(const Joints& j, const std::string& name) {
  for (std::size_t i = 0; i < j.name.size(); ++i) {
    if (j.name[i] == name) return i;
  }
  return std::nullopt;
}

msg::ThrusterCommand command(double starboard_rps, double port_rps) {
  msg::ThrusterCommand c;
  c.vessel_id("own");
  c.starboard().propeller_speed(starboard_rps);
  c.starboard().angle(0.1);  // 5.7 deg -> 6
  c.port().propeller_speed(port_rps);
  c.port().angle(-0.2);  // -11.5 deg -> -11
  c.bow_pwm(0.5);
  return c;
}

TEST(GatewayRos2Output, CycloneDecodesTheLabsJointStateForAKnownCommand) {
  const int domain = test_domain(0);
  CycloneJointReader cyclone(domain);
  ChildProcess gateway({HELMSMAN_GATEWAY, "--domain", std::to_string(domain), "--set",
                        "backend=ros2", "--log-level", "warn"},
                       temp_path("gw_ros2_stderr.txt"));
  bus::Participant control(on_domain(domain), contract::embedded(), "control", nullptr);
  auto commands = control.writer<msg::ThrusterCommand>("helmsman/thruster_command");
  ASSERT_TRUE(eventually([&] { return commands.matched() > 0; }, 15s))
      << read_file(temp_path("gw_ros2_stderr.txt"));

  // 20 rev/s starboard, 15 rev/s port: 1200 and 900 rpm on the wire.
  std::optional<Joints> seen;
  ASSERT_TRUE(eventually(
      [&] {
        commands.write(command(20.0, 15.0));
        std::this_thread::sleep_for(40ms);
        for (auto& j : cyclone.take()) {
          const auto sb = joint(j, "SB_aft_thruster_propeller");
          if (sb && j.velocity.size() == j.name.size() && j.velocity[*sb] == 1200.0) seen = j;
        }
        return seen.has_value();
      },
      15s))
      << "no JointState with the command's rpm reached Cyclone\n"
      << read_file(temp_path("gw_ros2_stderr.txt"));
  const Joints& j = *seen;
  ASSERT_EQ(j.name.size(), 5u);
  ASSERT_EQ(j.position.size(), 5u);
  const auto ps = joint(j, "PS_aft_thruster_propeller"), bow = joint(j, "BOW_thruster_propeller");
  const auto sb_az = joint(j, "SB_aft_thruster_joint"), ps_az = joint(j, "PS_aft_thruster_joint");
  ASSERT_TRUE(ps && bow && sb_az && ps_az);
  EXPECT_DOUBLE_EQ(j.velocity[*ps], 900.0);
  EXPECT_DOUBLE_EQ(j.velocity[*bow], 0.5);
  EXPECT_NEAR(j.position[*sb_az], 6.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(j.position[*ps_az], -11.0 * M_PI / 180.0, 1e-12);
  EXPECT_TRUE(std::isnan(j.position[*ps]));     // a propeller has no position
  EXPECT_TRUE(std::isnan(j.velocity[*sb_az]));  // an azimuth joint no velocity

  // Each command with its own value, at once (not at the next period): from the command's
  // write to the gateway's JointState write (both stamped by the same system clock, so the
  // test's polling does not count); reported, not timed.
  std::vector<double> latency_ms;
  for (int i = 0; i < 40; ++i) {
    const double rpm = 60.0 * (10.0 + 0.5 * i);
    const std::int64_t sent_ns = dds_time();
    commands.write(command(rpm / 60.0, 15.0));
    const bool arrived = eventually(
        [&] {
          for (auto& z : cyclone.take()) {
            const auto sb = joint(z, "SB_aft_thruster_propeller");
            if (sb && z.velocity[*sb] == rpm) {
              latency_ms.push_back(static_cast<double>(z.written_ns - sent_ns) * 1e-6);
              return true;
            }
          }
          return false;
        },
        3s);
    ASSERT_TRUE(arrived) << "no JointState with " << rpm << " rpm";
    std::this_thread::sleep_for(20ms);
  }
  std::sort(latency_ms.begin(), latency_ms.end());
  std::cout << "thruster_command write -> JointState write: p50 "
            << latency_ms[latency_ms.size() / 2] << " ms, p99 "
            << latency_ms[(latency_ms.size() - 1) * 99 / 100] << " ms (" << latency_ms.size()
            << " commands)\n";

  // The commands stop: zeros (angles held) within 0.25 s + one 0.05 s period (+ slack).
  commands.write(command(20.0, 15.0));
  const auto last = Clock::now();
  std::optional<double> zero_after_s;
  eventually(
      [&] {
        for (auto& z : cyclone.take()) {
          const auto sb = joint(z, "SB_aft_thruster_propeller");
          if (!zero_after_s && sb && z.velocity[*sb] == 0.0 && z.velocity[*ps] == 0.0 &&
              z.velocity[*bow] == 0.0) {
            zero_after_s = std::chrono::duration<double>(z.at - last).count();
            EXPECT_NEAR(z.position[*sb_az], 6.0 * M_PI / 180.0, 1e-12) << "angle not held";
          }
        }
        return zero_after_s.has_value();
      },
      3s);
  ASSERT_TRUE(zero_after_s) << "no zero reference after the commands stopped";
  std::cout << "stale command -> zero JointState after " << *zero_after_s << " s\n";
  EXPECT_GT(*zero_after_s, 0.2);
  EXPECT_LT(*zero_after_s, 0.25 + 0.05 + 0.15);
  EXPECT_EQ(gateway.stop(), 0) << read_file(temp_path("gw_ros2_stderr.txt"));
}

}  // namespace
}  // namespace helmsman::test
