// The receding-horizon benchmark: replans through the multi-target Imazu encounters with
// three targets and with five, the own ship following each plan exactly.
#include "receding_bench.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "helmsman/config/reader.hpp"
#include "helmsman/guidance/guidance_loop.hpp"
#include "helmsman/lockstep/scenario_obstacles.hpp"
#include "helmsman/machine/machine.hpp"
#include "helmsman/planner/milp_planner.hpp"
#include "helmsman/planner/path_checker.hpp"
#include "helmsman/scenario/imazu.hpp"
#include "helmsman/support/seeded_draw.hpp"
#include "support.hpp"

namespace helmsman::plantool {
namespace {

using nlohmann::json;
using namespace helmsman::planner;

// The three-target Imazu situations, cycled through episode by episode.
constexpr int kFirstSituation = 12, kSituations = 11;
// Seeded variation per episode: each target reaches the meeting point up to this much
// earlier or later, its track shifted up to this far sideways; the two extra targets of
// the five-target encounters spread wider in time.
constexpr double kArrivalJitterS = 4.0, kExtraArrivalJitterS = 8.0, kLateralJitterM = 0.5;
constexpr double kMinCourseSeparationDeg = 20.0;  // extra targets vs those present
constexpr double kArrivedM = 0.5;
constexpr int kFirstObstacleId = 10;

using Draw = support::SeededDraw;

// Every course of a target the own ship does not overtake in the Imazu table.
std::vector<double> crossing_courses() {
  std::vector<double> out;
  for (const auto& situation : scenario::imazu_situations()) {
    for (const auto& t : situation) {
      if (t.overtaken) continue;
      bool known = false;
      for (double c : out) known = known || c == t.course_deg;
      if (!known) out.push_back(t.course_deg);
    }
  }
  return out;
}

bool clear_of(double course_deg, const std::vector<scenario::ImazuTarget>& present) {
  for (const auto& t : present) {
    if (std::abs(std::remainder(course_deg - t.course_deg, 360.0)) < kMinCourseSeparationDeg) {
      return false;
    }
  }
  return true;
}

// Episode `episode` with `targets` (3 or 5) vessels: its situation's three, jittered, plus
// for five two more on courses of the table not within 20 deg of those present.
scenario::ImazuEncounter encounter_for(int episode, int targets, std::uint64_t seed) {
  const int situation = kFirstSituation + episode % kSituations;
  Draw draw(seed * 1000003u + static_cast<std::uint64_t>(episode * 10 + targets));
  const scenario::ImazuParams base;
  scenario::ImazuEncounter e = scenario::imazu_encounter(situation, base);
  std::vector<scenario::ImazuTarget> present =
      scenario::imazu_situations()[static_cast<std::size_t>(situation - 1)];
  std::vector<double> pool = crossing_courses();
  while (static_cast<int>(present.size()) < targets && !pool.empty()) {
    const std::size_t k = draw.index(pool.size());
    if (clear_of(pool[k], present)) present.push_back({pool[k], false});
    pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(k));
  }
  e.traffic.clear();
  for (std::size_t i = 0; i < present.size(); ++i) {
    scenario::ImazuParams p = base;
    const double jitter = i < 3 ? kArrivalJitterS : kExtraArrivalJitterS;
    p.meet_s += draw.uniform(-jitter, jitter);
    p.offset_m = draw.uniform(-kLateralJitterM, kLateralJitterM);
    e.traffic.push_back(
        scenario::imazu_target(present[i], p, e.meeting_m, "target" + std::to_string(i + 1)));
  }
  return e;
}

// Position after dt along a timed plan.
geometry::Vec2 advance(const Plan& plan, double dt) {
  const auto& pts = plan.points;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    if (dt <= pts[k + 1].t_s) {
      const double s = (dt - pts[k].t_s) / (pts[k + 1].t_s - pts[k].t_s);
      return pts[k].position_m + s * (pts[k + 1].position_m - pts[k].position_m);
    }
  }
  return pts.back().position_m;
}

