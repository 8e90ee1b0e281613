#pragma once
// When each recorded message goes out again: its offset from the recording's first message,
// divided by the rate, after skipping the first start_s of the recording and the topics
// not asked for. Pure (times in, offsets out).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace helmsman::replay {

struct ReplayOptions {
  double rate = 1.0;                // 2 = twice as fast
  double start_s = 0.0;             // skip this much of the recording's beginning
  std::vector<std::string> topics;  // empty: every topic
};

class Schedule {
 public:
  explicit Schedule(ReplayOptions options) : options_(std::move(options)) {}
  // The message's send time after the replay's first message [ns], or nothing when it is
  // not replayed. Call in file order; the first call fixes the recording's start.
  std::optional<std::int64_t> due_ns(std::string_view topic, std::uint64_t log_time_ns);
  bool wanted(std::string_view topic) const;

 private:
  ReplayOptions options_;
  std::optional<std::uint64_t> recording_start_ns_;
  std::optional<std::uint64_t> replay_start_ns_;  // log time of the first replayed message
};

}  // namespace helmsman::replay
