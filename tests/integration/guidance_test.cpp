// helmsman-guidance over DDS with the real simulator: it plans from the simulator's state
// and mission, publishes a trajectory that starts at the vessel and, checked here by the
// independent path checker against the scenario's obstacles, keeps the margin and the
// speed limit; without a mission it plans nothing; bad config exits 2; a flood of NaN
// obstacles is rejected without a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "config_rejected.hpp"
#include "helmsman/bus/participant.hpp"
#include "helmsman/lockstep/scenario_obstacles.hpp"
#include "helmsman/planner/path_checker.hpp"
#include "helmsman/scenario/scenario.hpp"
#include "paper_simulator.hpp"
#include "process.hpp"
#include "support.hpp"

namespace helmsman::test {
namespace {

using namespace std::chrono_literals;

// Subscribes like the controller (trajectory) and the monitor (plan status).
class PlanWatcher {
 public:
  explicit PlanWatcher(int domain)
      : control_(on_domain(domain), contract::embedded(), "control", nullptr),
        monitor_(on_domain(domain), contract::embedded(), "evaluation", nullptr),
        trajectory_(control_.reader<msg::Trajectory>("helmsman/trajectory",
                                                     [this](const msg::Trajectory& t, const auto&) {
                                                       std::lock_guard lock(m_);
                                                       trajectory_msg_ = t;
                                                     })),
        status_(monitor_.reader<msg::PlanStatus>("helmsman/plan_status",
                                                 [this](const msg::PlanStatus& s, const auto&) {
                                                   std::lock_guard lock(m_);
                                                   status_msg_ = s;
                                                   ++statuses_;
                                                 })) {}
  std::optional<msg::Trajectory> trajectory() {
    std::lock_guard lock(m_);
    return trajectory_msg_;
  }
  std::optional<msg::PlanStatus> status() {
    std::lock_guard lock(m_);
    return status_msg_;
  }
  int statuses() {
    std::lock_guard lock(m_);
    return statuses_;
  }

 private:
  std::mutex m_;
  std::optional<msg::Trajectory> trajectory_msg_;
  std::optional<msg::PlanStatus> status_msg_;
  int statuses_ = 0;
  bus::Participant control_, monitor_;
  bus::Reader<msg::Trajectory> trajectory_;
  bus::Reader<msg::PlanStatus> status_;
};

std::vector<std::string> guidance_command(int domain, const std::vector<std::string>& more) {
  // The rigs play perception only where a test needs obstacles.
  std::vector<std::string> argv{HELMSMAN_GUIDANCE,
                                "--domain",
                                std::to_string(domain),
                                "--log-level",
                                "warn",
                                "--set",
                                "plan_without_obstacle_source=true"};
  argv.insert(argv.end(), more.begin(), more.end());
  return argv;
}

// The simulator (paper scenario, no camera) and guidance (with `guidance_flags`) on one
// domain, perception's obstacle writer and a watcher of what guidance publishes.
struct GuidanceWithSimulator {
  explicit GuidanceWithSimulator(const std::vector<std::string>& guidance_flags = {})
      : watch(domain),
        perception(on_domain(domain), contract::embedded(), "perception", nullptr),
        obstacles(perception.writer<msg::ObstacleList>("helmsman/obstacles")),
        sim(paper_simulator(domain, "guidance_sim.yaml")),
        guidance(guidance_command(domain, guidance_flags)) {}