struct Tally {
  std::vector<double> ms;      // wall clock per replan, what real time is judged by
  std::vector<double> cpu_ms;  // the replan's own CPU time (what other processes do not add)
  std::map<std::string, int> statuses, encounter_counts;
  int episodes = 0, arrivals = 0, unsafe_steps = 0, collision_steps = 0;
  int relaxed = 0, restricted_replans = 0;
  std::size_t fewest_targets = 1000;  // targets of the episode with the fewest
  double min_clearance_m = 1e300;     // own ship (point) to any target's footprint [m]
  std::vector<std::string> situations;
};

void count_encounters(const RecedingHorizonPlanner& planner, const RecedingParams& rp, Tally& t) {
  bool restricting = false;
  for (const auto& [id, e] : planner.encounters()) {
    ++t.encounter_counts[to_string(e)];
    restricting = restricting || manoeuvre_for(e, rp.colregs_rules) != Manoeuvre::kUnrestricted;
  }
  t.restricted_replans += restricting ? 1 : 0;
}

// One episode: from rest at the start to the goal (or the scenario's duration, or the
// replan budget), a replan every period, the executed step judged against the true motion.
void run_episode(const scenario::ImazuEncounter& e, const PlannerConfig& cfg,
                 const RecedingParams& rp, const scenario::ClassTable& classes, int budget,
                 Tally& t) {
  VesselLimits limits = cfg.limits;
  limits.nominal_speed_mps = scenario::ImazuParams{}.own_speed_mps;
  limits.safety_margin_m = scenario::ImazuParams{}.margin_m;
  RecedingHorizonPlanner planner(cfg.milp, rp, limits, now_s);
  const PathChecker margin({1e9, std::nullopt, limits.safety_margin_m});
  const PathChecker contact({1e9, std::nullopt, 0.0});
  scenario::Scenario world;
  world.traffic = e.traffic;
  world.classes = classes;
  // The guidance service's prediction uncertainty (perception's velocities over DDS).
  const double growth = guidance::GuidanceParams{}.margin_growth_mps;
  ReplanInput in;
  in.position_m = e.start.position();
  in.velocity_mps = geometry::Vec2{0.0, 0.0};
  in.goal_m = e.goal_m;
  ++t.episodes;
  t.situations.push_back(e.name);
  t.fewest_targets = std::min(t.fewest_targets, e.traffic.size());
  for (int k = 0; k < budget && rp.replan_period_s * k < e.duration_s; ++k) {
    in.now_s = rp.replan_period_s * k;
    in.obstacles = lockstep::traffic_obstacles(world, in.now_s, kFirstObstacleId, growth);
    const double cpu0 = thread_cpu_s();
    const Plan plan = planner.replan(in);
    t.cpu_ms.push_back(1e3 * (thread_cpu_s() - cpu0));
    t.ms.push_back(1e3 * plan.solve_time_s);
    ++t.statuses[to_string(plan.status)];
    t.relaxed += plan.colregs_relaxed ? 1 : 0;
    count_encounters(planner, rp, t);
    const geometry::Vec2 next = advance(plan, rp.replan_period_s);
    // The executed step against the targets as they really move (no prediction growth).
    const auto step = timed_points({in.position_m, next}, rp.replan_period_s);
    const auto truth = lockstep::traffic_obstacles(world, in.now_s, kFirstObstacleId, 0.0);
    const CheckResult touch = contact.check(step, truth);
    t.min_clearance_m = std::min(t.min_clearance_m, touch.min_clearance_m);
    t.collision_steps += touch.ok ? 0 : 1;
    t.unsafe_steps += margin.check(step, truth).ok ? 0 : 1;
    in.velocity_mps = (1.0 / rp.replan_period_s) * (next - in.position_m);
    in.position_m = next;
    if (norm(in.goal_m - in.position_m) < kArrivedM) {
      ++t.arrivals;
      return;
    }
  }
}

