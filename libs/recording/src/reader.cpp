#include <array>
#include <istream>
#include <set>
#include <sstream>
#include <string>

#include "helmsman/recording/mcap.hpp"
#include "wire.hpp"

namespace helmsman::recording {

using wire::Bytes;
using wire::Decoder;
using wire::Opcode;

namespace {

// A record longer than this is taken as corruption rather than allocated.
constexpr std::uint64_t kMaxRecordBytes = std::uint64_t{1} << 32;

class Reader {
 public:
  Reader(std::istream& in, const ReadVisitor& visitor, ReadOptions options)
      : in_(in), visitor_(visitor), options_(options) {}
  ReadSummary run();

 private:
  enum class Got { kWhole, kNothing, kTorn };
  Got read(Bytes& into, std::uint64_t n);
  bool stop_early(Got got, const char* what);
  void dispatch(Opcode op, std::span<const std::byte> body, std::span<const std::byte> header);
  void inner_record(Opcode op, std::span<const std::byte> body);
  void chunk(std::span<const std::byte> body);
  void schema(std::span<const std::byte> body);
  void channel(std::span<const std::byte> body);
  void message(std::span<const std::byte> body);
  void statistics(std::span<const std::byte> body);
  void data_end(std::span<const std::byte> body);
  void footer(std::span<const std::byte> body, std::span<const std::byte> header);

