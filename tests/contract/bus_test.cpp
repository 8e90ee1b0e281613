// Contract test 2 (live half): a deliberately incompatible publisher/subscriber pair is
// reported by the real DDS incompatible-QoS events on both sides; plus the bus layer's own
// guarantees (deadline events, typed topic checks, handler faults, full-size camera frames).
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <optional>
#include <vector>

#include "helmsman/bus/participant.hpp"
#include "process.hpp"
#include "samples.hpp"
#include "support.hpp"

namespace helmsman::test {
namespace {

using namespace std::chrono_literals;

// A contract made for these tests, on the real message types.
const char* kTestContract = R"(version: 1
services: [writer_svc, reader_svc]
topics:
  - name: test/incompatible_reliability
    type: helmsman::msg::VesselState
    qos: {reliability: best_effort, durability: volatile, history_depth: 1}
    publishers: [writer_svc]
    subscribers: [{service: reader_svc, qos: {reliability: reliable}}]
  - name: test/incompatible_deadline
    type: helmsman::msg::VesselState
    qos: {reliability: reliable, durability: volatile, history_depth: 1, deadline_s: 0.5}
    publishers: [writer_svc]
    subscribers: [{service: reader_svc, qos: {deadline_s: 0.1}}]
  - name: test/deadline
    type: helmsman::msg::VesselState
    qos: {reliability: reliable, durability: volatile, history_depth: 1, deadline_s: 0.1}
    publishers: [writer_svc]
    subscribers: [reader_svc]
  - name: test/frames
    type: helmsman::msg::CameraFrame
    qos: {reliability: best_effort, durability: volatile, history_depth: 1}
    publishers: [writer_svc]
    subscribers: [reader_svc]
  - name: test/obstacles
    type: helmsman::msg::ObstacleList
    qos: {reliability: reliable, durability: volatile, history_depth: 1}
    publishers: [writer_svc]
    subscribers: [reader_svc]
)";

class EventLog {
 public:
  bus::EventHandler handler() {
    return [this](const bus::Event& e) {
      std::lock_guard lock(m_);
      events_.push_back(e);
    };
  }
  bool wait_for(bus::Event::Kind kind, const std::string& topic, bool writer_side,
                std::chrono::milliseconds timeout, std::string* detail = nullptr) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      {
        std::lock_guard lock(m_);
        for (const auto& e : events_) {
          if (e.kind == kind && e.topic == topic && e.writer_side == writer_side) {
            if (detail) *detail = e.detail;
            return true;
          }
        }
      }
      std::this_thread::sleep_for(20ms);
    }
    return false;
  }

 private:
  std::mutex m_;
  std::vector<bus::Event> events_;
};

// Both sides must have matched, or a volatile sample written now is lost.
template <class W, class R>
bool wait_matched(const W& writer, const R& reader) {
  const auto end = std::chrono::steady_clock::now() + 10s;
  while (std::chrono::steady_clock::now() < end) {
    if (writer.matched() > 0 && reader.matched() > 0) return true;
    std::this_thread::sleep_for(10ms);
  }
  return false;
}

class Bus : public ::testing::Test {
 protected:
  Bus() : contract_(contract::parse(kTestContract, "test contract")) {
    cfg_.domain = test_domain(0);
  }
  contract::Contract contract_;
  bus::ParticipantConfig cfg_;
  EventLog writer_events_, reader_events_;
};

TEST_F(Bus, IncompatibleReliabilityRaisesEventsOnBothSides) {
  bus::Participant w(cfg_, contract_, "writer_svc", writer_events_.handler());
  bus::Participant r(cfg_, contract_, "reader_svc", reader_events_.handler());
  auto writer = w.writer<msg::VesselState>("test/incompatible_reliability");
  auto reader =
      r.reader<msg::VesselState>("test/incompatible_reliability", [](const auto&, const auto&) {});
  std::string policy;
  EXPECT_TRUE(writer_events_.wait_for(bus::Event::Kind::kIncompatibleQos,
                                      "test/incompatible_reliability", true, 10s, &policy));
  EXPECT_EQ(policy, "reliability");
  EXPECT_TRUE(reader_events_.wait_for(bus::Event::Kind::kIncompatibleQos,
                                      "test/incompatible_reliability", false, 10s, &policy));
  EXPECT_EQ(policy, "reliability");
  EXPECT_EQ(writer.matched(), 0);
  EXPECT_EQ(reader.matched(), 0);
}

