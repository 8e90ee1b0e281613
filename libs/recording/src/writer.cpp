#include <algorithm>
#include <limits>
#include <set>
#include <string>

#include "helmsman/recording/mcap.hpp"
#include "wire.hpp"

namespace helmsman::recording {

using wire::Bytes;
using wire::Encoder;
using wire::Opcode;

std::string_view compression_name(Compression c) {
  switch (c) {
    case Compression::kZstd:
      return "zstd";
    case Compression::kLz4:
      return "lz4";
    case Compression::kNone:
      break;
  }
  return "";
}

Compression compression_from_name(std::string_view name) {
  for (Compression c : {Compression::kNone, Compression::kZstd, Compression::kLz4}) {
    if (compression_name(c) == name) return c;
  }
  throw McapError("mcap: unknown compression '" + std::string(name) + "'");
}

void BufferSink::write(std::span<const std::byte> bytes) {
  bytes_.insert(bytes_.end(), bytes.begin(), bytes.end());
}

namespace {

struct ChunkIndex {
  std::uint64_t start_ns = 0;
  std::uint64_t end_ns = 0;
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  std::uint64_t message_index_length = 0;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
};

Bytes schema_body(const Schema& s) {
  Bytes b;
  Encoder e(b);
  e.integer(s.id);
  e.string(s.name);
  e.string(s.encoding);
  e.string(s.data);  // bytes, uint32-prefixed like a string
  return b;
}

Bytes channel_body(const Channel& c) {
  Bytes b;
  Encoder e(b);
  e.integer(c.id);
  e.integer(c.schema_id);
  e.string(c.topic);
  e.string(c.message_encoding);
  e.map(c.metadata);
  return b;
}

Bytes statistics_body(const Statistics& s) {
  Bytes b;
  Encoder e(b);
  e.integer(s.message_count);
  e.integer(s.schema_count);
  e.integer(s.channel_count);
  e.integer(s.attachment_count);
  e.integer(s.metadata_count);
  e.integer(s.chunk_count);
  e.integer(s.message_start_time_ns);
  e.integer(s.message_end_time_ns);
  e.integer(static_cast<std::uint32_t>(s.channel_message_counts.size() * 10));
  for (const auto& [id, n] : s.channel_message_counts) {
    e.integer(id);
    e.integer(n);
  }
  return b;
}

Bytes chunk_index_body(const ChunkIndex& c, Compression compression) {
  Bytes b;
  Encoder e(b);
  e.integer(c.start_ns);
  e.integer(c.end_ns);
  e.integer(c.offset);
  e.integer(c.length);
  e.integer(static_cast<std::uint32_t>(c.message_index_offsets.size() * 10));
  for (const auto& [id, offset] : c.message_index_offsets) {
    e.integer(id);
    e.integer(offset);
  }
  e.integer(c.message_index_length);
  e.string(compression_name(compression));
  e.integer(c.compressed_size);
  e.integer(c.uncompressed_size);
  return b;
}

}  // namespace

struct McapWriter::State {
  State(ByteSink& s, WriterOptions o) : sink(s), options(std::move(o)) {}
  ByteSink& sink;
  WriterOptions options;
  std::uint64_t file_size = 0;
  std::uint32_t crc = 0;  // data section CRC, then summary CRC
  std::vector<Schema> schemas;
  std::vector<Channel> channels;
  std::set<std::uint16_t> schemas_written;
  std::set<std::uint16_t> channels_written;
  Bytes chunk;
  std::uint64_t chunk_start_ns = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t chunk_end_ns = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_messages;
  std::vector<ChunkIndex> chunk_indexes;
  Statistics stats;
  bool closed = false;

