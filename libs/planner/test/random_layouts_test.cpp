#include "helmsman/planner/random_layouts.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "helmsman/planner/milp_planner.hpp"
#include "helmsman/planner/path_checker.hpp"
#include "validation.hpp"

namespace helmsman::planner {
namespace {

using geometry::Vec2;

bool same_layout(const PlanningProblem& a, const PlanningProblem& b) {
  if (a.obstacles.size() != b.obstacles.size() || a.safety_margin_m != b.safety_margin_m ||
      a.goal_m.x != b.goal_m.x || a.goal_m.y != b.goal_m.y) {
    return false;
  }
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    const auto& va = a.obstacles[i].shape.vertices;
    const auto& vb = b.obstacles[i].shape.vertices;
    if (va.size() != vb.size()) return false;
    for (std::size_t j = 0; j < va.size(); ++j) {
      if (va[j].x != vb[j].x || va[j].y != vb[j].y) return false;
    }
    if (a.obstacles[i].velocity_mps.x != b.obstacles[i].velocity_mps.x) return false;
  }
  return true;
}

TEST(RandomLayouts, SameSeedSameLayoutOtherSeedOther) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    EXPECT_TRUE(same_layout(random_layout(seed), random_layout(seed))) << seed;
    EXPECT_FALSE(same_layout(random_layout(seed), random_layout(seed + 1))) << seed;
  }
}

// Pinned: the benchmark's cached optima belong to exactly these layouts.
TEST(RandomLayouts, FirstLayoutIsPinned) {
  const PlanningProblem p = random_layout(1);
  const LayoutSummary s = summarize_layout(p);
  EXPECT_EQ(describe(s), "3 boxes, 4 polygons, 0 vessels, route 16.5 m, margin 1.45 m");
}

TEST(RandomLayouts, EveryLayoutKeepsThePromisesAndTheMixIsWide) {
  int fewest = 99, most = 0, with_vessels = 0, with_polygons = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const PlanningProblem p = random_layout(seed);
    EXPECT_EQ(layout_defect(p), "") << "seed " << seed;
    EXPECT_EQ(detail::invalid_reason(p), std::nullopt) << "seed " << seed;
    const LayoutSummary s = summarize_layout(p);
    const int n = s.boxes + s.polygons + s.vessels;
    fewest = std::min(fewest, n), most = std::max(most, n);
    with_vessels += s.vessels > 0 ? 1 : 0;
    with_polygons += s.polygons > 0 ? 1 : 0;
    EXPECT_GE(s.route_m, 16.0);
    EXPECT_LE(s.route_m, 20.0);
  }
  EXPECT_EQ(fewest, 1);
  EXPECT_EQ(most, 8);
  EXPECT_GT(with_vessels, 30);  // about 30 % of 200
  EXPECT_LT(with_vessels, 90);
  EXPECT_GT(with_polygons, 60);  // polygons are 35 % of the static obstacles
}

TEST(RandomLayouts, DefectsAreFound) {
  PlanningProblem p = random_layout(3);
  ASSERT_EQ(layout_defect(p), "");
  PlanningProblem overlapping = p;
  overlapping.obstacles.push_back(overlapping.obstacles.front());
  overlapping.obstacles.back().id = 77;
  EXPECT_NE(layout_defect(overlapping), "");
  PlanningProblem blocked = p;
  blocked.obstacles.push_back(Obstacle::rectangle(78, p.goal_m, 0.0, 1.0, 0.3));
  EXPECT_NE(layout_defect(blocked), "");
  PlanningProblem empty = p;
  empty.obstacles.clear();
  EXPECT_NE(layout_defect(empty), "");
}

