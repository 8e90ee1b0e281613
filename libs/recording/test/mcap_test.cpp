#include "helmsman/recording/mcap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace helmsman::recording {
namespace {

std::vector<std::byte> payload(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::byte> out(n);
  // Half random, half repeating: compressible enough for zstd/lz4 to matter.
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = std::byte(i % 2 == 0 ? static_cast<unsigned char>(rng())
                                  : static_cast<unsigned char>(i % 7));
  }
  return out;
}

struct Recorded {
  std::vector<Schema> schemas;
  std::vector<Channel> channels;
  std::vector<Message> messages;
  ReadSummary summary;
};

// The offset of the last occurrence of needle in bytes (needle must occur).
std::size_t last_offset(const std::vector<std::byte>& bytes, std::span<const std::byte> needle) {
  const auto it = std::find_end(bytes.begin(), bytes.end(), needle.begin(), needle.end());
  EXPECT_NE(it, bytes.end());
  return static_cast<std::size_t>(it - bytes.begin());
}

Recorded read_all(const std::vector<std::byte>& bytes, ReadOptions options = {}) {
  Recorded r;
  ReadVisitor v{.on_schema = [&](const Schema& s) { r.schemas.push_back(s); },
                .on_channel = [&](const Channel& c) { r.channels.push_back(c); },
                .on_message = [&](const Message& m) { r.messages.push_back(m); },
                .on_statistics = {}};
  r.summary = read_mcap(bytes, v, options);
  return r;
}

