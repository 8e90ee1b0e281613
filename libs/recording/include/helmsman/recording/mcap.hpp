#pragma once
// MCAP (https://mcap.dev/spec, major version 0): the container file of recorded bus traffic.
// The writer streams chunked, compressed records to a sink (at most the open chunk is lost
// when the process dies) and writes the summary (schemas, channels, statistics, chunk
// indexes, summary offsets) and the CRCs on close. The reader walks a file record by record,
// checks the CRCs, and also reads a file that ends early (no summary), as a killed recorder
// leaves it.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace helmsman::recording {

// Bad input (not an MCAP file, truncated record, CRC mismatch, unknown compression).
struct McapError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class Compression { kNone, kZstd, kLz4 };
// "", "zstd", "lz4": the chunk's compression field.
std::string_view compression_name(Compression c);
// Throws McapError on an unknown name.
Compression compression_from_name(std::string_view name);

using Metadata = std::map<std::string, std::string>;

struct Schema {
  std::uint16_t id = 0;
  std::string name;      // e.g. "helmsman::msg::VesselState"
  std::string encoding;  // e.g. "omgidl"
  std::string data;      // the schema text
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;  // e.g. "cdr"
  Metadata metadata;
};

struct Message {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::vector<std::byte> data;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time_ns = 0;
  std::uint64_t message_end_time_ns = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

// Where the writer's bytes go (a file, a buffer in tests).
class ByteSink {
 public:
  virtual ~ByteSink() = default;
  virtual void write(std::span<const std::byte> bytes) = 0;
  // Pushes buffered bytes to the operating system (called after every chunk).
  virtual void flush() {}
};

// Appends to a vector (tests, in-memory recordings).
class BufferSink : public ByteSink {
 public:
  void write(std::span<const std::byte> bytes) override;
  const std::vector<std::byte>& bytes() const { return bytes_; }

 private:
  std::vector<std::byte> bytes_;
};

struct WriterOptions {
  Compression compression = Compression::kZstd;
  // A chunk is closed (compressed, written, flushed) once its records reach this size.
  std::uint64_t chunk_size_bytes = 1u << 20;
  std::string profile;  // "" (custom), "ros2", ...
  std::string library = "helmsman";
};

class McapWriter {
 public:
  // Writes the magic and the header to sink at once; sink must outlive the writer.
  McapWriter(ByteSink& sink, WriterOptions options);
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Ids start at 1 (0 means "no schema").
  std::uint16_t add_schema(std::string name, std::string encoding, std::string data);
  // Throws McapError for a schema id that was not added.
  std::uint16_t add_channel(std::uint16_t schema_id, std::string topic,
                            std::string message_encoding, Metadata metadata = {});

  // Throws McapError for an unknown channel or after close().
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
             std::uint64_t publish_time_ns, std::span<const std::byte> data);
  // Closes the open chunk now (a recorder calls this periodically to bound what a crash loses).
  void flush_chunk();
  // Data end, summary, footer and magic; the writer takes no messages afterwards.
  void close();

  const Statistics& statistics() const;
  std::uint64_t bytes_written() const;  // the file size so far
  std::uint64_t open_chunk_bytes() const;
  bool closed() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// What the reader found; called in file order. Messages come from chunks and from the
// data section alike.
struct ReadVisitor {
  std::function<void(const Schema&)> on_schema;
  std::function<void(const Channel&)> on_channel;
  std::function<void(const Message&)> on_message;
  std::function<void(const Statistics&)> on_statistics;  // from the summary
};

struct ReadSummary {
  std::string profile;
  std::string library;
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;
  bool complete = false;  // footer and trailing magic read (false: the file ended early)
  std::optional<Statistics> statistics;
  std::vector<std::string> compressions;  // one per chunk
};

struct ReadOptions {
  bool verify_crcs = true;
  // Accept a file that stops after a whole record (a killed writer); a torn record or a
  // bad CRC still throws.
  bool allow_truncated = false;
};

// Reads a whole MCAP stream; throws McapError on malformed input.
ReadSummary read_mcap(std::istream& in, const ReadVisitor& visitor, ReadOptions options = {});
ReadSummary read_mcap(std::span<const std::byte> bytes, const ReadVisitor& visitor,
                      ReadOptions options = {});

}  // namespace helmsman::recording
