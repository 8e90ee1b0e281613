#include "helmsman/planner/milp_planner.hpp"

#include <algorithm>
#include <cmath>
#include <thread>
#include <utility>

#include "face_descent.hpp"
#include "formulation.hpp"
#include "geometric_seed.hpp"
#include "helmsman/planner/path_checker.hpp"
#include "pass_search.hpp"
#include "validation.hpp"

namespace helmsman::planner {

using detail::Formulated;
using detail::SolveOutcome;
using detail::SolveResult;
using geometry::Vec2;

namespace {

struct Seeded {
  std::vector<Vec2> positions;  // LP optimum for the seed's face choice
  double objective = 0.0;
};

// The LP with every binary fixed to the faces a seed path clears: feasible means a
// genuine incumbent of the MILP, whatever the seed itself violated.
std::optional<Seeded> solve_seed(const Formulated& base, const std::vector<Vec2>& seed) {
  Formulated fixed = base;
  detail::fix_binaries(fixed, detail::assignment_for(base, seed));
  const SolveOutcome lp = detail::solve_lp(fixed.model);
  if (lp.result != SolveResult::kOptimal) return std::nullopt;
  return Seeded{detail::positions_of(fixed, lp.values), lp.objective};
}

std::vector<Vec2> fit_to_horizon(std::vector<Vec2> path, const PlanningProblem& p) {
  path.resize(p.steps + 1, path.empty() ? p.start_m : path.back());
  path.front() = p.start_m;
  return path;
}

// Local descent from one seed path: LP with its faces, then re-pick the faces the LP
// optimum clears best and solve again, which moves each face switch to where it costs least.
std::optional<Seeded> descend(const Formulated& base, const std::vector<Vec2>& seed) {
  auto s = solve_seed(base, seed);
  for (int i = 0; s && i < 8; ++i) {
    auto next = solve_seed(base, s->positions);
    if (!next || next->objective >= s->objective - 1e-9) break;
    s = std::move(next);
  }
  return s;
}

// Side assignments (homotopy classes) of the static obstacles nearest the straight route,
// all 2^k of them while k <= max_enumerated; the rest stay free.
std::vector<std::vector<detail::PassSide>> homotopies(const PlanningProblem& p,
                                                      int max_enumerated) {
  std::vector<std::pair<double, int>> near;
  for (int i = 0; i < static_cast<int>(p.obstacles.size()); ++i) {
    const Obstacle& o = p.obstacles[i];
    if (o.is_moving()) continue;
    double d = geometry::segment_crosses(o.shape, p.start_m, p.goal_m) ? 0.0 : INFINITY;
    for (const Vec2& v : o.shape.vertices) {
      d = std::min(d, geometry::distance_to_segment(v, p.start_m, p.goal_m));
    }
    near.emplace_back(d, i);
  }
  std::sort(near.begin(), near.end());
  if (static_cast<int>(near.size()) > max_enumerated) near.resize(max_enumerated);
  std::vector<std::vector<detail::PassSide>> out;
  if (near.empty()) return out;
  for (int mask = 0; mask < (1 << near.size()); ++mask) {
    std::vector<detail::PassSide> sides(p.obstacles.size(), detail::PassSide::kAny);
    for (std::size_t j = 0; j < near.size(); ++j) {
      sides[near[j].second] = (mask >> j) & 1 ? detail::PassSide::kRight : detail::PassSide::kLeft;
    }
    out.push_back(std::move(sides));
  }
  return out;
}

bool has_traffic(const PlanningProblem& p) {
  return std::any_of(p.obstacles.begin(), p.obstacles.end(), [](const Obstacle& o) {
    return o.velocity_mps.x != 0.0 || o.velocity_mps.y != 0.0;
  });
}

// The reference shifted sideways (left or right of the route), reached at a walking
// lateral speed: a seed in the other homotopy of a vessel ahead (overtaking, passing a
// meeting vessel) that the warm start, which keeps following, never offers.
std::vector<Vec2> sidestep(const PlanningProblem& p, double side) {
  const Vec2 along = p.goal_m - p.start_m;
  const double length = norm(along);
  const Vec2 d = length > 1e-9 ? (1.0 / length) * along : Vec2{1.0, 0.0};
  const Vec2 left{-d.y, d.x};
  double widest = 0.0;
  for (const Obstacle& o : p.obstacles) {
    for (const Vec2& v : o.shape.vertices) widest = std::max(widest, norm(v - o.shape.vertices[0]));
  }
  const double offset = p.safety_margin_m + 0.5 * widest + 0.3;
  const double lateral_step = 0.5 * p.max_speed_mps * p.dt_s;
  std::vector<Vec2> path;
  for (int k = 0; k <= p.steps; ++k) {
    path.push_back(p.reference_at(k) + (side * std::min(offset, lateral_step * k)) * left);
  }
  return path;
}

// Seed paths: the warm start, the free visibility-graph path and the cheapest few forced
// homotopies (ranked by the walked path's own cost, no LP); with traffic, side steps.
std::vector<std::vector<Vec2>> seed_paths(const PlanningProblem& p, const PlannerParams& params,
                                          const std::optional<std::vector<Vec2>>& warm_start) {
  constexpr std::size_t kDescended = 3;
  std::vector<std::vector<Vec2>> seeds;
  if (warm_start && !warm_start->empty()) seeds.push_back(fit_to_horizon(*warm_start, p));
  if (!params.use_geometric_seed) return seeds;
  // Chords between samples may cut the graph's corners by up to half a step. With long
  // steps that allowance can close the gaps between obstacles; the graph without it still
  // gives the faces to pass by (the seed's LP is exact either way).
  const double extra = 0.5 * p.max_speed_mps * p.dt_s + 2.0 * params.clearance_buffer_m;
  auto free_path = detail::geometric_seed(p, extra);
  if (!free_path) free_path = detail::geometric_seed(p, 2.0 * params.clearance_buffer_m);
  if (free_path) seeds.push_back(std::move(*free_path));
  if (has_traffic(p)) {
    seeds.push_back(sidestep(p, 1.0));
    seeds.push_back(sidestep(p, -1.0));
    const detail::SeedLimits limits{params.speed_polygon_sides, params.accel_polygon_sides,
                                    2.0 * params.clearance_buffer_m, 0.02};
    for (const double side : {1.0, -1.0}) {
      if (auto path = detail::overtaking_seed(p, side, limits)) seeds.push_back(std::move(*path));
    }
  }
  if (!params.homotopy_seeds) return seeds;
  std::vector<std::pair<double, std::vector<Vec2>>> ranked;
  constexpr int kMaxEnumerated = 4;  // 16 classes
  for (const auto& sides : homotopies(p, kMaxEnumerated)) {
    if (auto path = detail::geometric_seed(p, extra, sides)) {
      ranked.emplace_back(deviation_cost(p, params, *path), std::move(*path));
    }
  }
  std::sort(ranked.begin(), ranked.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t i = 0; i < ranked.size() && i < kDescended; ++i) {
    seeds.push_back(std::move(ranked[i].second));
  }
  return seeds;
}

// The path walked faster or slower (factor > 1: ahead of its schedule, then held at its
// end): with traffic, the timing decides which side of a crossing vessel is free.
std::vector<Vec2> time_warped(const std::vector<Vec2>& path, double factor) {
  std::vector<Vec2> out;
  const double last = static_cast<double>(path.size() - 1);
  for (std::size_t k = 0; k < path.size(); ++k) {
    const double at = std::min(last, factor * static_cast<double>(k));
    const auto i = static_cast<std::size_t>(std::floor(at));
    const std::size_t j = std::min(path.size() - 1, i + 1);
    const double w = at - static_cast<double>(i);
    out.push_back((1.0 - w) * path[i] + w * path[j]);
  }
  return out;
}

// Multi-seed candidates beyond the seed paths: the visibility-graph path of every side
// assignment of the (up to 5) static obstacles nearest the route, cheapest walked path
// first, and with traffic the free path walked at other speeds.
std::vector<std::vector<Vec2>> extra_candidates(const PlanningProblem& p,
                                                const PlannerParams& params,
                                                const std::vector<Vec2>* free_path) {
  constexpr int kMaxEnumerated = 5;  // 32 classes
  std::vector<std::pair<double, std::vector<Vec2>>> ranked;
  const double extra = 0.5 * p.max_speed_mps * p.dt_s + 2.0 * params.clearance_buffer_m;
  for (const auto& sides : homotopies(p, kMaxEnumerated)) {
    auto path = detail::geometric_seed(p, extra, sides);
    if (!path) path = detail::geometric_seed(p, 2.0 * params.clearance_buffer_m, sides);
    if (path) ranked.emplace_back(deviation_cost(p, params, *path), std::move(*path));
  }
  if (free_path && has_traffic(p)) {
    for (const double factor : {0.6, 0.8, 1.25, 1.6}) {
      auto path = time_warped(*free_path, factor);
      ranked.emplace_back(deviation_cost(p, params, path), std::move(path));
    }
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::vector<Vec2>> out;
  for (auto& r : ranked) out.push_back(std::move(r.second));
  return out;
}

std::optional<Seeded> best_seed(const Formulated& base, const PlanningProblem& p,
                                const PlannerParams& params,
                                const std::optional<std::vector<Vec2>>& warm_start) {
  const std::vector<std::vector<Vec2>> seeds = seed_paths(p, params, warm_start);
  std::vector<std::optional<Seeded>> results(seeds.size());
  // Descents are independent LPs: share them out over the configured threads.
  const int workers =
      std::clamp(params.threads, 1, std::max<int>(1, static_cast<int>(seeds.size())));
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) {
    pool.emplace_back([&, w] {
      for (std::size_t i = w; i < seeds.size(); i += workers) results[i] = descend(base, seeds[i]);
    });
  }
  for (std::size_t i = 0; i < seeds.size(); i += workers) results[i] = descend(base, seeds[i]);
  for (std::thread& t : pool) t.join();
  std::optional<Seeded> best;
  for (auto& s : results) {
    if (s && (!best || s->objective < best->objective)) best = std::move(s);
  }
  return best;
}

detail::SolverSettings settings_of(const PlannerParams& params) {
  return {params.time_limit_s, params.threads, params.relative_gap, params.cut_generators};
}

void count_model(const Formulated& f, Plan& plan) {
  plan.variables = f.model.columns();
  plan.binaries = f.model.integers();
  plan.constraints = f.model.rows();
}

}  // namespace

std::vector<PlanPoint> timed_points(const std::vector<Vec2>& positions, double dt_s) {
  std::vector<PlanPoint> points(positions.size());
  for (std::size_t k = 0; k < positions.size(); ++k) {
    points[k].t_s = dt_s * static_cast<double>(k);
    points[k].position_m = positions[k];
    if (k + 1 < positions.size()) {
      points[k].velocity_mps = (1.0 / dt_s) * (positions[k + 1] - positions[k]);
    }
  }
  return points;
}

double deviation_cost(const PlanningProblem& problem, const PlannerParams& params,
                      const std::vector<Vec2>& positions) {
  double cost = 0.0;
  for (std::size_t k = 0; k < positions.size(); ++k) {
    const Vec2 r = problem.reference_at(static_cast<int>(k));
    cost += step_weight(params, static_cast<int>(k), static_cast<int>(positions.size()) - 1) *
            (params.cost_x * std::abs(positions[k].x - r.x) +
             params.cost_y * std::abs(positions[k].y - r.y));
  }
  return cost;
}

double root_lp_bound(const PlanningProblem& problem, const PlannerParams& params) {
  const Formulated f =
      detail::formulate(problem, params, detail::options_for(params), std::nullopt);
  if (f.infeasible) return std::nan("");
  const SolveOutcome lp = detail::solve_lp(f.model);
  return lp.result == SolveResult::kOptimal ? lp.objective : std::nan("");
}

Plan hold_plan(const PlanningProblem& problem, Vec2 position, PlanStatus status,
               std::string reason) {
  Plan plan;
  plan.status = status;
  plan.reason = std::move(reason);
  const double dt = std::isfinite(problem.dt_s) && problem.dt_s > 0.0 ? problem.dt_s : 1.0;
  const int steps = problem.steps >= 1 && problem.steps <= detail::kMaxSteps ? problem.steps : 1;
  if (!is_finite(position)) return plan;  // nowhere sensible to hold: no points at all
  plan.points = timed_points(std::vector<Vec2>(steps + 1, position), dt);
  return plan;
}

MilpPlanner::MilpPlanner(PlannerParams params, SecondsClock clock)
    : params_(params), clock_(std::move(clock)) {}

namespace {

class PlanRun {
 public:
  PlanRun(const PlanningProblem& p, const PlannerParams& params, const SecondsClock& clock)
      : p_(p), params_(params), clock_(clock), started_s_(clock ? clock() : 0.0) {}