TEST_F(Bus, IncompatibleDeadlineRaisesEvent) {
  bus::Participant w(cfg_, contract_, "writer_svc", writer_events_.handler());
  bus::Participant r(cfg_, contract_, "reader_svc", reader_events_.handler());
  auto writer = w.writer<msg::VesselState>("test/incompatible_deadline");
  auto reader =
      r.reader<msg::VesselState>("test/incompatible_deadline", [](const auto&, const auto&) {});
  std::string policy;
  EXPECT_TRUE(reader_events_.wait_for(bus::Event::Kind::kIncompatibleQos,
                                      "test/incompatible_deadline", false, 10s, &policy));
  EXPECT_EQ(policy, "deadline");
}

TEST_F(Bus, SilentWriterTriggersDeadlineMissedOnBothSides) {
  bus::Participant w(cfg_, contract_, "writer_svc", writer_events_.handler());
  bus::Participant r(cfg_, contract_, "reader_svc", reader_events_.handler());
  auto writer = w.writer<msg::VesselState>("test/deadline");
  std::atomic<int> received{0};
  auto reader =
      r.reader<msg::VesselState>("test/deadline", [&](const auto&, const auto&) { ++received; });
  ASSERT_TRUE(wait_matched(writer, reader));
  ASSERT_TRUE(writer.write(full_vessel_state()));  // then nothing: the deadline must fire
  EXPECT_TRUE(
      reader_events_.wait_for(bus::Event::Kind::kDeadlineMissed, "test/deadline", false, 5s));
  EXPECT_TRUE(
      writer_events_.wait_for(bus::Event::Kind::kDeadlineMissed, "test/deadline", true, 5s));
  EXPECT_EQ(received.load(), 1);
}

TEST_F(Bus, RejectsWrongTypeUnknownTopicAndWrongSide) {
  bus::Participant w(cfg_, contract_, "writer_svc", nullptr);
  EXPECT_THROW(w.writer<msg::ThrusterCommand>("test/deadline"), std::invalid_argument);
  EXPECT_THROW(w.writer<msg::VesselState>("test/nope"), std::invalid_argument);
  EXPECT_THROW(w.reader<msg::VesselState>("test/deadline", [](const auto&, const auto&) {}),
               std::invalid_argument);
  bus::ParticipantConfig bad = cfg_;
  bad.domain = 500;
  EXPECT_THROW(bus::Participant(bad, contract_, "writer_svc", nullptr), std::invalid_argument);
  bad = cfg_;
  bad.peers = {"not-an-ip"};
  EXPECT_THROW(bus::Participant(bad, contract_, "writer_svc", nullptr), std::invalid_argument);
}

TEST_F(Bus, ThrowingHandlerIsReportedNotFatal) {
  bus::Participant w(cfg_, contract_, "writer_svc", nullptr);
  bus::Participant r(cfg_, contract_, "reader_svc", reader_events_.handler());
  auto writer = w.writer<msg::VesselState>("test/deadline");
  auto reader = r.reader<msg::VesselState>(
      "test/deadline", [](const auto&, const auto&) { throw std::runtime_error("bad sample"); });
  ASSERT_TRUE(wait_matched(writer, reader));
  writer.write(full_vessel_state());
  std::string detail;
  EXPECT_TRUE(reader_events_.wait_for(bus::Event::Kind::kHandlerError, "test/deadline", false, 5s,
                                      &detail));
  EXPECT_EQ(detail, "bad sample");
}

TEST_F(Bus, FullSizeCameraFrameArrivesIntact) {
  bus::Participant w(cfg_, contract_, "writer_svc", nullptr);
  bus::Participant r(cfg_, contract_, "reader_svc", nullptr);
  auto writer = w.writer<msg::CameraFrame>("test/frames");
  std::mutex m;
  std::optional<msg::CameraFrame> got;
  auto reader = r.reader<msg::CameraFrame>("test/frames", [&](const auto& f, const auto&) {
    std::lock_guard lock(m);
    got = f;
  });
  const auto sent = full_camera_frame(848, 480);
  const auto end = std::chrono::steady_clock::now() + 15s;
  while (std::chrono::steady_clock::now() < end) {
    if (reader.matched() > 0) writer.write(sent);
    std::this_thread::sleep_for(100ms);
    std::lock_guard lock(m);
    if (got) break;
  }
  std::lock_guard lock(m);
  ASSERT_TRUE(got.has_value()) << "no 848x480 frame arrived";
  EXPECT_EQ(got->depth_mm().size(), 848u * 480u);
  EXPECT_TRUE(*got == sent);
}

}  // namespace
}  // namespace helmsman::test

