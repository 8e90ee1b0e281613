#pragma once
// One recording: contract topics as MCAP channels (omgidl schema, cdr messages), samples
// written as they arrived, the open chunk flushed every flush_period_s, new parts by size
// or duration. Pure: the service gives it times and bytes; a sink factory gives it files.
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "helmsman/recording/mcap.hpp"

namespace helmsman::recorder_service {

struct TopicSpec {
  std::string topic;  // "helmsman/vessel_state"
  std::string type;   // "helmsman::msg::VesselState"
};

struct SessionOptions {
  recording::WriterOptions writer;
  std::uint64_t split_bytes = 0;  // start a new part beyond this size; 0 = never
  double split_s = 0.0;           // ... or after this much recorded time; 0 = never
  double flush_period_s = 1.0;    // the open chunk reaches the file at least this often
};

struct TopicCount {
  std::string topic;
  std::uint64_t messages = 0;
  std::uint64_t bytes = 0;
};

struct SessionStats {
  std::uint64_t messages = 0;
  std::uint64_t bytes_written = 0;  // over every part
  int parts = 0;
  std::vector<TopicCount> topics;
};

// Opens part k (0, 1, ...) of the recording; throws on failure.
using PartOpener = std::function<std::unique_ptr<recording::ByteSink>(int part)>;

// The file name of part k: "recording.mcap", then "recording.1.mcap", ...
std::string part_path(const std::string& first_path, int part);

class Session {
 public:
  // schema_text: the IDL holding every topic's type.
  Session(SessionOptions options, std::vector<TopicSpec> topics, std::string schema_text,
          PartOpener open_part);
  ~Session();

  // Thread-safe (DDS threads call it). topic_index indexes the constructor's topics.
  void record(std::size_t topic_index, std::int64_t log_time_ns, std::int64_t publish_time_ns,
              std::span<const std::byte> cdr);
  // Periodic: flushes the open chunk when flush_period_s has passed (steady time).
  void tick(std::int64_t steady_ns);
  // Closes the current part with its summary; record() afterwards is ignored.
  void close();

  SessionStats stats() const;

 private:
  void open_next_part(std::int64_t first_log_ns);
  void maybe_split(std::int64_t log_time_ns);

  SessionOptions options_;
  std::vector<TopicSpec> topics_;
  std::string schema_text_;
  PartOpener open_part_;
  mutable std::mutex mutex_;
  std::unique_ptr<recording::ByteSink> sink_;
  std::unique_ptr<recording::McapWriter> writer_;
  std::vector<std::uint16_t> channels_;   // per topic, in the current part
  std::vector<std::uint32_t> sequences_;  // per topic, over the recording
  std::vector<TopicCount> counts_;
  std::uint64_t closed_parts_bytes_ = 0;
  std::uint64_t messages_ = 0;
  int part_ = -1;
  std::int64_t part_start_ns_ = 0;
  std::int64_t last_flush_ns_ = 0;
  bool closed_ = false;
};

}  // namespace helmsman::recorder_service
