// Replay into live services: a short run (simulator with its camera, perception, guidance)
// is recorded by helmsman-recorder, then helmsman-replay publishes parts of the recording
// on another domain, into a fresh perception (camera frames + vessel_state) and a fresh
// guidance (obstacles + state + mission). They give the recorded obstacle lists and plans
// again, compared with the samples decoded from the recording itself.
//
// Perception is deterministic on the same frames in the same order (the tracker runs on
// the frames' stamps, RANSAC has a fixed seed), but it takes the latest frame: one that
// arrived while the pipeline was busy is skipped, in the live run or in the replay, and
// the recorder (best effort) may miss a frame. So lists are paired by their stamp (the
// frame's) and positions get a tolerance of a few track updates on a moored tug.
// Guidance replans on its own clock from the latest inputs, and each receding replan has
// a wall-clock CBC limit (planner.yaml: 0.07 s; a time-limited plan is the best found so
// far): a replayed plan is not paired with one recorded plan; each of the replay's last
// plans (made on the tug's settled track) must have the same mode and lie within a path
// tolerance of one of the recording's last plans (0.5 m each, median 0.2 m), and keep clear
// of the tug, which the straight line to the goal runs through.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <span>
#include <vector>

#include "helmsman/bus/decode.hpp"
#include "helmsman/bus/participant.hpp"
#include "helmsman/recording/mcap.hpp"
#include "process.hpp"
#include "support.hpp"

namespace helmsman::test {
namespace {

using namespace std::chrono_literals;

#ifdef __SANITIZE_ADDRESS__
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
// Under the sanitizers the pipeline runs at about 1 Hz: fewer lists, slower replay.
constexpr int kObstacleLists = kSanitized ? 6 : 15;
constexpr int kPlans = kSanitized ? 3 : 6;
// Perception's replay slowed so that the pipeline takes (nearly) every frame; guidance's at
// the recorded pace, its replans are on its own clock anyway.
constexpr const char* kPerceptionRate = kSanitized ? "0.3" : "0.5";

// Own ship at rest at the origin heading north, a tug moored broadside 4 m ahead, the goal
// behind it and a little to starboard: the straight line to the goal runs through the tug,
// so guidance has to plan round what perception reports, the starboard way the shorter (no
// near tie for a time-limited solver to break).
constexpr double kTugX = 4.3, kTugHalfWidth = 0.15, kTugHalfLength = 0.485;

std::string simulator_config() {
  const std::string scenario =
      write_file("replay_scenario.yaml",
                 "name: replay\n"
                 "vessel: " HELMSMAN_SOURCE_DIR
                 "/config/vessels/tito_neri.yaml\n"
                 "classes: " HELMSMAN_SOURCE_DIR
                 "/config/vessels/classes.yaml\n"
                 "start: {x_m: 0.0, y_m: 0.0, psi_rad: 0.0}\n"
                 "goal: {x_m: 9.0, y_m: 1.0}\n"
                 "nominal_speed_mps: 0.3\n"
                 "duration_s: 600\n"
                 "obstacles:\n"
                 "  - id: moored_tug\n"
                 "    box: {x_m: 4.3, y_m: 0.0, psi_rad: 1.5708, length_m: 0.97, width_m: 0.30}\n"
                 "    height_m: 0.28\n"
                 "    class: tugboat\n"
                 "camera: {x_m: 0.3, y_m: 0.0, z_m: -0.25, yaw_rad: 0.0, pitch_rad: -0.1}\n");
  return write_file("replay_sim.yaml",
                    "scenario: " + scenario + "\ncamera: {enabled: true, rate_hz: 5}\n");
}

std::vector<std::string> service(const char* binary, int domain, std::vector<std::string> more) {
  std::vector<std::string> argv{binary, "--domain", std::to_string(domain), "--log-level", "warn"};
  argv.insert(argv.end(), more.begin(), more.end());
  return argv;
}

// Every sample of a topic with its arrival, in order.
template <class T>
class Collector {
 public:
  struct Arrival {
    T sample;
    std::chrono::steady_clock::time_point at;
  };
  Collector(bus::Participant& p, const std::string& topic)
      : reader_(p.reader<T>(topic, [this](const T& s, const bus::SampleMeta&) {
          std::lock_guard lock(m_);
          got_.push_back({s, std::chrono::steady_clock::now()});
        })) {}
  std::vector<Arrival> all() const {
    std::lock_guard lock(m_);
    return got_;
  }
  int matched() const { return reader_.matched(); }