  Plan run(const std::optional<std::vector<Vec2>>& warm_start) {
    const detail::ModelOptions options = detail::options_for(params_);
    Formulated base = detail::formulate(p_, params_, options, std::nullopt);
    if (base.infeasible) return hold(PlanStatus::kInfeasible, *base.infeasible);
    if (params_.formulation == Formulation::kPaper) {
      return finish(base, detail::solve_milp(base.model, settings_of(params_), std::nullopt),
                    std::nullopt);
    }
    const bool switches = params_.switch_descent && detail::pass_search_applies(p_, options);
    std::optional<Seeded> seed = params_.multi_seed_descent
                                     ? multi_seed(base, options, switches, warm_start)
                                     : best_seed(base, p_, params_, warm_start);
    if (seed && switches && !params_.multi_seed_descent) {
      seed = descended(options, std::move(*seed), single_seed_late());
    }
    // Every plan better than the incumbent lies in the boxes this bound implies; the slack
    // keeps the incumbent itself feasible despite round-off.
    std::optional<double> bound;
    if (seed) bound = seed->objective * (1.0 + 1e-7) + 1e-6;
    Plan plan = lazy_solve(options, seed, bound);
    plan.warm_start_used = seed.has_value();
    return plan;
  }

 private:
  // Obstacle units enter the MILP only once a solution violates them (plus neighbours):
  // each round solves a relaxation, so a solution that clears every unit is optimal.
  Plan lazy_solve(detail::ModelOptions options, const std::optional<Seeded>& seed,
                  std::optional<double> bound) const {
    const auto units = detail::unit_endpoints(p_, options);
    options.active.assign(p_.obstacles.size(), std::vector<char>(units.size(), 0));
    detail::SolverSettings settings = settings_of(params_);
    double solver_s = 0.0;
    for (int round = 0;; ++round) {
      Formulated f = detail::formulate(p_, params_, options, bound);
      if (f.infeasible) {
        return seed ? finish_with_seed(f, *seed, true)
                    : hold(PlanStatus::kInfeasible, *f.infeasible);
      }
      const double left = params_.time_limit_s - elapsed_s(solver_s);
      if (seed && round > 0 && left < params_.min_round_share * params_.time_limit_s) {
        return finish_with_seed(f, *seed, false);
      }
      settings.time_limit_s = std::max(1e-3, left);
      const SolveOutcome out = detail::solve_milp(f.model, settings, bound);
      solver_s += out.seconds;
      if (out.values.empty()) return finish(f, out, seed);
      const auto missing = detail::violated_units(p_, options, detail::positions_of(f, out.values));
      if (!activate(options.active, missing)) return finish(f, out, seed);
      // The round's solution clears only its active units: with no time for another round
      // it is no plan, and the incumbent stands, with this relaxation's bound.
      if (elapsed_s(solver_s) >= params_.time_limit_s) {
        SolveOutcome late;
        late.result = SolveResult::kNoSolutionInTime;
        late.best_bound = out.best_bound;
        late.seconds = out.seconds;
        return finish(f, late, seed);
      }
    }
  }