TEST(RandomLayouts, PolygonGap) {
  const auto a = geometry::rotated_rectangle({0.0, 0.0}, 0.0, 2.0, 1.0);  // x +-1, y +-0.5
  EXPECT_NEAR(polygon_gap(a, geometry::rotated_rectangle({0.0, 3.0}, 0.0, 2.0, 1.0)), 2.0, 1e-9);
  EXPECT_EQ(polygon_gap(a, geometry::rotated_rectangle({0.5, 0.5}, 0.3, 2.0, 1.0)), 0.0);
  // A cross: no vertex of either inside the other, yet they overlap.
  EXPECT_EQ(polygon_gap(a, geometry::rotated_rectangle({0.0, 0.0}, 1.5707963, 2.0, 0.2)), 0.0);
}

// Layouts small enough for a quick deterministic test (no clock: every descent runs to
// its local optimum; CBC gets a millisecond, so the seeds decide).
std::vector<std::uint64_t> small_layouts(int count) {
  std::vector<std::uint64_t> out;
  for (std::uint64_t seed = 1; static_cast<int>(out.size()) < count; ++seed) {
    if (random_layout(seed).obstacles.size() <= 4) out.push_back(seed);
  }
  return out;
}

PlannerParams seeds_only(bool multi) {
  PlannerParams p;
  p.time_limit_s = 1e-3;
  p.multi_seed_descent = multi;
  return p;
}

TEST(RandomLayouts, MultiSeedDescentIsNeverWorseThanTheSingleSeed) {
  int better = 0;
  for (const std::uint64_t seed : small_layouts(6)) {
    const PlanningProblem p = random_layout(seed);
    const Plan single = MilpPlanner(seeds_only(false)).plan(p);
    const Plan multi = MilpPlanner(seeds_only(true)).plan(p);
    ASSERT_TRUE(is_usable(multi.status)) << seed << ": " << multi.reason;
    ASSERT_TRUE(multi.verified) << seed;
    if (!is_usable(single.status)) continue;
    EXPECT_LE(multi.objective, single.objective * (1.0 + 1e-9) + 1e-9) << "seed " << seed;
    better += multi.objective < 0.99 * single.objective ? 1 : 0;
  }
  EXPECT_GE(better, 1);  // the set has layouts where the single seed stops short
}

// The plan sampled every 0.1 s, each sample against every obstacle where it then is: an
// independent check beside the PathChecker's segment distances.
double least_sampled_clearance(const PlanningProblem& p, const Plan& plan) {
  double least = INFINITY;
  for (std::size_t k = 0; k + 1 < plan.points.size(); ++k) {
    const PlanPoint& a = plan.points[k];
    const PlanPoint& b = plan.points[k + 1];
    for (int i = 0; i < 20; ++i) {
      const double w = i / 20.0;
      const double t = a.t_s + w * (b.t_s - a.t_s);
      const Vec2 at = (1.0 - w) * a.position_m + w * b.position_m;
      for (const Obstacle& o : p.obstacles) {
        least = std::min(least, distance(at, o.shape_at(t)) - o.margin_at(p.safety_margin_m, t));
      }
    }
  }
  return least;
}

TEST(RandomLayouts, PlansOnGeneratedLayoutsAreCollisionFree) {
  PlannerParams params;
  params.time_limit_s = 0.5;  // whatever it finds by then must be safe (no figure judged)
  const SecondsClock clock = [] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  };
  int planned = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const PlanningProblem p = random_layout(seed);
    const Plan plan = MilpPlanner(params, clock).plan(p);
    if (!is_usable(plan.status)) continue;
    ++planned;
    EXPECT_TRUE(plan.verified) << seed;
    EXPECT_TRUE(PathChecker::for_problem(p).check(plan.points, p.obstacles).ok) << seed;
    EXPECT_GT(least_sampled_clearance(p, plan), -1e-6) << "seed " << seed;
    EXPECT_LT(norm(plan.points.back().position_m - p.goal_m), 0.5) << "seed " << seed;
  }
  EXPECT_GE(planned, 9);
}

}  // namespace
}  // namespace helmsman::planner