json tally_json(const Tally& t) {
  return {{"targets", t.fewest_targets},
          {"p50_ms", quantile(t.ms, 0.5)},
          {"p99_ms", quantile(t.ms, 0.99)},
          {"max_ms", quantile(t.ms, 1.0)},
          {"cpu_p50_ms", quantile(t.cpu_ms, 0.5)},
          {"cpu_p99_ms", quantile(t.cpu_ms, 0.99)},
          {"replans", t.ms.size()},
          {"episodes", t.episodes},
          {"arrivals", t.arrivals},
          {"situations", t.situations},
          {"statuses", t.statuses},
          {"unsafe_executed_steps", t.unsafe_steps},
          {"collision_steps", t.collision_steps},
          {"min_clearance_m", t.min_clearance_m},
          {"colregs_relaxed", t.relaxed},
          {"colregs_restricted_replans", t.restricted_replans},
          {"colregs_encounters", t.encounter_counts}};
}

json bench_targets(int targets, const BenchArgs& args, const PlannerConfig& cfg,
                   const RecedingParams& rp, const scenario::ClassTable& classes) {
  Tally t;
  for (int episode = 0; static_cast<int>(t.ms.size()) < args.replans; ++episode) {
    const int budget = args.replans - static_cast<int>(t.ms.size());
    run_episode(encounter_for(episode, targets, args.seed), cfg, rp, classes, budget, t);
    std::fprintf(stderr, "  %d targets: episode %d done, %zu/%d replans\n", targets, episode + 1,
                 t.ms.size(), args.replans);
  }
  const json j = tally_json(t);
  std::fprintf(stderr,
               "  %d targets: %zu replans in %d episodes (%d arrived): p50 %.1f ms, p99 %.1f ms, "
               "max %.1f ms (CPU p50 %.1f ms, p99 %.1f ms); executed steps within the margin "
               "broken %d, in contact %d, least clearance %.3f m\n    statuses %s\n",
               targets, t.ms.size(), t.episodes, t.arrivals, quantile(t.ms, 0.5),
               quantile(t.ms, 0.99), quantile(t.ms, 1.0), quantile(t.cpu_ms, 0.5),
               quantile(t.cpu_ms, 0.99), t.unsafe_steps, t.collision_steps, t.min_clearance_m,
               j["statuses"].dump().c_str());
  return j;
}

}  // namespace

json bench_receding(const BenchArgs& args) {
  PlannerConfig cfg = planner_config(args.config);
  cfg.milp.threads = args.threads;
  RecedingParams rp = cfg.receding;
  rp.colregs = args.colregs;
  const auto classes_file = config::find_shipped("vessels/classes.yaml");
  if (!classes_file) throw std::runtime_error("no shipped config/vessels/classes.yaml");
  const scenario::ClassTable classes = scenario::load_classes(*classes_file);
  const double load_before = machine::describe_machine().load_1min;
  std::fprintf(stderr,
               "receding: Imazu situations %d-%d (seed %llu), N = %d, dt %.2f s, solver limit "
               "%.3f s, COLREGs %s, %d replans per target count; load %.2f\n",
               kFirstSituation, kFirstSituation + kSituations - 1,
               static_cast<unsigned long long>(args.seed), rp.horizon_steps, rp.dt_s,
               rp.solver_time_limit_s, rp.colregs ? "on" : "off", args.replans, load_before);
  json out{{"encounters", "imazu_12_22"},
           {"seed", args.seed},
           {"replans_per_target_count", args.replans},
           {"horizon_steps", rp.horizon_steps},
           {"dt_s", rp.dt_s},
           {"solver_time_limit_s", rp.solver_time_limit_s},
           {"colregs", rp.colregs},
           {"load_1min_before", load_before}};
  int unsafe = 0, collisions = 0;
  for (int targets : {3, 5}) {
    json j = bench_targets(targets, args, cfg, rp, classes);
    unsafe += j["unsafe_executed_steps"].get<int>();
    collisions += j["collision_steps"].get<int>();
    out["targets_" + std::to_string(targets)] = std::move(j);
  }
  out["unsafe_executed_steps"] = unsafe;
  out["collision_steps"] = collisions;
  out["load_1min_after"] = machine::describe_machine().load_1min;
  return out;
}

}  // namespace helmsman::plantool