  // Every seed path's faces as an LP, then the extra candidates' (cheapest walked path
  // first) while the evaluation share of the time lasts; then descents from the best
  // distinct starts (static rectangles: after the single-seed path's result), within a
  // share of the time limit (at most 0.75 s) when there is a clock: the switch descent
  // where every obstacle is a static rectangle passed once (its LPs are smaller), else the
  // face descent.
  std::optional<Seeded> multi_seed(const Formulated& base, const detail::ModelOptions& options,
                                   bool switches,
                                   const std::optional<std::vector<Vec2>>& warm_start) const {
    constexpr double kShare = 0.75, kMaxSeedingS = 0.75, kEvaluationShare = 0.4;
    constexpr std::size_t kDescents = 3;
    constexpr int kLpsPerDescent = 600, kMoveIterations = 80;
    const double budget_s = std::min(kShare * params_.time_limit_s, kMaxSeedingS);
    const auto after = [this](double s) { return clock_ && clock_() - started_s_ > s; };
    const auto late = [&] { return after(budget_s); };
    // Static rectangles only: the single-seed path first (its seeds, re-picked faces and
    // switch descent), so the other starts can only improve on it (the paper scenario
    // keeps its plan: nothing beats that optimum). It keeps its own time share, so the
    // other starts get what it leaves.
    std::optional<Seeded> best;
    if (switches) {
      best = best_seed(base, p_, params_, warm_start);
      if (best) best = descended(options, std::move(*best), single_seed_late());
    }
    PlannerParams plain = params_;
    plain.homotopy_seeds = false;
    const auto seeds = seed_paths(p_, plain, warm_start);
    const std::size_t free_index = warm_start && !warm_start->empty() ? 1 : 0;
    const auto extra =
        extra_candidates(p_, params_, seeds.size() > free_index ? &seeds[free_index] : nullptr);
    detail::FaceDescent search(p_, base);
    std::vector<detail::FacePlan> starts;
    for (std::size_t i = 0; i < seeds.size() + extra.size(); ++i) {
      if (i >= seeds.size() && !starts.empty() && after(kEvaluationShare * budget_s)) break;
      const auto& path = i < seeds.size() ? seeds[i] : extra[i - seeds.size()];
      if (auto s = search.evaluate(fit_to_horizon(path, p_))) starts.push_back(std::move(*s));
    }
    std::stable_sort(starts.begin(), starts.end(),
                     [](const auto& a, const auto& b) { return a.objective < b.objective; });
    std::vector<const std::vector<double>*> descended_from;
    for (const detail::FacePlan& start : starts) {
      if (descended_from.size() == kDescents || (best && late())) break;
      const bool repeat = std::any_of(descended_from.begin(), descended_from.end(),
                                      [&](const auto* b) { return *b == start.binaries; });
      if (repeat) continue;
      descended_from.push_back(&start.binaries);
      Seeded d = switches ? descended(options, Seeded{start.positions, start.objective}, late)
                          : as_seeded(search.descend(start, late, kLpsPerDescent, kMoveIterations));
      if (!best || d.objective < best->objective) best = std::move(d);
    }
    return best;
  }

