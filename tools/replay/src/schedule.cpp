#include "schedule.hpp"

#include <algorithm>
#include <cmath>

namespace helmsman::replay {

bool Schedule::wanted(std::string_view topic) const {
  return options_.topics.empty() ||
         std::find(options_.topics.begin(), options_.topics.end(), topic) != options_.topics.end();
}

std::optional<std::int64_t> Schedule::due_ns(std::string_view topic, std::uint64_t log_time_ns) {
  if (!recording_start_ns_) recording_start_ns_ = log_time_ns;
  // Out-of-order stamps (two writers' clocks) count from the earliest seen so far.
  recording_start_ns_ = std::min(*recording_start_ns_, log_time_ns);
  const double since_start_s = static_cast<double>(log_time_ns - *recording_start_ns_) * 1e-9;
  if (!wanted(topic) || since_start_s < options_.start_s) return std::nullopt;
  if (!replay_start_ns_) replay_start_ns_ = log_time_ns;
  const std::uint64_t base = std::min(*replay_start_ns_, log_time_ns);
  return static_cast<std::int64_t>(
      std::llround(static_cast<double>(log_time_ns - base) / options_.rate));
}

}  // namespace helmsman::replay