 private:
  mutable std::mutex m_;
  std::vector<Arrival> got_;
  bus::Reader<T> reader_;
};

// Calls fn(log time [ns], sample) for each decoded sample of one topic in a recording, in
// file order.
template <class T, class Fn>
void for_each_recorded(const std::string& file, const std::string& topic, Fn fn) {
  std::map<std::uint16_t, std::string> topics;
  recording::ReadVisitor v;
  v.on_channel = [&](const recording::Channel& c) { topics[c.id] = c.topic; };
  v.on_message = [&](const recording::Message& m) {
    if (topics[m.channel_id] != topic) return;
    auto s = bus::decode<T>(std::span<const std::byte>(m.data));
    if (!s) ADD_FAILURE() << "undecodable " << topic << " sample in the recording";
    if (s) fn(m.log_time_ns, *s);
  };
  std::ifstream in(file, std::ios::binary);
  recording::read_mcap(in, v, {});
}

template <class T>
std::vector<T> recorded(const std::string& file, const std::string& topic) {
  std::vector<T> out;
  for_each_recorded<T>(file, topic, [&](std::uint64_t, T& s) { out.push_back(std::move(s)); });
  return out;
}

int with_obstacles(const std::vector<msg::ObstacleList>& lists) {
  return static_cast<int>(std::count_if(lists.begin(), lists.end(),
                                        [](const auto& l) { return !l.obstacles().empty(); }));
}

template <class T>
std::vector<T> samples(const std::vector<typename Collector<T>::Arrival>& a) {
  std::vector<T> out;
  for (const auto& x : a) out.push_back(x.sample);
  return out;
}

// Records the run once, into `file`, for both replays.
void record_run(const std::string& file) {
  std::filesystem::remove(file);
  const int domain = test_domain(0);
  const std::string err = temp_path("run_recorder.err");
  ChildProcess recorder(
      service(HELMSMAN_RECORDER, domain,
              {"--set", "output=" + file, "--set", "camera=true", "--set", "flush_period_s=0.5"}),
      err);
  bus::Participant monitor(on_domain(domain), contract::embedded(), "monitor", nullptr);
  bus::Participant control(on_domain(domain), contract::embedded(), "control", nullptr);
  Collector<msg::ObstacleList> obstacles(monitor, "helmsman/obstacles");
  Collector<msg::Trajectory> plans(control, "helmsman/trajectory");
  Collector<msg::ServiceStatus> heartbeats(monitor, "helmsman/service_status");
  // The recorder's readers exist (it reports active) before the services start: they then
  // discover each other as they come up, and the run's lists are in the file from the first.
  ASSERT_TRUE(eventually(
      [&] {
        for (const auto& h : heartbeats.all()) {
          if (h.sample.pid() == recorder.pid() && h.sample.state() == msg::LIFECYCLE_ACTIVE) {
            return true;
          }
        }
        return false;
      },
      60s))
      << read_file(err);
  ChildProcess sim(service(HELMSMAN_SIMULATOR, domain, {"--config", simulator_config()}));
  ChildProcess perception(service(HELMSMAN_PERCEPTION, domain, {}));
  ChildProcess guidance(service(HELMSMAN_GUIDANCE, domain, {}));
  const bool ran = eventually(
      [&] {
        const auto o = samples<msg::ObstacleList>(obstacles.all());
        return with_obstacles(o) >= kObstacleLists && plans.all().size() >= kPlans + 2u;
      },
      kSanitized ? 240s : 60s);
  EXPECT_TRUE(ran) << "the live run: " << obstacles.all().size() << " obstacle lists, "
                   << plans.all().size() << " plans";
  EXPECT_EQ(sim.stop(), 0);
  EXPECT_EQ(perception.stop(), 0);
  EXPECT_EQ(guidance.stop(), 0);
  recorder.signal(SIGTERM);
  EXPECT_EQ(recorder.wait_for_exit(30s), 0) << read_file(err);
}

// Replays `topics` of the recording onto `domain` at `rate` (waiting up to 60 s for their
// readers) and returns the exit code.
int replay(const std::string& file, int domain, const std::string& topics, const char* rate,
           const std::string& name, double start_s = 0.0) {
  support::ChildProcess r(
      {HELMSMAN_REPLAY, file, "--domain", std::to_string(domain), "--topics", topics, "--rate",
       rate, "--wait", "60", "--start", std::to_string(start_s)},
      support::SpawnOptions{"", "", temp_path(name + ".err")});
  return r.wait_for_exit(kSanitized ? 900s : 300s);
}

double distance(const msg::Obstacle& a, const msg::Obstacle& b) {
  return std::hypot(a.pose().x() - b.pose().x(), a.pose().y() - b.pose().y());
}

void expect_perception_replay(const std::string& file) {
  std::vector<std::int64_t> frames;  // stamps only: a frame is about 2 MB
  std::uint64_t first_frame_log_ns = 0, first_list_log_ns = 0;
  for_each_recorded<msg::CameraFrame>(file, "helmsman/camera_frame",
                                      [&](std::uint64_t at, const auto& f) {
                                        if (frames.empty()) first_frame_log_ns = at;
                                        frames.push_back(f.header().stamp_ns());
                                      });
  std::map<std::int64_t, msg::ObstacleList> before;
  for_each_recorded<msg::ObstacleList>(file, "helmsman/obstacles",
                                       [&](std::uint64_t at, const auto& l) {
                                         if (before.empty()) first_list_log_ns = at;
                                         before[l.header().stamp_ns()] = l;
                                       });
  ASSERT_GE(frames.size(), static_cast<std::size_t>(kObstacleLists));
  // The recorder may miss a list the test's own reader saw (14 of 15 under load).
  ASSERT_GE(before.size(), static_cast<std::size_t>(kObstacleLists - 2));

  const int domain = test_domain(1);
  bus::Participant planner(on_domain(domain), contract::embedded(), "guidance", nullptr);
  Collector<msg::ObstacleList> after(planner, "helmsman/obstacles");
  // The recorded frames are minutes old by now: age limit off, the stamps stay as recorded.
  ChildProcess perception(service(HELMSMAN_PERCEPTION, domain, {"--set", "max_frame_age_s=3600"}),
                          temp_path("replay_perception.err"));
  ASSERT_TRUE(eventually([&] { return after.matched() > 0; }, 60s)) << "perception discovered";
  // From 2 s before the live perception's first list: the frames before it came up are not
  // needed (vessel_state goes along; perception takes the pose from the frames).
  const double start_s =
      std::max(0.0, static_cast<double>(first_list_log_ns - first_frame_log_ns) * 1e-9 - 2.0);
  ASSERT_EQ(replay(file, domain, "helmsman/camera_frame,helmsman/vessel_state", kPerceptionRate,
                   "perception_replay", start_s),
            0)
      << read_file(temp_path("perception_replay.err"));
  // The last frame may still be in the pipeline when replay ends; nothing replaces it there.
  const std::int64_t last_frame_ns = frames.back();
  eventually(
      [&] {
        const auto a = after.all();
        return !a.empty() && a.back().sample.header().stamp_ns() == last_frame_ns;
      },
      kSanitized ? 60s : 10s);

  int paired = 0;
  double worst_m = 0.0;
  for (const auto& [list, at] : after.all()) {
    const auto it = before.find(list.header().stamp_ns());
    if (it == before.end()) continue;  // a frame the live pipeline skipped
    const msg::ObstacleList& was = it->second;
    if (was.obstacles().empty() != list.obstacles().empty()) continue;  // track confirmation
    ++paired;
    ASSERT_EQ(list.obstacles().size(), was.obstacles().size()) << "stamp " << it->first;
    for (const auto& o : list.obstacles()) {
      const auto nearest = std::min_element(
          was.obstacles().begin(), was.obstacles().end(),
          [&](const auto& a, const auto& b) { return distance(o, a) < distance(o, b); });
      worst_m = std::max(worst_m, distance(o, *nearest));
      EXPECT_EQ(o.obstacle_class(), nearest->obstacle_class());
      EXPECT_NEAR(o.length(), nearest->length(), 0.1);
    }
  }
  std::cout << "paired " << paired << " of " << after.all().size() << " replayed lists ("
            << before.size() << " recorded)"
            << ", worst position difference " << worst_m << " m\n";
  // Most frames give their list again (perception skips a frame that arrives while busy).
  EXPECT_GE(paired, static_cast<int>(before.size()) / 2) << "most frames give their list again";
  EXPECT_LT(worst_m, 0.05) << "the same tug where it was";
  EXPECT_GE(with_obstacles(samples<msg::ObstacleList>(after.all())), kObstacleLists / 2);
}

// The least distance of a plan's points from the moored tug's box (broadside: its length
// across the north axis).
double tug_clearance_m(const msg::Trajectory& t) {
  double least = INFINITY;
  for (const auto& p : t.points()) {
    const double dx = std::max(0.0, std::abs(p.position().x() - kTugX) - kTugHalfWidth);
    const double dy = std::max(0.0, std::abs(p.position().y()) - kTugHalfLength);
    least = std::min(least, std::hypot(dx, dy));
  }
  return least;
}

// The largest distance from a point of `a` to the polyline of `b`.
double path_gap_m(const msg::Trajectory& a, const msg::Trajectory& b) {
  double worst = 0.0;
  for (const auto& p : a.points()) {
    double best = INFINITY;
    for (std::size_t i = 1; i < b.points().size(); ++i) {
      const auto& u = b.points()[i - 1].position();
      const auto& v = b.points()[i].position();
      const double dx = v.x() - u.x(), dy = v.y() - u.y();
      const double len2 = dx * dx + dy * dy;
      const double t =
          len2 > 0 ? std::clamp(
                         ((p.position().x() - u.x()) * dx + (p.position().y() - u.y()) * dy) / len2,
                         0.0, 1.0)
                   : 0.0;
      best = std::min(
          best, std::hypot(u.x() + t * dx - p.position().x(), u.y() + t * dy - p.position().y()));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

std::vector<msg::Trajectory> moving(const std::vector<msg::Trajectory>& plans) {
  std::vector<msg::Trajectory> out;
  std::copy_if(plans.begin(), plans.end(), std::back_inserter(out),
               [](const auto& p) { return p.mode() != msg::PLAN_HOLD; });
  return out;
}

void expect_guidance_replay(const std::string& file) {
  // Holds (the obstacle list older than obstacle_timeout_s: under the sanitizers perception
  // publishes that rarely; a gap near the limit holds in one run and not the other) are
  // only counted; the plans round the tug are compared by shape.
  const auto recorded_plans = recorded<msg::Trajectory>(file, "helmsman/trajectory");
  const auto before = moving(recorded_plans);
  ASSERT_GE(before.size(), static_cast<std::size_t>(kPlans));
  const int domain = test_domain(1);
  bus::Participant control(on_domain(domain), contract::embedded(), "control", nullptr);
  Collector<msg::Trajectory> after(control, "helmsman/trajectory");
  ChildProcess guidance(service(HELMSMAN_GUIDANCE, domain, {}), temp_path("replay_guidance.err"));
  ASSERT_TRUE(eventually([&] { return after.matched() > 0; }, 60s)) << "guidance discovered";
  ASSERT_EQ(replay(file, domain, "helmsman/obstacles,helmsman/vessel_state,helmsman/mission", "1",
                   "guidance_replay"),
            0)
      << read_file(temp_path("guidance_replay.err"));
  const auto replayed_plans = samples<msg::Trajectory>(after.all());
  const auto plans = moving(replayed_plans);
  std::cout << "plans recorded " << recorded_plans.size() << " (" << before.size()
            << " moving), replayed " << replayed_plans.size() << " (" << plans.size()
            << " moving)\n";
  // Guidance replans on its own clock: under load fewer plans fit in the replay (5 of 6).
  ASSERT_GE(plans.size(), static_cast<std::size_t>(kPlans / 2))
      << read_file(temp_path("replay_guidance.err"));

  // The last recorded plans were made on the tug's settled track; so are the replay's.
  const msg::Trajectory& reference = before.back();
  // The planner keeps about 0.3 m from the reported box; the straight line runs through it.
  EXPECT_GT(tug_clearance_m(reference), 0.2) << "the recorded plan goes round the tug";
  std::vector<double> gaps;
  double worst_m = 0.0;
  for (std::size_t i = plans.size() - std::min<std::size_t>(plans.size(), kPlans); i < plans.size();
       ++i) {
    const auto& p = plans[i];
    EXPECT_EQ(p.mode(), reference.mode());
    ASSERT_GE(p.points().size(), 2u);
    // Nearest recorded plan in shape: the replans differ by the time limit and start state.
    double best = INFINITY;
    for (std::size_t j = before.size() - std::min<std::size_t>(before.size(), kPlans);
         j < before.size(); ++j) {
      best = std::min(best, std::max(path_gap_m(p, before[j]), path_gap_m(before[j], p)));
    }
    std::cout << "  replayed plan " << i << ": path gap " << best << " m, tug clearance "
              << tug_clearance_m(p) << " m\n";
    EXPECT_GT(tug_clearance_m(p), 0.2) << "round the tug perception reported";
    worst_m = std::max(worst_m, best);
    gaps.push_back(best);
  }
  std::sort(gaps.begin(), gaps.end());
  const double median_m = gaps[gaps.size() / 2];
  std::cout << "compared " << gaps.size() << " replayed plans, path gap median " << median_m
            << " m, worst " << worst_m << " m\n";
  // A 0.07 s incumbent round the tug may differ from another by some decimetres (measured
  // up to 0.37 m); most are the same plan within centimetres (medians 0.07-0.13 m).
  EXPECT_LT(worst_m, 0.5) << "the same way round the tug";
  EXPECT_LT(median_m, 0.2) << "mostly the same plan";
}

TEST(Replay, IntoPerceptionAndGuidanceGivesTheRecordedOutputsAgain) {
  const std::string file = temp_path("run.mcap");
  record_run(file);
  ASSERT_FALSE(HasFailure()) << "no run to replay";
  {
    SCOPED_TRACE("perception");
    expect_perception_replay(file);
  }
  {
    SCOPED_TRACE("guidance");
    expect_guidance_replay(file);
  }
}

}  // namespace
}  // namespace helmsman::test