  // The single seed's switch descent may take 90 % of the time limit.
  std::function<bool()> single_seed_late() const {
    constexpr double kDescentShare = 0.9;
    return
        [this] { return clock_ && clock_() - started_s_ > kDescentShare * params_.time_limit_s; };
  }

  static Seeded as_seeded(detail::FacePlan plan) {
    return Seeded{std::move(plan.positions), plan.objective};
  }

  // The seed's switch samples moved to a local optimum, within a share of the time limit
  // (CBC keeps the rest to improve on it or prove it).
  Seeded descended(const detail::ModelOptions& options, Seeded seed,
                   const std::function<bool()>& late) const {
    auto d = detail::switch_descent(p_, params_, options, seed.positions, seed.objective, late);
    if (!d || d->objective >= seed.objective) return seed;
    return Seeded{std::move(d->positions), d->objective};
  }

  // The time limit covers the whole plan() call when the caller gave a clock (model
  // building and seed LPs included), else CBC's own time.
  double elapsed_s(double solver_s) const { return clock_ ? clock_() - started_s_ : solver_s; }

  // Adds violated units and their neighbours; false if nothing new was violated.
  static bool activate(std::vector<std::vector<char>>& active,
                       const std::vector<std::vector<char>>& violated) {
    bool added = false;
    for (std::size_t o = 0; o < active.size(); ++o) {
      const int n = static_cast<int>(active[o].size());
      for (int u = 0; u < n; ++u) {
        if (!violated[o][u] || active[o][u]) continue;
        for (int v = std::max(0, u - 2); v <= std::min(n - 1, u + 2); ++v) active[o][v] = 1;
        added = true;
      }
    }
    return added;
  }

