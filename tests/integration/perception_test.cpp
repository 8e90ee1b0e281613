// helmsman-perception over DDS with the real simulator: a tug moored 4 m ahead of the
// own ship appears on helmsman/obstacles where the simulator's truth says it is, with its
// class, at the camera rate, with the frame's pose and with the pose from vessel_state +
// mount; garbage camera frames from another writer are dropped with a
// diagnostic while the service keeps publishing; a bad config exits 2; a frame folder
// published by helmsman-camera in the simulator's place is seen too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <numbers>
#include <optional>
#include <vector>

#include "config_rejected.hpp"
#include "helmsman/bus/participant.hpp"
#include "helmsman/frame_folder/frame_folder.hpp"
#include "process.hpp"
#include "support.hpp"

namespace helmsman::test {
namespace {

using namespace std::chrono_literals;

// The last sample of a topic, how many came, and the latency of each from its header stamp.
template <class T>
class LastSample {
 public:
  LastSample(bus::Participant& p, const std::string& topic)
      : reader_(p.reader<T>(topic, [this](const T& s, const bus::SampleMeta& meta) {
          std::lock_guard lock(m_);
          last_ = s;
          ++count_;
          stamp_to_reception_ns_.push_back(meta.reception_timestamp_ns - s.header().stamp_ns());
        })) {}
  std::optional<T> last() const {
    std::lock_guard lock(m_);
    return last_;
  }
  int count() const {
    std::lock_guard lock(m_);
    return count_;
  }
  std::vector<std::int64_t> latencies_ns() const {
    std::lock_guard lock(m_);
    return stamp_to_reception_ns_;
  }

