// The layout benchmark: on seeded random layouts, how far the global plan found within
// 0.25 s (--layout-limit) lies above the proven optimum, for the planner as configured and for its
// single-seed baseline (one visibility-graph seed and its descents) in the same run.
#include "layout_bench.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "helmsman/planner/milp_planner.hpp"
#include "helmsman/planner/random_layouts.hpp"
#include "helmsman/support/repo_file.hpp"
#include "support.hpp"

namespace helmsman::plantool {
namespace {

using nlohmann::json;
using namespace helmsman::planner;

constexpr double kNearShare = 0.02;  // "near-optimal": within 2 % of the optimum

// FNV-1a over the layout's numbers as printed: a cached optimum belongs to this layout
// only if the generator still makes exactly it.
std::string fingerprint(const PlanningProblem& p) {
  std::string text;
  char buf[64];
  const auto add = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.9g;", v);
    text += buf;
  };
  for (const double v :
       {p.start_m.x, p.start_m.y, p.goal_m.x, p.goal_m.y, p.dt_s, static_cast<double>(p.steps),
        p.nominal_speed_mps, p.max_speed_mps, p.max_accel_mps2.value_or(0.0), p.safety_margin_m}) {
    add(v);
  }
  for (const Obstacle& o : p.obstacles) {
    for (const auto& v : o.shape.vertices) add(v.x), add(v.y);
    add(o.velocity_mps.x), add(o.velocity_mps.y);
  }
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string cache_path(const BenchArgs& args) {
  if (!args.layouts_cache.empty()) return args.layouts_cache;
  return support::repo_file("config/bench/planner_layouts.json", HELMSMAN_SOURCE_DIR);
}

std::map<std::uint64_t, json> read_cache(const std::string& path) {
  std::map<std::uint64_t, json> out;
  std::ifstream in(path);
  if (!in) return out;  // no cache yet: everything is computed
  const json j = json::parse(in);
  for (const json& row : j.at("layouts")) out[row.at("seed").get<std::uint64_t>()] = row;
  return out;
}

void write_cache(const std::string& path, const std::map<std::uint64_t, json>& rows,
                 double proof_limit_s) {
  json layouts = json::array();
  for (const auto& [seed, row] : rows) layouts.push_back(row);
  const json j{{"about",
                "proven optima of planner::random_layout(seed) (plantool bench --layouts N "
                "--recompute); proof_s is the time to the proof when recomputed"},
               {"proof_limit_s", proof_limit_s},
               {"machine", machine_info()},
               {"layouts", layouts}};
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << j.dump(1) << '\n';
}

PlannerParams limited(PlannerParams params, double limit_s, int threads) {
  params.time_limit_s = limit_s;
  params.threads = threads;
  return params;
}

// The proven optimum of one layout (or what the limit left), as a cache row.
json prove(std::uint64_t seed, const PlanningProblem& p, const PlannerParams& params) {
  const Plan plan = MilpPlanner(params, now_s).plan(p);
  const bool usable = is_usable(plan.status) && plan.verified;
  return {{"seed", seed},
          {"fingerprint", fingerprint(p)},
          {"layout", describe(summarize_layout(p))},
          {"status", to_string(plan.status)},
          {"objective", usable ? json(plan.objective) : json(nullptr)},
          {"best_bound", plan.best_bound},
          {"proof_s", plan.solve_time_s}};
}

struct Excesses {
  std::vector<double> values;
  std::vector<double> over_bound;  // over the proof's lower bound: the most it can be
  int failed = 0;
  json summary() const {
    int near = 0;
    for (const double e : values) near += e <= kNearShare + 1e-9 ? 1 : 0;
    const double n = static_cast<double>(values.size());
    return {{"excess_median", quantile(values, 0.5)},
            {"excess_p90", quantile(values, 0.9)},
            {"excess_max", quantile(values, 1.0)},
            {"within_2pct_share", values.empty() ? 0.0 : near / n},
            {"judged", values.size()},
            {"excess_over_bound_median", quantile(over_bound, 0.5)},
            {"excess_over_bound_p90", quantile(over_bound, 0.9)},
            {"failed", failed}};
  }
};

struct Fast {
  Plan plan;
  bool usable = false;
};

Fast plan_fast(const PlanningProblem& p, const PlannerParams& params, bool cpu_clock) {
  Fast f{MilpPlanner(params, cpu_clock ? thread_cpu_s : now_s).plan(p), false};
  f.usable = is_usable(f.plan.status) && f.plan.verified;
  return f;
}

// An unproven result does not replace a better plan cached for the same layout (CBC's
// incumbent at a time limit varies from run to run); the best bound is the larger.
void keep_better_known(const std::map<std::uint64_t, json>& cache, std::uint64_t seed, json& row) {
  const auto old = cache.find(seed);
  if (old == cache.end() || row["status"] == "optimal" ||
      old->second.at("fingerprint") != row["fingerprint"] || old->second["objective"].is_null()) {
    return;
  }
  const double bound =
      std::max(old->second["best_bound"].get<double>(), row["best_bound"].get<double>());
  if (row["objective"].is_null() ||
      old->second["objective"].get<double>() < row["objective"].get<double>()) {
    row["objective"] = old->second["objective"];
    row["status"] = old->second["status"];
  }
  row["best_bound"] = bound;
}

// Proves the layouts that need it on `jobs` threads (each proof a serial CBC), into the
// cache; true if any was proven.
bool prove_missing(const BenchArgs& args, const PlannerParams& params,
                   std::map<std::uint64_t, json>& cache) {
  std::vector<std::uint64_t> todo;
  for (int i = 1; i <= args.layouts; ++i) {
    const auto seed = static_cast<std::uint64_t>(i);
    const auto cached = cache.find(seed);
    if (args.recompute || cached == cache.end() ||
        cached->second.at("fingerprint") != fingerprint(random_layout(seed))) {
      todo.push_back(seed);
    }
  }
  std::mutex mutex;
  std::size_t next = 0;
  const auto work = [&] {
    for (;;) {
      std::uint64_t seed = 0;
      {
        const std::lock_guard lock(mutex);
        if (next == todo.size()) return;
        seed = todo[next++];
      }
      const PlanningProblem p = random_layout(seed);
      json row = prove(seed, p, params);
      const std::lock_guard lock(mutex);
      keep_better_known(cache, seed, row);
      std::fprintf(stderr, "  proved layout %2llu (%zu of %zu): %s %s in %.1f s (%s)\n",
                   static_cast<unsigned long long>(seed), next, todo.size(),
                   row["status"].get<std::string>().c_str(), row["objective"].dump().c_str(),
                   row["proof_s"].get<double>(), row["layout"].get<std::string>().c_str());
      cache[seed] = std::move(row);
    }
  };
  std::vector<std::thread> pool;
  for (int j = 1; j < std::min<int>(args.proof_jobs, static_cast<int>(todo.size())); ++j) {
    pool.emplace_back(work);
  }
  work();
  for (std::thread& t : pool) t.join();
  return !todo.empty();
}

}  // namespace

json bench_layouts(const BenchArgs& args) {
  const PlannerParams configured = planner_config(args.config).milp;
  const PlannerParams proof = limited(configured, args.proof_limit_s, args.threads);
  const PlannerParams fast = limited(configured, args.layout_limit_s, args.threads);
  PlannerParams baseline = fast;
  baseline.multi_seed_descent = false;
  const std::string path = cache_path(args);
  std::map<std::uint64_t, json> cache = read_cache(path);
  std::fprintf(stderr,
               "layouts: %d seeded layouts, optima cached in %s (proof limit %.0f s); the "
               "%.2f s limit on the %s clock\n",
               args.layouts, path.c_str(), args.proof_limit_s, args.layout_limit_s,
               args.cpu_clock ? "planning thread's CPU" : "wall");
  if (prove_missing(args, proof, cache)) {
    write_cache(path, cache, args.proof_limit_s);
    std::fprintf(stderr, "  cache written: %s\n", path.c_str());
  }
  Excesses ours, single;
  std::vector<double> proof_s;
  int infeasible = 0, unproven = 0;
  json rows = json::array();
  for (int i = 1; i <= args.layouts; ++i) {
    const auto seed = static_cast<std::uint64_t>(i);
    const PlanningProblem p = random_layout(seed);
    const json& opt = cache.at(seed);
    const std::string status = opt.at("status");
    const Fast a = plan_fast(p, fast, args.cpu_clock), b = plan_fast(p, baseline, args.cpu_clock);
    json row{{"seed", seed},
             {"layout", opt.at("layout")},
             {"optimum_status", status},
             {"optimum", opt.at("objective")},
             {"proof_s", opt.at("proof_s")},
             {"best_bound", opt.at("best_bound")},
             {"ours", a.usable ? json(a.plan.objective) : json(to_string(a.plan.status))},
             {"ours_s", a.plan.solve_time_s},
             {"single_seed", b.usable ? json(b.plan.objective) : json(to_string(b.plan.status))}};
    if (opt.at("objective").is_null()) {
      // No plan even with the long limit: infeasible (proven) or nothing found.
      ++infeasible;
      ours.failed += a.usable ? 1 : 0;  // a plan where the proof says none: a defect
      std::fprintf(stderr, "  layout %2d: %s, limited: %s\n", i, status.c_str(),
                   to_string(a.plan.status));
      rows.push_back(row);
      continue;
    }
    double best = opt.at("objective").get<double>();
    if (status != "optimal") {
      ++unproven;
      for (const Fast* f : {&a, &b}) {
        if (f->usable) best = std::min(best, f->plan.objective);
      }
    }
    proof_s.push_back(opt.at("proof_s").get<double>());
    for (auto [f, e] : {std::pair{&a, &ours}, std::pair{&b, &single}}) {
      if (f->usable) {
        e->values.push_back(f->plan.objective / best - 1.0);
        const double bound = std::max(1e-9, opt.at("best_bound").get<double>());
        e->over_bound.push_back(f->plan.objective / std::min(best, bound) - 1.0);
      } else {
        ++e->failed;
      }
    }
    std::fprintf(stderr,
                 "  layout %2d: optimum %8.3f (%s, %.1f s)  limited: ours %8.3f (+%.1f %%, %.2f s) "
                 " single seed %8.3f (+%.1f %%)\n",
                 i, best, status.c_str(), opt.at("proof_s").get<double>(),
                 a.usable ? a.plan.objective : NAN, 100.0 * (a.plan.objective / best - 1.0),
                 a.plan.solve_time_s, b.usable ? b.plan.objective : NAN,
                 100.0 * (b.plan.objective / best - 1.0));
    rows.push_back(row);
  }
  const json o = ours.summary(), s = single.summary();
  std::fprintf(
      stderr,
      "  excess of the limited plan over the optimum: ours median %.2f %%, p90 %.2f %%, max %.2f "
      "%%, within 2 %%: %.0f %% (single seed: median %.2f %%, p90 %.2f %%, max %.2f %%, "
      "within 2 %%: %.0f %%); proof median %.1f s, p90 %.1f s; infeasible %d, failed "
      "%d, unproven %d\n",
      100.0 * o["excess_median"].get<double>(), 100.0 * o["excess_p90"].get<double>(),
      100.0 * o["excess_max"].get<double>(), 100.0 * o["within_2pct_share"].get<double>(),
      100.0 * s["excess_median"].get<double>(), 100.0 * s["excess_p90"].get<double>(),
      100.0 * s["excess_max"].get<double>(), 100.0 * s["within_2pct_share"].get<double>(),
      quantile(proof_s, 0.5), quantile(proof_s, 0.9), infeasible, ours.failed, unproven);
  json out{{"count", args.layouts},
           {"time_limit_s", args.layout_limit_s},
           {"clock", args.cpu_clock ? "thread_cpu" : "wall"},
           {"proof_limit_s", args.proof_limit_s},
           {"cache", path},
           {"infeasible", infeasible},
           {"failed", ours.failed},
           {"unproven", unproven},
           // The proofs as cached (recorded with --recompute); unproven ones at the limit.
           {"proof_median_s", quantile(proof_s, 0.5)},
           {"proof_p90_s", quantile(proof_s, 0.9)},
           {"ours", o},
           {"single_seed", s},
           {"per_layout", rows}};
  for (const auto& [key, value] : o.items()) out[key] = value;
  return out;
}

}  // namespace helmsman::plantool