  const int domain = test_domain(0);
  PlanWatcher watch;
  bus::Participant perception;
  bus::Writer<msg::ObstacleList> obstacles;
  ChildProcess sim;
  ChildProcess guidance;
};

// The scenario's static obstacles as a perfect perception would report them.
msg::ObstacleList reported(const scenario::Scenario& s) {
  msg::ObstacleList list;
  list.source_id("perception");
  for (const auto& o : s.obstacles) {
    msg::Obstacle m;
    m.id(o.id);
    m.pose().x(o.vertices.front().x);
    m.pose().y(o.vertices.front().y);
    m.confidence(1.0);
    for (const auto& v : o.vertices) {
      msg::Point2D p;
      p.x(v.x);
      p.y(v.y);
      m.polygon().push_back(p);
    }
    list.obstacles().push_back(m);
  }
  return list;
}

// The received trajectory checked against the scenario's true obstacles, not trusted for
// its own `verified` flag: clearance of the margin, speed within the vessel's limit.
planner::CheckResult check_received(const msg::Trajectory& t, const scenario::Scenario& s) {
  std::vector<planner::PlanPoint> points;
  const std::int64_t t0 = t.points().front().time_ns();
  for (const auto& q : t.points()) {
    points.push_back({static_cast<double>(q.time_ns() - t0) * 1e-9,
                      {q.position().x(), q.position().y()},
                      {q.velocity().vx(), q.velocity().vy()}});
  }
  const std::vector<planner::Obstacle> obstacles = lockstep::static_obstacles(s, 0);
  // config/planner.yaml: max speed 0.5 m/s; the margin less the MILP's own round-off buffer.
  const planner::PathChecker checker({0.5 + 1e-6, std::nullopt, s.safety_margin_m - 1e-3, 1e-4});
  return checker.check(points, obstacles);
}

TEST(Guidance, PlansATrajectoryClearOfTheReportedObstacles) {
  const scenario::Scenario paper = scenario::load(kPaperScenario);
  GuidanceWithSimulator rig;
  // Plans made once the obstacles are known: a few replans after the first report.
  int seen_with_obstacles = 0;
  std::uint64_t last_plan = 0;
  ASSERT_TRUE(eventually(
      [&] {
        rig.obstacles.write(reported(paper));
        const auto t = rig.watch.trajectory();
        if (t && t->plan_id() != last_plan) {
          last_plan = t->plan_id();
          ++seen_with_obstacles;
        }
        // The status reader is another participant: under the sanitizers its discovery
        // can finish after the first plans, so wait for a status too.
        return seen_with_obstacles >= 4 && rig.watch.status().has_value();
      },
      30s))
      << "no trajectory and plan status within 30 s";
  const auto t = *rig.watch.trajectory();
  const auto s = *rig.watch.status();
  EXPECT_TRUE(s.status() == msg::SOLVER_OPTIMAL || s.status() == msg::SOLVER_FEASIBLE_TIME_LIMIT)
      << s.message();
  ASSERT_GE(t.points().size(), 10u);
  EXPECT_EQ(t.mode(), msg::PLAN_RECEDING);
  const planner::CheckResult check = check_received(t, paper);
  EXPECT_TRUE(check.ok) << check.violation;
  // Starts where the vessel is (paper scenario start 0.7, 0.4) and heads for the goal.
  EXPECT_NEAR(t.points().front().position().x(), 0.7, 0.3);
  EXPECT_NEAR(t.points().front().position().y(), 0.4, 0.3);
  EXPECT_GT(t.points().back().position().y(), t.points().front().position().y() + 1.0);
  for (std::size_t i = 1; i < t.points().size(); ++i) {
    EXPECT_GT(t.points()[i].time_ns(), t.points()[i - 1].time_ns());
  }
  EXPECT_EQ(rig.guidance.stop(), 0);
}

// A global plan takes seconds (here, without obstacles, through its 600 steps); its
// schedule must start when it arrives, not when planning began, or the controller chases a
// reference that left without it.
TEST(Guidance, GlobalPlanStartsWhenPublished) {
  const int domain = test_domain(0);
  std::mutex m;
  std::optional<std::int64_t> received_ns;
  msg::PlanMode mode = msg::PLAN_HOLD;
  bus::Participant control(on_domain(domain), contract::embedded(), "control", nullptr);
  auto reader = control.reader<msg::Trajectory>(
      "helmsman/trajectory", [&](const msg::Trajectory& t, const auto&) {
        std::lock_guard lock(m);
        if (received_ns || t.points().empty()) return;
        received_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                          std::chrono::system_clock::now().time_since_epoch())
                          .count() -
                      t.points().front().time_ns();
        mode = t.mode();
      });
  ChildProcess sim(paper_simulator(domain, "guidance_sim.yaml"));
  ChildProcess guidance(
      guidance_command(domain, {"--set", "mode=global", "--set", "global_steps=600"}));
  ASSERT_TRUE(eventually(
      [&] {
        std::lock_guard lock(m);
        return received_ns.has_value();
      },
      40s))
      << "no global plan within 40 s";
  std::lock_guard lock(m);
  EXPECT_EQ(mode, msg::PLAN_GLOBAL);
  // Received this long after its first sample's time: the transport, not the planning.
  EXPECT_LT(*received_ns, 300'000'000) << static_cast<double>(*received_ns) * 1e-9 << " s late";
  EXPECT_GT(*received_ns, -50'000'000);
}

double nearest(const msg::Trajectory& t, double x, double y) {
  double d = INFINITY;
  for (const auto& q : t.points()) {
    d = std::min(d, std::hypot(q.position().x() - x, q.position().y() - y));
  }
  return d;
}

// Perception reports far obstacles late: once a newly reported one blocks the global plan,
// the rest of the mission is planned in receding horizon, round it.
TEST(Guidance, GlobalModeGivesWayToRecedingRoundAnObstacleReportedLater) {
  GuidanceWithSimulator rig({"--set", "mode=global"});
  ASSERT_TRUE(eventually([&] { return rig.watch.trajectory().has_value(); }, 30s)) << "no plan";
  const msg::Trajectory first = *rig.watch.trajectory();
  ASSERT_EQ(first.mode(), msg::PLAN_GLOBAL);
  // On the paper route (start 0.7, 0.4; goal 2.2, 17.5), where the first plan, made
  // without obstacles, runs, and within the receding horizon's reach.
  const double cx = 1.02, cy = 4.0;
  ASSERT_LT(nearest(first, cx, cy), 0.5);
  msg::ObstacleList list;
  list.source_id("perception");
  msg::Obstacle o;
  o.id("late");
  o.pose().x(cx);
  o.pose().y(cy);
  o.length(1.6);
  o.width(0.3);
  o.confidence(1.0);
  list.obstacles().push_back(o);
  ASSERT_TRUE(eventually(
      [&] {
        rig.obstacles.write(list);
        const auto t = rig.watch.trajectory();
        return t && t->plan_id() != first.plan_id();
      },
      30s))
      << "the plan through the reported obstacle was kept";
  const msg::Trajectory second = *rig.watch.trajectory();
  EXPECT_EQ(second.mode(), msg::PLAN_RECEDING);
  // Clear of the box (0.8 x 0.15 m half sizes) by the 2 m margin.
  EXPECT_GT(nearest(second, cx, cy), 2.0);
  EXPECT_EQ(rig.guidance.stop(), 0);
}

// An operator replaces the mission on the running stack (helmsman-missiontool, as
// ./helmsman mission send): guidance replans to the new goal; a goal inside an obstacle's
// margin is refused before anything is sent, and the plans keep the goal they had.
TEST(Guidance, ReplansToTheGoalAnOperatorSends) {
  GuidanceWithSimulator rig({"--set", "mode=receding"});
  ASSERT_TRUE(eventually([&] { return rig.watch.trajectory().has_value(); }, 30s)) << "no plan";
  auto end_near = [&](double x, double y, double within) {
    const auto t = rig.watch.trajectory();
    if (!t || t->points().empty()) return false;
    const auto& e = t->points().back().position();
    return std::hypot(e.x() - x, e.y() - y) < within;
  };
  const double gx = 3.0, gy = 0.4;  // 2.3 m north of the start, clear of o1's 2 m margin
  ASSERT_FALSE(end_near(gx, gy, 0.5)) << "the scenario's plan already ends there";
  auto missiontool = [&](const std::string& goal, const std::string& name) {
    ChildProcess tool({HELMSMAN_MISSIONTOOL, "send", "--goal", goal, "--scenario", kPaperScenario,
                       "--domain", std::to_string(rig.domain), "--wait", "20"},
                      temp_path(name));
    return tool.wait_for_exit(30s);
  };
  // o1's centre: refused, exit 2, naming the obstacle.
  EXPECT_EQ(missiontool("0.5,3.4", "mission_refused.txt"), 2);
  EXPECT_NE(read_file(temp_path("mission_refused.txt")).find("'o1'"), std::string::npos)
      << read_file(temp_path("mission_refused.txt"));
  EXPECT_EQ(missiontool("nan,1", "mission_nan.txt"), 2);
  ASSERT_EQ(missiontool(std::to_string(gx) + "," + std::to_string(gy), "mission_sent.txt"), 0)
      << read_file(temp_path("mission_sent.txt"));
  EXPECT_TRUE(eventually([&] { return end_near(gx, gy, 0.3); }, 20s))
      << "the plans do not end at the operator's goal; last end ("
      << rig.watch.trajectory()->points().back().position().x() << ", "
      << rig.watch.trajectory()->points().back().position().y() << ")";
  EXPECT_EQ(rig.guidance.stop(), 0);
}

TEST(Guidance, WithoutMissionNothingIsPlanned) {
  const int domain = test_domain(0);
  PlanWatcher watch(domain);
  ChildProcess guidance(guidance_command(domain, {}));
  std::this_thread::sleep_for(3s);
  EXPECT_FALSE(watch.trajectory().has_value());
  EXPECT_EQ(guidance.stop(), 0);
}

// Fail closed: while an obstacle list holds a non-finite obstacle guidance publishes hold
// plans (where the obstacle is cannot be known), and it survives.
TEST(Guidance, NonFiniteObstaclesHoldTheVessel) {
  GuidanceWithSimulator rig;
  msg::ObstacleList bad;
  bad.source_id("perception");
  msg::Obstacle o;
  o.pose().x(NAN);
  o.length(INFINITY);
  bad.obstacles().push_back(o);
  const auto end = std::chrono::steady_clock::now() + 8s;
  while (std::chrono::steady_clock::now() < end) {
    rig.obstacles.write(bad);
    std::this_thread::sleep_for(100ms);
  }
  ASSERT_TRUE(rig.watch.status().has_value()) << "guidance stopped planning";
  const auto s = *rig.watch.status();
  EXPECT_EQ(s.status(), msg::SOLVER_INVALID_INPUT) << s.message();
  ASSERT_TRUE(rig.watch.trajectory().has_value());
  EXPECT_EQ(rig.watch.trajectory()->mode(), msg::PLAN_HOLD);
  EXPECT_EQ(rig.guidance.stop(), 0) << "guidance did not survive NaN obstacles";
}

TEST(Guidance, BadConfigExitsTwo) {
  expect_config_rejected(HELMSMAN_GUIDANCE,
                         {"--config", write_file("guidance_bad.yaml", "mode: sideways\n")}, "mode");
}

}  // namespace
}  // namespace helmsman::test
