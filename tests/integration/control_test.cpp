// helmsman-control over DDS with the real simulator and guidance: the vessel moves along
// the plan (truth, as the evaluation sees it); when the simulator dies the vessel state
// goes stale and control publishes a zero-thrust hold (and zero force) within 1 s (the
// trajectory stays: it is transient local); bad config exits 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>

#include "config_rejected.hpp"
#include "helmsman/bus/participant.hpp"
#include "paper_simulator.hpp"
#include "process.hpp"
#include "support.hpp"

namespace helmsman::test {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// Reads truth as the evaluation does, commands and control status as the monitor does.
class LoopWatcher {
 public:
  explicit LoopWatcher(int domain)
      : evaluation_(on_domain(domain), contract::embedded(), "evaluation", nullptr),
        monitor_(on_domain(domain), contract::embedded(), "monitor", nullptr),
        truth_(evaluation_.reader<msg::VesselState>("helmsman/truth/vessels",
                                                    [this](const msg::VesselState& s, const auto&) {
                                                      if (s.vessel_id() != "own") return;
                                                      std::lock_guard lock(m_);
                                                      if (!first_truth_) first_truth_ = s;
                                                      truth_msg_ = s;
                                                    })),
        plan_(evaluation_.reader<msg::Trajectory>("helmsman/trajectory",
                                                  [this](const msg::Trajectory& t, const auto&) {
                                                    std::lock_guard lock(m_);
                                                    plan_msg_ = t;
                                                  })),
        command_(monitor_.reader<msg::ThrusterCommand>(
            "helmsman/thruster_command",
            [this](const msg::ThrusterCommand& c, const auto&) {
              std::lock_guard lock(m_);
              command_msg_ = c;
              command_at_ = Clock::now();
              if (!c.hold()) {
                max_propeller_rps_ =
                    std::max({max_propeller_rps_, std::abs(c.starboard().propeller_speed()),
                              std::abs(c.port().propeller_speed())});
              }
            })),
        force_(monitor_.reader<msg::GeneralizedForce>(
            "helmsman/force_command",
            [this](const msg::GeneralizedForce& f, const auto&) {
              std::lock_guard lock(m_);
              force_msg_ = f;
              if (!f.hold()) max_surge_force_ = std::max(max_surge_force_, f.surge_force());
            })),
        status_(monitor_.reader<msg::ControlStatus>(
            "helmsman/control_status", [this](const msg::ControlStatus& s, const auto&) {
              std::lock_guard lock(m_);
              status_msg_ = s;
              max_cross_track_ = std::max(max_cross_track_, s.mode() == msg::CONTROL_TRACKING
                                                                ? std::abs(s.cross_track_error())
                                                                : 0.0);
            })) {}

  template <class F>
  auto with(F f) {
    std::lock_guard lock(m_);
    return f(*this);
  }
  std::optional<msg::VesselState> first_truth_, truth_msg_;
  std::optional<msg::Trajectory> plan_msg_;
  std::optional<msg::ThrusterCommand> command_msg_;
  Clock::time_point command_at_;
  double max_propeller_rps_ = 0.0;  // while not holding
  std::optional<msg::GeneralizedForce> force_msg_;
  double max_surge_force_ = 0.0;  // while not holding [N]
  std::optional<msg::ControlStatus> status_msg_;
  double max_cross_track_ = 0.0;