  void emit(const Bytes& bytes) {
    sink.write(bytes);
    crc = wire::crc32(crc, bytes);
    file_size += bytes.size();
  }
  void emit_record(Opcode op, const Bytes& body) {
    Bytes record;
    wire::put_record(record, op, body);
    emit(record);
  }
  void chunk_record(Opcode op, const Bytes& body) { wire::put_record(chunk, op, body); }
  void announce(std::uint16_t channel_id);
  void close_chunk();
  std::uint64_t write_message_indexes(ChunkIndex& index);
  void write_summary();
};

void McapWriter::State::announce(std::uint16_t channel_id) {
  if (channels_written.contains(channel_id)) return;
  const Channel& c = channels[channel_id - 1];
  if (c.schema_id != 0 && !schemas_written.contains(c.schema_id)) {
    chunk_record(Opcode::kSchema, schema_body(schemas[c.schema_id - 1]));
    schemas_written.insert(c.schema_id);
  }
  chunk_record(Opcode::kChannel, channel_body(c));
  channels_written.insert(channel_id);
}

std::uint64_t McapWriter::State::write_message_indexes(ChunkIndex& index) {
  const std::uint64_t start = file_size;
  for (const auto& [id, entries] : chunk_messages) {
    Bytes b;
    Encoder e(b);
    e.integer(id);
    e.integer(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, offset] : entries) {
      e.integer(time);
      e.integer(offset);
    }
    index.message_index_offsets[id] = file_size;
    emit_record(Opcode::kMessageIndex, b);
  }
  return file_size - start;
}

void McapWriter::State::close_chunk() {
  if (chunk.empty()) return;
  const Bytes records = wire::compress(options.compression, chunk);
  Bytes body;
  Encoder e(body);
  const bool any_message = !chunk_messages.empty();
  e.integer(any_message ? chunk_start_ns : std::uint64_t{0});
  e.integer(chunk_end_ns);
  e.integer(static_cast<std::uint64_t>(chunk.size()));
  e.integer(wire::crc32(0, chunk));
  e.string(compression_name(options.compression));
  e.integer(static_cast<std::uint64_t>(records.size()));
  e.raw(records);

  ChunkIndex index;
  index.start_ns = any_message ? chunk_start_ns : 0;
  index.end_ns = chunk_end_ns;
  index.offset = file_size;
  index.compressed_size = records.size();
  index.uncompressed_size = chunk.size();
  emit_record(Opcode::kChunk, body);
  index.length = file_size - index.offset;
  index.message_index_length = write_message_indexes(index);
  chunk_indexes.push_back(index);
  ++stats.chunk_count;
  sink.flush();

  chunk.clear();
  chunk_messages.clear();
  chunk_start_ns = std::numeric_limits<std::uint64_t>::max();
  chunk_end_ns = 0;
}

void McapWriter::State::write_summary() {
  const std::uint64_t summary_start = file_size;
  crc = 0;
  struct Group {
    Opcode op;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](Opcode op, auto&& write_all) {
    const std::uint64_t start = file_size;
    write_all();
    if (file_size > start) groups.push_back({op, start, file_size - start});
  };
  group(Opcode::kSchema, [&] {
    for (const auto& s : schemas) emit_record(Opcode::kSchema, schema_body(s));
  });
  group(Opcode::kChannel, [&] {
    for (const auto& c : channels) emit_record(Opcode::kChannel, channel_body(c));
  });
  group(Opcode::kStatistics, [&] { emit_record(Opcode::kStatistics, statistics_body(stats)); });
  group(Opcode::kChunkIndex, [&] {
    for (const auto& c : chunk_indexes) {
      emit_record(Opcode::kChunkIndex, chunk_index_body(c, options.compression));
    }
  });
  const std::uint64_t offsets_start = file_size;
  for (const auto& g : groups) {
    Bytes b;
    Encoder e(b);
    e.integer(static_cast<std::uint8_t>(g.op));
    e.integer(g.start);
    e.integer(g.length);
    emit_record(Opcode::kSummaryOffset, b);
  }
  // Footer: the summary CRC covers everything from the summary start through the footer's
  // summary_offset_start field.
  Bytes footer;
  Encoder e(footer);
  e.integer(static_cast<std::uint8_t>(Opcode::kFooter));
  e.integer(std::uint64_t{20});
  e.integer(summary_start);
  e.integer(offsets_start);
  const std::uint32_t summary_crc = wire::crc32(crc, footer);
  e.integer(summary_crc);
  e.raw(std::as_bytes(std::span(wire::kMagic)));
  emit(footer);
}

