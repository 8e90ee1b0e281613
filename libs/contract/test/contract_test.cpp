#include "helmsman/contract/contract.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "helmsman/config/reader.hpp"

namespace hc = helmsman::contract;

namespace {

const char* kMinimal = R"(version: 1
services: [a, b, c]
topics:
  - name: t/one
    type: x::One
    qos: {reliability: reliable, durability: transient_local, history_depth: 1, deadline_s: 0.5}
    publishers: [a]
    subscribers: [b, {service: c, qos: {reliability: best_effort, durability: volatile}}]
)";

TEST(Contract, ParsesTopicsAndOverrides) {
  auto c = hc::parse(kMinimal, "min.yaml");
  ASSERT_EQ(c.topics.size(), 1u);
  const auto& t = c.topic("t/one");
  EXPECT_EQ(t.type, "x::One");
  EXPECT_EQ(c.writer_qos("t/one", "a").durability, hc::Durability::kTransientLocal);
  EXPECT_EQ(c.reader_qos("t/one", "c").reliability, hc::Reliability::kBestEffort);
  EXPECT_EQ(c.reader_qos("t/one", "c").deadline_s, 0.5);  // inherited from the topic
  EXPECT_THROW(c.reader_qos("t/one", "a"), std::out_of_range);
  EXPECT_THROW(c.topic("t/none"), std::out_of_range);
}

TEST(Contract, RejectsUnknownServiceKeyAndDuplicates) {
  std::string bad_service = kMinimal;
  bad_service.replace(bad_service.find("publishers: [a]"), 15, "publishers: [z]");
  EXPECT_THROW(hc::parse(bad_service, "s.yaml"), helmsman::config::ConfigError);
  std::string bad_key = kMinimal;
  bad_key.replace(bad_key.find("history_depth"), 13, "histroy_depth");
  try {
    hc::parse(bad_key, "k.yaml");
    FAIL() << "unknown key accepted";
  } catch (const helmsman::config::ConfigError& e) {
    EXPECT_EQ(e.key(), "topics[0].qos.histroy_depth");
  }
  std::string dup =
      std::string(kMinimal) + std::string(kMinimal).substr(std::string(kMinimal).find("  - name"));
  EXPECT_THROW(hc::parse(dup, "d.yaml"), helmsman::config::ConfigError);
}

TEST(Qos, DdsRequestOfferedRules) {
  hc::Qos strong{hc::Reliability::kReliable,
                 hc::Durability::kTransientLocal,
                 1,
                 0.1,
                 0,
                 hc::Liveliness::kManualByTopic,
                 1.0};
  hc::Qos weak{hc::Reliability::kBestEffort,
               hc::Durability::kVolatile,
               1,
               0.0,
               0,
               hc::Liveliness::kAutomatic,
               0.0};
  EXPECT_TRUE(hc::incompatibilities(strong, weak).empty());
  EXPECT_EQ(hc::incompatibilities(weak, strong).size(), 5u);
  hc::Qos slow = strong;
  slow.deadline_s = 0.2;
  auto why = hc::incompatibilities(slow, strong);
  ASSERT_EQ(why.size(), 1u);
  EXPECT_NE(why[0].find("deadline"), std::string::npos);
}

TEST(EmbeddedContract, EveryPairIsCompatibleAndEveryServiceKnown) {
  const auto& c = hc::embedded();
  EXPECT_GE(c.topics.size(), 10u);
  for (const auto& t : c.topics) {
    EXPECT_FALSE(t.publishers.empty()) << t.name;
    EXPECT_FALSE(t.subscribers.empty()) << t.name;
    for (const auto& p : t.publishers) {
      for (const auto& s : t.subscribers) {
        auto why = hc::incompatibilities(p.qos, s.qos);
        EXPECT_TRUE(why.empty()) << t.name << " " << p.service << "->" << s.service << ": "
                                 << (why.empty() ? "" : why[0]);
      }
    }
  }
}

// Only observers that feed nothing back into the stack (scoring, recording, the live view)
// see the truth.
TEST(EmbeddedContract, GroundTruthOnlyForEvaluationAndRecording) {
  for (const auto& t : hc::embedded().topics) {
    if (t.name.find("/truth/") == std::string::npos) continue;
    for (const auto& s : t.subscribers) {
      EXPECT_TRUE(s.service == "evaluation" || s.service == "recorder" || s.service == "bridge")
          << t.name << ": " << s.service;
    }
  }
}

TEST(EmbeddedContract, CameraFramesStayBestEffortKeepLastOne) {
  // 2 MB frames: reliable or deep history would queue seconds of video behind a slow reader.
  const auto& q = hc::embedded().topic("helmsman/camera_frame").qos;
  EXPECT_EQ(q.reliability, hc::Reliability::kBestEffort);
  EXPECT_EQ(q.history_depth, 1);
}