 private:
  std::mutex m_;
  bus::Participant evaluation_, monitor_;
  bus::Reader<msg::VesselState> truth_;
  bus::Reader<msg::Trajectory> plan_;
  bus::Reader<msg::ThrusterCommand> command_;
  bus::Reader<msg::GeneralizedForce> force_;
  bus::Reader<msg::ControlStatus> status_;
};

bool zero_thrust_hold(const msg::ThrusterCommand& c) {
  return c.hold() && c.starboard().propeller_speed() == 0.0 && c.port().propeller_speed() == 0.0 &&
         c.bow_pwm() == 0.0;
}

double distance(const msg::VesselState& a, const msg::VesselState& b) {
  return std::hypot(a.pose().x() - b.pose().x(), a.pose().y() - b.pose().y());
}

// The paper simulator, guidance (no perception here: it plans without obstacle lists, with
// `guidance_mode`) and control (the default MPC) on one domain.
struct ControlStack {
  ControlStack(int domain, const std::string& guidance_mode)
      : sim(paper_simulator(domain, "control_" + guidance_mode + "_sim.yaml")),
        guidance({HELMSMAN_GUIDANCE, "--domain", std::to_string(domain), "--log-level", "warn",
                  "--set", "mode=" + guidance_mode, "--set", "plan_without_obstacle_source=true"}),
        control({HELMSMAN_CONTROL, "--domain", std::to_string(domain), "--log-level", "warn"}) {}
  ChildProcess sim, guidance, control;
};

TEST(Control, FollowsThePlanAndHoldsWithZeroThrustWhenTheStateStops) {
  const int domain = test_domain(0);
  LoopWatcher watch(domain);
  ControlStack stack(domain, "receding");
  auto& [sim, guidance, control] = stack;
  ASSERT_TRUE(eventually(
      [&] {
        return watch.with([](auto& w) {
          return w.status_msg_ && w.status_msg_->mode() == msg::CONTROL_TRACKING;
        });
      },
      15s))
      << "control never tracked";
  std::this_thread::sleep_for(8s);
  const auto [first, now, status, cross] = watch.with([](auto& w) {
    return std::tuple{*w.first_truth_, *w.truth_msg_, *w.status_msg_, w.max_cross_track_};
  });
  EXPECT_GT(distance(first, now), 0.5) << "the vessel did not move under control";
  EXPECT_LT(cross, 0.5) << "cross-track error while tracking";
  EXPECT_GT(status.plan_id(), 0u);
  EXPECT_EQ(status.controller(), "mpc");  // the default
  {
    // The latest command may have its thrust cut while an azimuth slews, or brake: the
    // propellers turned and the force pushed forwards over the run.
    const auto [c, turned] = watch.with([](auto& w) {
      return std::pair{*w.command_msg_, w.max_propeller_rps_};
    });
    EXPECT_FALSE(c.hold());
    EXPECT_GT(turned, 0.0) << "the propellers never turned while tracking";
    const auto [f, forward] = watch.with([](auto& w) {
      return std::pair{w.force_msg_, w.max_surge_force_};
    });
    ASSERT_TRUE(f) << "no force_command while tracking";
    EXPECT_FALSE(f->hold());
    EXPECT_GT(forward, 0.0) << "no forward force while following the plan";
  }
  // The trajectory stays (transient local); only the vessel state goes away.
  sim.signal(SIGKILL);
  const auto killed = Clock::now();
  ASSERT_TRUE(eventually(
      [&] { return watch.with([](auto& w) { return zero_thrust_hold(*w.command_msg_); }); }, 1s))
      << "no zero-thrust hold within 1 s of the vessel state stopping";
  const auto held_at = watch.with([](auto& w) { return w.command_at_; });
  std::printf("hold %.0f ms after the simulator was killed\n",
              std::chrono::duration<double, std::milli>(held_at - killed).count());
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(watch.with([](auto& w) { return w.status_msg_->mode(); }),
            msg::CONTROL_HOLD_ZERO_THRUST);
  const auto held = watch.with([](auto& w) { return *w.force_msg_; });
  EXPECT_TRUE(held.hold());
  EXPECT_EQ(
      std::abs(held.surge_force()) + std::abs(held.sway_force()) + std::abs(held.yaw_moment()),
      0.0);
  EXPECT_EQ(control.stop(), 0);
  EXPECT_EQ(guidance.stop(), 0);
}

// A global plan is published once; it stays in force only while guidance lives. Guidance
// killed: control leaves tracking within trajectory_deadline_s (2 s) of its last heartbeat.
TEST(Control, HoldsWhenGuidanceDiesUnderAGlobalPlan) {
  const int domain = test_domain(1);
  LoopWatcher watch(domain);
  ControlStack stack(domain, "global");
  auto& [sim, guidance, control] = stack;
  const auto tracking = [&] {
    return watch.with(
        [](auto& w) { return w.status_msg_ && w.status_msg_->mode() == msg::CONTROL_TRACKING; });
  };
  ASSERT_TRUE(eventually(tracking, 15s)) << "control never tracked";
  ASSERT_EQ(watch.with([](auto& w) { return w.plan_msg_->mode(); }), msg::PLAN_GLOBAL);
  std::this_thread::sleep_for(3s);
  ASSERT_TRUE(tracking()) << "a live guidance's global plan went stale";
  guidance.signal(SIGKILL);
  const auto killed = Clock::now();
  ASSERT_TRUE(eventually([&] { return !tracking(); }, 4s))
      << "control flew the global plan on with guidance dead";
  const double after_s = std::chrono::duration<double>(Clock::now() - killed).count();
  // Within the deadline of guidance's last heartbeat, which may be up to a step before the
  // kill (the heartbeat waits while a step plans), so no lower bound here.
  std::printf("control held %.2f s after guidance was killed\n", after_s);
  EXPECT_NE(watch.with([](auto& w) { return w.status_msg_->mode(); }), msg::CONTROL_TRACKING);
  EXPECT_EQ(control.stop(), 0);
}

TEST(Control, BadConfigExitsTwo) {
  expect_config_rejected(HELMSMAN_CONTROL,
                         {"--config", write_file("control_bad.yaml", "controller: lqr\n")},
                         "controller");
  expect_config_rejected(HELMSMAN_CONTROL,
                         {"--config", write_file("control_typo.yaml", "pid: {lookahead: 0.5}\n")},
                         "lookahead");
}

}  // namespace
}  // namespace helmsman::test
