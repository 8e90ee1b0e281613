// Contract test 1: for every topic, a sample with every field set goes from a Fast DDS writer
// to a Cyclone DDS reader (Cyclone's own generated C types, helmsman-ddscheck echo) and from
// a Cyclone DDS writer back to a Fast DDS reader, and arrives with equal values.
#include <gtest/gtest.h>

#include <mutex>
#include <optional>

#include "helmsman/bus/participant.hpp"
#include "process.hpp"
#include "samples.hpp"

namespace helmsman::test {
namespace {

using namespace std::chrono_literals;

template <class Pred>
bool wait_until(Pred pred, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(20ms);
  }
  return pred();
}

class Interop : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    echo_.emplace(std::vector<std::string>{HELMSMAN_DDSCHECK, "echo", "--from",
                                           std::to_string(from_), "--to", std::to_string(to_),
                                           "--duration", "120"});
    ASSERT_TRUE(echo_->started());
  }
  void TearDown() override { EXPECT_EQ(echo_->stop(), 0) << "ddscheck echo did not exit cleanly"; }

  template <class T>
  void round_trip(const T& sent) {
    const auto& topic = contract::embedded().topic(GetParam());
    bus::ParticipantConfig a_cfg, b_cfg;
    a_cfg.domain = from_;
    b_cfg.domain = to_;
    bus::Participant a(a_cfg, contract::embedded(), topic.publishers.front().service, nullptr);
    bus::Participant b(b_cfg, contract::embedded(), topic.subscribers.front().service, nullptr);
    std::mutex m;
    std::optional<T> got;
    // The ROS 2 topics under the lab's VESSEL_ID, as ddscheck echo names them.
    const std::string name = contract::resolve_name(topic.name, contract::kLabVesselId);
    auto writer = a.writer<T>(topic.name, name);
    auto reader = b.reader<T>(topic.name, name, [&](const T& s, const bus::SampleMeta&) {
      std::lock_guard lock(m);
      got = s;
    });
    ASSERT_TRUE(wait_until([&] { return writer.matched() > 0 && reader.matched() > 0; }, 15s))
        << "no match: Fast DDS writer " << writer.matched() << ", reader " << reader.matched();
    // Best-effort topics may drop a sample: resend until one arrives.
    bool arrived = wait_until(
        [&] {
          writer.write(sent);
          std::this_thread::sleep_for(50ms);
          std::lock_guard lock(m);
          return got.has_value();
        },
        10s);
    ASSERT_TRUE(arrived) << "nothing came back through Cyclone DDS on " << topic.name;
    std::lock_guard lock(m);
    EXPECT_TRUE(*got == sent) << "values changed on the way through Cyclone DDS on " << topic.name;
  }

  const int from_ = test_domain(0);
  const int to_ = test_domain(1);
  std::optional<ChildProcess> echo_;
};

TEST_P(Interop, FastDdsToCycloneAndBackKeepsEveryField) {
  const std::string type = contract::embedded().topic(GetParam()).type;
  if (type == "helmsman::msg::VesselState") return round_trip(full_vessel_state());
  if (type == "helmsman::msg::ThrusterCommand") return round_trip(full_thruster_command());
  if (type == "helmsman::msg::GeneralizedForce") return round_trip(full_generalized_force());
  if (type == "helmsman::msg::Mission") return round_trip(full_mission());
  if (type == "helmsman::msg::Trajectory") return round_trip(full_trajectory());
  if (type == "helmsman::msg::PlanStatus") return round_trip(full_plan_status());
  if (type == "helmsman::msg::ObstacleList") return round_trip(full_obstacle_list());
  // Full 848x480 frames stay on Fast DDS shared memory (see bus_test); a small frame checks
  // the encoding of every field across vendors without loopback UDP buffer limits.
  if (type == "helmsman::msg::CameraFrame") return round_trip(full_camera_frame(64, 48));
  if (type == "helmsman::msg::ServiceStatus") return round_trip(full_service_status());
  if (type == "helmsman::msg::ControlStatus") return round_trip(full_control_status());
  if (type == "sensor_msgs::msg::dds_::JointState_") return round_trip(full_joint_state());
  if (type == "sensor_msgs::msg::dds_::NavSatFix_") return round_trip(full_navsatfix());
  if (type == "sensor_msgs::msg::dds_::Imu_") return round_trip(full_imu());
  if (type == "std_msgs::msg::dds_::Float32_") return round_trip(full_float32());
  if (type == "std_msgs::msg::dds_::Float32MultiArray_")
    return round_trip(full_float32_multiarray());
  FAIL() << "no sample for type " << type << ": add one to tests/contract/samples.cpp";
}

std::vector<std::string> topic_names() {
  std::vector<std::string> names;
  for (const auto& t : contract::embedded().topics) names.push_back(t.name);
  return names;
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = info.param;
  for (char& c : n) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return n;
}

INSTANTIATE_TEST_SUITE_P(EveryTopic, Interop, ::testing::ValuesIn(topic_names()), test_name);

}  // namespace
}  // namespace helmsman::test
