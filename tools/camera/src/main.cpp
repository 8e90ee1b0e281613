// helmsman-camera --from DIR: publishes an RGB-D frame folder (libs/frame_folder; camtool
// frames, perctool eval --write-frames) as helmsman/camera_frame, a drop-in for the
// simulator's camera: frames at their recorded spacing (divided by --rate), stamps rebased
// so the first frame is stamped now (perception drops frames older than max_frame_age_s),
// the camera pose and intrinsics as the sidecar gives them.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "conversions.hpp"
#include "helmsman/bus/participant.hpp"
#include "helmsman/cli/cli.hpp"
#include "helmsman/frame_folder/frame_folder.hpp"

namespace {

using namespace helmsman;
using Clock = std::chrono::steady_clock;

struct Args {
  std::string dir;
  double rate = 1.0;
  int domain = 0;
  double wait_s = 5.0;
  int loops = 1;
  bool json = false;
};

// SIGTERM / SIGINT end the stream after the current frame (exit 0, like a service).
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop = true; }

// Sleeps until `when` unless a signal ends the stream first; false then.
bool sleep_until(Clock::time_point when) {
  while (!g_stop && Clock::now() < when) {
    std::this_thread::sleep_for(
        std::min<Clock::duration>(when - Clock::now(), std::chrono::milliseconds(20)));
  }
  return !g_stop;
}

std::int64_t system_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// A bad folder is bad input (exit 2), found before anything is published where possible.
frame_folder::FolderFrame read(const std::string& sidecar) {
  try {
    return frame_folder::read_frame(sidecar, false);
  } catch (const frame_folder::FolderError& e) {
    throw cli::UsageError(e.what());
  }
}

bool wait_for_reader(bus::Writer<msg::CameraFrame>& w, double seconds) {
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (w.matched() == 0 && Clock::now() < end && !g_stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return w.matched() > 0;
}

int publish_folder(const Args& a) {
  std::vector<std::string> sidecars;
  try {
    sidecars = frame_folder::list_frames(a.dir);
  } catch (const frame_folder::FolderError& e) {
    throw cli::UsageError(e.what());
  }
  frame_folder::FolderFrame frame = read(sidecars.front());
  const std::int64_t first_stamp_ns = frame.frame.stamp_ns;
  bus::ParticipantConfig pc;
  pc.domain = a.domain;
  bus::Participant participant(pc, contract::embedded(), "camera", nullptr);
  auto writer = participant.writer<msg::CameraFrame>("helmsman/camera_frame");
  if (!wait_for_reader(writer, a.wait_s)) spdlog::info("no camera_frame reader yet");
  spdlog::info("publishing {} frames of {} at rate {}", sidecars.size(), a.dir, a.rate);

  msg::CameraFrame message;
  std::uint64_t seq = 0, sent = 0, late_frames = 0;
  std::chrono::nanoseconds lag{0};
  std::int64_t loop_offset_ns = 0, last_ns = 0;
  const auto start = Clock::now();
  const std::int64_t start_system_ns = system_now_ns();
  for (int loop = 0; loop < a.loops && !g_stop; ++loop) {
    for (std::size_t i = 0; i < sidecars.size(); ++i) {
      if (loop > 0 || i > 0) frame = read(sidecars[i]);
      // Recorded spacing, scaled; a loop follows the last frame one frame period later.
      const std::int64_t since_first_ns = frame.frame.stamp_ns - first_stamp_ns + loop_offset_ns;
      if (since_first_ns < last_ns) throw cli::UsageError(sidecars[i] + ": stamp goes backwards");
      last_ns = since_first_ns;
      // Behind schedule (reading the PNGs took longer than the spacing): the rest of the
      // stream shifts by the lag, so no frame is stamped in the past (perception drops
      // frames older than max_frame_age_s).
      auto due = std::chrono::nanoseconds(
                     static_cast<std::int64_t>(static_cast<double>(since_first_ns) / a.rate)) +
                 lag;
      if (const auto late = Clock::now() - (start + due); late > Clock::duration::zero()) {
        lag += std::chrono::duration_cast<std::chrono::nanoseconds>(late);
        due += std::chrono::duration_cast<std::chrono::nanoseconds>(late);
        ++late_frames;
      }
      if (!sleep_until(start + due)) break;
      simulator_service::camera_frame(frame.frame, frame.camera_id, start_system_ns + due.count(),
                                      seq++, message);
      if (writer.write(message)) ++sent;
    }
    loop_offset_ns =
        last_ns + (sidecars.size() > 1 ? last_ns / std::int64_t(sidecars.size() - 1) : 100'000'000);
  }
  writer.flush(2.0);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  spdlog::info("published {} frames in {:.1f} s ({} late: the stream shifted by {:.2f} s)", sent,
               seconds, late_frames, static_cast<double>(lag.count()) * 1e-9);
  if (a.json) {
    std::cout << nlohmann::json{{"dir", a.dir},
                                {"frames", sent},
                                {"late_frames", late_frames},
                                {"seconds", seconds}}
                     .dump()
              << "\n";
  }
  return sent > 0 || g_stop ? cli::kExitOk : cli::kExitFailed;
}

}  // namespace

int main(int argc, char** argv) {
  cli::App app("helmsman-camera",
               "Publishes an RGB-D frame folder (PNG colour, 16-bit PNG depth in mm, JSON\n"
               "sidecars) as helmsman/camera_frame, in place of the simulator's camera: at the\n"
               "recorded frame spacing, stamps rebased to now.",
               "0 published, 1 nothing published, 2 bad usage or a bad folder (missing sidecar,\n"
               "image of the wrong size or type, corrupt PNG)");
  Args a;
  app.add_option("--from", a.dir, "frame folder")->type_name("DIR")->required();
  app.add_option("--rate", a.rate, "speed factor (default 1 = recorded spacing)")
      ->check(cli::number(0.01, 100.0));
  app.add_option("--loops", a.loops, "times through the folder (default 1)")
      ->check(cli::integer(1, 1'000'000));
  app.add_option("--domain", a.domain, "DDS domain (default 0)")->check(cli::integer(0, 232));
  app.add_option("--wait", a.wait_s, "seconds to wait for a reader before the first frame")
      ->check(cli::number(0.0, 600.0));
  cli::add_json(app, a.json);
  if (auto code = app.parse_args(argc, argv)) return *code;
  spdlog::set_default_logger(spdlog::stderr_color_mt("camera"));
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  return cli::run(app, [&] { return publish_folder(a); });
}
