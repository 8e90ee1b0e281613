#pragma once
// Whether a camera's frames came often enough for the tracker's list to be trusted. The
// tracker drops a track unseen for max_coast_s, so after a longer gap between processed
// frames (frames lost on the network, a stalled camera) its list would claim clear water it
// has not looked at. Such a list is withheld until confirm_hits frames in a row came within
// the gap again (the tracker could confirm what is there); guidance then sees the obstacle
// list age and holds (obstacle_timeout_s) instead of planning through unseen obstacles.
#include <cstdint>
#include <map>
#include <string>

namespace helmsman::perception_service {

class FrameStream {
 public:
  enum class Verdict { kTrusted, kWarmingUp, kAfterGap };

  FrameStream(double max_gap_s, int frames_to_trust);
  // A processed frame of camera `camera_id` stamped `stamp_ns` (stamps increase per camera).
  Verdict on_frame(const std::string& camera_id, std::int64_t stamp_ns);

 private:
  struct Camera {
    std::int64_t last_ns = 0;
    int in_a_row = 0;     // frames, each within the gap of the one before
    bool gapped = false;  // the run began after a gap (not at start-up)
  };
  std::int64_t max_gap_ns_;
  int frames_to_trust_;
  std::map<std::string, Camera> cameras_;
};

}  // namespace helmsman::perception_service