  std::istream& in_;
  const ReadVisitor& visitor_;
  ReadOptions options_;
  ReadSummary summary_;
  std::uint32_t crc_ = 0;          // over everything before the current record
  std::uint32_t summary_crc_ = 0;  // over the summary records read so far
  std::set<std::uint16_t> schemas_;
  std::set<std::uint16_t> channels_;
  bool in_summary_ = false;
  bool footer_read_ = false;
};

Reader::Got Reader::read(Bytes& into, std::uint64_t n) {
  into.clear();
  constexpr std::uint64_t kStep = 16u << 20;  // grow as bytes arrive, not as the length claims
  while (into.size() < n) {
    const std::size_t old = into.size();
    const std::size_t want = static_cast<std::size_t>(std::min(n - old, kStep));
    into.resize(old + want);
    in_.read(reinterpret_cast<char*>(into.data() + old), static_cast<std::streamsize>(want));
    const auto got = static_cast<std::size_t>(in_.gcount());
    if (got < want) {
      into.resize(old + got);
      return into.empty() ? Got::kNothing : Got::kTorn;
    }
  }
  return Got::kWhole;
}

bool Reader::stop_early(Got got, const char* what) {
  if (got == Got::kWhole) return false;
  if (options_.allow_truncated) return true;
  throw McapError(std::string("mcap: the file ends ") +
                  (got == Got::kNothing ? "before the footer" : "inside a record") + " (" + what +
                  "); it was not closed");
}

ReadSummary Reader::run() {
  Bytes magic;
  if (read(magic, 8) != Got::kWhole ||
      !std::equal(magic.begin(), magic.end(), std::begin(wire::kMagic),
                  [](std::byte a, std::uint8_t b) { return a == std::byte{b}; })) {
    throw McapError("mcap: not an MCAP file (bad magic)");
  }
  crc_ = wire::crc32(0, magic);
  Bytes header;
  Bytes body;
  while (!footer_read_) {
    if (stop_early(read(header, wire::kRecordHeaderBytes), "record header")) return summary_;
    Decoder h(header, "record header");
    const auto op = static_cast<Opcode>(h.integer<std::uint8_t>());
    const auto length = h.integer<std::uint64_t>();
    if (length > kMaxRecordBytes) throw McapError("mcap: record length out of range");
    if (stop_early(read(body, length), "record body")) return summary_;
    const bool was_summary = in_summary_;
    dispatch(op, body, header);
    crc_ = wire::crc32(wire::crc32(crc_, header), body);
    if (was_summary) summary_crc_ = wire::crc32(wire::crc32(summary_crc_, header), body);
  }
  if (read(magic, 8) != Got::kWhole ||
      !std::equal(magic.begin(), magic.end(), std::begin(wire::kMagic),
                  [](std::byte a, std::uint8_t b) { return a == std::byte{b}; })) {
    throw McapError("mcap: no trailing magic after the footer");
  }
  summary_.complete = true;
  return summary_;
}

void Reader::dispatch(Opcode op, std::span<const std::byte> body,
                      std::span<const std::byte> header) {
  switch (op) {
    case Opcode::kHeader: {
      Decoder d(body, "header");
      summary_.profile = d.string();
      summary_.library = d.string();
      break;
    }
    case Opcode::kChunk:
      chunk(body);
      break;
    case Opcode::kStatistics:
      statistics(body);
      break;
    case Opcode::kDataEnd:
      data_end(body);
      break;
    case Opcode::kFooter:
      footer(body, header);
      break;
    default:
      inner_record(op, body);  // schema, channel, message outside chunks; the rest skipped
  }
}

void Reader::inner_record(Opcode op, std::span<const std::byte> body) {
  switch (op) {
    case Opcode::kSchema:
      schema(body);
      break;
    case Opcode::kChannel:
      channel(body);
      break;
    case Opcode::kMessage:
      message(body);
      break;
    default:
      break;  // indexes and records this reader does not use (the spec says: skip)
  }
}

void Reader::chunk(std::span<const std::byte> body) {
  Decoder d(body, "chunk");
  d.integer<std::uint64_t>();  // message start time
  d.integer<std::uint64_t>();  // message end time
  const auto size = d.integer<std::uint64_t>();
  const auto crc = d.integer<std::uint32_t>();
  const std::string compression = d.string();
  const auto records = d.raw(d.integer<std::uint64_t>());
  if (size > kMaxRecordBytes) throw McapError("mcap: chunk size out of range");
  const Bytes plain = wire::decompress(compression_from_name(compression), records, size);
  if (options_.verify_crcs && crc != 0 && wire::crc32(0, plain) != crc) {
    throw McapError("mcap: chunk CRC mismatch");
  }
  summary_.compressions.push_back(compression);
  ++summary_.chunks;
  Decoder inner(plain, "chunk records");
  while (!inner.done()) {
    const auto op = static_cast<Opcode>(inner.integer<std::uint8_t>());
    inner_record(op, inner.raw(inner.integer<std::uint64_t>()));
  }
}

void Reader::schema(std::span<const std::byte> body) {
  Decoder d(body, "schema");
  Schema s;
  s.id = d.integer<std::uint16_t>();
  s.name = d.string();
  s.encoding = d.string();
  s.data = d.string();
  if (s.id == 0) throw McapError("mcap: schema id 0 is reserved");
  if (schemas_.insert(s.id).second && visitor_.on_schema) visitor_.on_schema(s);
}

void Reader::channel(std::span<const std::byte> body) {
  Decoder d(body, "channel");
  Channel c;
  c.id = d.integer<std::uint16_t>();
  c.schema_id = d.integer<std::uint16_t>();
  c.topic = d.string();
  c.message_encoding = d.string();
  c.metadata = d.map();
  if (c.schema_id != 0 && !schemas_.contains(c.schema_id)) {
    throw McapError("mcap: channel '" + c.topic + "' before its schema");
  }
  if (channels_.insert(c.id).second && visitor_.on_channel) visitor_.on_channel(c);
}

void Reader::message(std::span<const std::byte> body) {
  Decoder d(body, "message");
  Message m;
  m.channel_id = d.integer<std::uint16_t>();
  m.sequence = d.integer<std::uint32_t>();
  m.log_time_ns = d.integer<std::uint64_t>();
  m.publish_time_ns = d.integer<std::uint64_t>();
  const auto data = d.rest();
  m.data.assign(data.begin(), data.end());
  if (!channels_.contains(m.channel_id)) throw McapError("mcap: message before its channel");
  ++summary_.messages;
  if (visitor_.on_message) visitor_.on_message(m);
}

void Reader::statistics(std::span<const std::byte> body) {
  Decoder d(body, "statistics");
  Statistics s;
  s.message_count = d.integer<std::uint64_t>();
  s.schema_count = d.integer<std::uint16_t>();
  s.channel_count = d.integer<std::uint32_t>();
  s.attachment_count = d.integer<std::uint32_t>();
  s.metadata_count = d.integer<std::uint32_t>();
  s.chunk_count = d.integer<std::uint32_t>();
  s.message_start_time_ns = d.integer<std::uint64_t>();
  s.message_end_time_ns = d.integer<std::uint64_t>();
  Decoder counts(d.raw(d.integer<std::uint32_t>()), "statistics");
  while (!counts.done()) {
    const auto id = counts.integer<std::uint16_t>();
    s.channel_message_counts[id] = counts.integer<std::uint64_t>();
  }
  summary_.statistics = s;
  if (visitor_.on_statistics) visitor_.on_statistics(s);
}

void Reader::data_end(std::span<const std::byte> body) {
  const auto crc = Decoder(body, "data end").integer<std::uint32_t>();
  if (options_.verify_crcs && crc != 0 && crc != crc_) {
    throw McapError("mcap: data section CRC mismatch");
  }
  in_summary_ = true;
}

void Reader::footer(std::span<const std::byte> body, std::span<const std::byte> header) {
  Decoder d(body, "footer");
  d.integer<std::uint64_t>();  // summary start
  d.integer<std::uint64_t>();  // summary offset start
  const auto crc = d.integer<std::uint32_t>();
  if (!in_summary_) throw McapError("mcap: footer without a data end record");
  if (options_.verify_crcs && crc != 0) {
    const std::uint32_t computed = wire::crc32(wire::crc32(summary_crc_, header), body.first(16));
    if (computed != crc) throw McapError("mcap: summary CRC mismatch");
  }
  footer_read_ = true;
}

}  // namespace

ReadSummary read_mcap(std::istream& in, const ReadVisitor& visitor, ReadOptions options) {
  return Reader(in, visitor, options).run();
}

ReadSummary read_mcap(std::span<const std::byte> bytes, const ReadVisitor& visitor,
                      ReadOptions options) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  return read_mcap(in, visitor, options);
}

}  // namespace helmsman::recording