  Plan hold(PlanStatus status, std::string reason) const {
    Plan plan = hold_plan(p_, p_.start_m, status, std::move(reason));
    plan.formulation = to_string(params_.formulation);
    return plan;
  }

  // proven: pruning found no room for anything better, so the incumbent is optimal.
  Plan finish_with_seed(const Formulated& f, const Seeded& seed, bool proven) const {
    SolveOutcome fake;
    fake.result = proven ? SolveResult::kInfeasible : SolveResult::kNoSolutionInTime;
    return finish(f, fake, seed);
  }

  Plan finish(const Formulated& f, const SolveOutcome& out,
              const std::optional<Seeded>& seed) const {
    std::vector<Vec2> positions;
    Plan plan;
    if (!out.values.empty()) {
      positions = detail::positions_of(f, out.values);
      plan.status = out.result == SolveResult::kOptimal ? PlanStatus::kOptimal
                                                        : PlanStatus::kFeasibleTimeLimit;
      plan.best_bound = out.best_bound;
    } else if (seed) {
      // Nothing better than the incumbent: proven (search exhausted) or not found in time.
      positions = seed->positions;
      const bool proven = out.result == SolveResult::kInfeasible;
      plan.status = proven ? PlanStatus::kOptimal : PlanStatus::kFeasibleTimeLimit;
      plan.best_bound = proven ? seed->objective : std::min(out.best_bound, seed->objective);
    } else {
      const bool infeasible = out.result == SolveResult::kInfeasible;
      plan = hold(infeasible ? PlanStatus::kInfeasible : PlanStatus::kSolverError,
                  infeasible ? "no plan satisfies the limits and obstacles"
                             : "no feasible plan within the time limit");
      count_model(f, plan);
      return plan;
    }
    plan = verified(f, std::move(plan), positions);
    plan.solve_time_s = out.seconds;
    return plan;
  }