 private:
  mutable std::mutex m_;
  std::optional<T> last_;
  int count_ = 0;
  std::vector<std::int64_t> stamp_to_reception_ns_;
  bus::Reader<T> reader_;
};

// Own ship at the origin heading north, camera 0.3 m forward of its origin; no wind, waves
// or current, so the own ship stays where it starts. `bodies` adds obstacles or traffic.
std::string scenario_file(const std::string& name, const std::string& bodies) {
  return write_file(name + "_scenario.yaml",
                    "name: " + name +
                        "\n"
                        "vessel: " HELMSMAN_SOURCE_DIR
                        "/config/vessels/tito_neri.yaml\n"
                        "classes: " HELMSMAN_SOURCE_DIR
                        "/config/vessels/classes.yaml\n"
                        "start: {x_m: 0.0, y_m: 0.0, psi_rad: 0.0}\n"
                        "goal: {x_m: 0.0, y_m: 20.0}\n"
                        "nominal_speed_mps: 0.3\n"
                        "duration_s: 600\n" +
                        bodies +
                        "camera: {x_m: 0.3, y_m: 0.0, z_m: -0.25, yaw_rad: 0.0, pitch_rad: "
                        "-0.1}\n");
}

// A broadside tug moored 4 m ahead of the camera.
const char* kMooredTug =
    "obstacles:\n"
    "  - id: moored_tug\n"
    "    box: {x_m: 4.3, y_m: 0.0, psi_rad: 1.5708, length_m: 0.97, width_m: 0.30}\n"
    "    height_m: 0.28\n"
    "    class: tugboat\n";

// A tug crossing the view from port to starboard, 4 m ahead, at 0.15 m/s heading east.
const char* kCrossingTug =
    "traffic:\n"
    "  - id: crossing_tug\n"
    "    class: tugboat\n"
    "    start: {x_m: 4.3, y_m: -1.6, psi_rad: 1.5708}\n"
    "    speed_mps: 0.15\n"
    "    waypoints: [{x_m: 4.3, y_m: 6.0}]\n";

std::string simulator_config(const char* bodies = kMooredTug) {
  const std::string name = bodies == kMooredTug ? "perception_moored" : "perception_moving";
  return write_file(name + "_sim.yaml", "scenario: " + scenario_file(name, bodies) +
                                            "\n"
                                            "truth_rate_hz: 10\n"
                                            "camera: {enabled: true, rate_hz: 10}\n");
}

std::vector<std::string> perception_args(int domain, const std::string& config) {
  std::vector<std::string> args{HELMSMAN_PERCEPTION, "--domain", std::to_string(domain),
                                "--log-level", "warn"};
  if (!config.empty()) args.insert(args.end(), {"--config", config});
  return args;
}

struct Stack {
  explicit Stack(int domain, const std::string& perception_config = "",
                 const char* bodies = kMooredTug)
      : sim({HELMSMAN_SIMULATOR, "--domain", std::to_string(domain), "--config",
             simulator_config(bodies), "--log-level", "warn"}),
        perception(perception_args(domain, perception_config)) {}
  ChildProcess sim;
  ChildProcess perception;
};

// Subscribes like the planner (obstacles) and the evaluation (truth).
struct Watch {
  explicit Watch(int domain)
      : guidance(on_domain(domain), contract::embedded(), "guidance", nullptr),
        evaluation(on_domain(domain), contract::embedded(), "evaluation", nullptr),
        obstacles(guidance, "helmsman/obstacles"),
        truth(evaluation, "helmsman/truth/obstacles") {}
  bool sees_an_obstacle() const {
    const auto l = obstacles.last();
    return l && !l->obstacles().empty();
  }
  bus::Participant guidance, evaluation;
  LastSample<msg::ObstacleList> obstacles;
  LastSample<msg::ObstacleList> truth;
};

double axis_error(double a, double b) {  // heading difference modulo pi, [0, pi/2]
  const double d = std::abs(std::remainder(a - b, std::numbers::pi));
  return d;
}

void expect_matches_truth(const msg::Obstacle& seen, const msg::Obstacle& truth) {
  const double error =
      std::hypot(seen.pose().x() - truth.pose().x(), seen.pose().y() - truth.pose().y());
  std::printf(
      "[ figures  ] position error vs truth %.3f m, heading %.3f rad (truth %.3f), "
      "length %.3f m, confidence %.2f\n",
      error, seen.pose().psi(), truth.pose().psi(), seen.length(), seen.confidence());
  EXPECT_LT(error, 0.3);
  EXPECT_EQ(seen.obstacle_class(), msg::OBSTACLE_TUGBOAT);
  EXPECT_EQ(seen.source(), msg::SOURCE_PERCEPTION);
  EXPECT_LT(axis_error(seen.pose().psi(), truth.pose().psi()), std::numbers::pi / 8);
  EXPECT_NEAR(seen.length(), 0.97, 0.1);
  EXPECT_LT(std::hypot(seen.velocity().vx(), seen.velocity().vy()), 0.2);  // moored
  for (double c : seen.covariance()) EXPECT_TRUE(std::isfinite(c));
  EXPECT_GT(seen.covariance()[0], 0.0);
  EXPECT_GT(seen.covariance()[5], 0.0);
}

double percentile_ms(std::vector<std::int64_t> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return double(v[std::size_t(q * double(v.size() - 1))]) * 1e-6;
}

TEST(Perception, DetectsTheMooredTugWhereTheTruthSaysAndKeepsPublishing) {
  const int domain = test_domain(0);
  Watch watch(domain);
  Stack stack(domain);
  ASSERT_TRUE(eventually([&] { return watch.sees_an_obstacle(); }, 20s))
      << "no obstacle on helmsman/obstacles within 20 s (" << watch.obstacles.count() << " lists)";
  const int lists_before = watch.obstacles.count();
  std::this_thread::sleep_for(3s);
  const int lists = watch.obstacles.count() - lists_before;
  std::printf(
      "[ figures  ] %d obstacle lists in 3 s; frame stamp -> list received p50 %.1f ms, "
      "max %.1f ms\n",
      lists, percentile_ms(watch.obstacles.latencies_ns(), 0.5),
      percentile_ms(watch.obstacles.latencies_ns(), 1.0));
  // The service drops stale frames by design, so a slow build (sanitizers) publishes fewer
  // lists: assert steady publishing here; the rate itself is a benchmark figure (printed).
#ifndef __SANITIZE_ADDRESS__  // the Debug sanitizer build runs the PCL stages at under 2 Hz
  EXPECT_GE(lists, 6) << "the obstacle stream stalled (under 2 Hz)";
#else
  EXPECT_GE(lists, 2) << "the obstacle stream stalled";
#endif
  const auto seen = watch.obstacles.last();
  const auto truth = watch.truth.last();
  ASSERT_TRUE(truth.has_value()) << "no truth from the simulator";
  ASSERT_EQ(seen->obstacles().size(), 1u) << "one vessel in view";
  ASSERT_EQ(truth->obstacles().size(), 1u);
  expect_matches_truth(seen->obstacles()[0], truth->obstacles()[0]);
  EXPECT_EQ(seen->source_id(), "perception");
  EXPECT_EQ(stack.perception.stop(), 0);
}

// The end-to-end case: a moving vessel in view appears with the right position,
// heading (bow, not only the axis) and velocity.
TEST(Perception, TracksAMovingTugWithItsPositionHeadingAndVelocity) {
#ifdef __SANITIZE_ADDRESS__
  // At the Debug sanitizer build's frame rate (under 2 Hz with the PCL stages) frames age
  // past max_frame_age_s and the track lags the tug by more than the 0.3 m asked here.
  GTEST_SKIP() << "real-time tracking figures: release build only";
#endif
  const int domain = test_domain(0);
  Watch watch(domain);
  Stack stack(domain, "", kCrossingTug);
  ASSERT_TRUE(eventually([&] { return watch.sees_an_obstacle(); }, 20s))
      << "the crossing tug never appeared on helmsman/obstacles";
  std::this_thread::sleep_for(4s);  // let the track's velocity settle
  const auto seen = watch.obstacles.last();
  const auto truth = watch.truth.last();
  ASSERT_TRUE(seen && truth);
  ASSERT_EQ(seen->obstacles().size(), 1u);
  ASSERT_EQ(truth->obstacles().size(), 1u);
  const auto& o = seen->obstacles()[0];
  const auto& t = truth->obstacles()[0];
  const double error = std::hypot(o.pose().x() - t.pose().x(), o.pose().y() - t.pose().y());
  const double heading_error =
      std::abs(std::remainder(o.pose().psi() - t.pose().psi(), 2 * std::numbers::pi));
  std::printf(
      "[ figures  ] moving tug: position error %.3f m, heading error %.3f rad, "
      "velocity (%.3f, %.3f) m/s vs truth (%.3f, %.3f)\n",
      error, heading_error, o.velocity().vx(), o.velocity().vy(), t.velocity().vx(),
      t.velocity().vy());
  EXPECT_LT(error, 0.3);
  EXPECT_LT(heading_error, std::numbers::pi / 8) << "heading (with bow direction) is off";
  EXPECT_NEAR(o.velocity().vy(), 0.15, 0.08);
  EXPECT_NEAR(o.velocity().vx(), 0.0, 0.08);
  EXPECT_EQ(o.obstacle_class(), msg::OBSTACLE_TUGBOAT);
  EXPECT_EQ(stack.perception.stop(), 0);
}

// The other pose source: the own ship's (measured, noisy) vessel_state composed with the
// mount, as for a camera driver that sends no pose.
TEST(Perception, CameraPoseFromVesselStateAndMountAlsoFindsTheTug) {
  const int domain = test_domain(0);
  Watch watch(domain);
  Stack stack(domain, write_file("perception_state_pose.yaml",
                                 "camera_pose: vessel_state\n"
                                 "camera_mount: {x_m: 0.3, y_m: 0.0, z_m: -0.25, yaw_rad: 0.0, "
                                 "pitch_rad: -0.1}\n"));
  ASSERT_TRUE(eventually([&] { return watch.sees_an_obstacle(); }, 20s));
  std::this_thread::sleep_for(1s);
  const auto seen = watch.obstacles.last();
  const auto truth = watch.truth.last();
  ASSERT_TRUE(truth.has_value());
  ASSERT_EQ(seen->obstacles().size(), 1u);
  expect_matches_truth(seen->obstacles()[0], truth->obstacles()[0]);
  EXPECT_EQ(stack.perception.stop(), 0);
}

// A frame whose buffers disagree with its intrinsics, and one with a NaN pose.
std::vector<msg::CameraFrame> bad_frames() {
  msg::CameraFrame wrong_size;
  wrong_size.camera_id("d435i");
  wrong_size.intrinsics().width(848);
  wrong_size.intrinsics().height(480);
  wrong_size.intrinsics().fx(612);
  wrong_size.intrinsics().fy(612);
  wrong_size.color_rgb8().assign(1000, 7);
  wrong_size.depth_mm().assign(77, 1234);
  wrong_size.orientation({1, 0, 0, 0});
  msg::CameraFrame nan_pose = wrong_size;
  nan_pose.color_rgb8().assign(848 * 480 * 3, 90);
  nan_pose.depth_mm().assign(848 * 480, 1500);
  nan_pose.position({NAN, 0, -0.2});
  return {wrong_size, nan_pose};
}

std::uint64_t diagnostic_count(const msg::ServiceStatus& s, const std::string& name) {
  for (const auto& d : s.diagnostics()) {
    if (d.name() == name) return d.count();
  }
  return 0;
}

TEST(Perception, GarbageFramesAreDroppedWithADiagnosticAndPublishingGoesOn) {
  const int domain = test_domain(0);
  Watch watch(domain);
  bus::Participant supervisor(on_domain(domain), contract::embedded(), "supervisor", nullptr);
  std::mutex m;
  std::optional<msg::ServiceStatus> status;
  auto status_reader = supervisor.reader<msg::ServiceStatus>(
      "helmsman/service_status", [&](const msg::ServiceStatus& s, const auto&) {
        if (s.service_name() != "perception") return;
        std::lock_guard lock(m);
        status = s;
      });
  bus::Participant fake_camera(on_domain(domain), contract::embedded(), "simulator", nullptr);
  auto frames = fake_camera.writer<msg::CameraFrame>("helmsman/camera_frame");
  Stack stack(domain);
  ASSERT_TRUE(eventually([&] { return watch.sees_an_obstacle(); }, 20s));
  const int lists_before = watch.obstacles.count();
  auto bad = bad_frames();
  auto counted = [&](const char* key) {
    std::lock_guard lock(m);
    return status && diagnostic_count(*status, key) > 0;
  };
  // The reader keeps the latest frame only and the simulator's real frames come at 10 Hz,
  // so a bad frame may be overwritten before it is processed (an ASan build processes a
  // few frames a second): send them for at least 3 s and until both kinds were counted.
  const auto start = std::chrono::steady_clock::now();
  // And a good frame stamped an hour ahead: dropped, and the later frames still count.
  msg::CameraFrame future = bad[1];
  future.position({0, 0, -0.2});
  for (std::int64_t i = 0; std::chrono::steady_clock::now() < start + 30s; ++i) {
    auto& f = i % 3 == 2 ? future : bad[std::size_t(i % 3)];
    f.header().stamp_ns(std::chrono::duration_cast<std::chrono::nanoseconds>(
                            std::chrono::system_clock::now().time_since_epoch())
                            .count() +
                        (i % 3 == 2 ? 3'600'000'000'000 : 0));
    frames.write(f);
    std::this_thread::sleep_for(70ms);
    if (std::chrono::steady_clock::now() > start + 3s && counted("camera_frame_invalid") &&
        counted("camera_frame_bad_pose") && counted("camera_frame_from_the_future")) {
      break;
    }
  }
  // Stopped would be none or one; an ASan build under a parallel ctest managed 7 in 3 s
  // (the real frames come at 10 Hz, each taking tens of ms there), so only ask for a few.
  EXPECT_GE(watch.obstacles.count() - lists_before, 3) << "publishing stopped";
  EXPECT_TRUE(watch.sees_an_obstacle()) << "the tug was lost among bad frames";
  std::this_thread::sleep_for(1s);  // a heartbeat with the counts
  const auto processed = [&] {
    std::lock_guard lock(m);
    return diagnostic_count(*status, "frames_processed");
  };
  const std::uint64_t processed_before = processed();
  EXPECT_TRUE(eventually([&] { return processed() > processed_before; }, 5s))
      << "a frame from the future stopped the later ones";
  {
    std::lock_guard lock(m);
    ASSERT_TRUE(status.has_value());
    EXPECT_GT(diagnostic_count(*status, "camera_frame_invalid"), 0u);
    EXPECT_GT(diagnostic_count(*status, "camera_frame_bad_pose"), 0u);
    EXPECT_GT(diagnostic_count(*status, "camera_frame_from_the_future"), 0u);
    EXPECT_GT(diagnostic_count(*status, "frames_processed"), 0u);
    EXPECT_EQ(diagnostic_count(*status, "pipeline_error"), 0u);
  }
  EXPECT_EQ(stack.perception.stop(), 0) << "the service did not survive bad frames";
}

// helmsman-camera --from DIR in the simulator's place: a frame folder written by camtool
// (the harbour scene, own ship at rest) feeds perception over DDS, and perception reports
// the folder's vessels where its ground truth puts them.
TEST(Perception, FrameFolderThroughHelmsmanCameraIsSeen) {
  const std::string dir = temp_path("harbour_frames");
  std::filesystem::remove_all(dir);
  ChildProcess camtool({HELMSMAN_CAMTOOL, "frames", "--out", dir, "--frames", "10", "--speed", "0"},
                       temp_path("camtool.err"));
  ASSERT_EQ(camtool.wait_for_exit(120s), 0) << read_file(temp_path("camtool.err"));
  const auto truth = frame_folder::read_frame(dir + "/000000.json").truth.value();
  const int domain = test_domain(0);
  Watch watch(domain);
  std::vector<std::string> perception_argv = perception_args(domain, "");
#ifdef __SANITIZE_ADDRESS__
  // The Debug sanitizer build processes a frame in more than the tracker's max_coast_s, so
  // the stream counts as starved (no lists) unless the tracker may coast that long.
  perception_argv.insert(perception_argv.end(), {"--set", "pipeline.tracker.max_coast_s=10"});
#endif
  ChildProcess perception(perception_argv, temp_path("folder_perception.err"));
  // The folder over and over (1 s a pass) until perception has confirmed its tracks.
  ChildProcess camera({HELMSMAN_CAMERA, "--from", dir, "--domain", std::to_string(domain),
                       "--loops", "1000", "--wait", "30"},
                      temp_path("camera.err"));
  ASSERT_TRUE(eventually([&] { return watch.sees_an_obstacle(); }, 60s))
      << "no obstacle from the frame folder: " << read_file(temp_path("camera.err"))
      << read_file(temp_path("folder_perception.err"));
  const auto seen = *watch.obstacles.last();
  int vessels_found = 0;
  for (const auto& o : seen.obstacles()) {
    for (const auto& t : truth) {
      const double d = std::hypot(o.pose().x() - t.body.x_m, o.pose().y() - t.body.y_m);
      const bool vessel = t.body.body_class != camera::BodyClass::kStaticBox;
      vessels_found += vessel && d < 0.3 ? 1 : 0;
    }
  }
  EXPECT_GE(vessels_found, 1) << seen.obstacles().size() << " obstacles reported";
  EXPECT_EQ(camera.stop(), 0) << read_file(temp_path("camera.err"));
  EXPECT_EQ(perception.stop(), 0);
}

// A bad folder is bad input: exit 2 with the problem named, nothing published.
TEST(Perception, HelmsmanCameraRefusesABadFolder) {
  const std::string dir = temp_path("bad_frames");
  std::filesystem::remove_all(dir);
  ChildProcess camtool({HELMSMAN_CAMTOOL, "frames", "--out", dir, "--frames", "1"});
  ASSERT_EQ(camtool.wait_for_exit(60s), 0);
  std::ofstream(dir + "/000000_depth.png") << "not a png";
  const std::string err = temp_path("bad_camera.err");
  ChildProcess corrupt({HELMSMAN_CAMERA, "--from", dir, "--wait", "0"}, err);
  EXPECT_EQ(corrupt.wait_for_exit(30s), 2);
  EXPECT_NE(read_file(err).find("000000_depth.png"), std::string::npos) << read_file(err);
  std::filesystem::remove(dir + "/000000.json");
  ChildProcess empty({HELMSMAN_CAMERA, "--from", dir, "--wait", "0"}, err);
  EXPECT_EQ(empty.wait_for_exit(30s), 2);
  EXPECT_NE(read_file(err).find("no frame sidecar"), std::string::npos) << read_file(err);
}

TEST(Perception, BadConfigExitsTwoNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"pipeline: {tracker: {confirm_hitz: 3}}\n", "confirm_hitz"},
      {"camera_pose: gps\n", "camera_pose"},
      {"pipeline: {depth: {decimation: {factor: 0}}}\n", "factor"}};
  for (const auto& [yaml, key] : cases) {
    expect_config_rejected(HELMSMAN_PERCEPTION,
                           {"--config", write_file("perception_bad.yaml", yaml)}, key);
  }
}

}  // namespace
}  // namespace helmsman::test
