#include "eval.hpp"

#include <gtest/gtest.h>

namespace helmsman::perctool {
namespace {

// A short hard-world sequence against looser thresholds than the 120-frame targets.
TEST(PerceptionEval, ShortHardSequenceMeetsLooseTargets) {
  EvalOptions o;
  o.frames = 12;
  o.world = World::kHard;
  const nlohmann::json r = run_eval(o, default_targets(World::kHard));
  EXPECT_EQ(r["world"], "hard");
  EXPECT_GE(r["ground_truths"].get<int>(), 15);
  EXPECT_GE(r["recall"].get<double>(), 0.6);
  EXPECT_GE(r["precision"].get<double>(), 0.7);
  EXPECT_LE(r["position_rmse_m"].get<double>(), 0.25);
  EXPECT_EQ(r["by_range"].size(), 7u);  // 1-2 ... 12-15 m
}

TEST(PerceptionEval, BasinKeepsItsFigures) {
  EvalOptions o;
  o.frames = 24;
  const nlohmann::json r = run_eval(o, default_targets(World::kBasin));
  EXPECT_GE(r["recall"].get<double>(), 0.99);
  EXPECT_GE(r["precision"].get<double>(), 0.99);
  EXPECT_GE(r["orientation_recall_pi8"].get<double>(), 0.9);
  EXPECT_LE(r["position_rmse_m"].get<double>(), 0.06);
}

}  // namespace
}  // namespace helmsman::perctool