TEST(TopicNames, VesselIdPlaceholderResolvesAndMatchesOneRosNameSegment) {
  EXPECT_EQ(hc::resolve_name("rt/{vessel_id}/telemetry", "RAS_TN_DB"), "rt/RAS_TN_DB/telemetry");
  EXPECT_EQ(hc::resolve_name("helmsman/mission", "RAS_TN_DB"), "helmsman/mission");
  EXPECT_TRUE(hc::name_matches("rt/{vessel_id}/telemetry", "rt/RAS_TN_OR/telemetry"));
  EXPECT_TRUE(hc::name_matches("helmsman/mission", "helmsman/mission"));
  EXPECT_FALSE(hc::name_matches("rt/{vessel_id}/telemetry", "rt//telemetry"));
  EXPECT_FALSE(hc::name_matches("rt/{vessel_id}/telemetry", "rt/a/b/telemetry"));
  EXPECT_FALSE(hc::name_matches("rt/{vessel_id}/telemetry", "rt/RAS/telemetry/imu"));
  EXPECT_FALSE(hc::valid_vessel_id("9TN"));
  EXPECT_TRUE(hc::valid_vessel_id("_tn9"));
  const auto* t = hc::embedded().match("rt/RAS_TN_DB/telemetry/gnss/fix");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->type, "sensor_msgs::msg::dds_::NavSatFix_");
  EXPECT_EQ(hc::embedded().match("rt/RAS_TN_DB/telemetry/gnss/fix/extra"), nullptr);
}

TEST(EmbeddedContract, TheBoatsRos2TopicsUseRos2NamingAndItsQos) {
  int ros2_topics = 0;
  for (const auto& t : hc::embedded().topics) {
    if (!t.name.starts_with("rt/")) continue;
    ++ros2_topics;
    EXPECT_NE(t.type.find("::msg::dds_::"), std::string::npos) << t.name;
    EXPECT_EQ(t.type.back(), '_') << t.name;
    EXPECT_EQ(t.qos.durability, hc::Durability::kVolatile) << t.name;
    EXPECT_EQ(t.qos.deadline_s, 0.0) << t.name;  // ROS 2's default profile has none
  }
  EXPECT_EQ(ros2_topics, 6);
  const auto& fix = hc::embedded().topic("rt/{vessel_id}/telemetry/gnss/fix").qos;
  EXPECT_EQ(fix.reliability, hc::Reliability::kBestEffort);  // sensor data
  const auto& act = hc::embedded().topic("rt/{vessel_id}/reference/actuation").qos;
  EXPECT_EQ(act.reliability, hc::Reliability::kReliable);
  EXPECT_EQ(act.history_depth, 10);
}

TEST(Readme, TopicTableIsGeneratedFromTheContract) {
  std::ifstream f(HELMSMAN_README);
  ASSERT_TRUE(f) << "cannot open " << HELMSMAN_README;
  std::stringstream s;
  s << f.rdbuf();
  const std::string text = s.str();
  const std::string begin = "<!-- topic-table:begin -->\n", end = "<!-- topic-table:end -->";
  auto b = text.find(begin), e = text.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(text.substr(b + begin.size(), e - b - begin.size()), hc::markdown_table(hc::embedded()))
      << "README topic table is stale: run ./helmsman contract table --update";
}

}  // namespace

TEST(EmbeddedContract, ObserversTakeTheirTopicsCameraFramesOnlyWhenAsked) {
  const auto& c = hc::embedded();
  const auto names = [](const std::vector<const hc::Topic*>& ts) {
    std::vector<std::string> out;
    for (const auto* t : ts) out.push_back(t->name);
    return out;
  };
  const auto all = names(c.observed_by("recorder", {}, false));
  EXPECT_EQ(all.size() + 1, c.subscribed_by("recorder").size());
  EXPECT_EQ(std::count(all.begin(), all.end(), "helmsman/camera_frame"), 0);
  EXPECT_EQ(c.observed_by("recorder", {}, true).size(), c.subscribed_by("recorder").size());
  EXPECT_EQ(names(c.observed_by("bridge", {"helmsman/plan_status"}, false)),
            std::vector<std::string>{"helmsman/plan_status"});
  try {
    c.observed_by("recorder", {"helmsman/nothing"}, false);
    FAIL() << "an unknown topic was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("helmsman/nothing"), std::string::npos);
  }
  EXPECT_THROW(c.observed_by("recorder", {"rt/{vessel_id}/telemetry"}, false),
               std::invalid_argument)
      << "not a topic the contract lists the recorder on";
}
