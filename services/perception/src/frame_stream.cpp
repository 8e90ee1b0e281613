#include "frame_stream.hpp"

#include <algorithm>
#include <cmath>

namespace helmsman::perception_service {

FrameStream::FrameStream(double max_gap_s, int frames_to_trust)
    : max_gap_ns_(std::llround(max_gap_s * 1e9)), frames_to_trust_(std::max(1, frames_to_trust)) {}

FrameStream::Verdict FrameStream::on_frame(const std::string& camera_id, std::int64_t stamp_ns) {
  auto [it, first] = cameras_.try_emplace(camera_id);
  Camera& c = it->second;
  if (first) {
    c.in_a_row = 1;
  } else if (stamp_ns - c.last_ns > max_gap_ns_) {
    c.in_a_row = 1;
    c.gapped = true;
  } else {
    c.in_a_row = std::min(c.in_a_row + 1, frames_to_trust_);
  }
  c.last_ns = stamp_ns;
  if (c.in_a_row >= frames_to_trust_) {
    c.gapped = false;
    return Verdict::kTrusted;
  }
  return c.gapped ? Verdict::kAfterGap : Verdict::kWarmingUp;
}

}  // namespace helmsman::perception_service
