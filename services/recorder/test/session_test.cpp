#include "session.hpp"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <vector>

namespace helmsman::recorder_service {
namespace {

// Parts kept in memory, readable while the session still writes.
struct Parts {
  std::vector<std::shared_ptr<recording::BufferSink>> sinks;
  PartOpener opener() {
    return [this](int) {
      auto sink = std::make_shared<recording::BufferSink>();
      sinks.push_back(sink);
      struct Shared final : recording::ByteSink {
        std::shared_ptr<recording::BufferSink> to;
        void write(std::span<const std::byte> b) override { to->write(b); }
      };
      auto out = std::make_unique<Shared>();
      out->to = sink;
      return out;
    };
  }
};

const std::vector<TopicSpec> kTopics = {
    {"helmsman/vessel_state", "helmsman::msg::VesselState"},
    {"helmsman/truth/vessels", "helmsman::msg::VesselState"},
    {"helmsman/trajectory", "helmsman::msg::Trajectory"},
};

std::vector<std::byte> cdr(int i) {
  std::vector<std::byte> b = {std::byte{0}, std::byte{1}, std::byte{0}, std::byte{0}};
  for (int k = 0; k < 64; ++k) b.push_back(std::byte(static_cast<unsigned char>(i + k)));
  return b;
}

struct Read {
  std::vector<recording::Schema> schemas;
  std::vector<recording::Channel> channels;
  std::vector<recording::Message> messages;
  recording::ReadSummary summary;
};

Read read(const recording::BufferSink& sink, bool allow_truncated = false) {
  Read r;
  recording::ReadVisitor v;
  v.on_schema = [&](const recording::Schema& s) { r.schemas.push_back(s); };
  v.on_channel = [&](const recording::Channel& c) { r.channels.push_back(c); };
  v.on_message = [&](const recording::Message& m) { r.messages.push_back(m); };
  recording::ReadOptions o;
  o.allow_truncated = allow_truncated;
  r.summary = recording::read_mcap(sink.bytes(), v, o);
  return r;
}

SessionOptions options() {
  SessionOptions o;
  o.writer.chunk_size_bytes = 1 << 20;
  return o;
}

TEST(RecorderSession, OneChannelPerTopicOneSchemaPerTypeAndEveryMessageInOrder) {
  Parts parts;
  Session s(options(), kTopics, "module helmsman { };", parts.opener());
  for (int i = 0; i < 30; ++i) s.record(static_cast<std::size_t>(i % 3), 1000 + i, 900 + i, cdr(i));
  s.close();
  const Read r = read(*parts.sinks.at(0));
  ASSERT_EQ(r.channels.size(), 3u);
  ASSERT_EQ(r.schemas.size(), 2u);
  EXPECT_EQ(r.schemas[0].encoding, "omgidl");
  EXPECT_EQ(r.schemas[0].data, "module helmsman { };");
  EXPECT_EQ(r.channels[2].topic, "helmsman/trajectory");
  EXPECT_EQ(r.channels[2].message_encoding, "cdr");
  ASSERT_EQ(r.messages.size(), 30u);
  std::map<std::uint16_t, std::uint32_t> next_seq;
  for (std::size_t i = 0; i < r.messages.size(); ++i) {
    const auto& m = r.messages[i];
    EXPECT_EQ(m.data, cdr(static_cast<int>(i)));
    EXPECT_EQ(m.log_time_ns, 1000 + i);
    EXPECT_EQ(m.publish_time_ns, 900 + i);
    EXPECT_EQ(m.sequence, next_seq[m.channel_id]++) << "per-topic sequence";
  }
  EXPECT_EQ(s.stats().messages, 30u);
  EXPECT_EQ(s.stats().topics[1].messages, 10u);
}

TEST(RecorderSession, TheOpenChunkReachesTheFileEveryFlushPeriod) {
  Parts parts;
  SessionOptions o = options();
  o.flush_period_s = 1.0;
  Session s(o, kTopics, "", parts.opener());
  s.tick(0);
  for (int i = 0; i < 5; ++i) s.record(0, i, i, cdr(i));
  s.tick(500'000'000);  // 0.5 s: still open
  EXPECT_EQ(read(*parts.sinks[0], true).messages.size(), 0u);
  s.tick(1'000'000'000);
  EXPECT_EQ(read(*parts.sinks[0], true).messages.size(), 5u) << "what a kill would keep";
}

TEST(RecorderSession, SplitsIntoPartsBySizeAndEachPartIsAWholeFile) {
  Parts parts;
  SessionOptions o = options();
  o.writer.chunk_size_bytes = 2048;
  o.split_bytes = 8 * 1024;
  Session s(o, kTopics, "", parts.opener());
  for (int i = 0; i < 600; ++i) s.record(static_cast<std::size_t>(i % 3), i, i, cdr(i));
  s.close();
  ASSERT_GE(parts.sinks.size(), 3u);
  std::size_t total = 0;
  for (const auto& p : parts.sinks) {
    const Read r = read(*p);
    EXPECT_TRUE(r.summary.complete);
    EXPECT_EQ(r.channels.size(), 3u) << "every part declares every channel";
    EXPECT_LT(p->bytes().size(), 8 * 1024 + 4096);
    total += r.messages.size();
  }
  EXPECT_EQ(total, 600u);
  EXPECT_EQ(s.stats().parts, static_cast<int>(parts.sinks.size()));
}

TEST(RecorderSession, SplitsByRecordedTime) {
  Parts parts;
  SessionOptions o = options();
  o.split_s = 10.0;
  Session s(o, kTopics, "", parts.opener());
  for (int i = 0; i < 35; ++i) s.record(0, 5'000'000'000LL + i * 1'000'000'000LL, 0, cdr(i));
  s.close();
  ASSERT_EQ(parts.sinks.size(), 4u);  // 0-9 s, 10-19 s, 20-29 s, 30-34 s
  EXPECT_EQ(read(*parts.sinks[0]).messages.size(), 10u);
  EXPECT_EQ(read(*parts.sinks[3]).messages.size(), 5u);
}

TEST(RecorderSession, IgnoresUnknownTopicsAndSamplesAfterClose) {
  Parts parts;
  Session s(options(), kTopics, "", parts.opener());
  s.record(7, 1, 1, cdr(1));
  s.record(0, -5, -5, cdr(2));  // a clock before the epoch is stamped 0, not wrapped
  s.close();
  s.record(0, 3, 3, cdr(3));
  const Read r = read(*parts.sinks[0]);
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_EQ(r.messages[0].log_time_ns, 0u);
}

TEST(RecorderSession, PartPaths) {
  EXPECT_EQ(part_path("runs/x/recording.mcap", 0), "runs/x/recording.mcap");
  EXPECT_EQ(part_path("runs/x/recording.mcap", 2), "runs/x/recording.2.mcap");
}

}  // namespace
}  // namespace helmsman::recorder_service