McapWriter::McapWriter(ByteSink& sink, WriterOptions options)
    : state_(std::make_unique<State>(sink, std::move(options))) {
  Bytes start;
  Encoder(start).raw(std::as_bytes(std::span(wire::kMagic)));
  Bytes header;
  Encoder e(header);
  e.string(state_->options.profile);
  e.string(state_->options.library);
  wire::put_record(start, Opcode::kHeader, header);
  state_->emit(start);
}

McapWriter::~McapWriter() = default;

std::uint16_t McapWriter::add_schema(std::string name, std::string encoding, std::string data) {
  auto& s = *state_;
  const auto id = static_cast<std::uint16_t>(s.schemas.size() + 1);
  s.schemas.push_back({id, std::move(name), std::move(encoding), std::move(data)});
  ++s.stats.schema_count;
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, std::string topic,
                                      std::string message_encoding, Metadata metadata) {
  auto& s = *state_;
  if (schema_id > s.schemas.size()) {
    throw McapError("mcap: channel '" + topic + "' names unknown schema " +
                    std::to_string(schema_id));
  }
  const auto id = static_cast<std::uint16_t>(s.channels.size() + 1);
  s.channels.push_back(
      {id, schema_id, std::move(topic), std::move(message_encoding), std::move(metadata)});
  ++s.stats.channel_count;
  return id;
}

void McapWriter::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, std::span<const std::byte> data) {
  auto& s = *state_;
  if (s.closed) throw McapError("mcap: write after close");
  if (channel_id == 0 || channel_id > s.channels.size()) {
    throw McapError("mcap: message on unknown channel " + std::to_string(channel_id));
  }
  s.announce(channel_id);
  const std::uint64_t offset = s.chunk.size();
  Bytes body;
  Encoder e(body);
  e.integer(channel_id);
  e.integer(sequence);
  e.integer(log_time_ns);
  e.integer(publish_time_ns);
  e.raw(data);
  s.chunk_record(Opcode::kMessage, body);
  s.chunk_messages[channel_id].emplace_back(log_time_ns, offset);
  s.chunk_start_ns = std::min(s.chunk_start_ns, log_time_ns);
  s.chunk_end_ns = std::max(s.chunk_end_ns, log_time_ns);

  auto& st = s.stats;
  st.message_start_time_ns =
      st.message_count == 0 ? log_time_ns : std::min(st.message_start_time_ns, log_time_ns);
  st.message_end_time_ns = std::max(st.message_end_time_ns, log_time_ns);
  ++st.message_count;
  ++st.channel_message_counts[channel_id];
  if (s.chunk.size() >= s.options.chunk_size_bytes) s.close_chunk();
}

void McapWriter::flush_chunk() {
  if (!state_->closed) state_->close_chunk();
}

void McapWriter::close() {
  auto& s = *state_;
  if (s.closed) return;
  s.close_chunk();
  Bytes data_end;
  Encoder(data_end).integer(s.crc);
  s.emit_record(Opcode::kDataEnd, data_end);
  s.write_summary();
  s.sink.flush();
  s.closed = true;
}

const Statistics& McapWriter::statistics() const { return state_->stats; }
std::uint64_t McapWriter::bytes_written() const { return state_->file_size; }
std::uint64_t McapWriter::open_chunk_bytes() const { return state_->chunk.size(); }
bool McapWriter::closed() const { return state_->closed; }

}  // namespace helmsman::recording