namespace helmsman::test {
namespace {

using namespace std::chrono_literals;

msg::ObstacleList obstacles(std::size_t count, std::size_t id_length = 4) {
  msg::ObstacleList list;
  list.source_id("perception");
  for (std::size_t i = 0; i < count; ++i) {
    msg::Obstacle o;
    o.id(std::string(id_length, 'a'));
    list.obstacles().push_back(o);
  }
  return list;
}

// What the reader's handler received, by obstacle count.
struct Received {
  std::mutex m;
  std::vector<std::size_t> counts;
  std::size_t last() {
    std::lock_guard lock(m);
    return counts.empty() ? 0 : counts.back();
  }
};

TEST_F(Bus, OversizedSampleIsRefusedByTheWriter) {
  bus::Participant w(cfg_, contract_, "writer_svc", writer_events_.handler());
  bus::Participant r(cfg_, contract_, "reader_svc", nullptr);
  auto writer = w.writer<msg::ObstacleList>("test/obstacles");
  Received got;
  auto reader = r.reader<msg::ObstacleList>("test/obstacles", [&](const auto& l, const auto&) {
    std::lock_guard lock(got.m);
    got.counts.push_back(l.obstacles().size());
  });
  ASSERT_TRUE(wait_matched(writer, reader));
  EXPECT_FALSE(writer.write(obstacles(msg::MAX_OBSTACLES + 1)));
  std::string detail;
  EXPECT_TRUE(
      writer_events_.wait_for(bus::Event::Kind::kOversized, "test/obstacles", true, 2s, &detail));
  EXPECT_EQ(detail, "obstacles: 65 > 64");
  EXPECT_FALSE(writer.write(obstacles(1, msg::MAX_STRING_LENGTH + 1)));  // one id too long
  // At the bound it is written and arrives (so the refusals above are the bounds').
  EXPECT_TRUE(writer.write(obstacles(msg::MAX_OBSTACLES, msg::MAX_STRING_LENGTH)));
  ASSERT_TRUE(eventually([&] { return got.last() == msg::MAX_OBSTACLES; }, 5s));
  std::lock_guard lock(got.m);
  EXPECT_EQ(got.counts.size(), 1u) << "an oversized sample reached the reader";
}

TEST_F(Bus, OversizedSampleFromAnotherWriterIsDroppedByTheReader) {
  // A writer that does not check (the bytes of 65 obstacles through a serialized endpoint,
  // as any other DDS implementation could send them).
  bus::Participant w(cfg_, contract_, "writer_svc", nullptr);
  bus::Participant r(cfg_, contract_, "reader_svc", reader_events_.handler());
  auto writer = w.serialized_writer("test/obstacles");
  Received got;
  auto reader = r.reader<msg::ObstacleList>("test/obstacles", [&](const auto& l, const auto&) {
    std::lock_guard lock(got.m);
    got.counts.push_back(l.obstacles().size());
  });
  ASSERT_TRUE(wait_matched(writer, reader));
  auto bytes_of = [](msg::ObstacleList list) {
    msg::ObstacleListPubSubType type;
    eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&list)());
    EXPECT_TRUE(type.serialize(&list, &payload));
    return bus::SerializedSample{{payload.data, payload.data + payload.length}};
  };
  EXPECT_TRUE(writer.write(bytes_of(obstacles(msg::MAX_OBSTACLES + 1))));
  std::string detail;
  EXPECT_TRUE(
      reader_events_.wait_for(bus::Event::Kind::kOversized, "test/obstacles", false, 5s, &detail));
  EXPECT_EQ(detail, "obstacles: 65 > 64");
  EXPECT_TRUE(writer.write(bytes_of(obstacles(3))));
  ASSERT_TRUE(eventually([&] { return got.last() == 3; }, 5s));
  std::lock_guard lock(got.m);
  EXPECT_EQ(got.counts.size(), 1u) << "the oversized sample reached the handler";
}

}  // namespace
}  // namespace helmsman::test

namespace helmsman::test {
namespace {

TEST(Bounds, FitStringCutsFreeTextToTheStringBound) {
  EXPECT_EQ(bus::fit_string("short"), "short");
  const std::string cut = bus::fit_string(std::string(600, 'y'));
  EXPECT_EQ(cut.size(), msg::MAX_STRING_LENGTH);
  EXPECT_TRUE(cut.ends_with("..."));
  msg::PlanStatus p;
  p.message(cut);
  EXPECT_EQ(bus::bound_violation(p), "");
  p.message(std::string(msg::MAX_STRING_LENGTH + 1, 'y'));
  EXPECT_EQ(bus::bound_violation(p), "message: 257 > 256");
}

}  // namespace
}  // namespace helmsman::test