  Plan verified(const Formulated& f, Plan plan, const std::vector<Vec2>& positions) const {
    plan.formulation = to_string(params_.formulation);
    plan.points = timed_points(positions, p_.dt_s);
    plan.objective = deviation_cost(p_, params_, positions);
    plan.gap = plan.status == PlanStatus::kOptimal
                   ? 0.0
                   : std::max(0.0, plan.objective - plan.best_bound) /
                         std::max(1e-9, std::abs(plan.objective));
    if (plan.status == PlanStatus::kOptimal) plan.best_bound = plan.objective;
    count_model(f, plan);
    const CheckResult check = PathChecker::for_problem(p_).check(plan.points, p_.obstacles);
    plan.min_clearance_m = check.min_clearance_m;
    if (check.ok) {
      plan.verified = true;
      return plan;
    }
    Plan rejected = hold(PlanStatus::kCheckFailed, "checker: " + check.violation);
    rejected.rejected_points = std::move(plan.points);
    rejected.objective = plan.objective;
    rejected.best_bound = plan.best_bound;
    rejected.min_clearance_m = check.min_clearance_m;
    count_model(f, rejected);
    return rejected;
  }

  const PlanningProblem& p_;
  const PlannerParams& params_;
  const SecondsClock& clock_;
  double started_s_;
};

}  // namespace

Plan MilpPlanner::plan(const PlanningProblem& problem,
                       const std::optional<std::vector<Vec2>>& warm_start) const {
  const double t0 = clock_ ? clock_() : 0.0;
  Plan plan;
  if (auto reason = detail::invalid_reason(problem)) {
    plan = hold_plan(problem, problem.start_m, PlanStatus::kInvalidInput, *reason);
    plan.formulation = to_string(params_.formulation);
  } else {
    plan = PlanRun(problem, params_, clock_).run(warm_start);
  }
  if (plan.status == PlanStatus::kInvalidInput || plan.status == PlanStatus::kInfeasible ||
      plan.status == PlanStatus::kCheckFailed || plan.status == PlanStatus::kSolverError) {
    // A hold is still checked: it tells the caller whether standing still is safe.
    plan.verified = !plan.points.empty() &&
                    PathChecker::for_problem(problem).check(plan.points, problem.obstacles).ok;
  }
  if (clock_) plan.solve_time_s = clock_() - t0;
  return plan;
}

const char* to_string(Formulation formulation) {
  return formulation == Formulation::kPaper ? "paper" : "continuous";
}

}  // namespace helmsman::planner