// A writer with two schemas and three channels; messages() writes n of them.
struct Fixture {
  explicit Fixture(WriterOptions options) : writer(sink, std::move(options)) {
    const auto state = writer.add_schema("helmsman::msg::VesselState", "omgidl", "struct A {};");
    const auto plan = writer.add_schema("helmsman::msg::Trajectory", "omgidl", "struct B {};");
    channels = {writer.add_channel(state, "helmsman/vessel_state", "cdr"),
                writer.add_channel(plan, "helmsman/trajectory", "cdr", {{"qos", "reliable"}}),
                writer.add_channel(state, "helmsman/truth/vessels", "cdr")};
  }
  void messages(int n) {
    for (int i = 0; i < n; ++i) {
      const auto data = payload(40 + (i * 37) % 900, static_cast<unsigned>(i));
      const auto ch = channels[static_cast<std::size_t>(i) % channels.size()];
      writer.write(ch, static_cast<std::uint32_t>(i), 1'000'000'000ull + 10'000'000ull * i,
                   1'000'000'000ull + 10'000'000ull * i - 5, data);
      written.push_back(data);
    }
  }
  BufferSink sink;
  McapWriter writer;
  std::vector<std::uint16_t> channels;
  std::vector<std::vector<std::byte>> written;
};

WriterOptions options(Compression c, std::uint64_t chunk_size_bytes = 1u << 20) {
  WriterOptions o;
  o.compression = c;
  o.chunk_size_bytes = chunk_size_bytes;
  return o;
}

class RoundTrip : public ::testing::TestWithParam<Compression> {};

TEST_P(RoundTrip, ReadsBackEveryMessageSchemaAndChannelWithTheSummary) {
  Fixture f(options(GetParam(), 8 * 1024));
  f.messages(300);
  f.writer.close();
  const Recorded r = read_all(f.sink.bytes());

  EXPECT_TRUE(r.summary.complete);
  EXPECT_EQ(r.summary.library, "helmsman");
  ASSERT_EQ(r.messages.size(), 300u);
  for (std::size_t i = 0; i < r.messages.size(); ++i) {
    EXPECT_EQ(r.messages[i].sequence, i);
    EXPECT_EQ(r.messages[i].channel_id, f.channels[i % 3]);
    EXPECT_EQ(r.messages[i].log_time_ns, 1'000'000'000ull + 10'000'000ull * i);
    EXPECT_EQ(r.messages[i].data, f.written[i]) << "message " << i;
  }
  ASSERT_EQ(r.schemas.size(), 2u);
  EXPECT_EQ(r.schemas[0].name, "helmsman::msg::VesselState");
  EXPECT_EQ(r.schemas[0].encoding, "omgidl");
  ASSERT_EQ(r.channels.size(), 3u);
  EXPECT_EQ(r.channels[1].metadata.at("qos"), "reliable");
  EXPECT_GT(r.summary.chunks, 10u);
  for (const auto& c : r.summary.compressions) EXPECT_EQ(c, compression_name(GetParam()));

  ASSERT_TRUE(r.summary.statistics.has_value());
  const Statistics& s = *r.summary.statistics;
  EXPECT_EQ(s.message_count, 300u);
  EXPECT_EQ(s.schema_count, 2u);
  EXPECT_EQ(s.channel_count, 3u);
  EXPECT_EQ(s.chunk_count, r.summary.chunks);
  EXPECT_EQ(s.channel_message_counts.at(f.channels[0]), 100u);
  EXPECT_EQ(s.message_start_time_ns, 1'000'000'000ull);
  EXPECT_EQ(s.message_end_time_ns, 1'000'000'000ull + 10'000'000ull * 299);
}

INSTANTIATE_TEST_SUITE_P(Compressions, RoundTrip,
                         ::testing::Values(Compression::kNone, Compression::kZstd,
                                           Compression::kLz4));

TEST(Mcap, CompressionShrinksRepetitiveChunks) {
  Fixture plain(options(Compression::kNone));
  Fixture zstd(options(Compression::kZstd));
  plain.messages(200);
  zstd.messages(200);
  plain.writer.close();
  zstd.writer.close();
  EXPECT_LT(zstd.sink.bytes().size() * 10, plain.sink.bytes().size() * 8);
}

TEST(Mcap, StartsAndEndsWithTheMagicAndTheFooterPointsAtTheSummary) {
  Fixture f(WriterOptions{});
  f.messages(10);
  f.writer.close();
  const auto& b = f.sink.bytes();
  const unsigned char magic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
  ASSERT_GT(b.size(), 16u);
  EXPECT_EQ(std::memcmp(b.data(), magic, 8), 0);
  EXPECT_EQ(std::memcmp(b.data() + b.size() - 8, magic, 8), 0);
  // Footer: opcode 0x02, length 20, summary_start, summary_offset_start, crc, magic.
  const std::size_t footer = b.size() - 8 - 29;
  EXPECT_EQ(static_cast<int>(b[footer]), 0x02);
  std::uint64_t summary_start = 0;
  std::memcpy(&summary_start, b.data() + footer + 9, 8);
  ASSERT_LT(summary_start, footer);
  EXPECT_EQ(static_cast<int>(b[summary_start]), 0x03) << "the summary starts with the schemas";
  EXPECT_EQ(static_cast<int>(b[summary_start - 13]), 0x0F) << "data end just before it";
  EXPECT_EQ(f.writer.bytes_written(), b.size());
}

TEST(Mcap, AKilledWriterLosesOnlyTheOpenChunk) {
  Fixture f(options(Compression::kZstd, 4096));
  f.messages(120);
  f.writer.flush_chunk();
  const auto flushed = f.sink.bytes();  // what was on disk at the last chunk boundary
  f.messages(5);                        // in the open chunk when the process dies
  EXPECT_GT(f.writer.open_chunk_bytes(), 0u);
  EXPECT_EQ(f.sink.bytes().size(), flushed.size()) << "open chunks stay in memory";

  EXPECT_THROW(read_all(flushed), McapError);
  const Recorded r = read_all(flushed, {.allow_truncated = true});
  EXPECT_FALSE(r.summary.complete);
  EXPECT_EQ(r.messages.size(), 120u);
  EXPECT_FALSE(r.summary.statistics.has_value());
}

TEST(Mcap, ATornRecordIsReportedOrSkippedButEarlierChunksStayReadable) {
  Fixture f(options(Compression::kLz4, 4096));
  f.messages(200);
  f.writer.close();
  auto torn = f.sink.bytes();
  torn.resize(torn.size() / 2);
  EXPECT_THROW(read_all(torn), McapError);
  const Recorded r = read_all(torn, {.allow_truncated = true});
  EXPECT_GT(r.messages.size(), 50u);
  EXPECT_LT(r.messages.size(), 200u);
  for (std::size_t i = 0; i < r.messages.size(); ++i) EXPECT_EQ(r.messages[i].data, f.written[i]);
}

TEST(Mcap, AFlippedByteInAChunkIsACrcMismatch) {
  Fixture f(options(Compression::kNone, 1 << 20));
  f.messages(20);
  f.writer.close();
  auto bad = f.sink.bytes();
  bad[last_offset(bad, f.written[3]) + 10] ^= std::byte{0x40};  // a payload byte in the chunk
  EXPECT_THROW(read_all(bad), McapError);
  EXPECT_NO_THROW(read_all(bad, {.verify_crcs = false, .allow_truncated = false}));
}

TEST(Mcap, AFlippedByteInTheSummaryIsASummaryCrcMismatch) {
  Fixture f(WriterOptions{});
  f.messages(20);
  f.writer.close();
  auto bad = f.sink.bytes();
  const std::string text = "struct B {};";  // the last copy is the summary's schema record
  bad[last_offset(bad, std::as_bytes(std::span(text.data(), text.size()))) + 3] ^= std::byte{1};
  try {
    read_all(bad);
    FAIL() << "no error";
  } catch (const McapError& e) {
    EXPECT_NE(std::string(e.what()).find("summary CRC"), std::string::npos) << e.what();
  }
}

TEST(Mcap, GarbageNeverCrashesTheReader) {
  Fixture f(options(Compression::kZstd, 2048));
  f.messages(60);
  f.writer.close();
  std::mt19937 rng(7);
  int errors = 0;
  for (int trial = 0; trial < 300; ++trial) {
    auto bytes = f.sink.bytes();
    for (int k = 0; k < 1 + trial % 5; ++k) {
      bytes[8 + rng() % (bytes.size() - 8)] = std::byte(static_cast<unsigned char>(rng()));
    }
    if (trial % 3 == 0) bytes.resize(8 + rng() % (bytes.size() - 8));
    try {
      read_all(bytes, {.verify_crcs = trial % 2 == 0, .allow_truncated = trial % 4 == 0});
    } catch (const McapError&) {
      ++errors;
    }
  }
  EXPECT_GT(errors, 100);
  EXPECT_THROW(read_all(std::vector<std::byte>(100, std::byte{0})), McapError);
}

TEST(Mcap, RefusesUnknownChannelsSchemasAndWritesAfterClose) {
  BufferSink sink;
  McapWriter w(sink, {});
  EXPECT_THROW(w.add_channel(3, "t", "cdr"), McapError);
  const auto ch = w.add_channel(0, "schemaless", "json");
  const std::vector<std::byte> data(4, std::byte{1});
  EXPECT_THROW(w.write(ch + 1, 0, 0, 0, data), McapError);
  w.write(ch, 0, 5, 5, data);
  w.close();
  EXPECT_THROW(w.write(ch, 1, 6, 6, data), McapError);
  EXPECT_EQ(read_all(sink.bytes()).messages.size(), 1u);
  EXPECT_THROW(compression_from_name("bz2"), McapError);
}

}  // namespace
}  // namespace helmsman::recording
