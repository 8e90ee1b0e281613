#pragma once
// The perception node: camera frames + own-ship state in, obstacle list out. All of the
// vision and tracking is libs/perception; this class owns the DDS endpoints, the worker
// thread, the clock and the turning of bad input into a dropped frame and a diagnostic.
//
// Threads: the DDS callback only copies the newest frame of each camera (camera_id) into
// its slot of the mailbox (an unprocessed frame it overwrites is counted as
// camera_frame_dropped_stale); the worker runs the pipeline, one tracker over every
// camera's frames, and publishes one ObstacleList per processed frame.
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "helmsman/node/service.hpp"
#include "helmsman/perception/pipeline.hpp"
#include "latest_slot.hpp"
#include "frame_stream.hpp"
#include "settings.hpp"

namespace helmsman::perception_service {

class PerceptionService final : public node::Service {
 public:
  std::string_view name() const override { return "perception"; }
  void configure(config::Reader& config) override;
  void activate(node::Context& context) override;
  void deactivate() override;

 private:
  struct TimedState {
    perception::OwnShipState pose;
    std::int64_t stamp_ns = 0;
  };
  void on_state(const msg::VesselState& s);
  void run_worker();
  void process(const msg::CameraFrame& m);
  bool is_fresh(const msg::CameraFrame& m);
  std::optional<camera::CameraPose> pose_for(const msg::CameraFrame& m);
  void publish(const std::vector<perception::Track>& tracks, std::int64_t stamp_ns);
  void drop(const std::string& diagnostic, const std::string& why);

  PerceptionSettings settings_;
  node::Diagnostics* diagnostics_ = nullptr;
  const support::Clock* clock_ = nullptr;
  std::unique_ptr<perception::PerceptionPipeline> pipeline_;  // worker thread only
  camera::Frame frame_;                                       // worker thread only
  std::map<std::string, std::int64_t> last_stamp_ns_;         // per camera; worker only
  std::uint64_t seq_ = 0;                                     // worker thread only
  std::optional<FrameStream> stream_;                         // worker thread only

  std::mutex state_mutex_;
  std::optional<TimedState> state_;

  LatestSlot<msg::CameraFrame> frames_;
  std::optional<bus::Writer<msg::ObstacleList>> obstacle_writer_;
  std::optional<bus::Reader<msg::VesselState>> state_reader_;
  std::optional<bus::Reader<msg::CameraFrame>> frame_reader_;
  std::thread worker_;
};

}  // namespace helmsman::perception_service
