// The planner benchmark: figures for the paper scenario, receding horizon (receding_bench.cpp)
// and scaling.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "helmsman/planner/milp_planner.hpp"
#include "helmsman/planner/path_checker.hpp"
#include "helmsman/planner/reference_problems.hpp"
#include "layout_bench.hpp"
#include "receding_bench.hpp"
#include "support.hpp"

namespace helmsman::plantool {
namespace {

using nlohmann::json;
using namespace helmsman::planner;

struct Series {
  std::vector<double> seconds;
  Plan last;
};

// `label`: a progress line per run on stderr (a global plan takes up to its limit, 60 s).
Series run_global(const PlanningProblem& problem, PlannerParams params, int runs,
                  const char* label = nullptr) {
  Series s;
  const MilpPlanner planner(params, now_s);
  for (int i = 0; i < runs; ++i) {
    s.last = planner.plan(problem);
    s.seconds.push_back(s.last.solve_time_s);
    if (label != nullptr) {
      std::fprintf(stderr, "  [%s] run %d/%d: %.3f s %s\n", label, i + 1, runs, s.last.solve_time_s,
                   to_string(s.last.status));
    }
  }
  return s;
}

PlannerParams params_with(Formulation f, int threads, double limit_s, bool paper_semantics) {
  PlannerParams p;
  p.formulation = f;
  p.threads = threads;
  p.time_limit_s = limit_s;
  p.paper_semantics = paper_semantics;
  return p;
}

json series_json(const Series& s) {
  return {{"median_s", quantile(s.seconds, 0.5)},
          {"p99_s", quantile(s.seconds, 0.99)},
          {"runs", s.seconds.size()},
          {"plan", plan_json(s.last, false)}};
}

// The paper's path judged on clearance alone (its own per-axis speed bound, no
// acceleration limit): does it cut corners between the samples?
json paper_geometry(const PlanningProblem& problem, const Plan& plan) {
  const auto& pts = plan.rejected_points.empty() ? plan.points : plan.rejected_points;
  const PathChecker clearance_only(
      {std::sqrt(2.0) * problem.max_speed_mps, std::nullopt, problem.safety_margin_m});
  const CheckResult r = clearance_only.check(pts, problem.obstacles);
  const CheckResult full = PathChecker::for_problem(problem).check(pts, problem.obstacles);
  std::fprintf(stderr,
               "  paper path: clearance %s (min %.3f m), speed max %.3f m/s, accel max "
               "%.3f m/s^2\n",
               r.ok ? "ok" : r.violation.c_str(), r.min_clearance_m, full.max_speed_mps,
               full.max_accel_mps2);
  return {{"clearance_ok", r.ok},
          {"min_clearance_m", r.min_clearance_m},
          {"violation", r.violation},
          {"max_speed_mps", full.max_speed_mps},
          {"max_accel_mps2", full.max_accel_mps2}};
}

json bench_global(int runs, int threads) {
  const PlanningProblem problem = paper_problem(60);
  std::fprintf(stderr, "global: paper scenario, N = %d, dt = %.2f s, %d runs ours, %d paper\n",
               problem.steps, problem.dt_s, runs, std::max(1, runs / 2));
  const Series ours =
      run_global(problem, params_with(Formulation::kContinuous, threads, 60, false), runs, "ours");
  const Series same = run_global(problem, params_with(Formulation::kContinuous, threads, 60, true),
                                 runs, "ours, paper semantics");
  PlannerParams uncut = params_with(Formulation::kContinuous, threads, 60, false);
  uncut.step_bound_cuts = uncut.coupled_step_cut = false;
  const Series plain = run_global(problem, uncut, runs, "ours without step cuts");
  // The per-step rows (off by default) on top of the coupled row.
  PlannerParams all_cuts = params_with(Formulation::kContinuous, threads, 60, false);
  all_cuts.step_bound_cuts = true;
  const Series with_all = run_global(problem, all_cuts, runs, "ours with per-step rows");
  const Series paper = run_global(problem, params_with(Formulation::kPaper, threads, 120, false),
                                  std::max(1, runs / 2), "paper");
  // What ours delivers inside the 0.25 s target: the best verified plan by then, unproven;
  // with and without the switch descent from the seed.
  const Series fast =
      run_global(problem, params_with(Formulation::kContinuous, threads, 0.25, false), runs,
                 "ours, 0.25 s limit");
  PlannerParams no_descent = params_with(Formulation::kContinuous, threads, 0.25, false);
  no_descent.switch_descent = false;
  const Series fast_plain = run_global(problem, no_descent, runs, "ours, 0.25 s, no descent");
  std::fprintf(stderr,
               "  ours, 0.25 s limit: %s obj %9.4f (bound %.4f) median %.3f s p99 %.3f s; "
               "without the switch descent obj %9.4f\n",
               to_string(fast.last.status), fast.last.objective, fast.last.best_bound,
               quantile(fast.seconds, 0.5), quantile(fast.seconds, 0.99),
               fast_plain.last.objective);
  // Root LP bounds with and without the per-step cuts (ours), to judge the cuts.
  const double root_cut =
      root_lp_bound(problem, params_with(Formulation::kContinuous, threads, 60, false));
  const double root_uncut = root_lp_bound(problem, uncut);
  PlannerParams sloped = params_with(Formulation::kContinuous, threads, 60, false);
  sloped.step_bound_cuts = sloped.sloped_step_cuts = true;
  const double root_sloped = root_lp_bound(problem, sloped);
  const double root_paper =
      root_lp_bound(problem, params_with(Formulation::kPaper, threads, 60, false));
  std::fprintf(stderr,
               "  root LP bound: ours %.4f (with sloped step cuts %.4f, without step cuts %.4f), "
               "paper %.4f\n",
               root_cut, root_sloped, root_uncut, root_paper);
  std::fprintf(stderr, "  ours without step cuts: %s obj %9.4f median %.3f s\n",
               to_string(plain.last.status), plain.last.objective, quantile(plain.seconds, 0.5));
  std::fprintf(stderr, "  ours with per-step rows too (root %.4f): %s obj %9.4f median %.3f s\n",
               root_lp_bound(problem, all_cuts), to_string(with_all.last.status),
               with_all.last.objective, quantile(with_all.seconds, 0.5));
  const double om = quantile(ours.seconds, 0.5), pm = quantile(paper.seconds, 0.5);
  const double sm = quantile(same.seconds, 0.5);
  std::fprintf(stderr,
               "  ours  %-20s obj %9.4f  median %.3f s  (%d binaries)\n"
               "  ours, paper semantics %-8s obj %9.4f  median %.3f s\n"
               "  paper %-20s obj %9.4f  median %.3f s  (%d binaries)  speedup %.1fx / %.1fx\n",
               to_string(ours.last.status), ours.last.objective, om, ours.last.binaries,
               to_string(same.last.status), same.last.objective, sm, to_string(paper.last.status),
               paper.last.objective, pm, paper.last.binaries, pm / om, pm / sm);
  return {{"steps", problem.steps},
          {"dt_s", problem.dt_s},
          {"ours_median_s", om},
          {"ours_p99_s", quantile(ours.seconds, 0.99)},
          {"paper_median_s", pm},
          {"paper_p99_s", quantile(paper.seconds, 0.99)},
          {"speedup", pm / om},
          {"ours_objective", ours.last.objective},
          {"ours_root_lp_bound", root_cut},
          {"ours_root_lp_bound_sloped_step_cuts", root_sloped},
          {"ours_without_step_cuts_median_s", quantile(plain.seconds, 0.5)},
          {"ours_without_step_cuts_objective", plain.last.objective},
          {"ours_without_step_cuts", series_json(plain)},
          {"ours_all_step_cuts", series_json(with_all)},
          {"ours_all_step_cuts_root_lp_bound", root_lp_bound(problem, all_cuts)},
          {"ours_root_lp_bound_without_step_cuts", root_uncut},
          {"paper_root_lp_bound", root_paper},
          {"paper_objective", paper.last.objective},
          {"ours_status", to_string(ours.last.status)},
          {"paper_status", to_string(paper.last.status)},
          {"paper_reason", paper.last.reason},
          {"paper_path_geometry", paper_geometry(problem, paper.last)},
          {"ours_time_limited_median_s", quantile(fast.seconds, 0.5)},
          {"ours_time_limited_objective", fast.last.objective},
          {"ours_time_limited_status", to_string(fast.last.status)},
          {"ours_time_limited_best_bound", fast.last.best_bound},
          {"ours_time_limited_p99_s", quantile(fast.seconds, 0.99)},
          // Share by which the plan within 0.25 s exceeds the proven optimum (0: found it).
          {"ours_time_limited_excess", fast.last.objective / ours.last.objective - 1.0},
          {"ours_time_limited_without_descent_objective", fast_plain.last.objective},
          // The paper formulation's time to its plan over ours' within the 0.25 s limit.
          {"ours_time_limited_speedup", pm / quantile(fast.seconds, 0.5)},
          {"ours_paper_semantics_objective", same.last.objective},
          {"ours_paper_semantics_median_s", sm},
          {"ours_paper_semantics_speedup", pm / sm},
          {"ours", series_json(ours)},
          {"ours_paper_semantics", series_json(same)},
          {"ours_time_limited", series_json(fast)},
          {"paper", series_json(paper)}};
}

PlanningProblem scaling_problem(int steps, int obstacles) {
  PlanningProblem p =
      route_problem({0.0, 0.0}, {0.0, 60.0}, {0.5, 0.7, 0.2}, 180.0 / steps, steps, 1.0);
  p.start_velocity_mps = geometry::Vec2{0.0, 0.0};
  for (int i = 0; i < obstacles; ++i) {
    const double y = 60.0 * (i + 1) / (obstacles + 1);
    const double x = (i % 2 == 0 ? 0.4 : -0.4) + 0.1 * i;
    p.obstacles.push_back(Obstacle::rectangle(i + 1, {x, y}, 0.3 * i, 1.5, 0.5));
  }
  return p;
}

json bench_scaling(int threads) {
  json rows = json::array();
  std::fprintf(stderr,
               "scaling (ours, 5 s limit): steps x obstacles -> seconds status objective gap\n");
  for (int steps : {20, 40, 60, 80, 100, 120}) {
    for (int obstacles : {1, 2, 5, 10}) {
      const Series s = run_global(scaling_problem(steps, obstacles),
                                  params_with(Formulation::kContinuous, threads, 5.0, false), 1);
      std::fprintf(stderr, "  %3d x %2d: %7.3f s %s %.3f %.3f\n", steps, obstacles, s.seconds[0],
                   to_string(s.last.status), s.last.objective, s.last.gap);
      rows.push_back({{"steps", steps},
                      {"obstacles", obstacles},
                      {"seconds", s.seconds[0]},
                      {"status", to_string(s.last.status)},
                      {"objective", s.last.objective},
                      {"gap", s.last.gap},
                      {"binaries", s.last.binaries}});
    }
  }
  return rows;
}

}  // namespace

int run_bench(const BenchArgs& args) {
  const int runs = args.runs;
  const int threads = args.threads;
  json out{{"machine", machine_info()}, {"threads", threads}};
  std::fprintf(stderr, "machine: %s, %d cores; CBC threads %d\n",
               out["machine"]["cpu"].get<std::string>().c_str(), out["machine"]["cores"].get<int>(),
               threads);
  if (args.layouts > 0) {
    out["layouts"] = bench_layouts(args);
    if (args.json) std::cout << out.dump() << std::endl;
    return out["layouts"]["failed"] == 0 ? kExitOk : kExitFailed;
  }
  if (!args.receding_only) out["global"] = bench_global(runs, threads);
  out["receding"] = bench_receding(args);
  if (args.scaling) out["scaling"] = bench_scaling(threads);
  if (args.json) std::cout << out.dump() << std::endl;
  const std::string ours = args.receding_only ? "optimal" : out["global"]["ours_status"];
  const bool ok = (ours == "optimal" || ours == "feasible_time_limit") &&
                  out["receding"]["collision_steps"] == 0;
  return ok ? kExitOk : kExitFailed;
}

}  // namespace helmsman::plantool
