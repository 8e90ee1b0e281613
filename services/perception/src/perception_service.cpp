#include "perception_service.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

#include "convert.hpp"

namespace helmsman::perception_service {
namespace {

double milliseconds_between(std::int64_t from_ns, std::int64_t to_ns) {
  return static_cast<double>(to_ns - from_ns) * 1e-6;
}

}  // namespace

void PerceptionService::configure(config::Reader& c) {
  settings_ = read_settings(c, HELMSMAN_SOURCE_DIR);
}

void PerceptionService::activate(node::Context& ctx) {
  diagnostics_ = &ctx.diagnostics;
  clock_ = &ctx.clock;
  pipeline_ = std::make_unique<perception::PerceptionPipeline>(settings_.pipeline);
  stream_.emplace(settings_.pipeline.tracker.max_coast_s, settings_.pipeline.tracker.confirm_hits);
  obstacle_writer_.emplace(ctx.bus.writer<msg::ObstacleList>("helmsman/obstacles"));
  state_reader_.emplace(ctx.bus.reader<msg::VesselState>(
      "helmsman/vessel_state",
      [this](const msg::VesselState& s, const bus::SampleMeta&) { on_state(s); }));
  frame_reader_.emplace(ctx.bus.reader<msg::CameraFrame>(
      "helmsman/camera_frame", [this](const msg::CameraFrame& m, const bus::SampleMeta&) {
        const PutResult r = frames_.put(m.camera_id(), m);
        if (r == PutResult::kReplaced) {
          diagnostics_->report("camera_frame_dropped_stale", node::Level::kWarn,
                               "pipeline slower than the camera: an older frame was skipped");
        } else if (r == PutResult::kRefused) {
          diagnostics_->report("camera_frame_too_many_cameras", node::Level::kWarn,
                               "frame of camera '" + m.camera_id() +
                                   "' dropped: more cameras than the mailbox keeps");
        }
      }));
  worker_ = std::thread([this] { run_worker(); });  // last: frames wait in the slot until then
  spdlog::info("perception: camera pose from {}, classes from {}",
               settings_.pose_source == PoseSource::kFrame ? "the frame" : "vessel_state",
               settings_.classes_file);
}

void PerceptionService::on_state(const msg::VesselState& s) {
  if (s.vessel_id() != settings_.vessel_id) return;
  auto pose = own_ship_of(s);
  if (!pose) {
    diagnostics_->report("vessel_state_invalid", node::Level::kWarn,
                         "own-ship state without a valid finite position and heading");
    return;
  }
  std::lock_guard lock(state_mutex_);
  state_ = TimedState{*pose, s.header().stamp_ns()};
}

void PerceptionService::run_worker() {
  msg::CameraFrame m;
  while (frames_.take(m)) process(m);
}

void PerceptionService::drop(const std::string& diagnostic, const std::string& why) {
  diagnostics_->report(diagnostic, node::Level::kWarn, why);
  spdlog::debug("perception: frame dropped ({}): {}", diagnostic, why);
}

bool PerceptionService::is_fresh(const msg::CameraFrame& m) {
  const std::int64_t stamp = m.header().stamp_ns();
  if (stamp <= last_stamp_ns_[m.camera_id()]) {
    drop("camera_frame_out_of_order", "stamp not after the previous frame's");
    return false;
  }
  // The stamp is another process's system time, so the age is on the system clock too.
  const double age_s = double(clock_->system_ns() - stamp) * 1e-9;
  if (-age_s > settings_.max_frame_lead_s) {
    drop("camera_frame_from_the_future", "frame stamped " + std::to_string(-age_s) + " s ahead");
    return false;
  }
  if (age_s > settings_.max_frame_age_s) {
    drop("camera_frame_too_old", "frame " + std::to_string(age_s) + " s old");
    return false;
  }
  return true;
}

// The frame's own pose by default: it is the pose at the frame's instant, where the latest
// vessel_state is up to a state period off.
std::optional<camera::CameraPose> PerceptionService::pose_for(const msg::CameraFrame& m) {
  if (settings_.pose_source == PoseSource::kFrame) {
    auto pose = camera_pose_of(m);
    if (!pose) drop("camera_frame_bad_pose", "camera pose non-finite or not a rotation");
    return pose;
  }
  std::optional<TimedState> state;
  {
    std::lock_guard lock(state_mutex_);
    state = state_;
  }
  const double gap_s =
      state ? std::abs(double(m.header().stamp_ns() - state->stamp_ns)) * 1e-9 : INFINITY;
  if (gap_s > settings_.state_timeout_s) {
    drop("vessel_state_missing", "no own-ship state within state_timeout_s of the frame");
    return std::nullopt;
  }
  return perception::camera_pose_in_ned(state->pose, settings_.mount);
}

void PerceptionService::process(const msg::CameraFrame& m) {
  if (auto why = frame_problem(m)) return drop("camera_frame_invalid", *why);
  if (!is_fresh(m)) return;
  auto pose = pose_for(m);
  if (!pose) return;
  to_frame(m, *pose, frame_);
  last_stamp_ns_[m.camera_id()] = frame_.stamp_ns;
  const std::int64_t start_ns = clock_->steady_ns();
  try {
    const auto& tracks = pipeline_->step(frame_);
    switch (stream_->on_frame(m.camera_id(), frame_.stamp_ns)) {
      case FrameStream::Verdict::kTrusted: publish(tracks, frame_.stamp_ns); break;
      case FrameStream::Verdict::kWarmingUp: break;
      case FrameStream::Verdict::kAfterGap:
        diagnostics_->report("camera_stream_starved", node::Level::kWarn,
                             "frames further apart than the tracker's max_coast_s: no "
                             "obstacle list until confirm_hits frames in a row");
        break;
    }
  } catch (const std::exception& e) {
    // A core failure loses this frame only; the tracker keeps its tracks for the next one.
    spdlog::error("perception pipeline failed: {}", e.what());
    diagnostics_->report("pipeline_error", node::Level::kError, e.what());
    return;
  }
  diagnostics_->report(
      "frames_processed", node::Level::kOk,
      fmt::format("last frame {:.1f} ms", milliseconds_between(start_ns, clock_->steady_ns())));
}

void PerceptionService::publish(const std::vector<perception::Track>& tracks,
                                std::int64_t stamp_ns) {
  auto out = to_obstacle_list(tracks, stamp_ns, seq_++, settings_.publish_tentative);
  if (out.rejected > 0) {
    diagnostics_->report("track_non_finite", node::Level::kError,
                         std::to_string(out.rejected) + " track(s) with a non-finite field");
  }
  if (!obstacle_writer_->write(out.list)) {
    diagnostics_->report("obstacles_write_failed", node::Level::kWarn, "DDS refused the list");
  }
}

// No final list: an empty one would claim the water is clear. The contract's 1 s lifespan
// retires the last list at the subscribers.
void PerceptionService::deactivate() {
  frame_reader_.reset();
  state_reader_.reset();
  frames_.close();
  if (worker_.joinable()) worker_.join();
  obstacle_writer_.reset();
}

}  // namespace helmsman::perception_service
